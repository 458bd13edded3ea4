"""Which known verb a word the lexicon does not know may have meant: "grabb" (a misspelling of
"grab"), "pick" (the first word of "pick up"). Pure and ordered: the same words and verbs
always give the same answer, ties going to the verb listed first."""

from __future__ import annotations

import functools
from typing import NamedTuple, Sequence

from rapidfuzz.distance import OSA

from engine.nlu import morphology


class Near(NamedTuple):
    """A known verb phrase a word may have meant, and the words that stand for it."""

    action: str  # the action the phrase names ("pickUp")
    phrase: str  # the verb phrase ("pick up")
    words: tuple[str, ...]  # what replaces the word in the utterance ("pick", "up" or only "pick")
    distance: int  # edits between the word and the phrase's word it was taken for (0: a prefix)


def edits(a: str, b: str) -> int:
    """Insertions, deletions, substitutions and swaps of two neighbours that turn a into b (the
    optimal string alignment distance, rapidfuzz's: a suggestion weighs it for every known verb)."""
    return OSA.distance(a, b)


def allowed_edits(word: str) -> int:
    """A short word takes one slip ('grap' for 'grab'), a long one two ('relaese' for 'release')."""
    return 1 if len(word) <= 5 else 2


def nearest(word: str, following: Sequence[str], phrases: Sequence[tuple[str, str]]) -> Near | None:
    """The known verb phrase closest to `word`, said before `following`; None when none is close.

    `phrases` are (action, verb phrase) in order of preference. A phrase of several words is
    near when the word is its first word ("pick" the cup: pick up) or a slip of it with the rest
    said after it ("pik up the cup"); a phrase of one word when the word is a slip of it."""
    if len(word) < 3 or not word.isalpha():
        return None
    # A verb of English ("play") is a verb of its own, never a slip of another ("lay"), unless they
    # share the first letter, which is rarely mistyped, and a typist's slip makes one of the other
    # ("garb", "fin"; lemminflect has no frequencies): "smack" is no slip of "stack"
    from engine.nlu.readings import slip_kind  # (readings reads the edits allowed from here)

    english_verb = morphology.is_verb(word)
    allowed = allowed_edits(word)
    best: tuple[tuple[int, int, int], Near] | None = None
    for order, action, phrase, first, rest in _split(tuple(phrases)):
        said_after = tuple(following[: len(rest)]) == rest
        if rest and word == first and not said_after:
            near = Near(action, phrase, (first, *rest), 0)
        else:
            if english_verb and (word[0] != first[0] or slip_kind(word, first) > 1) or rest and not said_after \
                    or abs(len(word) - len(first)) > allowed:
                continue  # a length apart by more than the edits allowed is never near
            distance = OSA.distance(word, first, score_cutoff=allowed)
            if distance == 0 or distance > allowed:
                continue
            near = Near(action, phrase, (first,), distance)
        rank = (near.distance, word[0] != first[0], order)
        if best is None or rank < best[0]:
            best = (rank, near)
    return best[1] if best is not None else None


@functools.lru_cache(maxsize=16)
def _split(phrases: tuple[tuple[str, str], ...]) -> tuple[tuple[int, str, str, str, tuple[str, ...]], ...]:
    """(order, action, phrase, its first word, the rest) of each phrase whose first word is not
    an inflection (the plain verb is the one to offer), made once for the verbs known."""
    out = []
    for order, (action, phrase) in enumerate(phrases):
        first, *rest = phrase.split()
        if not first.endswith("ing"):
            out.append((order, action, phrase, first, tuple(rest)))
    return tuple(out)
