"""Complaints about what the robot just did, as the users of a tabletop arm typed them
(engine/language/complaints.py, engine/language/undoing.py, engine/language/contrasts.py;
docs/language/aalborg.md): a judgement of the thing taken means the other one of its kind, a
judgement of the robot alone ("you screwed up", "not what i meant") makes it ask what to do instead, a command after either is the correction, and "undo" after a grasp puts the
thing down again. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import complaints
from tests.nlu.corpus import Table

SWAPPED = [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]


def _requested(table: Table, mark: int) -> list[tuple[str, tuple[str, ...]]]:
    return [(name, args[:1]) for name, args in table.requested(mark)]


@pytest.mark.parametrize("text", [
    "nah that's not the one",
    "that isn't the right one",
    "not this one",
    "wrong thing you dummy",
    "no no, that was incorrect",
    "incorrect one, try once more",
])
def test_the_thing_judged_wrong_is_swapped_for_the_other_of_its_kind(text):
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _requested(table, mark) == SWAPPED
    assert table.said(mark)[0] == "I will put the red block down first."
    assert table.replays()


@pytest.mark.parametrize("text, grasped", [
    ("that's not it, take the knife", "knife"),
    ("no that is not correct grab the plate", "plate"),
    ("you messed up, i want you to take the cup", "cup"),
])
def test_a_command_after_the_complaint_is_the_correction(text, grasped):
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _requested(table, mark) == [("releaseObject", ("red_block",)), ("graspObject", (grasped,))]


@pytest.mark.parametrize("text", ["no", "you screwed it up", "you were wrong", "bad robot", "that is not what i had in mind",
                                  "it not what i need"])
def test_the_robot_judged_alone_asks_what_to_do_instead_and_keeps_what_it_holds(text):
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert table.said(mark) == ["Sorry. What should I do instead?"]
    assert table.requested(mark) == []
    mark = len(table.journal.entries)
    assert table.line("the blue one")
    assert _requested(table, mark) == SWAPPED


@pytest.mark.parametrize("text", ["that's not what i meant", "no that is not it", "wrong, try again"])
def test_a_complaint_with_nothing_done_before_corrects_nothing_and_asks_what_to_do(text):
    table = Table()
    mark = len(table.journal.entries)
    assert table.line(text)
    assert table.requested(mark) == []
    assert table.said(mark) == ["Sorry. What should I do?"]


def test_a_complaint_while_teaching_takes_back_the_step_as_before():
    table = Table.after("I will teach you how to stow the cup.", "Grab the cup.")
    mark = len(table.journal.entries)
    table.line("no that is wrong")
    assert table.requested(mark) == []
    assert any("undo" in s or "not" in s.lower() for s in table.said(mark))


@pytest.mark.parametrize("text", ["undo", "undo that please", "revert it"])
def test_undo_after_a_grasp_puts_the_thing_down_again(text):
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _requested(table, mark) == [("releaseObject", ("red_block",))]
    assert table.said(mark)[0] == "I will put the red block down again."
    assert table.replays()


def test_undo_of_a_deed_that_took_nothing_undoes_nothing():
    table = Table.after("Grab the red block.", "Point at the cup.")
    mark = len(table.journal.entries)
    table.line("undo")
    assert table.requested(mark) == []


WORDS = st.lists(st.sampled_from(["no", "not", "that", "is", "it", "the", "one", "wrong", "you", "fucking", "robot",
                                  "what", "i", "meant", "try", "again", ",", "right", "grab", "cup", "a", "stupid"]),
                 max_size=9)


@settings(max_examples=300, deadline=None)
@given(WORDS)
def test_reading_any_words_gives_a_complaint_or_none_and_never_raises(words):
    complaint = complaints.read(words)
    assert complaint is None or complaint.judged in ("thing", "robot")
    if complaint is not None and complaint.rest:
        assert list(complaint.rest) == words[len(words) - len(complaint.rest):]


@settings(max_examples=200, deadline=None)
@given(WORDS)
def test_words_with_no_judgement_or_insult_are_no_complaint(words):
    if not {"no", "not", "wrong", "bad", "fucking", "stupid"} & set(words):
        assert complaints.read(words) is None


@pytest.mark.parametrize("text", ["blue", "the blue one", "Blue block."])
def test_a_colour_said_alone_against_the_last_commands_colour_is_the_thing_meant_instead(text):
    table = Table.after("Grab the red block.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _requested(table, mark) == SWAPPED


@pytest.mark.parametrize("before, text", [("Grab the red block.", "the knife"), ("Grab the red block.", "red"),
                                          ("Grab the cup.", "white")])
def test_a_thing_of_another_kind_or_the_same_colour_said_alone_is_asked_about(before, text):
    table = Table.after(before)
    mark = len(table.journal.entries)
    assert table.line(text)
    assert table.requested(mark) == []
    assert table.said(mark)[-1].startswith("What should I do with")


@pytest.mark.parametrize("text", ["stupid", "you moron", "dumb robot"])
def test_an_insult_alone_with_nothing_done_asks_what_to_do_and_a_no_alone_answers_nothing(text):
    table = Table()
    mark = len(table.journal.entries)
    assert table.line(text)
    assert table.said(mark) == ["Sorry. What should I do?"]
    mark = len(table.journal.entries)
    table.line("no")
    assert table.said(mark) != ["Sorry. What should I do?"]
