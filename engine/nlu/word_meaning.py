"""What an English word the lexicon lacks means, in words the robot knows, from WordNet
(engine/nlu/wordnet.py): a verb that shares a sense with a known verb ("acquire" is "get"), or
whose sense is a kind of a known verb's ("clasp" is a way to "hold"); a noun that is a kind of a
thing in the scene ("cube" is a block, "mug" a cup).

Chosen conservatively, so that a word is never forced into an action it does not mean:
- only the word's most frequent senses count (`WORD_SENSES`), and only the known verb's own
  most frequent ones (`KNOWN_SENSES`): "take" has 42 senses, and "deliver" shares one of them
  ("deliver a speech" is not picking anything up); and one of the two senses is its word's
  most frequent ("recognize" shares a rarer sense with a rarer sense of "spot": not taken);
- both senses are done to a thing (WordNet's frame "Somebody ----s something"): "go" shares
  a sense with "move", but travelling is not moving a thing;
- a kind of a known verb's sense counts only for the word's two most frequent senses, the
  known verb's most frequent one, and when that sense is specific (`MOST_KINDS`): "pour" and
  "whistle" are kinds of moving, which is too general to stand for them, and "identify" is a
  kind of "set" only in a rare sense of it;
- a shared sense ranks before a kind of one, a more frequent sense before a rarer one;
- a noun is a scene's kind only by a hypernym within `NOUN_DEPTH` steps of one of its
  senses, and only when a single kind is reached that way ("container" reaches none: it is
  more general than a cup, not a kind of one).
Pure and ordered: the same word and the same known words give the same answer."""

from __future__ import annotations

import functools
from typing import NamedTuple, Sequence

from engine.nlu import dictionary, wordnet

WORD_SENSES = 4  # the unknown verb's senses that may carry its meaning
KNOWN_SENSES = 3  # the known verb's senses it may share
NOUN_SENSES = 3
NOUN_DEPTH = 2
MOST_KINDS = 20  # a known sense with more kinds than this is too general to take a kind of it for it
SAME_SENSE, A_KIND_OF = 0, 1


class Meaning(NamedTuple):
    word: str  # as said ("acquired")
    known: str  # the known word it was taken as ("get")
    relation: int  # SAME_SENSE or A_KIND_OF
    sense: int  # the rank of the word's sense that carried it (0: its most frequent)


def verb_meanings(word: str, known: Sequence[str]) -> tuple[Meaning, ...]:
    """The known verbs (words or phrases, in order of preference) `word` may mean, best first;
    () when none is close, or WordNet is not installed."""
    if not wordnet.available() or not word.isalpha():
        return ()
    return _verb_meanings(word, tuple(known))


@functools.lru_cache(maxsize=1024)
def _verb_meanings(word: str, known: tuple[str, ...]) -> tuple[Meaning, ...]:
    lemma = dictionary.lemma(word, dictionary.VERB)
    own = wordnet.senses(lemma, wordnet.VERB)[:WORD_SENSES]
    if not own or lemma in known:
        return ()
    ranked: dict[str, tuple[int, int, int]] = {}
    for order, phrase in enumerate(known):
        theirs = {s.offset: (j, s) for j, s in enumerate(wordnet.senses(phrase, wordnet.VERB)[:KNOWN_SENSES])
                  if s.takes_a_thing}
        for i, sense in enumerate(own):
            if not sense.takes_a_thing:  # "go" (travel) is not "move" (displace a thing)
                continue
            for relation, offsets in ((SAME_SENSE, (sense.offset,)), (A_KIND_OF, sense.hypernyms)):
                for offset in offsets:
                    j, known_sense = theirs.get(offset, (None, None))
                    if known_sense is None or min(i, j) > 0 or relation == A_KIND_OF and (
                            i > 1 or j > 0 or known_sense.kinds > MOST_KINDS):
                        continue
                    rank = (relation, i + j, order)
                    if phrase not in ranked or rank < ranked[phrase]:
                        ranked[phrase] = rank
    best = sorted(ranked.items(), key=lambda item: item[1])
    return tuple(Meaning(word, phrase, rank[0], rank[1]) for phrase, rank in best)


def noun_kind(word: str, kinds: Sequence[str]) -> str | None:
    """The one kind of `kinds` (nouns of the scene, "block", "cup") that `word` names a kind of
    ("cube": block); None when it reaches none or more than one."""
    if not wordnet.available() or not word.isalpha() or word in kinds:
        return None
    return _noun_kind(word, tuple(kinds))


@functools.lru_cache(maxsize=1024)
def _noun_kind(word: str, kinds: tuple[str, ...]) -> str | None:
    lemma = dictionary.lemma(word, dictionary.NOUN)
    by_offset: dict[int, str] = {}
    for kind in kinds:
        for s in wordnet.senses(kind, wordnet.NOUN)[:NOUN_SENSES]:
            by_offset.setdefault(s.offset, kind)
    reached: dict[str, int] = {}
    for i, sense in enumerate(wordnet.senses(lemma, wordnet.NOUN)[:NOUN_SENSES]):
        steps = ((sense, 0),) + wordnet.hypernym_closure(wordnet.NOUN, sense, NOUN_DEPTH)
        for s, distance in steps:
            kind = by_offset.get(s.offset)
            if kind is not None:
                reached[kind] = min(reached.get(kind, 99), distance + i)
    if not reached:
        return None
    nearest = min(reached.values())
    kinds_at = sorted(k for k, d in reached.items() if d == nearest)
    return kinds_at[0] if len(kinds_at) == 1 else None
