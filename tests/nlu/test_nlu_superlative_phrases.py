"""A superlative as people build it before a noun (engine/nlu/lexicon.py `_add_superlative_phrases`):
"the furthest away block", "the most distant cup", "the furthest most block", "the next to
farthest block", "the next closest one"; resolved on a row of blocks going away from the robot.
Phrasings written for this test."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.2, 0.0, 0.25)
SCENE = [("near", "block", "red", (0.35, 0.0, 0.025)), ("middle", "block", "red", (0.55, 0.05, 0.025)),
         ("far", "block", "red", (0.75, -0.05, 0.025))]


def _picked(text: str) -> str:
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    state, res = resolve(observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)]),
                         r.semantics, "human")
    assert res.status == "resolved", f"{text!r}: {res.status} {res.question}"
    first = str(res.semantics.args[2].args[1])
    return next(e.percept for e in state.entities if e.ref_id == first)


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(["furthest away", "farthest away", "most distant", "furthest most", "most far", "farthest out",
                        "very furthest", "most far away"]), st.sampled_from(["grab", "take", "get"]))
def test_the_most_far_said_before_the_noun_is_the_farthest(phrase, verb):
    assert _picked(f"{verb} the {phrase} red block") == "far"


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["next to farthest", "next to furthest away", "second to farthest", "next farthest",
                        "second farthest away"]), st.sampled_from(["block", "red block"]))
def test_the_one_after_the_most_is_the_second(phrase, noun):
    assert _picked(f"grab the {phrase} {noun}") == "middle"


def test_near_words_go_the_other_way_and_keep_whose_view():
    assert _picked("grab the next closest block") == "middle"
    assert _picked("grab the most close block") == "near"
    assert _picked("take the block furthest most from you") == "far"
    assert _picked("take the block nearest most to me") == "far"


def test_a_thing_next_to_the_farthest_is_still_a_relation():
    r = parse("grab the block next to the farthest block", "human")
    assert "related(next_to" in str(r.semantics) and "rank_2" not in str(r.semantics)
