"""The table as where a thing goes (engine/language/table_destination.py): what is held is let go
of, a thing on another is put beside it, a thing on the table already is said so; the table is
never "a table I could not find" and never a reason to ask where, but while a task is taught and
the thing is there already."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from tests.nlu.corpus import Table

VERBS = ("Put", "Place", "Set", "Lay", "Move")
PLACES = ("on the table", "onto the table", "back on the table", "down on the table", "on the tabletop",
          "back onto the table")
NEVER = ("could not find a table", "Where should I put", "did not understand")


def _said_after(before: tuple[str, ...], text: str) -> tuple[Table, int]:
    table = Table.after(*before)
    mark = len(table.journal.entries)
    table.say(text)
    assert table.settle()
    return table, mark


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(("it", "the cup")), st.sampled_from(PLACES))
def test_what_the_robot_holds_put_on_the_table_is_let_go_of(verb, thing, place):
    table, mark = _said_after(("Grab the cup.",), f"{verb} {thing} {place}.")
    assert table.requested(mark) == [("releaseObject", ("cup",))], (verb, thing, place, table.said(mark))
    assert not any(n in s for s in table.said(mark) for n in NEVER), table.said(mark)


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(("the knife", "the red block", "the spoon", "the plate")),
       st.sampled_from(PLACES))
def test_a_thing_on_the_table_already_is_said_so_and_nothing_moves(verb, thing, place):
    table, mark = _said_after((), f"{verb} {thing} {place}.")
    assert table.requested(mark) == [], (verb, thing, place)
    assert any("already on the table" in s for s in table.said(mark)), table.said(mark)


def test_the_commands_after_a_thing_already_there_go_on():
    table, mark = _said_after((), "Put the knife on the table, then grab the cup.")
    assert table.requested(mark) == [("graspObject", ("cup",))]
    assert table.said(mark)[0] == "The knife is already on the table."


def test_a_thing_on_another_thing_is_put_beside_it_on_the_table():
    table, mark = _said_after(("Put the cup on the plate.",), "Move the cup onto the table.")
    [(primitive, (obj, where))] = table.requested(mark)
    assert (primitive, obj) == ("placeObject", "cup") and where.startswith("xyz_"), table.requested(mark)
    mark = len(table.journal.entries)
    table.say("Is the cup on the plate?")
    assert table.settle()
    assert table.said(mark)[0].startswith("No"), table.said(mark)


def test_a_relation_said_of_the_thing_is_where_it_goes_and_the_table_its_landmarks_place():
    table, mark = _said_after((), "Put the knife next to the cup on the table.")
    [(primitive, (obj, _))] = table.requested(mark)
    assert (primitive, obj) == ("placeObject", "knife")
    assert not any("already" in s for s in table.said(mark))


def test_a_thing_in_the_persons_hand_is_not_taken_from_it():
    table, mark = _said_after(("@human graspObject cup",), "Put the cup on the table.")
    assert table.requested(mark) == []
    assert table.said(mark) == ["You are holding the cup; I can put it on the table once I have it."]


def test_the_table_as_a_landmark_of_a_question_or_a_description_is_as_before():
    table, mark = _said_after((), "Grab the cup on the table.")
    assert table.requested(mark) == [("graspObject", ("cup",))]
    table, mark = _said_after((), "Is the knife on the table?")
    assert table.said(mark)[0].startswith("Yes"), table.said(mark)


def test_a_session_that_put_things_on_the_table_replays():
    table = Table.after("Put the cup on the plate.", "Move the cup onto the table.", "Grab the knife.",
                        "Put it back on the table.", "Put the red block on the table.")
    assert table.replays()


@settings(max_examples=10, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(("it", "the cup")), st.sampled_from(PLACES))
def test_while_a_task_is_taught_a_thing_on_the_table_already_is_no_step_dropped(verb, thing, place):
    """Rosie's scripts teach 'put the mug on the counter' as a step; the thing being there now
    does not make the step nothing: it is said, and where it goes asked (the answer is the step)."""
    table, mark = _said_after(("I will teach you how to tidy the cup.",), f"{verb} {thing} {place}.")
    said = table.said(mark)
    assert said == ["The cup is already on the table. Where should I put the cup?"], (verb, thing, place, said)
    mark = len(table.journal.entries)
    table.say("On the plate.")
    assert table.settle()
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))], table.said(mark)
