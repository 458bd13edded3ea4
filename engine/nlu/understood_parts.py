"""What was understood of a line from which the parser made no reading at all (issue 27.4), found by
lookups, never by parsing: the verbs of the lexicon and of the actions taught ("pick" of a taught
"pick up"), the things (a noun of the lexicon or of the scene with its colours and sizes, a colour
said alone, "it"), the speaker's "me", the ways (left, up) and the places ("on top of", "middle").
Each part is words said, in order, none overlapping; every other word is left out, so what the
robot did not follow it can say (engine/language/focused_question.py)."""

from __future__ import annotations

from typing import NamedTuple, Sequence

from engine.nlu.utterances import once_per_lexicon

VERB, THING, SPEAKER, WAY, PLACE = "verb", "thing", "speaker", "way", "place"
#: Words a noun phrase opens with; they belong to the thing, not to what is left out.
DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "some", "my", "your", "another"})
PRONOUNS = frozenset({"it", "them"})
#: The ways a thing or the robot's head may go, as the lexicon's commands take them.
WAYS = frozenset({"left", "right", "up", "down", "forward", "forwards", "back", "backwards", "backward", "upwards",
                  "downwards", "closer", "away"})
#: Places on a board or a table said alone ("put red middle", "the top row").
PLACE_WORDS = frozenset({"middle", "center", "centre", "top", "bottom", "corner", "edge", "side", "row", "column",
                         "end", "upper", "lower", "uppermost", "lowermost", "leftmost", "rightmost", "topmost"})
#: A verb's particle, said after it ("pick up"), that a phrase said without it still names.
PARTICLES = frozenset({"up", "down", "off", "out", "away", "over", "on", "back"})
LONGEST_PLACE = 8  # the most words of a placement phrase ("to the bottom right of")


class Part(NamedTuple):
    """Words understood: their kind, (start, end) in the words, the words, and for a thing its noun
    ("" for a colour said alone, "it" for a pronoun) and the unknown words said inside it ("the blinkin cup");
    for a verb, the phrase it stands for ("pick up" for "pick")."""

    kind: str
    span: tuple[int, int]
    words: tuple[str, ...]
    head: str = ""
    unknown: tuple[str, ...] = ()

    @property
    def text(self) -> str:
        """The part as a command's words: a verb's phrase, a thing as "the <modifiers> <noun>"."""
        if self.kind == VERB:
            return self.head
        if self.kind != THING:
            return " ".join(self.words)
        if self.head == "it":
            return "it"
        said = [w for w in self.words if w not in DETERMINERS and w not in self.unknown]
        return " ".join(["the", *said] + ([] if self.head else ["one"]))


class Understood(NamedTuple):
    words: tuple[str, ...]
    parts: tuple[Part, ...]

    def of(self, kind: str) -> tuple[Part, ...]:
        return tuple(p for p in self.parts if p.kind == kind)

    @property
    def left_out(self) -> tuple[str, ...]:
        inside = {i for p in self.parts for i in range(*p.span)}
        return tuple(w for i, w in enumerate(self.words) if i not in inside)

    def spans_left_out(self) -> list[tuple[str, ...]]:
        """The runs of words left out, in order (words inside a thing not among them)."""
        inside = {i for p in self.parts for i in range(*p.span)}
        runs: list[list[str]] = [[]]
        for i, w in enumerate(self.words):
            if i in inside:
                runs.append([])
            else:
                runs[-1].append(w)
        return [tuple(r) for r in runs if r]


def find(words: Sequence[str], lexicon, nouns: frozenset[str], taught: Sequence[str]) -> Understood:
    """The parts understood of `words` (lower case), from the left, the longest at each word first.
    `nouns`: the kinds of thing in sight; `taught`: the verb phrases of the actions taught."""
    ws = tuple(words)
    phrases = _verb_phrases(lexicon)
    taught_phrases = tuple(tuple(t.split()) for t in taught)
    parts: list[Part] = []
    i = 0
    while i < len(ws):
        placed = i > 0 and ws[i] in PLACE_WORDS  # "move red lower middle": "lower" a place, not a verb
        part = (_place(ws, i, lexicon) if placed else None) or _verb(ws, i, phrases, taught_phrases, lexicon) \
            or _thing(ws, i, lexicon, nouns) or _place(ws, i, lexicon) or _way(ws, i) or _speaker(ws, i)
        if part is None:
            i += 1
            continue
        parts.append(part)
        i = part.span[1]
    return Understood(ws, tuple(parts))


def _verb_phrases(lexicon) -> frozenset[tuple[str, ...]]:
    """Every phrase the lexicon names an action with, as words (made once per lexicon)."""
    return once_per_lexicon(_make_verb_phrases, lexicon)


def _make_verb_phrases(lexicon) -> frozenset[tuple[str, ...]]:
    return frozenset(tuple(p.split()) for said in lexicon.action_words.values() for p in said)


def _verb(ws, i, phrases, taught, lexicon) -> Part | None:
    """The longest verb phrase said at `i` (a taught one first), or a phrase said without its particle."""
    word = ws[i]
    if word not in lexicon.verb_words and not any(t[0] == word for t in taught):
        return None
    for known in (taught, phrases):
        said = [p for p in known if ws[i:i + len(p)] == p]
        if said:
            longest = max(said, key=len)
            return Part(VERB, (i, i + len(longest)), longest, " ".join(longest))
    without = sorted(p for p in (*taught, *phrases) if len(p) == 2 and p[0] == word and p[1] in PARTICLES)
    if without:  # "pick the block" with "pick up" known: the phrase it stands for
        chosen = next((p for p in without if p in taught), without[0])
        return Part(VERB, (i, i + 1), (word,), " ".join(chosen))
    return None


def _thing(ws, i, lexicon, nouns) -> Part | None:
    """A noun phrase at `i`: [determiner] (modifier | unknown word)* noun, a colour said alone with its
    modifiers ("left blue"), or a pronoun. Unknown words count only before a noun ("the blinkin cup")."""
    if ws[i] in PRONOUNS:
        return Part(THING, (i, i + 1), (ws[i],), "it")
    j = i + 1 if ws[i] in DETERMINERS else i
    lacked: list[str] = []
    colour_at = None
    while j < len(ws):
        w = ws[j]
        if _is_noun(w, lexicon, nouns):
            return Part(THING, (i, j + 1), ws[i:j + 1], w, tuple(lacked))
        if w in lexicon.colours:
            colour_at = j
        elif not (_is_modifier(w, lexicon) or unknown(w, lexicon)):
            break
        if unknown(w, lexicon):
            lacked.append(w)
        j += 1
    if colour_at is None or lacked:  # "the wotsit red": no noun to tell what the unknown word is
        return None
    end = colour_at + 1  # a colour said alone: the thing ends there ("red" of "put red middle")
    return Part(THING, (i, end), ws[i:end], "")


def _is_noun(word: str, lexicon, nouns) -> bool:
    return word in nouns or word.rstrip("s") in nouns or lexicon.word_kind(word) == "noun"


def _is_modifier(word: str, lexicon) -> bool:
    return word in lexicon.adjectives or word in lexicon.sizes or lexicon.word_kind(word) == "modifier"


def unknown(word: str, lexicon) -> bool:
    """A word of letters the lexicon lacks ("wotsit")."""
    return word.isalpha() and not lexicon.knows(word) and not lexicon.is_function_word(word)


def _place(ws, i, lexicon) -> Part | None:
    """A placement phrase of the lexicon at `i` ("on top of", "next to"), the longest, or a place
    word said alone ("middle")."""
    if ws[i] in PLACE_WORDS:
        return Part(PLACE, (i, i + 1), (ws[i],))
    for n in range(min(LONGEST_PLACE, len(ws) - i), 0, -1):
        if " ".join(ws[i:i + n]) in _placements(lexicon):
            return Part(PLACE, (i, i + n), ws[i:i + n])
    return None


def _placements(lexicon) -> frozenset[str]:
    """The lexicon's place phrases without those that are a single function word ("to", "on"): said
    alone they place nothing ("put it on" is a verb's particle). Made once per lexicon."""
    return once_per_lexicon(_make_placements, lexicon)


def _make_placements(lexicon) -> frozenset[str]:
    said = set(lexicon.placement_words) | set(lexicon.predicate_words)
    return frozenset(p for p in said if " " in p or not lexicon.is_function_word(p))


def ends_a_place(word: str, lexicon) -> bool:
    """Whether a thing said after the word is where something goes or is ("on", "next to", "top of")."""
    return word in _place_ends(lexicon)


def _place_ends(lexicon) -> frozenset[str]:
    return once_per_lexicon(_make_place_ends, lexicon)


def _make_place_ends(lexicon) -> frozenset[str]:
    return frozenset(p.split()[-1] for p in (*lexicon.placement_words, *lexicon.predicate_words))


def _way(ws, i) -> Part | None:
    return Part(WAY, (i, i + 1), (ws[i],)) if ws[i] in WAYS else None


def _speaker(ws, i) -> Part | None:
    return Part(SPEAKER, (i, i + 1), (ws[i],)) if ws[i] == "me" else None
