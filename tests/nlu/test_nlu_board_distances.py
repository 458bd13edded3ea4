"""A distance said with a placement by a thing on the board (engine/nlu/board_distances.py; docs/language/blocks.md,
shape 15): one unit is the relation itself, more are left out and said so, a move's own distance stays refused."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings, strategies as st

from engine.nlu import board_distances
from engine.nlu.lexicon import load
from engine.nlu.utterances import strip_addressing, words
from tests.nlu.board_words import done_and_said


def _apart(text: str) -> tuple[str, list[str]]:
    lexicon = load()
    ws, left_out = board_distances.apart(strip_addressing(words(text, lexicon), lexicon, "Simon"),
                                         lexicon.placement_words, lambda w: w in lexicon.verb_words)
    return " ".join(ws), left_out


@pytest.mark.parametrize("text, read, left_out", [
    ("Place the cup one column to the left of the plate.", "place the cup to the left of the plate", []),
    ("move the cup so it's a row below and to the right of the plate", "move the cup so it is below and to the right of the plate", []),
    ("Put the cup half a block above the plate.", "put the cup above the plate", []),
    ("place the cup six spots above the plate", "place the cup above the plate", ["six spots"]),
    ("Move the cup so that it is two empty block spaces above the plate.",
     "move the cup so that it is above the plate", ["two empty block spaces"]),
    ("put it a full two blocks under the plate", "put it under the plate", ["a full two blocks"]),
    ("Move the cup two spaces up from the plate", "move the cup above the plate", ["two spaces"]),
    ("The cup should be three blocks north and two blocks west of the plate",
     "the cup should be northwest of the plate", ["three blocks north", "two blocks west"]),
])
def test_a_distance_before_a_place_by_a_thing_is_taken_out(text, read, left_out):
    assert _apart(text) == (read, left_out)


@pytest.mark.parametrize("text", [
    "Put two blocks to the left of the plate.",  # the blocks are the things moved
    "Stack a block on the plate.",
    "Put the cup and two blocks on the plate.",
    "Slide the cup two spaces to the left.",  # a move's own distance: no thing after it
    "Move the block one space.",
])
def test_things_and_moves_are_left_as_said(text):
    assert _apart(text) == (" ".join(strip_addressing(words(text, load()), load(), "Simon")), [])


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["the", "cup", "plate", "two", "one", "a", "spaces", "blocks", "rows", "above", "to",
                                 "left", "of", "north", "and", "west", "up", "from", "put", "it", "full", "empty"]),
                max_size=14))
@example(["put", "it", "two", "blocks", "north", "and", "two", "blocks", "west", "of", "the", "cup"])
def test_any_words_give_words_and_what_was_left_out_was_said(ws):
    lexicon = load()
    out, left_out = board_distances.apart(ws, lexicon.placement_words, lambda w: w in lexicon.verb_words)
    assert all(isinstance(w, str) and w for w in out)
    assert all(board_distances.is_distance(d) for d in left_out)
    assert len(out) + sum(len(d.split()) for d in left_out) <= len(ws)


def test_the_place_is_done_and_the_distance_said_left_out():
    done, said = done_and_said("Place the red block six spots above the blue block.")
    assert done == ["placeObject"]
    assert any("leaving out 'six spots'" in s and "not a distance from it" in s for s in said)


def test_a_distance_after_the_place_is_left_out_too():
    done, said = done_and_said("Put the red block to the left of the blue block two spaces.")
    assert done == ["placeObject"]
    assert any("leaving out 'two spaces'" in s for s in said)


def test_a_moves_own_distance_is_refused_and_said_of_the_move_not_the_grasp_before_it():
    done, said = done_and_said("Take the red block and slide it two spaces to the left.")
    assert any(s.startswith("I cannot move the red block left by 'two spaces'") for s in said), said
    assert not any("grasp the red block by" in s for s in said)
