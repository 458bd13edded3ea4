"""What kind of English word a word the lexicon does not know is: its parts of speech from
lemminflect's lemma tables (about 100,000 English words: every inflection of a noun, verb,
adjective or adverb, irregular ones too). "doorway" is a noun, "throw" and "threw" verbs,
"shiny" an adjective, "gently" an adverb; a word in no table ("qwerty", "objekt") is none.

The tables are the ones engine/nlu/morphology.py already loads to inflect the lexicon, so
knowing a word's kind costs a dictionary look-up, no new load."""

from __future__ import annotations

import functools

from engine.nlu.morphology import lemminflect_module

NOUN, VERB, ADJ, ADV = "NOUN", "VERB", "ADJ", "ADV"


def load() -> None:
    """Load lemminflect's lemma tables now (about half a second, once)."""
    lemminflect_module().getAllLemmas("load")


@functools.lru_cache(maxsize=8192)
def kinds(word: str) -> frozenset[str]:
    """The parts of speech of an English word in any inflection (empty when it is in no table)."""
    if not word.isalpha() or not word.isascii():
        return frozenset()
    return frozenset(lemminflect_module().getAllLemmas(word.lower()))


def is_english(word: str) -> bool:
    return bool(kinds(word))


def is_verb(word: str) -> bool:
    return VERB in kinds(word)


@functools.lru_cache(maxsize=8192)
def is_participle(word: str) -> bool:
    """A verb's past participle ("chipped", "broken"): said of a thing, as an adjective is."""
    module = lemminflect_module()
    return any(word.lower() in module.getInflection(lemma, tag="VBN") for lemma in module.getAllLemmas(word.lower()).get(VERB, ()))


@functools.lru_cache(maxsize=8192)
def lemma(word: str, kind: str) -> str:
    """The word's lemma as that part of speech ('threw' -> 'throw'), or the word itself (kept per
    word: a turn asks for the lemmas of its words several times)."""
    found = lemminflect_module().getAllLemmas(word.lower()).get(kind)
    return found[0] if found else word
