"""Between the members of one group (engine/nlu/between_groups.py): "the block between two red
blocks", "the one right between the red blocks", "between 2 blue blocks and close to you", as
crowd-workers describe one block among many; resolved on a row of blocks. Phrasings written for
this test."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.0, 0.0, 0.25)
# A row across the table, the robot's left +y: red, blue, red, blue, with a green block far behind.
SCENE = [("red_1", "block", "red", (0.5, 0.30, 0.025)), ("blue_1", "block", "blue", (0.5, 0.10, 0.025)),
         ("red_2", "block", "red", (0.5, -0.10, 0.025)), ("blue_2", "block", "blue", (0.5, -0.30, 0.025)),
         ("green_1", "block", "green", (0.9, 0.0, 0.025))]


def _state() -> ReferenceState:
    return observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)])


def _picked(text: str) -> tuple[str, str]:
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    state, res = resolve(_state(), r.semantics, "human")
    assert res.status == "resolved", f"{text!r}: {res.status} {res.reason} {res.question}"
    core = res.semantics.args[2]
    first = str(core.args[1])
    return next(e.percept for e in state.entities if e.ref_id == first), res.reason


def test_one_phrase_naming_several_things_is_both_ends_at_once():
    for text in ("grab the blue block between the red blocks", "grab the blue block that is between two red blocks",
                 "take the blue block that is right between the red ones", "get the blue block in between 2 red blocks"):
        assert _picked(text) == ("blue_1", ""), text


def test_a_bare_number_is_never_a_thing_of_its_own():
    r = parse("grab the blue block between two red blocks", "human")
    said = str(r.semantics)
    assert "around(between" in said and "count_2" in said and "related(between" not in said


def test_two_phrases_stay_the_two_ends():
    r = parse("grab the cup between the red block and the plate", "human")
    assert str(r.semantics).count("related(between") == 2 and len(r.parts) <= 1


def test_an_and_after_the_group_joins_a_second_modifier_not_a_second_command():
    for text in ("grab the blue block that is between two red blocks and close to you",
                 "grab the blue block which is between the red blocks and nearest to the green block"):
        r = parse(text, "human")
        assert r.ok and len(r.parts) <= 1, text
        assert _picked(text)[0] == "blue_1", text


def test_a_group_that_has_nothing_between_two_of_it_leaves_the_kind_and_says_so():
    thing, note = _picked("grab the green block between the red blocks")
    assert thing == "green_1" and "between the red blocks" in note


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["two", "2", "the two", "both the"]), st.sampled_from(["between", "in between", "right between"]),
       st.sampled_from(["grab", "take", "get"]))
def test_any_count_and_wording_of_the_group_picks_the_block_between(count, between, verb):
    text = f"{verb} the blue block {between} {count} red blocks"
    assert _picked(text)[0] == "blue_1", text
