"""Inflections of the lexicon's words, made by lemminflect (a maintained English inflection
table with a rule fallback for words it has not seen), so that no plural, tense or degree of
comparison is listed by hand: "plates", "knives", "grabbed", "picking", "bigger", "tallest"."""

from __future__ import annotations

import functools

#: Penn tags of the verb forms a person may use for a command's verb.
VERB_FORMS = ("VBD", "VBZ", "VBG", "VBN")


@functools.lru_cache(maxsize=None)
def lemminflect_module():
    import lemminflect  # loads its tables once (about a second): only when the lexicon is built

    return lemminflect


def _forms(word: str, tag: str) -> tuple[str, ...]:
    return tuple(f for f in lemminflect_module().getInflection(word, tag=tag) if f.isalpha() and f != word)


def plurals(noun: str) -> tuple[str, ...]:
    """'knife' -> ('knives',); a multi-word noun inflects its last word ('red block' -> 'red blocks')."""
    *head, last = noun.split()
    return tuple(" ".join([*head, f]) for f in _forms(last, "NNS"))


def verb_forms(phrase: str) -> tuple[str, ...]:
    """'pick up' -> ('picked up', 'picks up', 'picking up'): the first word's other forms."""
    first, *rest = phrase.split()
    out = [" ".join([f, *rest]) for tag in VERB_FORMS for f in _forms(first, tag)]
    return tuple(dict.fromkeys(out))


def comparative(adjective: str) -> tuple[str, ...]:
    return _forms(adjective, "JJR")


def superlative(adjective: str) -> tuple[str, ...]:
    return _forms(adjective, "JJS")


def is_verb(word: str) -> bool:
    """Whether lemminflect's dictionary has the word as a verb ("play", "touch", but not "grabb" or
    "pik"): a verb of its own, to be learned, rather than a slip of another ("lay")."""
    return "VERB" in lemminflect_module().getAllLemmas(word)

