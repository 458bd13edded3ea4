"""The board's frame (docs/language/blocks.md, "The board and the table"): the board seen from above is the
table as the robot sees it, so its top is the side away from the robot and its left and right are the
robot's; an instruction in the board's words has its left and right said as the person's before parsing."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import board_frame


@pytest.mark.parametrize("text, seen", [
    ("put it below the plate then slide it left", "put it below the plate then slide it right"),
    ("move it north of the cup and to the right", "move it north of the cup and to the left"),
    ("slide it up and to the left of the cup", "slide it up and to the right of the cup"),
    ("put its top left corner against the cup", "put its top right corner against the cup"),
    ("place it right above the plate then slide it left", "place it right above the plate then slide it right"),
])
def test_left_and_right_in_the_boards_words_are_the_robots(text, seen):
    assert " ".join(board_frame.as_seen_by_the_person(text.split())) == seen


@pytest.mark.parametrize("text", [
    "put the cup to the left of the plate",  # the person's own left
    "pick up the cup and put it to the right of the plate",  # "up" of pick up is no board word
    "put the cup on top of the plate to the left",
    "move the knife a bit to the right",
    "point at the top left ball",  # a place in the layout: the robot's view already (engine/nlu/positions.py)
    "put the cup on the ball in the bottom right corner",
])
def test_left_and_right_are_the_persons_without_the_boards_words(text):
    assert board_frame.as_seen_by_the_person(text.split()) == text.split()


_WORDS = st.sampled_from(["left", "right", "put", "it", "the", "cup", "below", "above", "north", "slide", "up",
                          "and", "to", "of", "next", "on", "top", "pick", "then", "corner", "one", "space"])


@given(st.lists(_WORDS, max_size=14))
def test_turning_twice_gives_the_words_back_and_only_left_and_right_change(ws):
    once = board_frame.as_seen_by_the_person(ws)
    assert len(once) == len(ws)
    assert all(a == b or {a, b} == {"left", "right"} for a, b in zip(ws, once))
    degree = [w for w in (ws, once) if board_frame.DEGREE_RIGHT.search(" ".join(w).replace("left", "right"))]
    if not degree and board_frame.in_board_words(once) == board_frame.in_board_words(ws):  # "left below": no degree
        assert board_frame.as_seen_by_the_person(once) == ws
