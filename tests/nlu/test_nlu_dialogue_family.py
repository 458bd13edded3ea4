"""The conversation around a command, from the grammar of each construction (docs/language/dialogue.md):
a no and a stop made of any of their parts, a correction of the last action, the next thing of a
series, the person's hand-over held out, a lesson's end, and "Do you mean the cup?" for a thing
the robot lacks that is close to one in sight, which "yes" carries out and "no" drops."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import meant_thing, yes_no
from tests.nlu.corpus import Table
from tests.nlu.test_nlu_lessons import HAND_OVER

KINDS = ("block", "cup", "knife", "plate", "spoon")


def _said(table: Table, line: str) -> list[str]:
    mark = len(table.journal.entries)
    table.line(line)
    return table.said(mark)


def _requested(table: Table, line: str) -> list[tuple[str, tuple[str, ...]]]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.requested(mark)


_NO = sorted(yes_no.NO_WORDS)
_DECLINING = sorted(yes_no.DECLINING)
_AFTER = sorted(yes_no.AFTER_A_NO)


@given(st.lists(st.sampled_from(_NO), min_size=1, max_size=2), st.lists(st.sampled_from(_AFTER + _DECLINING), max_size=2),
       st.sampled_from(["", "oh", "well", "um"]), st.sampled_from(["", "thanks", "please"]))
def test_a_no_with_any_of_the_parts_people_add_to_it_declines(no, added, opener, closer):
    words = [opener] + [w for part in no for w in (*part, ",")] + [w for part in added for w in (*part, ",")] + [closer]
    assert yes_no.declines([w for w in words if w])


@given(st.lists(st.sampled_from(_AFTER), min_size=1, max_size=2))
def test_what_declines_only_beside_a_no_does_not_decline_alone(added):
    words = [w for part in added for w in part]
    assert yes_no.declines(words) == all(tuple(p) in yes_no.DECLINING for p in
                                                   yes_no.parts_of(tuple(words), yes_no.NO_PARTS))


@given(st.sampled_from(_NO), st.sampled_from(["grab the cup", "point at the knife", "the red block", "look left"]))
def test_a_no_before_a_command_or_a_thing_is_no_decline(no, rest):
    assert not yes_no.declines([*no, ",", *rest.split()])


@settings(max_examples=30, deadline=None)
@given(st.lists(st.sampled_from(sorted(yes_no.AROUND_A_STOP)), max_size=2),
       st.sampled_from(sorted(yes_no.STOP_WORDS)))
def test_a_stop_among_the_words_people_put_round_it_stops_what_runs(around, stop):
    text = ", ".join(" ".join(p) for p in [*around, stop]) + "."
    table = Table.after("!Grab the plate.")
    said = _said(table, text)
    assert any(s.startswith(("Ok, I stopped", "Ok, I am not doing")) for s in said), (text, said)


def test_a_no_alone_stops_only_while_the_robot_does_what_the_speaker_asked():
    assert _said(Table.after("!Grab the plate."), "No!") == ["Ok, I stopped grasping the plate."]
    assert _said(Table(), "No!") == ["I did not ask anything."]


@pytest.mark.parametrize("line", ["No, I said grab it.", "Not point, grab.", "Grab it, not point at it.",
                                  "Instead of pointing at it, grab it.", "You should have grabbed it.",
                                  "Wrong action, grab it.", "Rather grab it."])
def test_a_correction_of_the_last_action_keeps_its_thing(line):
    table = Table.after("Point at the red block.")
    assert _requested(table, line) == [("graspObject", ("red_block",))]
    assert table.replays()


def test_that_is_not_the_thing_is_no_correction_of_the_action():
    table = Table.after("Grab the blue block.")
    assert _requested(table, "That is not the spoon.") == []


@pytest.mark.parametrize("line", ["The cup now.", "Next, the cup.", "And now the cup.", "Then the cup."])
def test_the_next_thing_of_a_series_is_the_last_command_on_it(line):
    table = Table.after("Point at the knife.")
    assert _requested(table, line) == [("pointTo", ("cup",))]


def test_the_next_thing_while_teaching_is_a_step_and_takes_nothing_back():
    table = Table.after("I will teach you how to tour.", "Point at the knife.")
    table.line("Now the cup.")
    table.line("That's all.")
    body = table.engine.state["goals"].scripts["tour"].body
    assert [(s.name, s.values()[1:]) for s in body] == [("pointTo", ("the_silver_knife",)), ("pointTo", ("the_blue_cup",))]


@pytest.mark.parametrize("line", ["Here you go.", "You can have it.", "Here's the cup.", "Take the cup, here."])
def test_what_people_say_as_they_hold_a_thing_out_is_their_hand_over(line):
    table = Table.after(*HAND_OVER, "@human graspObject cup")
    assert _said(table, line)[-1] == "Ok." and table.replays()


def test_here_you_go_with_nothing_held_out_is_no_hand_over():
    assert _said(Table.after(*HAND_OVER), "Here you go.")[-1] != "Ok."


@pytest.mark.parametrize("line", ["Can I hand you the cup?", "May I give you the cup?",
                                  "I am about to hand the cup over to you.", "My turn: I will pass you the cup."])
def test_an_offer_or_a_hand_over_about_to_be_done_is_announced(line):
    assert _said(Table.after(*HAND_OVER), line) == ["Ok."]


@pytest.mark.parametrize("noun, kind", [("mug", "cup"), ("tumbler", "cup"), ("goblet", "cup"), ("ladle", "spoon"),
                                        ("cupp", "cup")])
def test_a_noun_close_to_one_kind_in_sight_names_it(noun, kind):
    assert meant_thing.closest_kind(noun, KINDS) == kind


@pytest.mark.parametrize("noun", ["pen", "table", "box", "lid", "wrench", "qwzx"])
def test_a_noun_close_to_no_kind_or_to_several_names_none(noun):
    assert meant_thing.closest_kind(noun, KINDS) is None


def test_a_thing_it_lacks_close_to_one_in_sight_is_asked_about_and_yes_does_it():
    table = Table()
    assert _said(table, "Grab the blue mug.") == ["I do not see a blue mug. Do you mean the cup?"]
    assert table.engine.state["language"].refs.pending is not None
    assert _requested(table, "Yes.") == [("graspObject", ("cup",))]
    assert table.engine.state["language"].refs.pending is None
    assert table.replays()


@pytest.mark.parametrize("answer, requested", [("No.", []), ("Nah, never mind.", []),
                                               ("No, the plate.", [("graspObject", ("plate",))]),
                                               ("Yes, the cup.", [("graspObject", ("cup",))]),
                                               ("Point at the knife.", [("pointTo", ("knife",))])])
def test_no_drops_the_thing_asked_about_and_a_thing_said_instead_is_taken(answer, requested):
    table = Table.after("Grab the mug.")
    assert _requested(table, answer) == requested
    assert table.engine.state["language"].refs.pending is None


def test_a_thing_it_would_mean_that_is_not_single_is_not_asked_about():
    # two blocks: "brick" is close to a block, but to which?
    said = _said(Table(), "Grab the brick.")  # "I cannot grasp the brick: I do not know what a brick is."
    assert len(said) == 1 and "brick" in said[0] and "Do you mean" not in said[0]


@pytest.mark.parametrize("answer, requested", [("No, forget it.", []), ("Yeah, sure.", [("graspObject", ("cup",))]),
                                               ("No, the knife.", [("graspObject", ("knife",))])])
def test_a_grasp_offered_is_a_proposal_a_no_drops(answer, requested):
    table = Table.after("Bring me the cup.")  # "... Shall I grasp the cup?"
    assert _requested(table, answer) == requested
    assert table.engine.state["language"].refs.pending is None


@pytest.mark.parametrize("correction, placed", [("No, the blue one.", "blue_block"), ("Not that block, the other one.",
                                                                                     "blue_block"),
                                                ("I said the knife.", "knife")])
def test_a_correction_of_a_placement_re_describes_the_thing_put_unless_it_names_the_place(correction, placed):
    table = Table.after("Put the red block on the plate.")
    requested = _requested(table, correction)
    assert requested and requested[-1][0] == "placeObject" and requested[-1][1][0] == placed
