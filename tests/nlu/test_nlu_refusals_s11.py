"""Refusals turned into doing or asking, as a person expects (docs/language/dialogue.md, section 12).
The phrasings are written for this test, before the code, in words not used elsewhere."""

from __future__ import annotations

import pytest

from tests.nlu.corpus import Table, reply_class


def _done(table: Table, mark: int) -> list[tuple[str, ...]]:
    return [(name, *args) for name, args in table.requested(mark) if name != "findObject"]


# --- a full hand: "it" is what the hand will hold when its command starts --------------------
@pytest.mark.parametrize("text, thing, then", [
    ("Grab the knife and put it on the plate.", "knife", "placeObject"),
    ("Take the red block, then set it on the plate.", "red_block", "placeObject"),
    ("Get the blue block and move it up.", "blue_block", "moveObject"),
    ("Seize the knife and let go of it.", "knife", "releaseObject"),
    ("Hold the red block and then place it next to the plate.", "red_block", "placeObject"),
])
def test_with_a_full_hand_the_held_thing_is_put_down_then_it_is_the_new_one(text, thing, then):
    table = Table.after("Grab the cup.")
    mark = len(table.journal.entries)
    assert table.line(text)
    done = _done(table, mark)
    assert done[:2] == [("releaseObject", "cup"), ("graspObject", thing)]
    assert done[2][:2] == (then, thing)
    said = table.said(mark)
    assert said[0] == "I will put the cup down first."
    assert not any(reply_class(r) in ("refused", "failed") for r in said)
    assert table.replays()


# --- a part of a thing is on this table, never a place the robot is not in ------------------
@pytest.mark.parametrize("text, part", [
    ("Grab the red block surrounded on two sides by blue blocks.", "sides"),
    ("Take the blue block hemmed in on both sides by the plate and the cup.", "sides"),
    ("Grasp the knife lying flush against the plate's edge.", "edge"),
    ("Grab the red block nudged into the far corner.", "corner"),
    ("Point to the cup perched at the very center.", "center"),
])
def test_a_part_of_a_thing_is_never_refused_as_a_place_elsewhere(text, part):
    table = Table()
    mark = len(table.journal.entries)
    assert table.line(text)
    assert not any(f"there is no {part} here" in r or "I am an arm at this table" in r for r in table.said(mark))


@pytest.mark.parametrize("word, part", [("side", True), ("edge", True), ("corner", True), ("middle", True),
                                        ("tip", True), ("kitchen", False), ("hallway", False), ("park", False),
                                        ("garage", False), ("doorway", False)])
def test_which_locations_are_parts_of_a_thing(word, part):
    from engine.language import places

    assert places.thing_part(word) is part


def test_a_place_elsewhere_is_still_refused_in_one_sentence_that_keeps_what_it_holds():
    table = Table.after("Grab the cup.")
    mark = len(table.journal.entries)
    assert table.line("Grab the knife in the bathroom.")
    said = table.said(mark)
    assert len(said) == 1 and reply_class(said[0]) == "refused" and "bathroom" in said[0]
    assert _done(table, mark) == []  # nothing put down, nothing taken
    assert table.line("Put it on the plate.")  # the cup is still in hand, and "it"
    assert _done(table, mark) == [("placeObject", "cup", "plate")]


# --- a second arm it lacks: the first taken, the second set aside and said ------------------
@pytest.mark.parametrize("text, first, second", [
    ("Take hold of the red block and the plate.", "red_block", "the plate"),
    ("Grab the cup, then grab the red block as well.", "cup", "the red block"),
    ("Hold both the knife and the cup.", "knife", "the cup"),
    ("Grasp the plate and the blue block.", "plate", "the blue block"),
])
def test_with_one_hand_the_first_is_taken_and_the_second_set_aside_and_said(text, first, second):
    table = Table()
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _done(table, mark) == [("graspObject", first)]
    said = table.said(mark)
    assert said[0].startswith("I will grasp ") and said[0].endswith(f"; I cannot hold {second} as well: I have one hand.")
    assert {reply_class(r) for r in said} == {"understood"}
    mark = len(table.journal.entries)
    assert table.line("Release it.")  # what it took is what it holds
    assert _done(table, mark) == [("releaseObject", first)]
    assert table.replays()


def test_one_thing_said_twice_is_held_once():
    table = Table()
    mark = len(table.journal.entries)
    assert table.line("Grab the blue block that is in front of a red and a blue block.")
    assert _done(table, mark) == [("graspObject", "blue_block")]
    assert not any("one hand" in r for r in table.said(mark))
