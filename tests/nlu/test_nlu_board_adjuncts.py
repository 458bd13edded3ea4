"""What people add after a placement on the board (engine/nlu/board_adjuncts.py) and a placement's place said in
another order (engine/nlu/placement_order.py); docs/language/blocks.md, shapes 16 and 17."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import board_adjuncts, placement_order
from engine.nlu.lexicon import load
from engine.nlu.utterances import strip_addressing, words
from tests.nlu.board_words import done_and_said


def _said(text: str) -> list[str]:
    return strip_addressing(words(text, load()), load(), "Simon")


def _restated(text: str) -> tuple[str, list[str], list[str]]:
    ws, gaps, parts = board_adjuncts.without_restatements(_said(text), load().placement_words)
    return " ".join(ws), gaps, parts


def _ordered(text: str) -> str:
    lexicon = load()
    return " ".join(placement_order.as_said_in_order(_said(text), lexicon.placement_words,
                                                     lambda w: w in lexicon.verb_words))


@pytest.mark.parametrize("text, read", [
    ("Put the cup below and to the left of the plate, with corners just touching.", "put the cup below and to the left of the plate"),
    ("Put the cup left of the plate on the same horizontal line.", "put the cup left of the plate"),
    ("Move the cup to the right of the plate so that both logos touch each other and get aligned.",
     "move the cup to the right of the plate"),
    ("Put the cup under the plate, as close to it as possible.", "put the cup under the plate"),
    ("Put the cup left of the plate, keeping it in line with the plate.", "put the cup left of the plate"),
    ("move the cup below the plate, but leave a half block space between them", "move the cup below the plate"),
    ("Move the cup to the left of the plate, and make sure it touches.", "move the cup to the left of the plate"),
    ("Place the cup to the left of the plate, but not touching it.", "place the cup to the left of the plate"),
    ("Move the cup directly to the left of and lined up with the plate.", "move the cup directly to the left of the plate"),
])
def test_what_restates_a_placement_is_taken_out(text, read):
    assert _restated(text) == (read, [], [])


def test_a_gap_of_a_space_and_a_part_of_the_board_are_taken_out_to_be_said_left_out():
    assert _restated("Put the cup left of the plate with one empty space between them.") == (
        "put the cup left of the plate", ["one empty space between them"], [])
    assert _restated("Place the cup under the plate, in the bottom half of the board.") == (
        "place the cup under the plate", [], ["in the bottom half of the board"])
    assert board_adjuncts.is_gap("one empty space between them")


@pytest.mark.parametrize("text", [
    "Put the cup on the same line.",  # no placement by a thing before it
    "Grab the cup with the knife.",
    "Are the cup and the plate touching?",
])
def test_without_a_placement_before_them_the_words_are_left_as_said(text):
    assert _restated(text) == (" ".join(_said(text)), [], [])


@pytest.mark.parametrize("text, read", [
    ("To the left of the plate, place the cup.", "place the cup to the left of the plate"),
    ("Under the plate and to the left of the knife, put the cup.", "put the cup under the plate and to the left of the knife"),
    ("move the cup to be below the plate", "put the cup below the plate"),
    ("Place the cup as close as possible to the plate.", "place the cup next to the plate"),
    ("put the cup on the left side the plate", "put the cup on the left side of the plate"),
    ("Put the cup in the same column as the plate, above.", "put the cup above the plate"),
    ("Start to form a line by placing the cup to the left of the plate.", "put the cup to the left of the plate"),
    ("place the cup so its aligned with the plate", "place the cup so it is aligned with the plate"),
    ("put the cup left of the knife then slide it up into line with the plate",
     "put the cup left of the knife then slide it up until it is in line with the plate"),
    ("Put the cup so that the plate is directly under it.", "put the cup above the plate"),
    ("slide the cup straight down until it is past the plate", "slide the cup down until it is past the plate"),
    ("take the cup and put directly behind the plate", "take the cup and put it directly behind the plate"),
    ("put the cup lined up with and directly below the plate", "put the cup directly below the plate"),
    ("Position the cup such that it is right of the plate", "position the cup so that it is right of the plate"),
    ("Move the cup over to the left side of the plate.", "move the cup to the left side of the plate"),
    ("Put the cup on the plate's left.", "put the cup to the left of the plate"),
    ("Move the cup next to the plate on its left side.", "move the cup to the left of the plate"),
    ("Place the cup so that it is touching the bottom of the plate.", "place the cup so that it is below the plate"),
])
def test_a_place_said_in_another_order_is_said_verb_thing_place(text, read):
    assert _ordered(text) == read


@pytest.mark.parametrize("text", ["Grab the cup.", "Put the cup so its handle faces me.", "Go by the plate.",
                                  "To the left of the plate is the cup."])
def test_other_orders_are_left_as_said(text):
    assert _ordered(text) == " ".join(_said(text))


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(["the", "cup", "plate", "put", "to", "left", "of", ",", "with", "corners", "touching",
                                 "same", "line", "on", "be", "below", "so", "its", "as", "close", "possible", "by",
                                 "placing", "between", "them", "space", "one", "and", "lined", "up", "board"]), max_size=16))
def test_any_words_give_words_and_never_an_error(ws):
    lexicon = load()
    out, gaps, parts = board_adjuncts.without_restatements(ws, lexicon.placement_words)
    assert all(w for w in out) and all(board_adjuncts.is_gap(g) for g in gaps)
    assert all(w for w in placement_order.as_said_in_order(ws, lexicon.placement_words, lambda w: w in lexicon.verb_words))


def test_a_placement_said_with_what_it_means_is_done_without_a_word_left_out():
    done, said = done_and_said("Put the red block below and to the left of the blue block, with corners just touching.")
    assert done == ["placeObject"]
    assert not any("leaving out" in s for s in said)


def test_a_part_of_the_board_is_said_left_out_and_the_placement_done():
    done, said = done_and_said("Place the red block under the blue block, in the bottom half of the board.")
    assert done == ["placeObject"]
    assert any("leaving out 'in the bottom half of the board'" in s for s in said)


@pytest.mark.parametrize("text, read, away, left_out", [
    ("Move the cup to the left of the plate, about a block away.", "move the cup to the left of the plate", [], []),
    ("Move the cup to the left of the plate, about two blocks away.", "move the cup to the left of the plate",
     ["two blocks"], []),
    ("Place the cup below the plate, but a little to the right.", "place the cup below the plate", [],
     ["a little to the right"]),
    ("Move the cup next to the plate, then up one space.", "move the cup next to the plate then up one space", [], []),
    ("Grab the cup, the blue one.", "grab the cup the blue one", [], []),
    ("Put the cup on the plate, then grab the knife.", "put the cup on the plate then grab the knife", [], []),
])
def test_a_last_phrase_after_a_placement_is_taken_out_to_be_said(text, read, away, left_out):
    lexicon = load()
    ws, distances, said = board_adjuncts.trailing_phrase(_said(text), text, lexicon.placement_words,
                                                         lambda w: w in lexicon.verb_words)
    assert (" ".join(ws), distances, said) == (read, away, left_out)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(["now", "then", "please", "carefully", "next", "the", "green", "one"]), max_size=4),
       st.sampled_from(["left of", "below", "to the right of", "above", "next to"]),
       st.sampled_from([", with corners just touching", " on the same horizontal line", ", as close to it as possible",
                        " so that they line up"]))
def test_a_restatement_after_a_placement_is_taken_out_whatever_words_come_before(before, place, restated):
    """The placement looked for once before any phrase is tried must find it wherever it is said."""
    read, gaps, parts = _restated(f"{' '.join(before)} put the cup {place} the plate{restated}")
    assert read.endswith(f"put the cup {place} the plate") and not gaps and not parts, read
