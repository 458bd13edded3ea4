"""Inflections of the lexicon's words, made by lemminflect (a maintained English inflection
table with a rule fallback for words it has not seen), so that no plural, tense or degree of
comparison is listed by hand: "plates", "knives", "grabbed", "picking", "bigger", "tallest"."""

from __future__ import annotations

import functools
from collections.abc import Mapping
from pathlib import Path

from engine.nlu import build_cache, packed_table
from engine.nlu.packed_table import PackedTable

#: Penn tags of the verb forms a person may use for a command's verb.
VERB_FORMS = ("VBD", "VBZ", "VBG", "VBN")


@functools.lru_cache(maxsize=None)
def lemminflect_module():
    """lemminflect with its tables loaded: from the build cache (engine/nlu/build_cache.py) when an
    earlier process read them, else from its gzipped CSV files (about 12 s of an engine's cold
    start on a loaded machine, 2026-12-24), then kept for the next process. The two large tables
    are packed (engine/nlu/packed_table.py: 3 MB instead of 50 MB of dicts for every engine)."""
    import lemminflect

    lemmatizer, inflections = lemminflect.Lemmatizer(), lemminflect.Inflections()
    tables = build_cache.cached("lemminflect", _tables_key(lemminflect), lambda: _read_tables(lemmatizer, inflections))
    # the attributes lemminflect's own lazy loaders fill (`_getLemmaDict`, ...), filled here first
    lemmatizer.lemma_dict, lemmatizer.overrides_dict, inflections.infl_dict, inflections.overrides_dict = tables
    return lemminflect


def _tables_key(lemminflect) -> str:
    from lemminflect import config

    files = (config.lemma_lu_fn, config.lemma_overrides_fn, config.inflection_lu_fn, config.infl_overrides_fn)
    return build_cache.key_of(lemminflect.__version__, *(Path(f) for f in files), Path(packed_table.__file__))


def _read_tables(lemmatizer, inflections) -> tuple[Mapping, dict, Mapping, dict]:
    return (PackedTable(lemmatizer._getLemmaDict()), lemmatizer._getOverridesDict(), PackedTable(inflections._getInflDict()),
            inflections._getOverridesDict())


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


def participles(verb: str) -> tuple[str, ...]:
    """'hold' -> ('held',), 'grab' -> ('grabbed',): the past participles of a one-word verb."""
    return _forms(verb, "VBN")


def comparative(adjective: str) -> tuple[str, ...]:
    return _forms(adjective, "JJR")


def superlative(adjective: str) -> tuple[str, ...]:
    return _forms(adjective, "JJS")


@functools.lru_cache(maxsize=8192)
def is_verb(word: str) -> bool:
    """Whether lemminflect's dictionary has the word as a verb ("play", "touch", but not "grabb" or
    "pik"): a verb of its own, to be learned, rather than a slip of another ("lay")."""
    return "VERB" in lemminflect_module().getAllLemmas(word)

