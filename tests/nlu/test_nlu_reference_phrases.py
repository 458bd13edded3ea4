"""Noun phrases that say where a thing is relative to an agent or another thing (issue 27.3):
superlatives of distance and position, an agent's side, ordinals, groups of a plural, relative
clauses around a modifier; resolved on a scene of blocks with agents placed as placing takes
them. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState
from schemas.terms import Predicate

ROBOT = (0.2, 0.0, 0.0)  # placing's spot in front of the robot's base
PERSON = (1.0, 0.0, 0.25)  # a hand across the table; the person looks back along -x, their left at -y
# Four blocks in a square and a cup; the robot's left is +y.
SCENE = [("b_near_left", "block", "red", (0.4, 0.15, 0.025)), ("b_near_right", "block", "blue", (0.4, -0.2, 0.025)),
         ("b_far_left", "block", "green", (0.8, 0.25, 0.025)), ("b_far_right", "block", "red", (0.8, -0.3, 0.025)),
         ("cup", "cup", "blue", (0.6, 0.0, 0.045))]


def _state(objects=SCENE) -> ReferenceState:
    state = observe_objects(ReferenceState(), objects)
    return observe_agents(state, [("self", ROBOT), ("human", PERSON)])


def _picked(text: str, state: ReferenceState | None = None) -> list[str]:
    """The percepts the command's object resolves to, in order (every one of a group)."""
    state = state or _state()
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    state, res = resolve(state, r.semantics, "human")
    assert res.status == "resolved", f"{text!r}: {res.status} {res.reason}"
    percept = {e.ref_id: e.percept for e in state.entities}
    core = res.semantics.args[2]
    first = core.args[1] if isinstance(core, Predicate) else core
    variable = next((v for v, ref in res.bindings.items() if ref == str(first)), None)
    return [percept[i] for i in res.each.get(variable, (str(first),))]


@pytest.mark.parametrize("text, expected", [
    ("point at the block closest to you", "b_near_left"),
    ("point at the block nearest to me", "b_far_left"),
    ("point at the block farthest away from you", "b_far_right"),
    ("point at the block furthest from me", "b_near_right"),
    ("point at the leftmost block", "b_far_left"),
    ("point at the block on the far right", "b_far_right"),
    ("point at the block furthest to my left", "b_far_right"),  # the person's left is the robot's right
    ("point at the block to my right", "b_far_left"),
    ("point at the second block from the left", "b_near_left"),
    ("point at the third block from your right", "b_near_left"),
    ("point at the thing right in front of you", "cup"),
    ("point at the nearest block to me", "b_far_left"),
    ("point at the block to your left of the cup", "b_far_left"),
])
def test_a_position_said_relative_to_an_agent_or_thing_picks_that_one(text, expected):
    assert _picked(text) == [expected]


def test_a_superlative_picks_among_what_its_other_words_describe():
    assert _picked("point at the red block closest to you") == ["b_near_left"]
    assert _picked("point at the blue object furthest from me") == ["b_near_right"]


def test_a_modifier_of_the_thing_a_modifier_refers_to_is_resolved_first():
    # the red block farthest to the robot's right is b_far_right; the block to the robot's left of it in its row
    assert _picked("point at the block just to your left of the red block that is farthest to your right") == [
        "b_far_left"]


def test_an_agent_whose_place_is_unknown_leaves_the_phrase_ambiguous_not_wrong():
    state = observe_objects(ReferenceState(), SCENE)  # no places: a resolution without the agents
    r = parse("point at the block closest to you", "human")
    _, res = resolve(state, r.semantics, "human")
    assert res.status == "ambiguous"


@pytest.mark.parametrize("group", ["the pile of", "the row of", "the cluster of", "the group of", "a bunch of"])
def test_a_group_of_a_plural_is_every_one_of_them(group):
    assert sorted(_picked(f"point at {group} blocks")) == sorted(_picked("point at all the blocks"))
    assert sorted(_picked(f"point at {group} red blocks")) == ["b_far_right", "b_near_left"]


MODIFIERS = ["closest to you", "furthest from me", "on the far left", "to my right", "furthest to your right",
             "nearest to the cup", "in front of you", "next to the cup"]


@pytest.mark.parametrize("clause", ["that is", "which is"])
@pytest.mark.parametrize("modifier", MODIFIERS)
def test_a_relative_clause_around_a_modifier_resolves_to_the_same_thing(clause, modifier):
    assert _picked(f"point at the block {clause} {modifier}") == _picked(f"point at the block {modifier}")


positions = st.tuples(st.floats(0.3, 1.0), st.floats(-0.6, 0.6)).map(lambda xy: (round(xy[0], 2), round(xy[1], 2)))


@given(st.lists(positions, min_size=2, max_size=6, unique_by=lambda p: p[1]))
@settings(max_examples=60, deadline=None)
def test_superlatives_pick_the_extreme_of_their_measure_wherever_the_blocks_are(places):
    blocks = [(f"b{i}", "block", "red", (x, y, 0.025)) for i, (x, y) in enumerate(places)]
    state = _state(blocks)
    by_y = sorted(blocks, key=lambda b: b[3][1])
    assert _picked("point at the block furthest to your left", state) == [by_y[-1][0]]
    assert _picked("point at the block furthest to my left", state) == [by_y[0][0]]
    assert _picked("point at the second block from the right", state) == [by_y[1][0]]
    distance = {b[0]: round(((b[3][0] - ROBOT[0]) ** 2 + (b[3][1] - ROBOT[1]) ** 2) ** 0.5, 3) for b in blocks}
    nearest = min(distance.values())
    assume(sum(d == nearest for d in distance.values()) == 1)
    assert _picked("point at the block closest to you", state) == [min(distance, key=distance.get)]
    assert _picked("point at the block that is closest to you", state) == _picked("point at the block closest to you", state)
