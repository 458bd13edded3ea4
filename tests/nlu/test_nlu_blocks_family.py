"""Block-moving instructions as people write them for a board seen from above (docs/language/blocks.md):
each shape read as the placement it asks for, and the diagonal, row and column placements grounded."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.goals import placing
from engine.nlu import block_moves, board_frame, parse
from engine.nlu.lexicon import load
from engine.nlu.utterances import strip_addressing, words
from tests.nlu.corpus import Table


def _said(text: str) -> list[str]:
    """The words as the tokenizer reads them before the shapes: addressing and discourse words off."""
    return strip_addressing(words(text, load()), load(), "Simon")


def _read(text: str) -> str:
    lexicon = load()
    return " ".join(block_moves.as_placements(board_frame.as_seen_by_the_person(_said(text)), lexicon.placement_words,
                                              lambda w: w in lexicon.verb_words, text))


@pytest.mark.parametrize("text, read", [
    ("The cup should be north of the plate.", "put the cup north of the plate"),
    ("The cup has to touch the plate.", "put the cup next to the plate"),
    ("I want the cup to be south of the knife.", "put the cup south of the knife"),
    ("Move the cup so that it is right below the plate.", "put the cup below the plate"),
    ("Shift the cup left until it nearly touches the plate.", "put the cup to the right of the plate"),
    ("Slide the cup up until it is lined up with the plate.", "put the cup in row with the plate"),
    ("Push the cup right till it's even with the knife.", "put the cup in column with the knife"),
    ("Put the cup so its lower left corner meets the top right corner of the plate.",
     "put the cup in front of and to the left of the plate"),  # the board's top right: the robot's far right
    ("Place the cup's left edge against the right edge of the plate.", "put the cup to the right of the plate"),
    ("Put the cup in the empty spot to the immediate left of the plate.", "put the cup to the left of the plate"),
    ("The cup: directly beside the plate.", "put the cup beside the plate"),
    ("Slide the cup up one block-length.", "slide the cup forward a bit"),  # up the board: toward the person
    ("Slide the cup left until it is past the plate.", "put the cup to the left of the plate"),  # its far side
    ("Push the cup up until it is beyond the plate.", "put the cup in front of the plate"),
])
def test_each_shape_is_read_as_the_placement_it_asks_for(text, read):
    assert _read(text) == read


@pytest.mark.parametrize("text", [
    "Grab the cup.", "Move the knife up.", "The cup should also be next to the plate.", "Is the cup on the plate?",
    "You should grab the cup.", "Put the cup on the plate, then look up.",
])
def test_other_utterances_are_left_as_said(text):
    assert _read(text) == " ".join(_said(text))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["the", "cup", "plate", "until", "it", "is", "even", "with", "corner", "of", "should",
                                 "be", "below", "slide", "up", ",", "so", "that", "touches", "left", "its", "space",
                                 "one", "north", "then", "and", "directly"]), max_size=14))
def test_any_words_give_words_and_never_an_error(ws):
    lexicon = load()
    out = block_moves.as_placements(ws, lexicon.placement_words, lambda w: w in lexicon.verb_words, " ".join(ws))
    assert isinstance(out, list) and all(isinstance(w, str) and w for w in out)


# The board is the table as the robot sees it: its top away from the robot (in front of things, as the
# person sees them), its left and right the robot's (the person's right and left).
@pytest.mark.parametrize("text, relation", [
    ("Place the red block southeast of the blue block.", "behind_left_of"),
    ("Put the red block above and to the left of the plate.", "in_front_right_of"),
    ("Put the red block below the plate.", "behind"),
    ("Put the red block north of the plate.", "in_front_of"),
    ("Put the red block east of the plate.", "left_of"),
    ("Put the red block below the plate, then slide it left.", "behind"),
    ("Put the red block to the left of the plate.", "left_of"),  # no board words: the person's left
])
def test_board_words_parse_to_the_tables_relations(text, relation):
    result = parse(text, "human")
    assert result.ok and f",{relation}," in str(result.semantics)


def _bodies() -> dict[str, placing.Body]:
    return {"a": placing.Body((0.5, 0.0, 0.02), (0.04, 0.04, 0.04)), "b": placing.Body((0.5, -0.2, 0.02), (0.04, 0.04, 0.04)),
            "human": placing.Body((1.2, 0.0, 0.5), (0.3, 0.3, 1.0), agent=True)}


@pytest.mark.parametrize("relation", sorted(placing.DIAGONALS))
def test_a_diagonal_placement_holds_both_of_its_sides(relation):
    bodies = _bodies()
    choice = placing.choose("a", relation, "b", bodies, "human")
    assert isinstance(choice, placing.Choice)
    moved = {**bodies, "a": bodies["a"]._replace(position=choice.position)}
    assert all(placing.holds("a", side, "b", moved, "human") for side in placing.DIAGONALS[relation])


def test_a_row_or_column_placement_keeps_the_side_the_object_is_on():
    bodies = _bodies()  # 'a' is to the person's right of 'b' (the person faces the robot across the table)
    side = placing.choose("a", placing.ROW, "b", bodies, "human")
    assert isinstance(side, placing.Choice) and side.relation == ("right_of" if placing.holds("a", "right_of", "b", bodies, "human")
                                                                 else "left_of")
    assert placing.choose("a", placing.COLUMN, "a", bodies, "human") == "I cannot put something in line with itself."


@pytest.mark.parametrize("sentences, kept", [
    (("The cup should be below the plate.", "Do not move the cup."), ("Put the plate in front of the cup.", "Do not move the cup.")),
    (("The cup must be southeast of the knife.", "Don't move the cup!"),
     ("Put the knife in front of and to the right of the cup.", "Don't move the cup!")),
    (("The cup should be below the plate.", "Do not move the plate."),
     ("The cup should be below the plate.", "Do not move the plate.")),  # the block to move is the cup, as said
])
def test_a_goal_whose_subject_is_kept_still_moves_the_other_block(sentences, kept):
    assert block_moves.kept_still(sentences, load().placement_relations) == kept


def test_a_second_command_begins_at_a_verb_of_moving_it():
    assert _read("place the cup right above the plate now slide it one space to the left") == \
        "place the cup above the plate then slide it a bit to the right"  # the board's left: the robot's, the person's right


def _placed(said: str):
    table = Table()
    mark = len(table.journal.entries)
    table.line(said)
    return table.requested(mark), table.said(mark)


def test_above_a_thing_that_holds_it_up_is_on_it_and_above_a_block_is_the_boards_top_in_front_of_it():
    assert _placed("Put the red block above the plate.")[0] == [("placeObject", ("red_block", "plate"))]
    requested, said = _placed("Put the red block above the blue block.")
    assert [name for name, _ in requested] == ["placeObject"] and requested[0][1][1].startswith("xyz_")
    assert "in front of the blue block" in said[0]  # the board's top: the side away from the robot


def test_below_a_block_is_the_robots_side_of_it_and_reached():
    requested, said = _placed("Put the red block below the blue block.")
    assert [name for name, _ in requested] == ["placeObject"]
    assert said[0] == "I will put the red block behind the blue block, as you see it." and "reach" not in " ".join(said)


def test_the_boards_top_right_corner_is_the_persons_front_left_and_reached():
    requested, said = _placed("Put the red block above and to the right of the blue block.")
    assert [name for name, _ in requested] == ["placeObject"]
    assert said[0] == "I will put the red block in front of and to the left of the blue block, as you see it."
    assert "reach" not in " ".join(said)


@pytest.mark.parametrize("text, kept, second", [
    ("move the cup above the plate and below and to the left of the knife", "move the cup above the plate",
     "below and to the left of the knife"),
    ("the cup should be south of the plate and northwest of the knife", "the cup should be south of the plate",
     "northwest of the knife"),
    ("put the cup next to the plate but directly behind the knife", "put the cup next to the plate", "behind the knife"),
    ("put the cup below and to the left of the plate", "put the cup below and to the left of the plate", ""),
    ("put the cup on the plate and then put the knife next to it", "put the cup on the plate and then put the knife next to it", ""),
    ("put the cup between the plate and the knife", "put the cup between the plate and the knife", ""),
])
def test_a_second_place_of_one_placement_is_taken_out_as_said(text, kept, second):
    ws, left_out = block_moves.without_second_place(text.split(), load().placement_words)
    assert (" ".join(ws), left_out) == (kept, second)


def test_two_places_at_once_the_first_is_done_and_the_second_said_left_out():
    requested, said = _placed("Put the red block to the right of the blue block and behind the plate.")
    assert [name for name, _ in requested] == ["placeObject"]
    assert said[0] == ("I will put the red block right of the blue block, leaving out 'behind the plate': "
                       "I place a thing by one other at a time.")
