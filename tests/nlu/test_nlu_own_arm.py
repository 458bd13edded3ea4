"""The robot's own arm moved, and two verbs said with one object, as the users of a tabletop arm typed
them (engine/nlu/own_arm.py, engine/nlu/shared_object.py; docs/language/aalborg.md). Phrasings written
for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import own_arm, shared_object
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table, reply_class

LEX = load()


@pytest.mark.parametrize("text, grasped", [
    ("move your hand over to the plate and grab it", "plate"),
    ("reach out for the knife then take it", "knife"),
    ("put your left gripper near the red block and grip it", "red_block"),
    ("move your arm in order to grasp the cup", "cup"),
])
def test_the_arm_moved_to_a_thing_before_an_action_on_it_is_that_action(text, grasped):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    assert table.requested(mark) == [("graspObject", (grasped,))]
    assert table.replays()


@pytest.mark.parametrize("text, thing", [("move your hand towards the plate", "plate"),
                                         ("bring your right arm above the blue block", "blue_block")])
def test_the_arm_moved_to_a_thing_alone_points_at_it(text, thing):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    assert table.requested(mark) == [("pointTo", (thing,))]


def test_an_arm_move_with_no_thing_is_set_aside_and_said():
    table = Table()
    mark = len(table.journal.entries)
    table.line("raise your hand and then grab the cup")
    assert table.requested(mark) == [("graspObject", ("cup",))]
    assert any("leaving out 'raise your hand'" in s for s in table.said(mark))


def test_an_arm_moved_up_after_a_grasp_moves_what_is_held():
    assert own_arm.rewritten("grab the cup and move your hands to upwards") == ("grab the cup and move it up", ())


@given(st.text(alphabet="abcdefgijklmnopqstuvwxyz ", max_size=40))
def test_an_utterance_with_no_arm_is_read_as_said(text):
    if not any(w in own_arm.BODY for w in text.split()) and "reach" not in text:
        assert own_arm.rewritten(text) == (text, ())


VERBS = ["grab", "lift", "find", "point at", "release", "take"]


@given(st.sampled_from(VERBS), st.sampled_from(VERBS), st.sampled_from(["the cup", "the red block", "that plate"]))
def test_two_verbs_said_with_one_object_each_act_on_it(first, second, thing):
    said = f"{first} and {second} {thing}".split()
    assert shared_object.rewritten(said, LEX) == f"{first} {thing} and {second} it".split()


@pytest.mark.parametrize("text", ["grab the cup and lift it", "grab the cup and the knife", "look up and point at the cup", "look and point at the cup",
                                  "turn and grab the cup",
                                  "red and blue blocks"])
def test_other_coordinations_are_left_as_said(text):
    assert shared_object.rewritten(text.split(), LEX) is None


@pytest.mark.parametrize("text, grasped", [
    ("go over to the plate and grab it", "plate"),
    ("move towards the blue block and then take it", "blue_block"),
    ("head to the knife and grip it", "knife"),
])
def test_going_to_a_thing_before_an_action_on_it_is_that_action(text, grasped):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    assert table.requested(mark) == [("graspObject", (grasped,))]


@pytest.mark.parametrize("text", ["go to the cup", "go to the kitchen and grab it", "go to the plate and grab the knife"])
def test_going_alone_or_to_a_room_or_before_another_things_action_stays_a_move_of_its_own(text):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    assert table.requested(mark) == []
    assert reply_class(table.said(mark)[0]) == "refused"
