"""A thing by how the others stand around it (engine/nlu/apart_from.py; references' around(surrounded)):
"the block separated from the rest", "the one isolated from the other blocks", "the block
surrounded by red blocks", "flanked by two red blocks"; and an answer to "which one?" whose words
name one of the things asked about though the rest of it fits none. Phrasings written for this test."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.references import answer, observe_agents, observe_objects, resolve
from schemas.references import ReferenceState

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.2, 0.0, 0.25)
# A blue block with red blocks on three sides, a green one far off by itself, a red one at the edge.
SCENE = [("blue", "block", "blue", (0.5, 0.0, 0.025)), ("red_left", "block", "red", (0.5, 0.07, 0.025)),
         ("red_right", "block", "red", (0.5, -0.07, 0.025)), ("red_behind", "block", "red", (0.57, 0.0, 0.025)),
         ("green", "block", "green", (0.8, 0.45, 0.025)), ("cup", "cup", "white", (0.35, -0.3, 0.045))]


def _state() -> ReferenceState:
    return observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)])


def _picked(text: str, state: ReferenceState | None = None) -> str:
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    state, res = resolve(state or _state(), r.semantics, "human")
    assert res.status == "resolved", f"{text!r}: {res.status} {res.question}"
    first = str(res.semantics.args[2].args[1])
    return next(e.percept for e in state.entities if e.ref_id == first)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["separated from", "separate from", "isolated from", "set apart from", "apart from"]),
       st.sampled_from(["the rest", "the others", "the other blocks", "the rest of the blocks", "everything else"]))
def test_apart_from_the_rest_is_the_one_standing_alone(apart, rest):
    assert _picked(f"grab the block {apart} {rest}") == "green"


def test_apart_from_one_thing_said_is_the_furthest_from_it():
    assert "alone" not in str(parse("grab the block separated from the cup", "human").semantics)
    assert _picked("grab the block separated from the cup") == "green"


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(["surrounded by", "that is surrounded by", "surrounded on all sides by", "encircled by",
                        "which is surrounded by"]), st.sampled_from(["red blocks", "the red blocks", "three red blocks"]))
def test_surrounded_by_a_group_is_the_one_with_them_next_to_it(surrounded, group):
    assert _picked(f"take the block {surrounded} {group}") == "blue"


def test_flanked_by_two_is_between_them():
    assert _picked("grab the block flanked by two red blocks") == "blue"


def test_surrounded_by_what_is_not_there_takes_the_kind_and_says_so():
    r = parse("grab the cup surrounded by red blocks", "human")
    state, res = resolve(_state(), r.semantics, "human")
    assert res.status == "resolved" and "surrounded by" in res.reason


def test_an_answer_naming_one_of_those_asked_about_is_taken_though_the_rest_fits_none():
    state, res = resolve(_state(), parse("grab the red block", "human").semantics, "human")
    assert res.status == "ambiguous"
    state, res = answer(state, parse("the red block surrounded by green blocks", "human"))
    assert res.status == "ambiguous"  # three red blocks: the words still name three of them
    state, res = resolve(_state(), parse("grab the block", "human").semantics, "human")
    state, res = answer(state, parse("green block next to the cup", "human"))
    assert res.status == "resolved" and "next to the cup" in res.reason


def test_a_description_said_without_its_article_is_a_definite_one():
    for text in ("blue block in front of you next to a red block", "red block surrounded by blue blocks on all sides",
                 "green block separated from the rest next to the cup"):
        r = parse(text, "human")
        assert r.ok and str(r.semantics).startswith("REPLY(") and "definite(X)" in str(r.semantics), text
        assert str(r.semantics) == str(parse(f"the {text}", "human").semantics), text
