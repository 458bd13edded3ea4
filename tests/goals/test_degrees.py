"""Degree words on a held object's move ("a bit higher", "a lot to the left"): the parser writes
them on the direction, the world scales the move's distance, a learned step keeps them, and the
journal replays (tabletop and engine in lockstep, tests/nlu/corpus.py's `Table`)."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from schemas import events
from schemas.directions import DEGREES, split_degree
from tests.nlu.corpus import Table


def _height_after(*lines: str) -> float:
    table = Table()
    for line in ("Grab the knife.", *lines):
        assert table.line(line)
    assert table.replays()
    return table.sim.world._positions["knife"][2]


def test_a_bit_higher_moves_half_as_far_as_up_and_a_lot_twice():
    start = _height_after()
    up = _height_after("Move it up.") - start
    a_bit = _height_after("Move it a bit higher.") - start
    a_lot = _height_after("Move it a lot higher.") - start
    assert up > 0
    assert a_bit == pytest.approx(up / 2)
    assert a_lot == pytest.approx(up * 2)


def test_the_degree_reaches_the_world_and_the_move_is_verified():
    table = Table()
    table.line("Grab the knife.")
    since = len(table.journal.entries)
    table.line("Move the knife up a little.")
    assert [r.args for r in table.records(events.ActionRequested, since)] == [("knife", "up_a_bit")]
    assert table.said(since) == ["Ok."]


def test_a_step_taught_with_a_degree_keeps_it():
    table = Table()
    for line in ("I will teach you how to lift the knife.", "Grab the knife.", "Move it a bit higher.",
                 "That is how you lift the knife.", "Release the knife."):
        assert table.line(line)
    since = len(table.journal.entries)
    table.line("Lift the cup.")
    assert ("cup", "up_a_bit") in [r.args for r in table.records(events.ActionRequested, since)]
    assert table.replays()


@given(st.sampled_from(["left", "right", "forward", "up", "down", "back"]), st.sampled_from(["", *DEGREES]))
def test_a_direction_with_or_without_a_degree_splits_back(direction, degree):
    value = f"{direction}_{degree}" if degree else direction
    assert split_degree(value) == (direction, DEGREES.get(degree, 1.0))
