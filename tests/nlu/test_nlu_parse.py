"""Table-driven parsing tests: every utterance's semantics before resolution."""

from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from common.term_syntax import parse_term
from engine.nlu import parse


def load_table() -> dict:
    """The utterance table next to this file."""
    with open(Path(__file__).with_name("utterances.toml"), "rb") as f:
        return tomllib.load(f)


TABLE = load_table()
UTTERANCES = TABLE["utterance"]
FAILURES = TABLE["failure"]


def test_the_table_has_at_least_80_distinct_forms():
    texts = {u["text"] for u in UTTERANCES} | {f["text"] for f in FAILURES}
    assert len(texts) == len(UTTERANCES) + len(FAILURES)
    assert len(texts) >= 80


@pytest.mark.parametrize("case", UTTERANCES, ids=[u["text"] for u in UTTERANCES])
def test_semantics_before_resolution(case):
    r = parse(case["text"], case.get("speaker", "human"))
    assert r.ok, r.error
    assert r.semantics == parse_term(case["semantics"])
    assert r.text_form == str(parse_term(case["semantics"]))
    assert parse_term(r.text_form) == r.semantics
    if "inferred_verbs" in case:
        assert r.inferred_verbs == case["inferred_verbs"]
    if "unknown_words" in case:
        assert r.unknown_words == case["unknown_words"]


@pytest.mark.parametrize("case", FAILURES, ids=[f["text"] or "<empty>" for f in FAILURES])
def test_not_understood_gives_a_clear_message(case):
    r = parse(case["text"], "human")
    assert not r.ok and r.semantics is None
    assert case["error_contains"] in r.error
    if "unknown_words" in case:
        assert r.unknown_words == case["unknown_words"]


def test_the_robot_name_is_a_parameter():
    r = parse("Baxter, look up", "human", robot_name="Baxter")
    assert r.ok and r.text_form == "INSTRUCT(human,self,look(self,up))"
    # another name said first is the person's own name for the robot (issue 27.1), never a thing
    assert parse("Simon, look up", "human", robot_name="Baxter").text_form == "INSTRUCT(human,self,look(self,up))"
    assert parse("Baxter look up", "human", robot_name="Simon").text_form == "INSTRUCT(human,self,look(self,up))"


def test_unknown_verb_is_inferred_from_the_rest_of_the_syntax():
    r = parse("Pass me the knife", "human")
    assert r.unknown_words == ["pass"] and r.inferred_verbs == ["pass"]


def test_an_unknown_word_that_fits_nowhere_is_named():
    r = parse("grab the knife blorp", "human")
    assert not r.ok and "'blorp'" in r.error and r.unknown_words == ["blorp"]


def test_the_lexicon_is_extended_by_data_alone():
    import tomllib

    from engine.nlu.lexicon import DEFAULT_PATH, from_data
    from engine.nlu.parser import parse_with

    data = tomllib.loads(DEFAULT_PATH.read_text())
    data["verb"].append({"action": "wipeSurface", "words": ["wipe", "clean"], "frames": ["tv"]})
    data["nouns"]["words"].append("sponge")
    r = parse_with(from_data(data), "Wipe the table with", "human", "Simon")
    assert not r.ok
    r = parse_with(from_data(data), "Clean the sponge", "human", "Simon")
    assert r.ok and r.text_form == "INSTRUCT(human,self,wipeSurface(self,X) ∧ sponge(X) ∧ definite(X))"
    assert r.unknown_words == [] and r.inferred_verbs == []
