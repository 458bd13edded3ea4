"""Corrections and coordinated commands that meet a question (issue 17, points 3 and 6), on the
handover tabletop in lockstep; each journal replayed by `replay --check`."""

from __future__ import annotations

from engine import app
from engine.settings import Settings
from replay.check import check
from schemas import events
from schemas.terms import pred
from tests.nlu.corpus import Table




def _replays(table: Table) -> bool:
    return check(table.journal.entries, app.settings_metadata(Settings())).divergence is None


def test_a_correction_that_names_another_kind_of_thing_re_targets_to_it():
    table = Table.after("Grasp the plate.")
    mark = len(table.journal.entries)
    table.line("No, I meant the knife.")  # not "a plate knife"
    assert table.requested(mark) == [("releaseObject", ("plate",)), ("graspObject", ("knife",))]  # one hand
    assert _replays(table)


def test_the_commands_after_a_question_are_done_once_it_is_answered():
    table = Table.after("Grab the block, move it up and then release it.")
    assert table.requested() == []
    table.line("The blue one.")
    assert table.requested() == [("graspObject", ("blue_block",)), ("moveObject", ("blue_block", "up")),
                                 ("releaseObject", ("blue_block",))]
    assert _replays(table)


def test_the_commands_after_a_missing_direction_wait_for_the_answer_too():
    table = Table.after("Grasp the knife, move it and then release it.")
    assert table.requested() == [("graspObject", ("knife",))]
    table.line("Up.")
    assert table.requested()[1:] == [("moveObject", ("knife", "up")), ("releaseObject", ("knife",))]
    assert _replays(table)


def test_a_definite_plural_is_each_one_said_before_it_is_done():
    table = Table.after("Point at the blocks.")
    said = [e.record.text for e in table.journal.entries if isinstance(e.record, events.Said)]
    assert said[0] == "I will point to the blue block, then point to the red block."
    assert table.requested() == [("pointTo", ("blue_block",)), ("pointTo", ("red_block",))]
    assert _replays(table)


def test_the_other_one_is_of_the_kind_in_focus_but_not_the_thing_in_focus():
    table = Table.after("Grab the block.", "The blue one.")
    mark = len(table.journal.entries)
    table.line("No, I meant the other one.")
    assert table.requested(mark) == [("releaseObject", ("blue_block",)), ("graspObject", ("red_block",))]
    table.line("Point at the cup.")
    mark = len(table.journal.entries)
    table.line("Point at the other cup.")  # there is one cup: said so, in words
    said = [e.record.text for e in table.journal.entries[mark:] if isinstance(e.record, events.Said)]
    assert said == ["I cannot do that: I see no other cup."] and not table.requested(mark)
    assert _replays(table)


def test_the_other_one_after_a_described_block_is_the_other_block():
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    table.line("No, I meant the other one.")
    assert table.requested(mark) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]


def test_a_correction_of_a_grasp_puts_back_what_the_robot_took_by_mistake_first():
    table = Table.after("Grab the block.", "The red one.")
    mark = len(table.journal.entries)
    table.line("No, I meant the blue one.")
    assert table.requested(mark) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]
    assert table.said(mark) == ["I will put the red block down first.", "Ok."]  # the choice said, as for any grasp
    holding = [str(f) for f in table.engine.state["world"].facts if str(f).startswith("holding(self,")]
    assert holding == ["holding(self,blue_block)"]
    assert table.replays()


def test_while_teaching_the_put_back_is_not_learned_as_a_step():
    table = Table.after("I will teach you how to tidy up.", "Grab the red block.", "No, I meant the blue one.",
                        "That is how you tidy up.")
    steps = table.engine.state["goals"].scripts["tidy"].body
    assert [(s.name, s.values()[1:]) for s in steps] == [("graspObject", ("the_blue_block",))]
    assert table.replays()


def test_a_correction_that_matches_nothing_puts_nothing_back():
    table = Table.after("Grab the knife.")
    mark = len(table.journal.entries)
    table.line("No, I meant the green one.")
    assert table.requested(mark) == []
    assert pred("holding", "self", "knife") in table.engine.state["world"].facts
