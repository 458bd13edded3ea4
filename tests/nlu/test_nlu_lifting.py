"""'Lift it up' said of a thing the hand will not hold is picking it up; of the thing it holds, a
move up (engine/language/lifting.py; docs/language/aalborg.md). Phrasings written for this test."""

from __future__ import annotations

import pytest

from tests.nlu.corpus import Table

PICK_UP = ("I will teach you how to pick up the knife.", "Find the knife.", "Grasp it.", "Move it up.",
           "That is how you pick up the knife.", "Release the knife.")


def _done(table: Table, mark: int) -> list[tuple[str, str]]:
    return [(name, args[0]) for name, args in table.requested(mark) if name != "findObject"]


@pytest.mark.parametrize("text, thing", [
    ("locate the plate and lift it up", "plate"),
    ("lift the blue block up", "blue_block"),
    ("please raise the cup up", "cup"),
])
def test_lifting_a_thing_not_in_hand_picks_it_up(text, thing):
    table = Table.after(*PICK_UP)
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _done(table, mark) == [("graspObject", thing), ("moveObject", thing)]
    assert table.replays()


@pytest.mark.parametrize("text", ["lift it up", "grab the cup and then lift it up"])
def test_lifting_what_the_hand_holds_or_will_hold_moves_it_up(text):
    table = Table.after("Grab the cup.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _done(table, mark)[-1] == ("moveObject", "cup")
    assert ("graspObject", "cup") not in _done(table, mark)[-1:]


def test_a_move_up_said_without_lifting_is_left_as_it_was():
    table = Table()
    mark = len(table.journal.entries)
    table.line("move the plate up")
    assert ("graspObject", "plate") not in _done(table, mark)


@pytest.mark.parametrize("text", ["grab the plate and lift it", "take the plate then raise it"])
def test_lifting_a_thing_just_taken_raises_it_without_grasping_it_again(text):
    table = Table.after(*PICK_UP)
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _done(table, mark) == [("graspObject", "plate"), ("moveObject", "plate")]
