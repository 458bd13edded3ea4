"""From an utterance's text to lexicon entry keys: normalising, vocatives, phrases, task names."""

from __future__ import annotations

import dataclasses
import functools
import re
from dataclasses import dataclass, field

from engine.nlu import (address_terms, block_moves, board_adjuncts, board_distances, board_frame, degree_phrases,
                        dictionary, memo, paths, periphery, placement_order, reasons, requests, sequence_words,
                        wanted_states, watching)
from engine.nlu.lexicon import Lexicon
from engine.nlu.repairs import without_self_repairs

_WORD = re.compile(r"\w+(?:'\w+)?|[^\w\s]", re.UNICODE)
_DROPPED_PUNCT = frozenset(".!?;:\"()[]{}'`")
_NAME = re.compile(r"^[a-z][a-z0-9_]*$")
_IN_WORD_HYPHEN = re.compile(r"(?<=[^\W\d_])-(?=[^\W\d_])")
_HYPHEN_DASH = re.compile(r"\s[-\u2013\u2014]+\s|[\u2013\u2014]")
_BROKEN_OFF = re.compile(r"\b(\w+)-\s*(?=\1\w)")  # "the pl- plate", "c-cup": a word begun, broken off, said again
_ELLIPSIS = re.compile(r"\.{2,}|\u2026")  # "grab the... the knife": a pause, as a comma is
_SPACED_CONTRACTION = re.compile(r"(?<=\w) +(?=(?:n't|'s|'re|'ll|'ve|'d|'m)\b)")  # "it 's", "do n't": tokenised text


class UtteranceError(ValueError):
    """The utterance cannot be tokenised; the message says why."""


@dataclass
class Tokens:
    keys: list[str]
    unknown: list[str] = field(default_factory=list)
    task: str | None = None
    robot_mentions: list[str] = field(default_factory=list)
    speaker_mentions: list[str] = field(default_factory=list)
    agent_mentions: dict[str, str] = field(default_factory=dict)  # a named agent's word -> its id
    degree: str | None = None  # the first degree word's name ("a_bit" for "a bit"), see lexicon [degrees]
    manner: list[str] = field(default_factory=list)  # how to act ("quickly"), taken out: no action takes it
    measures: list[str] = field(default_factory=list)  # "ninety degrees", "five feet": taken out, no action takes one
    adverbs: list[str] = field(default_factory=list)  # unknown words after the first ending in -ly ("speedily")
    reasons: list[str] = field(default_factory=list)  # a clause of reason after the command ("as I do not know ..."), taken out
    places: list[str] = field(default_factory=list)  # a second place of a placement ("... and below the plate"), taken out


def words(text: str, lexicon: Lexicon, disfluent: bool = False) -> list[str]:
    """Lower-cased words and commas, contractions expanded, other punctuation dropped,
    disfluencies taken out (kept when `disfluent`). Worked out once per text (`engine.nlu.memo`):
    deciding one utterance reads its words a dozen times."""
    said = _WORDS.get(lexicon, text, lambda: tuple(_words_said(text, lexicon)))
    if disfluent:
        return list(said)
    return list(_FLUENT.get(lexicon, text, lambda: tuple(without_disfluencies(list(said), lexicon))))


_WORDS = memo.TextMemo(512)
_FLUENT = memo.TextMemo(512)


def _words_said(text: str, lexicon: Lexicon) -> list[str]:
    text = _ELLIPSIS.sub(" , ", text.replace("\u2019", "'").replace("\u2018", "'").lower())
    text = _BROKEN_OFF.sub("", text) if "-" in text else text
    text = _SPACED_CONTRACTION.sub("", text) if " '" in text or " n'" in text else text
    text = _HYPHEN_DASH.sub(",", _IN_WORD_HYPHEN.sub(" ", text))  # "pick-up", "mess-hall": two words; a dash: a pause
    out: list[str] = []
    said = _WORD.findall(text)
    i = 0
    while i < len(said):
        w = said[i]
        i += 1
        if w in _DROPPED_PUNCT:
            continue
        spaced = lexicon.contractions.get(f"{w}'{said[i]}") if i < len(said) and said[i] in CONTRACTED_ENDS else None
        if spaced:  # "don t", "it s", "you re": a contraction typed with a space for its apostrophe
            out.extend(spaced)
            i += 1
            continue
        misplaced = lexicon.contraction_letters.get(w.replace("'", "")) if "'" in w else None  # "do'nt"
        out.extend(lexicon.contractions.get(w) or misplaced or (w,))
    return out


CONTRACTED_ENDS = frozenset({"t", "s", "m", "d", "re", "ll", "ve"})  # what a contraction's apostrophe goes before


def without_disfluencies(ws: list[str], lexicon: Lexicon) -> list[str]:
    """Without fillers ("um", "uh"), a word said twice in a row ("the the cup") unless the pair is a
    phrase ("bye bye"), a phrase restarted ("grab the grab the cup") and what a repair repairs
    ("the red, I mean the blue block", "a block, a red block"), until none is left. Fillers alone
    are kept: they are what was said."""
    out = _said_once(ws, lexicon)
    while True:
        repaired = without_repairs(without_self_repairs(out, lexicon), lexicon)
        if repaired == out:
            return out or ws
        out = _said_once(repaired, lexicon)  # a repair may leave a phrase said twice


def _said_once(ws: list[str], lexicon: Lexicon) -> list[str]:
    """Without fillers (a word, or a phrase set off by commas: "find the, you know, the spoon"), a
    word said twice in a row (with only a pause between: "the, the cup") and a phrase restarted."""
    fillers = _as_set(lexicon.settings.fillers)
    out: list[str] = []
    hesitated = False  # a filler said since the last word
    for i, w in enumerate(ws):
        if w in fillers or _a_hesitation(w):
            hesitated = True
            continue
        if w != "," and hesitated:
            del out[len(out) - _hesitated_over(out, w, lexicon):]
        hesitated = hesitated and w == ","
        if w != "," and _repeated(out, w) and (w, w) not in lexicon.phrases:
            del out[len(out) - 1 - out[::-1].index(w) + 1:]  # the pause between goes with it
            continue
        if out and _broken_off_before(out[-1], w, lexicon):  # "the cu cup": begun, broken off, said again
            out.pop()
        out.append(w)
        if w == ",":
            del out[len(out) - _aside_length(out, lexicon):]
        del out[len(out) - said_again(out):]
    return out


_HESITATION = re.compile(r"^(u+h*m+|u+h+|e+r+m*|e+h+m*|h+m+|m{2,}|a+h+)$")


def _a_hesitation(word: str) -> bool:
    """A sound of hesitation however long it is typed ("ummm", "uhhh", "errr", "hmmmm")."""
    return len(word) > 2 and _HESITATION.match(word) is not None


def _hesitated_over(out: list[str], w: str, lexicon: Lexicon) -> int:
    """How many of the last words a hesitation before `w` repairs: a verb or a colour said just
    before another ("grab uh find the cup", "the blue uh red block"), or a noun phrase restarted
    with its determiner ("point at the plate, er, the cup": from the determiner's last saying, no
    "and" between); 0 when it repairs nothing (a filler between words that go on)."""
    said = [x for x in out if x != ","]
    if not said:
        return 0
    last, commas = said[-1], len(out) - 1 - out[::-1].index(said[-1])
    if (w in lexicon.verb_words and last in lexicon.verb_words and not lexicon.is_function_word(last)
            or w in lexicon.colours and last in lexicon.colours):  # "can you um look": "you" is no verb repaired
        return len(out) - commas
    if w in REPAIRED and w in out:  # the noun phrase said just before the hesitation, nothing after it
        start = len(out) - 1 - out[::-1].index(w)
        if all(x == "," or not lexicon.is_function_word(x) and x not in lexicon.verb_words for x in out[start + 1:]):
            return len(out) - start
    return 0


def _broken_off_before(fragment: str, word: str, lexicon: Lexicon) -> bool:
    """Whether `fragment` is the start of `word` and no word of the lexicon ("cu" of "cup", "kn" of
    "knife", "poi" of "point": an English word too, but none a person says right before the word it begins)."""
    if fragment == "i" and word in _BEGUN_WITH_I:  # "the door i in front of you": no "I" goes before "in"
        return True
    return (len(fragment) < len(word) and word.startswith(fragment) and fragment.isalpha()
            and not lexicon.knows(fragment) and not lexicon.is_function_word(fragment)
            and (fragment, word) not in lexicon.phrases_begun)  # "re red" is begun again, "re do" a phrase


_BEGUN_WITH_I = frozenset({"in", "into", "inside"})  # prepositions a broken-off "i" begins


def _repeated(out: list[str], w: str) -> bool:
    """Whether `w` is the word said last, with nothing or only commas after it."""
    last = next((x for x in reversed(out) if x != ","), None)
    return last == w and (out[-1] == w or len(out) > 1)


def _aside_length(out: list[str], lexicon: Lexicon) -> int:
    """How many of the last words (a comma, a filler of several words, the comma that ends it) are
    an aside said between two commas ("find the, you know, the spoon") or first ("like, grab the
    cup"): 0 when they are not."""
    for aside in lexicon.settings.asides:
        said = aside.split()
        n = len(said) + 2
        if len(out) >= n and out[-n] == "," and out[-n + 1:-1] == said:
            return n - 1  # the first comma stays: a pause
        if len(out) == n - 1 and out[:-1] == said:  # said first: "like, grab the cup"
            return n - 1
    return 0


MOST_SAID_AGAIN = 4  # the words of a phrase restarted at most ("put the cup on, put the cup on the plate")


def said_again(ws: list[str]) -> int:
    """How many of the last words (and the commas before them) say again the words just before
    them: a phrase of two to MOST_SAID_AGAIN words restarted ("grab the grab the cup", "put the,
    put the cup down"); 0 when they do not."""
    if len(ws) < 4 or ws.index(ws[-1]) == len(ws) - 1:  # most words: the last one not said before
        return 0
    for n in range(2, MOST_SAID_AGAIN + 1):
        last = ws[-n:]
        if len(ws) < 2 * n or "," in last:
            continue
        end = len(ws) - n
        while end > 0 and ws[end - 1] == ",":
            end -= 1
        if end >= n and ws[end - n : end] == last:
            return len(ws) - end
    return 0


REPAIRED = ("a", "an", "the", "this", "that")  # the determiners a noun phrase said again opens with
MAX_REPAIRED = 5  # the words of a noun phrase said again, at most ("a big red wooden block")


def without_repairs(ws: list[str], lexicon: Lexicon) -> list[str]:
    """A noun phrase said again, the second time as meant ("a block, a red block", "the cup the
    blue cup"): the last version kept. Both open with a determiner and hold no function word
    between (so "the block on the block" is two things), and end with the same word, or the first
    is broken off before its noun ("the red uh the blue block": only modifiers said)."""
    if sum(w in REPAIRED for w in ws) < 2:  # most utterances: no noun phrase said twice
        return ws
    out = list(ws)
    i = 0
    while i < len(out):
        first = _repaired_span(out, i, lexicon)
        if first is not None:
            j = first
            while j < len(out) and out[j] == ",":  # a pause or two between ("a block, er, the blue block")
                j += 1
            second = _repaired_span(out, j, lexicon)
            if second is not None and (out[second - 1] == out[first - 1] or _broken_off(out[i + 1:first], lexicon)) \
                    and not _a_list_goes_on(out, j, second):
                del out[i:j]
                continue
        i += 1
    return out


def _a_list_goes_on(ws: list[str], second: int, end: int) -> bool:
    """ "the blue block, the red block and the plate": a list of things (its last joined by "and"),
    not the first said again, when the second differs from the first after a comma and "and" follows."""
    return ws[second - 1] == "," and end + 1 < len(ws) and ws[end] == "and" and ws[end + 1] in REPAIRED


def _broken_off(said: list[str], lexicon: Lexicon) -> bool:
    """Whether the words after a determiner are modifiers only, no noun ("the red", "a big")."""
    return all(lexicon.word_kind(w) == "modifier" for w in said)


def _repaired_span(ws: list[str], i: int, lexicon: Lexicon) -> int | None:
    """Where a noun phrase that may be said again ends (after its last word), from a determiner at i."""
    if i >= len(ws) or ws[i] not in REPAIRED:
        return None
    end = i + 1
    while end < len(ws) and end - i <= MAX_REPAIRED and ws[end] != "," and ws[end] not in REPAIRED \
            and not lexicon.is_function_word(ws[end]) and ws[end] not in lexicon.verb_words:
        end += 1
    return end if end > i + 1 else None


def moved_particle(ws: list[str], lexicon: Lexicon) -> list[str] | None:
    """A particle said after the object moved back to its verb: "pick the spoon up" -> "pick up
    the spoon", "let the knife go" -> "let go of the knife", for any verb phrase of the lexicon
    that is a verb and its particle (and a preposition after it); None when there is none to move."""
    split = _split_phrases(lexicon)
    moved = None
    for _ in range(len(ws)):  # each command's particle: "point the knife out and pick it up"
        again = _one_particle_moved(moved or ws, split)
        if again is None:
            return moved
        moved = again
    return moved


def _one_particle_moved(ws: list[str], split: dict[tuple[str, str], tuple[str, ...]]) -> list[str] | None:
    for i in range(2, len(ws)):
        for j in range(i - 1):
            tail = split.get((ws[j], ws[i]))
            # a verb said with its particle already ("set down the knife on top of ...") takes no other
            if tail is not None and not _opens_a_noun_phrase(ws, i + 1) and ws[j + 1] not in PARTICLES \
                    and ws[i - 1] not in ARTICLES_AND_POSSESSIVES:  # "take the block in the back": a noun
                return ws[: j + 1] + [ws[i], *tail] + ws[j + 1 : i] + ws[i + 1 :]
    return None


ARTICLES_AND_POSSESSIVES = frozenset({"the", "a", "an", "my", "your", "its", "his", "her", "their", "our"})
NOUN_PHRASE_OPENERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your", "its", "it", "them",
                                 "me", "some", "any", "each", "every", "both", "all"})


def _opens_a_noun_phrase(ws: list[str], i: int) -> bool:
    """Whether a noun phrase starts at word i: then the word before it is its preposition ("put
    the knife on the plate"), not a particle moved after the object ("put the knife down")."""
    return i < len(ws) and ws[i] in NOUN_PHRASE_OPENERS


def particle_inside(ws: list[str], lexicon: Lexicon) -> bool:
    """Whether a particle moved back to its verb stood between its object and more words ("put
    the cup down on the plate"): the verb phrase then takes those words ("put down ... on the
    plate": a placement), not the particle alone."""
    split = _split_phrases(lexicon)
    return any((ws[j], ws[i]) in split and not _opens_a_noun_phrase(ws, i + 1) and _a_plain_object(ws[j + 1:i], lexicon)
               for i in range(2, len(ws) - 1) for j in range(i - 1))


def _a_plain_object(ws: list[str], lexicon: Lexicon) -> bool:
    """Whether the words between a verb and its particle are a noun phrase with no phrase after its
    noun: one that holds a preposition ("put the cup next to the plate down carefully") keeps it,
    since the particle after it closes the noun phrase."""
    return not any(lexicon.is_function_word(w) and w not in NOUN_PHRASE_OPENERS for w in ws)


_MADE: dict[tuple[str, int], tuple[Lexicon, int, object]] = {}


def once_per_lexicon(make, lexicon: Lexicon, name: str = ""):
    """`make(lexicon)`, made again only for another lexicon or when its phrases grew (`name`: what
    is made, when `make` has no name of its own)."""
    key = (name or make.__name__, id(lexicon))
    kept = _MADE.get(key)
    if kept is None or kept[0] is not lexicon or kept[1] != len(lexicon.phrases):
        kept = _MADE[key] = (lexicon, len(lexicon.phrases), make(lexicon))
    return kept[2]


def _split_phrases(lexicon: Lexicon) -> dict[tuple[str, str], tuple[str, ...]]:
    """(verb, particle) -> the words said after the particle ("of" of "let go of"), for every verb
    phrase of the lexicon of a verb, a particle and at most one word more (made once per lexicon)."""
    return once_per_lexicon(_verb_particles, lexicon)


def _verb_particles(lexicon: Lexicon) -> dict[tuple[str, str], tuple[str, ...]]:
    out: dict[tuple[str, str], tuple[str, ...]] = {}
    for phrase, key in sorted(lexicon.phrases.items()):
        if 2 <= len(phrase) <= 3 and lexicon.knows(key) and phrase[0] in lexicon.verb_words \
                and dictionary.is_verb(phrase[0]) and _a_particle(lexicon, phrase[1:]):
            out.setdefault(phrase[:2], phrase[2:])
    return out


PARTICLES = frozenset({"up", "down", "back", "away", "over", "off", "out", "on", "in", "around", "aside"})


def _a_particle(lexicon: Lexicon, words: tuple[str, ...]) -> bool:
    """A verb's particle ("up", "down"), or a word and a preposition ("go of", "hold of")."""
    return words[0] in PARTICLES or (len(words) == 2 and not lexicon.is_function_word(words[0])
                                     and lexicon.is_function_word(words[1]))


DETERMINERS = ("the", "a", "an", "this", "that", "my", "your")  # before a word that then names a thing, not the addressee


def strip_addressing(ws: list[str], lexicon: Lexicon, robot_name: str, commas: bool = False) -> list[str]:
    """Drop vocatives (the robot's name at an edge or by a comma), politeness and leading discourse
    markers; the commas too, unless `commas` (where a phrase set aside ends). Worked out once per
    words (`engine.nlu.memo`)."""
    said = tuple(ws)
    return list(_ADDRESSED.get(lexicon, (said, robot_name, commas),
                               lambda: tuple(_without_addressing(list(said), lexicon, robot_name, commas))))


_ADDRESSED = memo.TextMemo(512)


def _without_addressing(ws: list[str], lexicon: Lexicon, robot_name: str, commas: bool) -> list[str]:
    name = robot_name.lower()
    names = _as_set(lexicon.settings.vocatives) | {name}
    polite = _as_set(lexicon.settings.politeness)
    ws = address_terms.without_address_terms([w for w in ws if w not in polite], names)  # "hello my dear"
    out: list[str] = []
    for i, w in enumerate(ws):
        if w in names and not _a_verb_said_first(ws, i, lexicon):
            before = ws[i - 1] if i > 0 else ","
            after = ws[i + 1] if i + 1 < len(ws) else ","
            if before in (",", "hey", "okay", "ok") or after == ",":
                continue
        out.append(w)
    out = without_benefactive(periphery.without_edges(out, lambda w: w in lexicon.verb_words), lexicon)
    markers = _markers(lexicon.settings.discourse_markers)
    addressed = [w for w in out if w != "," and w not in names]
    if tuple(addressed) in lexicon.phrases:  # "Hey there!", "Okay.": the whole is a phrase, not a marker
        return addressed
    while out:  # "All right, turn right", "Okay so ...": an opener said first
        opener = _opening(out, markers, lexicon)
        if not (opener or out[0] == "," or out[0] in names and not _a_verb_said_first(out, 0, lexicon)):
            break
        del out[: opener or 1]
    while out and (out[-1] == "," or out[-1] in names and (len(out) < 2 or out[-2] not in DETERMINERS)
                   or len(out) > 1 and out[-1] in TRAILING):
        out.pop()  # "Hi robot.", "Look up, Simon." (not "Give it to the robot."), "Turn left then."
    if not out:  # nothing but discourse markers ("Hey!", "Okay."): they are what was said
        return addressed
    return out if commas else [w for w in out if w != ","]


def _a_verb_said_first(ws: list[str], i: int, lexicon: Lexicon) -> bool:
    """Whether a word people call the robot by is the command's own verb: said first, an English verb
    ("machine the part", "man the station") and followed by neither a comma nor a verb of ours
    ("machine, look up", "robot grab the cup" address the robot)."""
    if i != 0 or not dictionary.is_verb(ws[0]) or len(ws) < 2:
        return False
    return ws[1] != "," and ws[1] not in lexicon.verb_words


BENEFACTIVES = frozenset({"me", "us"})
SEEKING = ("findObject", "look", "pointTo")  # actions for which "for me" adds nothing


def without_benefactive(ws: list[str], lexicon: Lexicon) -> list[str]:
    """'Find me the knife', 'locate us a cup': "me" after a verb of finding or looking names whom it
    is done for, which adds nothing to what is done ("find the knife"); after a verb of giving
    ("hand me the knife") it is the one given to, and stays."""
    if not BENEFACTIVES.intersection(ws):
        return ws
    seeking = _seeking_verbs(lexicon)
    return [w for i, w in enumerate(ws) if not (w in BENEFACTIVES and 0 < i < len(ws) - 1 and ws[i - 1] in seeking
                                                and ws[i + 1] in NOUN_PHRASE_OPENERS)]


def _seeking_verbs(lexicon: Lexicon) -> frozenset[str]:
    return once_per_lexicon(_verbs_of_seeking, lexicon)


def _verbs_of_seeking(lexicon: Lexicon) -> frozenset[str]:
    """The one-word verbs of finding, looking and pointing (made once per lexicon)."""
    return frozenset(w for action in SEEKING for w in lexicon.action_words.get(action, ()) if " " not in w)


@functools.lru_cache(maxsize=64)
def _as_set(words: tuple[str, ...]) -> frozenset[str]:
    """A settings list as a set, made once (tokenising reads several for every utterance and reading)."""
    return frozenset(words)


TRAILING = ("then", "now")  # said last, after the command, they add nothing ("turn left then")


@functools.lru_cache(maxsize=8)
def _markers(said: tuple[str, ...]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """The discourse markers as word sequences by their first word, longest first ("all right")."""
    return by_first_word(tuple(sorted((tuple(m.split()) for m in said), key=len, reverse=True)))


def _opening(ws: list[str], markers: dict[str, tuple[tuple[str, ...], ...]], lexicon: Lexicon) -> int:
    """How many words from the start are one discourse marker ("well", "all right"); 0 when none, and
    when the marker with the word after it is a phrase of the lexicon ("next to the knife")."""
    said = _said_at(ws, 0, markers)
    if said is None or tuple(ws[:len(said) + 1]) in lexicon.phrases:
        return 0
    return len(said)


FOCUS = frozenset({"just", "now", "simply", "also", "then", "first"})  # said before "go and V", adding nothing
GOING = (("go", "ahead"), ("go",), ("come",))  # "go grab the cup", "go ahead and look": said before the command


def without_going_to_do(ws: list[str], lexicon: Lexicon) -> list[str]:
    """Without a "go", "come" or "go ahead" (and its "and") said before a verb the robot knows at
    the start of a command: "go get the cup" asks for the cup, not a move of the robot's own."""
    if "go" not in ws and "come" not in ws:  # most utterances
        return ws
    joining = {c for c in lexicon.settings.conjunctions if " " not in c}
    out: list[str] = []
    i = 0
    while i < len(ws):
        opens = not out or out[-1] in joining or all(w in FOCUS for w in out)  # "just go and point at it"
        going = next((g for g in GOING if tuple(ws[i : i + len(g)]) == g), None) if opens else None
        after = i + len(going) if going else i
        after += after < len(ws) and ws[after] == "and"
        if going and after < len(ws) and ws[after] in lexicon.verb_words and ws[after] not in ("go", "come"):
            i = after
            continue
        out.append(ws[i])
        i += 1
    return out


# A run-on sentence that says where the thing just named is ("bring me my cup it is on the table",
# "grab the knife it's the one by the plate", "find the spoon i think it should be on the table"):
# the second clause describes the noun phrase before it, as a relative clause would ("my cup that is
# on the table"), and is read as its modifier (docs/language/words.md section 6).
LOCATED_SUBJECTS = frozenset({"it", "they"})
LOCATED_BE = (("is",), ("are",), ("should", "be"), ("must", "be"), ("might", "be"), ("will", "be"), ("ought", "to", "be"),
              ("is", "probably"), ("should", "probably", "be"), ("was",))
HEDGES = (("i", "think"), ("i", "guess"), ("i", "believe"), ("i", "suppose"), ("probably",))
LOCATED_FILLERS = frozenset({"just", "right", "still", "over", "there", "here", "now", "somewhere", "lying", "sitting",
                             "standing", "resting", "placed", "located", "kept", "the", "one", "that"})
LOCATIVES = frozenset({"on", "in", "at", "by", "near", "next", "beside", "behind", "under", "underneath", "below",
                       "above", "inside", "left", "right", "to", "close", "between", "in front", "on top"})


def with_location_joined(ws: list[str], lexicon: Lexicon) -> list[str]:
    """A run-on "<command> <noun phrase> it is <place>" as "<command> <noun phrase> that is <place>"; the
    words as they were when no clause of that shape follows a noun."""
    if not LOCATED_SUBJECTS.intersection(ws) or len(ws) < 5:  # most utterances
        return ws
    for k in range(2, len(ws) - 2):
        if ws[k] not in LOCATED_SUBJECTS:
            continue
        start = k
        for hedge in HEDGES:  # "... i think it is on the table"
            if tuple(ws[k - len(hedge):k]) == hedge:
                start = k - len(hedge)
        noun = ws[start - 1]
        if lexicon.is_function_word(noun) or noun in lexicon.verb_words or noun in (",", "if", "where", "when"):
            continue
        be = next((b for b in sorted(LOCATED_BE, key=len, reverse=True) if tuple(ws[k + 1:k + 1 + len(b)]) == b), None)
        if be is None:
            continue
        rest = k + 1 + len(be)
        while rest < len(ws) and ws[rest] in LOCATED_FILLERS and not _a_locative(ws, rest):
            rest += 1
        if rest == len(ws):  # "grab the cup it is right there"
            return ws[:start]
        if _a_locative(ws, rest):  # "that is": "take X next to Y" alone would move X there
            return ws[:start] + ["that", "is"] + ws[rest:]
    return ws


def _a_locative(ws: list[str], i: int) -> bool:
    return ws[i] in LOCATIVES and i + 1 < len(ws) and ws[i] != "right" or ws[i] == "right" and ws[i + 1:i + 2] == ["of"]


# "I want my cup", "I'd like the knife please", "I really need the cup": a speaker who wants a thing
# the robot can hand over asks for it, as "bring me my cup" does; "I want the cup on the plate" (a
# place after it) asks for it to be put there.
WANTING = (("i", "want"), ("i", "need"), ("i", "would", "like"), ("i", "really", "want"), ("i", "really", "need"),
           ("i", "would", "really", "like"), ("i", "would", "love"), ("we", "need"), ("we", "want"),
           # (aalborg) asked for in the first person: "can i get an apple", "may i have the knife"
           *((modal, person, verb) for modal in ("can", "could", "may") for person in ("i", "we") for verb in ("have", "get")))
WANTED_OPENERS = frozenset({"the", "a", "an", "my", "your", "our", "that", "this", "some"})


def as_asked_for(ws: list[str]) -> list[str]:
    """'i want my cup' as 'bring me my cup', 'i want the cup on the plate' as 'put the cup on the
    plate'; other words as they were."""
    if len(ws) < 3 or ws[0] not in ("i", "we", "can", "could", "may"):
        return ws
    wanting = next((w for w in WANTING if tuple(ws[:len(w)]) == w), None)
    if wanting is None or len(ws) <= len(wanting) or ws[len(wanting)] not in WANTED_OPENERS:
        return ws
    rest = ws[len(wanting):]
    relative = next((i for i in range(len(rest) - 1) if rest[i:i + 2] == ["that", "is"]), len(rest))
    if "you" in rest:  # "i want the cup you are holding": a relative clause the parser reads itself
        return ws
    if LOCATIVES.intersection(rest[1:relative]):  # "I want the cup on the plate": put it there
        return ["put"] + rest
    return ["bring", "me"] + rest


# "Check if the cup is on the plate", "see whether the knife is red", "check that the spoon is on the
# table": asking to find out whether something is so is asking whether it is (a yes/no question).
FINDING_OUT = (("check", "if"), ("check", "whether"), ("check", "that"), ("see", "if"), ("see", "whether"),
               ("find", "out", "if"), ("find", "out", "whether"), ("go", "check", "if"), ("go", "see", "if"))
# ("make sure the cup is on the plate" is a request to bring it about: engine/nlu/wanted_states.py)
COPULAS = frozenset({"is", "are"})


ASKED = (("can", "you"), ("could", "you"), ("would", "you"), ("will", "you"), ("please",))
_FINDING_OUT_FIRST = re.compile(r"^\W*(?:(?:please|can you|could you|would you|will you|just|now|go)\s+)*"
                                r"(?:check|see|find out)\s+(?:if|whether)\b", re.I)


def finds_out_first(text: str) -> bool:
    """Whether the text opens by asking to find out whether something is so ("check if the cup is
    on the plate"): a question, not a command under a condition."""
    return bool(_FINDING_OUT_FIRST.match(text))


def as_yes_no_question(ws: list[str]) -> list[str]:
    """'check if the cup is on the plate' as 'is the cup on the plate'; 'check if there is a cup on
    the table' as 'is there a cup on the table'; other words as they were."""
    if not ws or ws[0] not in ("check", "see", "find", "make", "go", "can", "could", "would", "will", "please"):
        return ws
    asked = next((a for a in ASKED if tuple(ws[:len(a)]) == a), ())
    said = next((f for f in sorted(FINDING_OUT, key=len, reverse=True) if tuple(ws[len(asked):len(asked) + len(f)]) == f),
                None)
    if said is None:
        return ws
    rest = ws[len(asked) + len(said):]
    be = next((i for i, w in enumerate(rest) if w in COPULAS), None)
    if be is None or be == 0 or be > 6:
        return ws
    return [rest[be]] + rest[:be] + rest[be + 1:]


def without_degree(ws: list[str], lexicon: Lexicon) -> list[str]:
    """Drop degree words ("a bit", "slightly"): the primitives move a fixed distance."""
    degrees = by_first_word(lexicon.settings.degree_modifiers)
    if not any(w in degrees for w in ws):  # most utterances: none to drop
        return list(ws) or ws
    out: list[str] = []
    i = 0
    while i < len(ws):
        seq = _said_at(ws, i, degrees)
        if seq is not None:
            i += len(seq)
        else:
            out.append(ws[i])
            i += 1
    return out or ws


def without_manner(ws: list[str], lexicon: Lexicon) -> tuple[list[str], list[str]]:
    """The words without those that say how to act ("quickly", "at once"), and those words."""
    manners = by_first_word(lexicon.settings.manner_words)
    if not any(w in manners for w in ws):  # most utterances: none said
        return (list(ws), []) if ws else (ws, [])
    out: list[str] = []
    manner: list[str] = []
    manner_ended = -1  # the length of `out` when the last manner was taken out
    i = 0
    while i < len(ws):
        said = _said_at(ws, i, manners)
        if said is None:
            out.append(ws[i])
            i += 1
            continue
        words_said = list(said)
        while out and out[-1] in INTENSIFIERS:  # "very gently", "really really slowly"
            words_said.insert(0, out.pop())
        if manner and out and out[-1] in MANNERS_JOINED and manner_ended == len(out) - 1:
            # "slowly and carefully", "quickly but carefully": one manner, its "and" with it
            manner[-1] = " ".join([manner[-1], out.pop(), *words_said])
        else:
            manner.append(" ".join(words_said))
        i += len(said)
        manner_ended = len(out)
    return (out, manner) if out else (ws, [])


INTENSIFIERS = frozenset({"very", "really", "so", "extra", "super", "quite", "more", "most", "real", "rather", "too"})
MANNERS_JOINED = frozenset({"and", "but", "or", "yet", ","})  # between two manners said


def without_measures(ws: list[str], lexicon: Lexicon) -> tuple[list[str], list[str]]:
    """The words without the measures said ("ninety degrees", "another five feet": a number or
    digits and a unit, see lexicon [measures]), and those measures as said."""
    before, numbers, units = lexicon.measure_words
    before, numbers = by_first_word(before), by_first_word(numbers)
    if not any(w in before or w in numbers or _digits(w) for w in ws):  # most utterances: no measure begins
        return list(ws), []
    out: list[str] = []
    measures: list[str] = []
    i = 0
    while i < len(ws):
        start = i
        said_before = _said_at(ws, i, before)
        i += len(said_before) if said_before is not None else 0
        n = _number_length(ws, i, numbers)
        n += n > 0 and i + n + 1 < len(ws) and ws[i + n] in MORE and ws[i + n + 1] in units  # "thirty five more degrees"
        if n and i + n < len(ws) and ws[i + n] in units:
            n += 1 if i + n + 1 < len(ws) and ws[i + n + 1] == _ANGLE and ws[i + n].startswith("degree") else 0
            measures.append(" ".join(ws[start : i + n + 1]))
            i += n + 1
        else:
            out.append(ws[start])
            i = start + 1
    return out, measures


def _digits(word: str) -> bool:
    """'12', '0.5': a number written in digits."""
    return word.isdigit() or word.replace(".", "", 1).isdigit()


def _number_length(ws: list[str], i: int, numbers: dict[str, tuple[tuple[str, ...], ...]]) -> int:
    """How many words from i say a number ("forty five", "12", "a couple of"); 0 when none do.
    `numbers`: the number words by their first word (`by_first_word`)."""
    n = 0
    while i + n < len(ws):
        if _digits(ws[i + n]):
            n += 1
            continue
        said = _said_at(ws, i + n, numbers)
        if said is None and n and ws[i + n] == "and" and ws[i + n - 1] in _HUNDREDS:  # "one hundred and eighty"
            said = _said_at(ws, i + n + 1, numbers)
            n += 1 if said is not None else 0
        if said is None:
            break
        n += len(said)
    return n


_HUNDREDS = frozenset({"hundred", "thousand"})
MORE = frozenset({"more", "further", "additional", "extra", "other"})  # said between a measure's number and its unit
_ANGLE = "angle"  # "a ninety degree angle": the measure's noun ("a five degree turn" keeps its turn, the action)


@functools.lru_cache(maxsize=64)
def by_first_word(sequences: tuple[tuple[str, ...], ...]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """Word sequences by their first word, each word's in the order given (longest first, as listed):
    matching at a word tries only those that start with it."""
    index: dict[str, list[tuple[str, ...]]] = {}
    for seq in sequences:
        if seq:
            index.setdefault(seq[0], []).append(seq)
    return {first: tuple(seqs) for first, seqs in index.items()}


def _said_at(ws: list[str], i: int, index: dict[str, tuple[tuple[str, ...], ...]]) -> tuple[str, ...] | None:
    """The first of the indexed sequences said at word i, or None."""
    for seq in index.get(ws[i], ()) if i < len(ws) else ():
        if tuple(ws[i : i + len(seq)]) == seq:
            return seq
    return None


def unknown_adverbs(ws: list[str], lexicon: Lexicon, names: frozenset[str]) -> list[str]:
    """Unknown words after the first that end in -ly ("speedily"): said how to act, perhaps (the
    parser takes them out only when the utterance does not parse with them: "grab the jelly")."""
    return [w for w in ws[1:] if _unknown_adverb(w, lexicon, names)]


def _unknown_adverb(word: str, lexicon: Lexicon, names: frozenset[str]) -> bool:
    return (len(word) >= 5 and word.endswith("ly") and word.isalpha() and word not in names
            and word not in _first_words(lexicon))  # "really high" is a direction


def _first_words(lexicon: Lexicon) -> frozenset[str]:
    """The first word of every phrase of the lexicon, of one word or more (made once per lexicon:
    scanning the phrases for each word ending in -ly was most of a tokenising)."""
    return once_per_lexicon(_phrase_openers, lexicon)


def _phrase_openers(lexicon: Lexicon) -> frozenset[str]:
    return frozenset(p[0] for p in lexicon.phrases if p)


def _phrase_lengths(lexicon: Lexicon) -> dict[str, tuple[int, ...]]:
    """first word -> the lengths of the phrases it opens, longest first (made once per lexicon):
    a word is matched against its own phrases only, not against every length up to the longest."""
    return once_per_lexicon(_lengths_by_first_word, lexicon)


def _lengths_by_first_word(lexicon: Lexicon) -> dict[str, tuple[int, ...]]:
    lengths: dict[str, set[int]] = {}
    for phrase in lexicon.phrases:
        if 0 < len(phrase) <= lexicon.max_phrase:
            lengths.setdefault(phrase[0], set()).add(len(phrase))
    return {word: tuple(sorted(ns, reverse=True)) for word, ns in lengths.items()}


def degree_of(ws: list[str], lexicon: Lexicon) -> str | None:
    """The name of the first degree word in the words ("a little" -> a_bit), or None."""
    longest = max((len(k) for k in lexicon.degrees), default=0)
    for i in range(len(ws)):
        for n in range(min(longest, len(ws) - i), 0, -1):
            name = lexicon.degrees.get(tuple(ws[i : i + n]))
            if name is not None:
                return name
    return None


def task_name(ws: list[str]) -> str:
    """A task constant from its words: 'clean up' -> clean_up."""
    name = "_".join(re.sub(r"[^a-z0-9_]", "", w) for w in ws)
    return re.sub(r"_+", "_", name).strip("_")


def tokenize(text: str, lexicon: Lexicon, robot_name: str, speaker: str, agents: tuple[tuple[str, str], ...] = ()) -> Tokens:
    """Entry keys for the parser; multi-word phrases are matched longest first. `agents`:
    (name, id) of the agents that may be named ("give the cup to Ada"). Worked out once per text
    (`engine.nlu.memo`: a reading is parsed with each tier of entries); a copy, for the caller."""
    toks = _TOKENS.get(lexicon, (text, robot_name, speaker, tuple(agents)),
                       lambda: _tokens_or_error(text, lexicon, robot_name, speaker, tuple(agents)))
    if isinstance(toks, UtteranceError):
        raise UtteranceError(*toks.args)
    return dataclasses.replace(toks, keys=list(toks.keys), unknown=list(toks.unknown),
                               robot_mentions=list(toks.robot_mentions), speaker_mentions=list(toks.speaker_mentions),
                               agent_mentions=dict(toks.agent_mentions), manner=list(toks.manner),
                               measures=list(toks.measures), adverbs=list(toks.adverbs), reasons=list(toks.reasons),
                               places=list(toks.places))


_TOKENS = memo.TextMemo(256)


def _moving_verb(word: str, lexicon: Lexicon) -> str | None:
    """The verb of moving or placing (block_moves' placing verbs) that a word is a form of ("placed", "slid",
    "moved" -> "place", "slide", "move"), or None."""
    verb = dictionary.lemma(word, dictionary.VERB) if word.isalpha() else word
    return verb if verb in block_moves.PLACING_VERBS_SET and verb in lexicon.verb_words else None


def _tokens_or_error(text: str, lexicon: Lexicon, robot_name: str, speaker: str,
                     agents: tuple[tuple[str, str], ...]) -> Tokens | UtteranceError:
    try:
        return _tokenized(text, lexicon, robot_name, speaker, agents)
    except UtteranceError as exc:
        return exc


def _tokenized(text: str, lexicon: Lexicon, robot_name: str, speaker: str, agents: tuple[tuple[str, str], ...]) -> Tokens:
    s = lexicon.settings
    if len(text) > s.max_chars:
        raise UtteranceError(f"the utterance is too long ({len(text)} characters; the limit is {s.max_chars})")
    said = strip_addressing(words(text, lexicon, disfluent=True), lexicon, robot_name)
    if len(said) > s.max_tokens:  # counted as said: a bound on the work, whatever is dropped after
        raise UtteranceError(f"the utterance has too many words ({len(said)}; the limit is {s.max_tokens})")
    # disfluencies taken out where the commas still are: ", no, the knife" is a repair
    addressed = strip_addressing(words(text, lexicon), lexicon, robot_name)
    addressed = requests.without_frames(addressed, robot_name, lambda w: w in lexicon.verb_words or dictionary.is_verb(w))
    addressed = sequence_words.in_order(addressed, lambda w: w in lexicon.verb_words, lambda ws: ws in lexicon.phrases)
    addressed = degree_phrases.as_named(addressed, lexicon.degrees)
    addressed, purpose = reasons.without_purpose(addressed, lexicon)
    board = board_frame.in_board_words(addressed)
    addressed, distances = board_distances.apart(addressed, lexicon.placement_words, lambda w: w in lexicon.verb_words)
    addressed, gaps, board_parts = board_adjuncts.without_restatements(addressed, lexicon.placement_words)
    addressed, away, trailing = board_adjuncts.trailing_phrase(addressed, text, lexicon.placement_words,
                                                               lambda w: w in lexicon.verb_words)
    gaps, board_parts = gaps + away, board_parts + trailing
    addressed = placement_order.as_said_in_order(addressed, lexicon.placement_words, lambda w: w in lexicon.verb_words)
    addressed = wanted_states.as_wanted(addressed, block_moves.placement_pattern(lexicon.placement_words))
    addressed = wanted_states.as_moved(addressed, lambda w: _moving_verb(w, lexicon))
    addressed = paths.as_placed(addressed, block_moves.placement_pattern(lexicon.placement_words))
    addressed, second_place = block_moves.without_second_place(addressed, lexicon.placement_words)
    addressed = block_moves.as_placements(board_frame.as_seen_by_the_person(addressed, board), lexicon.placement_words,
                                         lambda w: w in lexicon.verb_words, text)
    addressed = as_yes_no_question(as_asked_for(with_location_joined(addressed, lexicon)))
    addressed = watching.as_search(addressed, lambda verb: watching.searching(verb, lexicon)) or addressed
    addressed = watching.as_scan(addressed) or addressed
    addressed, said_why = reasons.set_aside(addressed, lexicon)
    said_why = purpose + said_why
    names = {n.lower(): i for n, i in agents}
    ws, measures = without_measures(addressed, lexicon)
    measures = distances + gaps + measures  # "two spaces above Y": the place beside Y, the distance said left out
    if not ws and measures and s.measure_alone:  # "Twenty degrees.", "another three feet": the last move again
        ws = [s.measure_alone]
    elif not ws:
        ws, measures = addressed, []
    ws, manner = without_manner(without_degree(without_going_to_do(ws, lexicon), lexicon), lexicon)
    if not ws:
        raise UtteranceError("there is nothing to understand in the utterance")
    if len(ws) > s.max_tokens:
        raise UtteranceError(f"the utterance has too many words ({len(ws)}; the limit is {s.max_tokens})")
    taken = sum(len(m.split()) for m in manner + measures)
    degree = degree_of(addressed, lexicon) if len(ws) + taken < len(addressed) else None
    out = Tokens(keys=[], degree=degree, manner=manner, measures=measures, reasons=said_why,
                 places=([second_place] if second_place else []) + board_parts,
                 adverbs=unknown_adverbs(ws, lexicon, frozenset(names) | {robot_name.lower(), speaker.lower()}))
    i = 0
    name, spk = robot_name.lower(), speaker.lower()
    lengths = _phrase_lengths(lexicon)
    while i < len(ws):
        for n in lengths.get(ws[i], ()):  # longest first, only the lengths of phrases opened by this word
            key = lexicon.phrases.get(tuple(ws[i : i + n])) if i + n <= len(ws) else None
            if key is not None:
                break
        else:
            key, n = ws[i], 1
        out.keys.append(key)
        i += n
        if key in lexicon.tails:
            rest = ws[i:]
            if not rest:
                raise UtteranceError(f"'{' '.join(ws)}' names no task after '{key.replace('_', ' ')}'")
            task = task_name(rest)
            if not _NAME.match(task) or len(task) < 2:
                raise UtteranceError(f"'{' '.join(rest)}' is not a task name I can use")
            out.task = task
            out.keys.append(task)
            break
        if not lexicon.knows(key) and key not in s.conjunctions and not lexicon.is_function_word(key):
            if key == name:
                out.robot_mentions.append(key)
            elif key == spk:
                out.speaker_mentions.append(key)
            elif key in names:
                out.agent_mentions[key] = names[key]
            else:
                out.unknown.append(key)
    return out
