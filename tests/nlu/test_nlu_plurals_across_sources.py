"""Plurals as people of every source say them (issue 27.3, docs/language/plurals.md, tenth session):
an exception is a noun phrase resolved on its own; a superlative denied picks among the rest; "not
near any other", "not part of that group"; a count and a bare noun before a relation are the things;
a quantifier floated after the verb; the inverted locative; the group is what a command acts on.
Scenes and words written for this test (forks, bowls, mugs, jars)."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import noun_phrases, parse, presentations, quantities
from engine.nlu.lexicon import load
from engine.nlu.references import grounding, observe_objects, resolve
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Variable, conj

SCENE = [  # id, type, colour, position, size
    ("fork_near", "fork", "green", (0.30, 0.20, 0.01), (0.18, 0.03, 0.02)),
    ("fork_far", "fork", "green", (0.75, 0.18, 0.01), (0.18, 0.03, 0.02)),
    ("bowl", "bowl", "yellow", (0.45, -0.05, 0.03), (0.20, 0.20, 0.08)),
    ("mug", "mug", "white", (0.50, -0.35, 0.05), (0.08, 0.08, 0.10)),
    ("jar", "jar", "white", (0.70, -0.35, 0.05), (0.08, 0.08, 0.12)),
]


def _scene() -> ReferenceState:
    return observe_objects(ReferenceState(), SCENE)


def _said(state: ReferenceState, text: str):
    result = parse(text, "human")
    assert result.ok, f"{text!r}: {result.error}"
    return resolve(state, result.semantics, "human")


def _picked(state: ReferenceState, text: str) -> set[str]:
    """The things the command's object stands for (each of a plural)."""
    after, res = _said(state, text)
    assert res.status == "resolved", (text, res.reason, res.question)
    var = next(v for v in ("X", "Y", "Z") if v in res.bindings)
    return {grounding(after, r) for r in res.each.get(var, (res.bindings[var],))}


@pytest.mark.parametrize("text, meant", [
    ("point at all the forks except the one closest to the bowl", {"fork_far"}),
    ("look at everything except the bowl and the jar", {"fork_near", "fork_far", "mug"}),
    ("point at all the things apart from the forks", {"bowl", "mug", "jar"}),
    ("point at every white thing other than the jar", {"mug"}),
    ("look at all the objects except for the yellow one", {"fork_near", "fork_far", "mug", "jar"}),
])
def test_an_exception_is_a_noun_phrase_resolved_on_its_own(text, meant):
    assert _picked(_scene(), text) == meant


def test_an_exception_leaves_the_verb_its_place():
    result = parse("put all the things except the bowl on the jar", "human")
    core = result.semantics.args[2].args[0]
    assert core.name == "putObject" and len(core.args) == 4  # the place is the verb's, not the exception's


@pytest.mark.parametrize("text, meant", [
    ("point at the fork that is not closest to the bowl", "fork_far"),
    ("grab the fork which isn't furthest from the bowl", "fork_near"),
    ("point at the white thing that is not the tallest", "mug"),
])
def test_a_superlative_denied_is_every_other_one_of_the_kind(text, meant):
    assert _picked(_scene(), text) == {meant}


def test_the_group_said_back_is_not_the_domain_of_a_thing_said_not_to_be_of_it():
    state, _ = _said(_scene(), "look at the forks")
    state, _ = _said(state, "look at the mug")  # another in focus, the forks the last group
    state, _ = _said(state, "look at the forks")
    after, res = _said(state, "point at the thing that is not part of that group")
    assert res.status == "ambiguous" and set(after.pending.candidates) == {"bowl", "mug", "jar"}


def test_not_near_any_other_is_the_one_standing_alone():
    result = parse("point at the fork that is not near any other forks", "human")
    assert Predicate("alone", (Variable("X"),)) in result.semantics.args[2].args


@pytest.mark.parametrize("text", [
    "there are two forks beside the bowl",
    "point at a fork near the bowl",
    "is there a mug next to the jar?",
])
def test_a_count_and_a_bare_noun_before_a_relation_are_the_things_not_a_distance(text):
    result = parse(text, "human")
    assert result.ok and not result.ignored_words, (text, result.error, result.ignored_words)
    names = {p.name for p in result.semantics.args[2].args if isinstance(p, Predicate)}
    assert "related" in names


@pytest.mark.parametrize("said, meant", [
    ("On the left side of the table are two forks.", "there are two forks on the left side of the table."),
    ("Near the bowl are 3 mugs", "there are 3 mugs near the bowl"),
    ("Behind the jar is a mug.", "there is a mug behind the jar."),
])
def test_an_inverted_locative_is_the_claim_that_they_are_there(said, meant):
    assert presentations.as_existential(said) == meant


def test_a_sentence_with_its_subject_first_is_left_as_said():
    assert presentations.as_existential("Two forks are near the bowl.") == "Two forks are near the bowl."


_WORDS = st.lists(st.sampled_from(["the", "forks", "are", "all", "both", "each", "red", "of", "them", "near", "bowl",
                                   "point", "at", "except", "apart", "from", "everything", "1", "mug", "and"]),
                  min_size=1, max_size=12).map(" ".join)


@given(_WORDS)
def test_floating_quantifiers_only_ever_drop_a_quantifier(text):
    out = noun_phrases.floating_quantifiers(load(), text).split()
    said = text.split()
    assert len(out) <= len(said)
    dropped = list(said)
    for w in out:
        dropped.remove(w)
    assert set(dropped) <= {"all", "both", "each"}


@given(_WORDS)
def test_a_quantifier_before_a_noun_phrase_is_kept(text):
    out = noun_phrases.floating_quantifiers(load(), text)
    for before_a_phrase in ("all the", "all of"):  # words, not letters: "all them" is no "all the"
        assert _phrases(out, before_a_phrase) == _phrases(text, before_a_phrase)


def _phrases(text: str, phrase: str) -> int:
    words, wanted = text.split(), phrase.split()
    return sum(words[i:i + len(wanted)] == wanted for i in range(len(words)))


@given(_WORDS)
def test_exception_words_are_read_once(text):
    once = noun_phrases.exceptions_after_all(text)
    assert noun_phrases.exceptions_after_all(once).count("except") == once.count("except")
    assert ("apart from" in once) <= ("apart from" in text)


def test_a_group_is_what_a_command_acts_on_not_what_places_it():
    act = Predicate("INSTRUCT", (Constant("human"), Constant("self"), conj([
        Predicate("findObject", (Constant("self"), Constant("r1"))), Predicate("related", (Constant("next_to"), Constant("r1"), Constant("r2")))])))
    assert quantities.acted_on(act, {"X": "r1", "Y": "r2"}) == ["r1"]
