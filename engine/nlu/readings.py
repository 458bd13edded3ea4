"""Other readings of an utterance that did not parse as said, in the order they are tried: the
entries of tier 1 on the words as said; a particle moved back to its verb ("pick the spoon up");
misspelt words corrected against the lexicon's and the scene's words ("grab the spon"); and a
phrase set aside that changes nothing the robot does (an instrument, a manner, a purpose: "use
your left hand to ...", "... with care", one word it does not know after the command's verb)."""

from __future__ import annotations

from typing import Callable, Iterator, NamedTuple

from rapidfuzz import process
from rapidfuzz.distance import OSA

from engine.nlu import dictionary, indirect, noun_phrases, question_forms, size_senses, utterances
from engine.nlu.lexicon import Lexicon
from engine.nlu.near_words import allowed_edits
from engine.nlu.utterances import PARTICLES, moved_particle, strip_addressing, words

MAX_READINGS = 12  # a bound on the parses one utterance may cost ...
WORDS_READ = 48  # ... and on the words they parse in all: a long utterance is read fewer ways
_ENDS = frozenset({",", "and", "then"})


class Reading(NamedTuple):
    text: str
    set_aside: tuple[str, ...] = ()  # phrases taken out, as said
    corrected: tuple[tuple[str, str], ...] = ()  # (said, taken as) for content words
    tier: int = 1  # the entries it is parsed with (0: without a noun modified by a phrase)


def of(lexicon: Lexicon, text: str, robot_name: str, speaker: str, agents: tuple[tuple[str, str], ...],
       vocabulary: tuple[str, ...], first) -> Iterator[Reading]:
    """The readings to try, at most MAX_READINGS, none twice."""
    if len(words(text, lexicon, disfluent=True)) > lexicon.settings.max_tokens or len(text) > lexicon.settings.max_chars:
        return  # refused as said, whatever a reading would drop
    ws = strip_addressing(words(text, lexicon), lexicon, robot_name, commas=True)
    names = {robot_name.lower(), speaker.lower(), *(n.lower() for n, _ in agents)}
    seen: set[tuple[str, int]] = set()
    most = max(2, min(MAX_READINGS, WORDS_READ // max(1, len(ws))))
    for reading in _in_order(lexicon, ws, names, vocabulary, first):
        reading = reading._replace(text=" ".join(_without_commas(lexicon, reading.text.split())))
        if (reading.text, reading.tier) in seen or not reading.text.strip():
            continue
        seen.add((reading.text, reading.tier))
        if len(seen) > most:
            return
        yield reading


def _in_order(lexicon: Lexicon, ws: list[str], names: set[str], vocabulary: tuple[str, ...],
              first) -> Iterator[Reading]:
    """Every reading in the order tried, each made only when the one before it was taken (a long
    utterance is read two or three ways: the spellings of the later ones are never looked up)."""
    bases: list[Reading] = []
    late: list[Reading] = []  # tried after the spelling's readings (a long utterance is read fewer ways)
    grammatical = noun_phrases.reading(lexicon, ws) if not first.ok or first.unknown_words else None
    if not first.ok:
        bases.append(Reading(" ".join(ws)))
    if grammatical is not None:  # "all the blocks except the red one", "the red and the blue block", "two blues"
        bases.append(Reading(" ".join(grammatical)))
    if not first.ok:
        asked = indirect.direct(ws)  # "tell me what you see": "what do you see"
        if asked is not None:
            bases.append(Reading(" ".join(asked)))
        plainer = question_forms.plainer(ws)  # "what can you see right now": "what can you see"
        if plainer is not None:  # first: "what can you see right" would parse as a direction asked of
            bases.insert(0, Reading(" ".join(plainer)))
        moved = moved_particle(ws, lexicon)
        if moved is not None:  # before the words as said when more follow it: "put the cup down on the plate"
            inside = utterances.particle_inside(ws, lexicon)  # its placement kept, as "put down the cup on the plate" is
            bases.insert(0 if inside else len(bases), Reading(" ".join(moved), tier=0 if inside else 1))
            late += [Reading(" ".join(moved))] if inside else []  # "pick the block up which is next to the plate"
    if not first.ok:
        reduced = _relative_reduced(ws)
        if reduced is not None:  # "put the cup that you are holding down": the cup you are holding
            moved = moved_particle(reduced, lexicon)
            bases += [Reading(" ".join(moved), tier=0)] if moved is not None else []
            bases.append(Reading(" ".join(reduced)))
        free = _free_relative_as_thing(ws)
        if free is not None:  # "put what you are holding down": the thing you are holding (first: the words
            moved = moved_particle(free, lexicon)  # as said cost the parser most of its edges to fail)
            bases[:0] = [Reading(" ".join(free))] + ([Reading(" ".join(moved))] if moved is not None else [])
        back = _back_dropped(lexicon, ws)
        if back is not None:  # "put it back down", "set the knife back on the plate"
            moved = moved_particle(back, lexicon)
            bases += [Reading(" ".join(moved), tier=0)] if moved is not None else []
            bases += [Reading(" ".join(back), tier=0), Reading(" ".join(back))]  # a placement first, as said words are
        joined = _commands_run_on(lexicon, ws)
        if joined is not None:  # "grab the cup put it on the plate": two commands, nothing typed between
            bases.append(joined)
    searched = _condition_as_search(ws)
    if searched is not None:  # tried first: it keeps what the condition names for 'it'
        moved = moved_particle(searched.text.split(), lexicon)
        bases[:0] = [searched] + ([Reading(" ".join(moved))] if moved is not None else [])
    named = _vocative_dropped(lexicon, ws)
    as_said = ws  # "coud you grab the cup": a first word taken for a name may be a slip, spelt after
    if named is not None:  # "James, grab the cup": the person calls the robot by a name of their own
        bases.append(named)
        ws = named.text.split()
    confused = _confusables_swapped(lexicon, ws)
    if confused is not None:
        bases.append(confused)
    # a word it does not know typed for one that sounds alike ("witch") before the phrases set aside; one
    # it knows ("too", "of") last of all: a word of the lexicon is the least likely to be a slip
    sounding = [(r._replace(tier=t), w) for r, w in _sound_alikes_swapped(lexicon, ws) for t in (0, 1)]  # a placement first
    late += [r for r, w in sounding if not lexicon.knows(w) and not lexicon.is_function_word(w)]
    sounding = [r for r, w in sounding if lexicon.knows(w) or lexicon.is_function_word(w)]
    yield from bases
    for said in [confused.text.split() if confused else ws] + ([as_said] if named is not None else []):
        for alternative in range(TWO_LETTER_GUESSES):  # the next guesses differ only in a two-letter slip ("ot")
            fixed = corrected(lexicon, said, names, vocabulary, alternative)
            if fixed is None or alternative and fixed.text in {b.text for b in bases}:
                break
            spelt = _spelt(lexicon, fixed)
            bases += spelt
            yield from spelt
    respaced = _space_moved(lexicon, ws, names, vocabulary)
    if respaced is not None:
        bases.append(respaced)
        yield respaced
    bases += late
    yield from late
    for b in bases:
        yield from set_aside(lexicon, b, names)
    yield from sounding


def particle_moved(lexicon: Lexicon, text: str, robot_name: str) -> str | None:
    moved = moved_particle(strip_addressing(words(text, lexicon), lexicon, robot_name), lexicon)
    return " ".join(moved) if moved is not None else None


_RELATIVE_PRONOUNS = frozenset({"that", "which", "whom"})
_SUBJECTS = frozenset({"you", "i", "we"})


def _relative_reduced(ws: list[str]) -> list[str] | None:
    """A relative clause on its object said without its pronoun ("the cup that you are holding":
    the cup you are holding), the way the grammar reads it; None when there is none."""
    at = next((i for i in range(1, len(ws) - 1) if ws[i] in _RELATIVE_PRONOUNS and ws[i + 1] in _SUBJECTS), None)
    return ws[:at] + ws[at + 1:] if at is not None else None


_FREE_RELATIVES = frozenset({"what", "whatever", "whichever"})


def _free_relative_as_thing(ws: list[str]) -> list[str] | None:
    """A free relative as a command's object read as the noun phrase it stands for ("put what you
    are holding down", "grab whatever is on the plate": the thing that ...); None when the
    utterance opens with no verb followed by one (a question "what is ..." is not one)."""
    at = next((i for i in range(1, len(ws) - 1) if ws[i] in _FREE_RELATIVES and ws[i - 1] not in _FREE_RELATIVES
               and (ws[i + 1] in _SUBJECTS or ws[i + 1] in ("is", "was"))), None)
    if at is None or ws[0] in _FREE_RELATIVES:
        return None
    thing = ["the", "thing"] if ws[at + 1] in _SUBJECTS else ["the", "thing", "that"]  # as `_relative_reduced` reads it
    return ws[:at] + thing + ws[at + 1:]


#: Said after the object before a particle or a place, adding nothing the robot does: "back" (it goes
#: where it is put, wherever it came from), "right" and "straight" (only how exactly).
_BEFORE_A_PARTICLE = frozenset({"back", "right", "straight"})


def _back_dropped(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """Without a "back" or "right" said after the object before another particle or a place ("put
    it back down", "set the knife back on the plate", "put the knife right down"); None when no
    such word is said ("put it right of the cup" keeps it: 'right of' is a place)."""
    at = next((i for i in range(2, len(ws) - 1) if ws[i] in _BEFORE_A_PARTICLE and _ends_a_noun(lexicon, ws[i - 1])
               and ws[i + 1] != "of" and (ws[i + 1] in PARTICLES or lexicon.is_function_word(ws[i + 1]))), None)
    return ws[:at] + ws[at + 1:] if at is not None else None


def _commands_run_on(lexicon: Lexicon, ws: list[str]) -> Reading | None:
    """Commands typed one after another with no stop, comma or "and" between ("grab the cup put
    it on the plate"): an "and" before each verb of the lexicon that follows a noun in a command
    opened by a verb of the lexicon; None when no verb does."""
    out: list[str] = []
    opened = bool(ws) and ws[0] in lexicon.verb_words
    for i, w in enumerate(ws):
        if opened and i > 1 and i + 1 < len(ws) and w in lexicon.verb_words and dictionary.is_verb(w) \
                and _ends_a_noun(lexicon, ws[i - 1]):
            out.append("and")
        out.append(w)
    return Reading(" ".join(out)) if len(out) > len(ws) else None


def _without_commas(lexicon: Lexicon, ws: list[str]) -> list[str]:
    """The words without their commas, which ended phrases; one between two commands (the first
    opened by a verb of the lexicon) is an "and" ("put the knife on the plate, put it next to the
    cup"; not "among the boxes, point at ...")."""
    out: list[str] = []
    opened = bool(ws) and (ws[0] in lexicon.verb_words or ws[:2] == ["do", "not"])
    for i, w in enumerate(ws):
        if w != ",":
            out.append(w)
        elif opened and out and i + 1 < len(ws) and ws[i + 1] in lexicon.verb_words and _ends_a_noun(lexicon, out[-1]):
            out.append("and")
    return out


def _ends_a_noun(lexicon: Lexicon, word: str) -> bool:
    """A word a noun phrase ends with: no function word, verb or modifier of the lexicon ("cup", "it")."""
    if word in ("it", "them", "one", "me", "this", "that"):
        return True
    return word.isalpha() and not lexicon.is_function_word(word) and lexicon.word_kind(word) not in ("verb", "modifier")


_CONDITIONS = frozenset({"if", "when", "once", "whenever"})
_SEEING = frozenset({"see", "find", "spot", "notice"})


def _condition_as_search(ws: list[str]) -> Reading | None:
    """'If you see the cup, pick it up': looking for it first, then the command ("find the cup and
    pick it up"; 'it' is the cup); None when the utterance does not open with such a condition."""
    if len(ws) < 5 or ws[0] not in _CONDITIONS or ws[1] != "you" or ws[2] not in _SEEING:
        return None
    end = next((j for j in range(4, len(ws) - 1) if ws[j] in (",", "then")), None)
    return Reading(" ".join(["find", *ws[3:end], "and", *ws[end + 1:]])) if end is not None else None


MOST_NAME_WORDS = 2  # "James", "Mister Robot": the words of a name said before the command


def _vocative_dropped(lexicon: Lexicon, ws: list[str]) -> Reading | None:
    """Without a name said first to address the robot, one it does not know as its own: the words
    before a comma that opens the utterance, none of them a word the lexicon knows ("James, grab
    the cup"), or one word that is no English verb before a verb the lexicon knows ("Bob grab the
    cup"); None when the utterance opens with no such name."""
    comma = ws.index(",") if "," in ws[: MOST_NAME_WORDS + 1] else None
    if comma is not None and comma > 0 and all(_a_name(lexicon, w) for w in ws[:comma]) and comma + 1 < len(ws):
        return Reading(" ".join(ws[comma + 1:]))
    if len(ws) > 2 and _a_name(lexicon, ws[0]) and not dictionary.is_verb(ws[0]) and ws[1] in lexicon.verb_words:
        return Reading(" ".join(ws[1:]))
    return None


def _a_name(lexicon: Lexicon, word: str) -> bool:
    return word.isalpha() and not lexicon.knows(word) and not lexicon.is_function_word(word) \
        and word not in lexicon.phrases_start


def sounded(lexicon: Lexicon, text: str, robot_name: str, only: set[str]) -> str | None:
    """The utterance with the words of `only` typed for others that sound the same swapped for
    them ("wear is the cup", "i cant see it"); None when it has none."""
    ws = strip_addressing(words(text, lexicon), lexicon, robot_name)
    out = [w2 for w in ws for w2 in ((lexicon.confusables.get(w) or lexicon.sound_alikes.get(w, (w,))) if w in only else (w,))]
    return " ".join(out) if out != ws else None


def _confusables_swapped(lexicon: Lexicon, ws: list[str]) -> Reading | None:
    """Words typed for others that sound the same ("its fine", "your are holding") swapped for
    them; None when there is none."""
    out = [w2 for w in ws for w2 in lexicon.confusables.get(w, (w,))]
    return Reading(" ".join(out)) if out != ws else None


MOST_SOUND_ALIKES = 3  # the places a word typed for another is tried at, one at a time, in the order said


def _sound_alikes_swapped(lexicon: Lexicon, ws: list[str]) -> list[tuple[Reading, str]]:
    """Words of English typed for others that sound or look alike ("were is the cup", "next too the
    cup"), swapped one place at a time: one slip is the likeliest and the word is right at its other
    places ("put the knife next too the cup to the left"); each with the word swapped; none when there is none."""
    at = [i for i, w in enumerate(ws) if w in lexicon.sound_alikes][:MOST_SOUND_ALIKES]
    return [(Reading(" ".join(ws[:i] + list(lexicon.sound_alikes[ws[i]]) + ws[i + 1:])), ws[i]) for i in at]


def _as_said_back(lexicon: Lexicon, near: str) -> str:
    """The word a slip is said back as: a verb by its lemma, the command's own form ("grasb" read
    as "grabs" is said back as 'grab': the person gave an order, not a third person's verb)."""
    if lexicon.word_kind(near):  # a word of its own kind ("grab", "blocks")
        return near
    base = dictionary.lemma(near, dictionary.VERB)
    return base if base != near and base in lexicon.verb_words else near


def _spelt(lexicon: Lexicon, fixed: Reading) -> list[Reading]:
    """A spelling's readings: first without a noun modified by a phrase, as said words are ("put
    the cup onn the plate": a placement, not "the cup on the plate" with no place to put it),
    then with it; with a particle said after its object moved back to its verb."""
    moved = moved_particle(fixed.text.split(), lexicon)
    spelt: list[Reading] = []
    if moved is not None and utterances.particle_inside(fixed.text.split(), lexicon):
        spelt.append(Reading(" ".join(moved), corrected=fixed.corrected, tier=0))  # "put the cup down on the plaet"
    spelt += [fixed._replace(tier=0), fixed._replace(tier=1)]
    if moved is not None:
        spelt.append(Reading(" ".join(moved), corrected=fixed.corrected))
    return spelt


def corrected(lexicon: Lexicon, ws: list[str], names: set[str], vocabulary: tuple[str, ...],
              alternative: int = 0) -> Reading | None:
    """Each word the lexicon does not know replaced by the nearest known word (edits allowed by
    its length: one for a short word, two for a long one); None when no word changed. A slip of
    two letters ("ot") has several near function words: `alternative` picks which. An English
    word ("hall", "pleas") is only taken for a function word with a letter left out or added
    ("please", "the" for "thee"), never for a content word: it may be one the robot lacks."""
    scene = _scene_words(vocabulary)
    choices = lexicon.vocabulary() + scene if scene else lexicon.vocabulary()
    said, ws = ws, rejoined(lexicon, ws, names, scene)
    out, changed = [], []
    for at, w in enumerate(ws):
        if len(ws) > 1 and _two_letter_slip(lexicon, w, names):
            guesses = two_letter_guesses(w, lexicon.function_words)
            out.append(guesses[alternative] if alternative < len(guesses) else w)
            continue
        wanted = _wanted_kind(lexicon, ws, at)
        if wanted and len(w) == 2 and _no_word(lexicon, w, names, scene) and w not in lexicon.settings.fillers:
            near = _nearest(w, choices, alternative=alternative, kind=lexicon.word_kind, wanted=wanted)  # "the rd block": red
        elif _is_known(lexicon, w, names) or w in scene:
            near = None
        elif (sized := size_senses.size_word_meant(w, frozenset(lexicon.sizes))) is not None:
            near = sized  # "the slimmest spoon": the thinnest (an English adjective, no slip: WordNet's sense)
        elif dictionary.is_verb(w):  # a verb of its own, to be learned ("bellow"), never a slip of "below"
            near = None
        elif dictionary.is_english(w):
            near = _nearest(w, (), functions=lexicon.function_words, limit=1)
            if near is not None and len(near) == len(w):  # a letter left out or doubled ("pleas", "thee"): "day" is not "may"
                near = None
        else:
            split = run_together(lexicon, w, scene)
            if split is not None:  # "nextto": "next to", "bluecup": "blue cup"
                out.extend(split)
                continue  # the same letters: nothing to say back
            near = _nearest(w, choices, lexicon.function_words, alternative=alternative, kind=lexicon.word_kind,
                            wanted=wanted) or _same_ends(w, choices)
        if near is None or near in lexicon.verb_words and not a_sure_slip(lexicon, w, near):
            out.append(w)  # a verb it may not be is asked about ("Do you mean point at the cup?")
            continue
        out.append(near)
        taken = _as_said_back(lexicon, near)
        if not lexicon.is_function_word(near) and (w, taken) not in changed:  # said back once ("objekt ... objekt")
            changed.append((w, taken))
    if out == said:
        return None
    respaced = ws != said or len(out) != len(ws)  # words split or joined
    return Reading(" ".join(out), corrected=tuple(changed), tier=0 if respaced else 1)


def rejoined(lexicon: Lexicon, ws: list[str], names: set[str], scene: tuple[str, ...] = (), moved: bool = False) -> list[str]:
    """The words with a space typed inside a word taken out: two neighbours, one of them no word
    at all, that are one known word together ("kni fe", "pla te": knife, plate); with `moved`,
    also a space typed a letter or more off, the two letters two other known words ("ont he": on
    the; a reading of its own, since "mee the" is a slip of "me", not "meet he"). The same words
    when there is none."""
    out = list(ws)
    i = 0
    while i < len(out) - 1:
        pair = out[i : i + 2]
        joined = "".join(pair)
        if joined.isalpha() and any(_no_word(lexicon, w, names, scene) for w in pair):
            if lexicon.knows(joined) or joined in scene or lexicon.is_function_word(joined):
                out[i : i + 2] = [joined]
                continue
            split = run_together(lexicon, joined, scene) if moved else None
            if split is not None and list(split) != pair:
                out[i : i + 2] = list(split)
        i += 1
    return out


def _space_moved(lexicon: Lexicon, ws: list[str], names: set[str], vocabulary: tuple[str, ...]) -> Reading | None:
    """'put the knife ont he plate': the words with a space typed off read where it belongs; None when none is."""
    scene = _scene_words(vocabulary)
    respaced = rejoined(lexicon, ws, names, scene, moved=True)
    return Reading(" ".join(respaced), tier=0) if respaced != rejoined(lexicon, ws, names, scene) else None


def _scene_words(vocabulary: tuple[str, ...]) -> tuple[str, ...]:
    return tuple(w for v in vocabulary for w in v.lower().split() if w.isalpha())


def _no_word(lexicon: Lexicon, word: str, names: set[str], scene: tuple[str, ...]) -> bool:
    """Letters that are no word the lexicon, the scene or English knows ("kni", "fe")."""
    return (word.isalpha() and word not in names and word not in scene and not lexicon.knows(word)
            and not lexicon.is_function_word(word) and word not in lexicon.phrases_start
            and not dictionary.is_english(word))


def run_together(lexicon: Lexicon, word: str, scene: tuple[str, ...] = ()) -> tuple[str, str] | None:
    """Two known words typed without the space between them ("nextto", "infront", "bluecup",
    "theplate"): a split into a phrase the lexicon has first, else the split whose shorter part is
    longest (each part a known word of two letters or more); None when no split is known."""
    words = utterances.once_per_lexicon(lambda lex: frozenset(lex.words), lexicon, "word_set")  # not a tuple's scan

    def known(part: str) -> bool:
        return len(part) >= 2 and (part in words or lexicon.is_function_word(part) or part in scene)

    splits = [(word[:i], word[i:]) for i in range(2, len(word) - 1) if known(word[:i]) and known(word[i:])]
    if not splits:
        return None
    openings = _two_word_openings(lexicon)
    return min(splits, key=lambda s: (s not in openings, -min(map(len, s)), s))


def _two_word_openings(lexicon: Lexicon) -> frozenset[tuple[str, ...]]:
    """The first two words of every phrase of two words or more (made once per lexicon: a run-together
    word's splits were each looked for among all the phrases)."""
    return utterances.once_per_lexicon(lambda lex: frozenset(p[:2] for p in lex.phrases if len(p) >= 2), lexicon,
                                       "two_word_openings")


TWO_LETTER_GUESSES = 3  # "ot": "to" (two letters swapped), then "it", "at" (one changed, the last kept)


def _two_letter_slip(lexicon: Lexicon, word: str, names: set[str]) -> bool:
    """A word of two letters with a vowel the lexicon does not know ("ot"), said among others; a
    sound without one ("hm", "mm") is a hesitation, not a slip."""
    return (len(word) == 2 and word.isalpha() and any(c in "aeiouy" for c in word) and word not in names and not lexicon.is_function_word(word)
            and not lexicon.knows(word) and not dictionary.is_english(word))


def two_letter_guesses(word: str, functions: tuple[str, ...]) -> list[str]:
    """The function words one slip from a two-letter word, most likely first: of two letters, its
    letters swapped, then a key struck beside the right one ("uo": up), then one letter changed
    keeping the last, then keeping the first; then of three, one with a letter left out ("yu": you)."""
    near = [f for f in functions if len(f) == 2 and OSA.distance(word, f) == 1
            or len(f) == 3 and slip_kind(word, f) == 0]
    return sorted(near, key=lambda f: (len(f) != 2, f != word[::-1], slip_kind(word, f), f[1] != word[1],
                                       f[0] != word[0], f))


def _is_known(lexicon: Lexicon, word: str, names: set[str]) -> bool:
    return (not word.isalpha() or len(word) < 3 or word in names or lexicon.is_function_word(word)
            or lexicon.knows(word) or word in lexicon.phrases_start)


def _nearest(word: str, choices: tuple[str, ...], functions: tuple[str, ...] = (), limit: int = 2,
             alternative: int = 0, kind: Callable[[str], str] | None = None, wanted: str = "") -> str | None:
    """The known word fewest edits away (a swap of two neighbours counts one); of those, one that
    a common slip makes (a letter left out, doubled, or two swapped: 'nife' for 'knife', 'mee',
    'teh'), then one of the kind its place wants (`kind` of a candidate equal to `wanted`: 'blue
    blck' wants a noun), then one with the same first letter, then a function word ('mee': 'me',
    not 'meet'), then the first in order; the `alternative`-th of them (the last when there are
    fewer); None when none is within the edits allowed. A content word has at least three
    letters, a function word two."""
    limit = min(limit, allowed_edits(word))
    ranked = []
    for pool, shortest, is_content in ((choices, 3, True), (functions, 2, False)):
        for c, d, i in process.extract(word, pool, scorer=OSA.distance, score_cutoff=limit, limit=None):
            if len(c) >= shortest and d > 0:
                fits = kind is None or not wanted or kind(c) == wanted
                ranked.append((d, slip_kind(word, c), not fits, c[0] != word[0] and c[1:] != word, is_content, i, c))
    ranked.sort()
    return ranked[min(alternative, len(ranked) - 1)][-1] if ranked else None


def _wanted_kind(lexicon: Lexicon, ws: list[str], at: int) -> str:
    """The kind of word a noun phrase's place wants after a determiner or modifier: a modifier
    before a noun or modifier ("the blu block"), a noun last ("the blue blck"); '' elsewhere."""
    before = ws[at - 1] if at else ""
    if not (lexicon.is_function_word(before) or lexicon.word_kind(before) == "modifier"):
        return ""
    after = lexicon.word_kind(ws[at + 1]) if at + 1 < len(ws) else ""
    return "modifier" if after in ("noun", "modifier") else "noun"


def slip_kind(said: str, meant: str) -> int:
    """How a typist slips from `meant` to `said` in one edit: 0 a letter left out, doubled, or two
    neighbours swapped ('nife', 'mee', 'teh'); 1 a key struck for one next to it or for a letter
    that sounds alike, or an extra key beside one ('cuo', 'frab', 'grap', 'lokate', 'cuyp'); 2 any
    other slip."""
    if len(said) == len(meant):
        if sorted(said) == sorted(meant):
            return 0
        wrong = [(a, b) for a, b in zip(said, meant) if a != b]
        return 1 if len(wrong) == 1 and (wrong[0][0] in KEYS_NEAR.get(wrong[0][1], "") or frozenset(wrong[0]) in SOUNDS_ALIKE) else 2
    if len(said) + 1 == len(meant):
        return 0 if any(meant[:i] + meant[i + 1:] == said for i in range(len(meant))) else 2
    if len(said) == len(meant) + 1:
        extra = [i for i in range(len(said)) if said[:i] + said[i + 1:] == meant]
        if any(said[i] in said[i - 1:i] + said[i + 1:i + 2] for i in extra):
            return 0
        return 1 if any(_struck_beside(said, i) for i in extra) else 2
    return 2


def _struck_beside(said: str, i: int) -> bool:
    """Whether the letter at i is a key next to the letter before or after it ("cuyp": y beside u)."""
    return any(said[i] in KEYS_NEAR.get(said[j], "") for j in (i - 1, i + 1) if 0 <= j < len(said))


_ROWS = ("qwertyuiop", "asdfghjkl", "zxcvbnm")


def _keys_near() -> dict[str, str]:
    """Each letter's neighbours on a QWERTY keyboard: left and right on its row, and the keys
    above and below that touch it (a row is offset half a key from the next)."""
    near: dict[str, set[str]] = {}
    for r, row in enumerate(_ROWS):
        for i, key in enumerate(row):
            keys = near.setdefault(key, set())
            keys.update(row[max(0, i - 1):i] + row[i + 1:i + 2])
            if r > 0:
                keys.update(_ROWS[r - 1][i:i + 2])
            if r + 1 < len(_ROWS):
                keys.update(_ROWS[r + 1][max(0, i - 1):i + 1])
    for key, keys in list(near.items()):  # touching is mutual
        for other in keys:
            near[other].add(key)
    return {key: "".join(sorted(keys)) for key, keys in sorted(near.items())}


KEYS_NEAR = _keys_near()
#: Letters written for one another because they sound alike (voiced and voiceless pairs, the
#: spellings of /k/ and /s/): "grap" for grab, "objekt" for object, "releace" for release.
SOUNDS_ALIKE = frozenset(map(frozenset, ("bp", "dt", "gk", "ck", "cs", "sz", "fv", "iy", "kq")))


def a_verb_mistyped(lexicon: Lexicon, words: list[str]) -> bool:
    """Whether one of the words taken for verbs to learn is a verb of the lexicon mistyped: a sure
    slip of one ("grabb"), or one run together with the next word ("grabthe", "pickup")."""
    return any(len(w) >= 3 and w.isalpha() and not dictionary.is_english(w)
               and (_nearest_verb(lexicon, w) or (run_together(lexicon, w) or ("",))[0] in lexicon.verb_words) for w in words)


def _nearest_verb(lexicon: Lexicon, word: str) -> str | None:
    return next((v for v in sorted(lexicon.verb_words) if a_sure_slip(lexicon, word, v)), None)


def a_sure_slip(lexicon: Lexicon, said: str, verb: str) -> bool:
    """Whether a word that is no English word is a slip of the verb `verb` a typist makes (see
    `slip_kind`), and the likeliest of every verb of another action: read as it and said back
    ("grabb": grab, "fnid": find, "frab": grab), where a slip it is less sure of is asked about
    ("Do you mean ...?")."""
    kind = slip_kind(said, verb)
    if kind > 1 or len(said) < 3:
        return False
    actions = _verb_actions(lexicon)
    return not any(v != verb and actions[v] != actions[verb] and slip_kind(said, v) <= kind for v in lexicon.verb_words)


def _verb_actions(lexicon: Lexicon) -> dict[str, frozenset[str]]:
    """Each verb word's actions (the actions of the phrases it opens: "grab", "grasp": graspObject),
    made once per lexicon: a slip near two verbs of one action ("grasb") is sure of the action."""
    return utterances.once_per_lexicon(_actions_of_verb_words, lexicon)


def _actions_of_verb_words(lexicon: Lexicon) -> dict[str, frozenset[str]]:
    out: dict[str, set[str]] = {}
    for action, phrases in sorted(lexicon.action_words.items()):
        for phrase in phrases:
            out.setdefault(phrase.split()[0], set()).add(action)
    return {w: frozenset(a) for w, a in out.items()}


def _same_ends(word: str, choices: tuple[str, ...]) -> str | None:
    """The one known word two slips from a short word that keeps its first and last letters
    ("grrn": green; people seldom mistype a word's ends); None when none is, or several are."""
    if not 4 <= len(word) <= 5:  # a longer word is allowed two slips anyway
        return None
    found = sorted({c for c, d, _ in process.extract(word, choices, scorer=OSA.distance, score_cutoff=2, limit=None)
                    if d == 2 and len(c) >= 3 and c[0] == word[0] and c[-1] == word[-1]})
    return found[0] if len(found) == 1 else None


def set_aside(lexicon: Lexicon, reading: Reading, names: set[str]) -> Iterator[Reading]:
    """The reading without one phrase that changes nothing done: a function word the lexicon has no
    entry for (after the first word), a phrase opened by an adjunct word ("with your left hand") up to
    the end of its command, an instrument said first ("use your left hand to ...")."""
    ws = reading.text.split()
    for i in range(1, len(ws) - 1):  # one said last is missing its phrase ("wipe the table with")
        if lexicon.is_function_word(ws[i]) and not lexicon.knows(ws[i]) and ws[i] not in lexicon.phrases_start:
            yield _without(reading, ws, i, i + 1)
    if len(ws) > 2 and ws[-1] in lexicon.standalone and not lexicon.knows(ws[-1]):  # "grab the knife anyway"
        yield _without(reading, ws, len(ws) - 1, len(ws))
    openers = utterances.by_first_word(lexicon.adjunct_openers)
    for i in range(len(ws)):
        for opener in openers.get(ws[i], ()):
            if tuple(ws[i : i + len(opener)]) == opener:
                end = next((j for j in range(i + 1, len(ws)) if ws[j] in _ENDS), len(ws))
                # said first, it ends before the command ("if you see the cup, pick it up")
                if end > i + len(opener) and (i > 0 or end < len(ws)):
                    # first without a noun modified by a phrase: "put the knife on the plate without
                    # dropping it" is a placement, not the knife on the plate with no place to put it
                    yield _without(reading, ws, i, end)._replace(tier=0)
                    yield _without(reading, ws, i, end)
    if len(ws) > 1 and ws[-1] in lexicon.particles:  # "throw it away", "turn around"
        yield _without(reading, ws, len(ws) - 1, len(ws))
    deictic = _deictic_last(ws)
    if deictic:  # "point at the plate over there": said with a look or a gesture the robot does not see
        yield _without(reading, ws, len(ws) - deictic, len(ws))
    for prefix in lexicon.instrument_prefixes:
        if tuple(ws[: len(prefix)]) == prefix and "to" in ws[len(prefix) :]:
            yield _without(reading, ws, 0, ws.index("to", len(prefix)) + 1)


DEICTIC = (("over", "there"), ("over", "here"), ("right", "there"), ("right", "here"), ("there",), ("here",))


def _deictic_last(ws: list[str]) -> int:
    """How many last words are a place said by pointing ("over there", "here") after a noun phrase of
    three words or more; 0 otherwise."""
    return next((len(d) for d in DEICTIC if len(ws) >= len(d) + 3 and tuple(ws[-len(d):]) == d), 0)


def _without(reading: Reading, ws: list[str], start: int, end: int) -> Reading:
    said = " ".join(w for w in ws[start:end] if w != ",")
    rest = [w for w in ws[:start] + ws[end:]]
    return Reading(" ".join(rest), reading.set_aside + (said,), reading.corrected)
