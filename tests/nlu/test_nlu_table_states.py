"""The table as a state in goals and conditions (engine/language/table_destination.py `as_state`,
engine/goals/conditions.py `on_the_table`): "the goal is that the cup is on the table", "if the knife
is on the table, then ...", as Rosie's instructors teach. A thing is on the table when no one holds it
and it rests on no other thing; a goal of it is reached as putting it on the table is, decided from
where the thing is when the step runs. The parser's "is there" never reaches a reply ("is a seen")."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.goals import conditions, placing
from tests.nlu.corpus import Table
from tests.nlu.test_nlu_table_destination import _said_after

LESSON = ("I will teach you how to tidy the cup.",)
GOALS = ("The goal is that the cup is on the table.", "The only goal is that the cup is on the table.",
         "The goal is that the cup is on the tabletop.", "So the goal is that the cup is back on the table.",
         "The aim is that the cup ends up on the table.")


def _no_parser_word(table: Table, mark: int) -> None:
    assert not any(" a seen" in s or "not a seen" in s for s in table.said(mark)), table.said(mark)


@settings(max_examples=12, deadline=None)
@given(st.sampled_from(GOALS))
def test_a_goal_of_the_table_lets_go_of_what_is_held(goal):
    table, mark = _said_after(("Grab the cup.",), goal)
    assert table.requested(mark) == [("releaseObject", ("cup",))], table.said(mark)
    _no_parser_word(table, mark)


@settings(max_examples=8, deadline=None)
@given(st.sampled_from(GOALS))
def test_a_goal_of_the_table_that_holds_is_said_to_hold(goal):
    table, mark = _said_after((), goal)
    assert table.requested(mark) == []
    assert table.said(mark) == ["The cup is already on the table."]


def test_a_goal_of_the_table_puts_a_thing_beside_what_it_rests_on():
    table, mark = _said_after(("Put the cup on the plate.",), "The goal is that the cup is on the table.")
    (name, args), = table.requested(mark)
    assert name == "placeObject" and args[0] == "cup" and args[1] != "plate", table.requested(mark)
    assert table.line("If the cup is on the table, then grab it.")
    assert table.requested(mark)[-1] == ("graspObject", ("cup",))


def test_a_condition_of_the_table_is_checked():
    table, mark = _said_after(("Put the cup on the plate.",), "If the cup is on the table, then grab it.")
    assert table.requested(mark) == []
    assert table.said(mark) == ["The cup is not on the table, so I did not grab it."]
    table, mark = _said_after((), "If the knife is on the table, then grab it.")
    assert table.requested(mark) == [("graspObject", ("knife",))]
    table, mark = _said_after(("Put the cup on the plate.",), "If the cup is not on the table, then grab it.")
    assert table.requested(mark) == [("graspObject", ("cup",))]


def test_a_taught_goal_of_the_table_is_reached_from_where_the_thing_is_when_it_runs():
    table = Table.after(*LESSON)
    mark = len(table.journal.entries)
    assert table.line("The only goal is that the cup is on the table.")
    assert table.said(mark) == ["Ok, the object is already on the table; each time I tidy, I will see to it that "
                                "the object is on the table."]
    for line in ("Grab the cup.", "That is all.", "Put the cup on the plate."):
        assert table.line(line)
    mark = len(table.journal.entries)
    assert table.line("Tidy the cup.")  # on the plate: put beside it, then the grasp
    (first, first_args), second = table.requested(mark)
    assert first == "placeObject" and first_args[0] == "cup" and first_args[1] != "plate"
    assert second == ("graspObject", ("cup",))
    mark = len(table.journal.entries)
    assert table.line("Tidy the cup.")  # held now: let go of, then grasped again
    assert table.requested(mark) == [("releaseObject", ("cup",)), ("graspObject", ("cup",))]


def test_a_clause_that_says_only_that_a_thing_is_there_is_no_kind():
    table, mark = _said_after(LESSON, "If the cup is here, then grab it.")
    assert table.requested(mark) == []
    _no_parser_word(table, mark)


_coordinates = st.floats(-0.3, 0.3, allow_nan=False)


@settings(max_examples=60, deadline=None)
@given(_coordinates, _coordinates, st.floats(0.0, 0.2), _coordinates, _coordinates, st.booleans())
def test_a_thing_on_another_or_held_is_never_on_the_table(x, y, z, rx, ry, held):
    bodies = {"a": placing.Body((x, y, 0.03 + z), (0.05, 0.05, 0.05)),
              "b": placing.Body((rx, ry, 0.03), (0.2, 0.2, 0.02))}
    on_the_table = conditions.on_the_table("a", bodies, frozenset({"a"} if held else ()))
    assert not (on_the_table and (held or placing.holds("a", placing.ON, "b", bodies, "")))
    assert on_the_table or held or placing.holds("a", placing.ON, "b", bodies, "")


def test_a_later_command_to_the_table_proposes_it_in_words():
    table, mark = _said_after((), "After five minutes, move the cup onto the table.")
    assert table.said(mark) == ["I cannot do that after five minutes: I keep no clock to act by. "
                                "Shall I put the cup on the table now?"]


@pytest.mark.parametrize("said", ["Where is the table?", "Describe the table.", "Find the table.", "Point at the table.",
                                  "where's the tabletop"])
def test_the_table_asked_after_is_said_where_it_is(said):
    """It is what the things stand on: never 'I do not see a table', never silence ('where is the
    table?' raised inside the decider: table_parts had nothing left of the question but the table)."""
    table, mark = _said_after((), said)
    assert table.said(mark) == ["The table is the one I work at, right in front of me: the things I see stand on it."]
    assert table.requested(mark) == []


def test_looking_at_the_table_looks_down():
    table, mark = _said_after((), "Look at the table.")
    assert table.requested(mark) == [("look", ("down",))]
