"""What the robot says when the teacher stops it mid-action: the action as a person would say
it ("Ok, I stopped placing the cup on the plate."), on the handover table, for seeded pairs of
the objects it can reach (tests/nlu/followups.toml, `objects`)."""

from __future__ import annotations

import itertools
import random
import tomllib
from pathlib import Path

import pytest

from tests.nlu import corpus

DATA = tomllib.loads(Path(__file__).with_name("followups.toml").read_text())

PAIRS = random.Random(DATA["seed"]).sample(sorted(itertools.permutations(DATA["objects"], 2)), 6)


def _stopped_while(table: corpus.Table, line: str) -> str:
    table.line("!" + line)  # said without waiting: the stop arrives while the robot acts on it
    table.line("Stop.")
    return table.said()[-1]


@pytest.mark.parametrize("held, reference", PAIRS)
def test_a_place_stopped_says_what_it_was_placing_and_on_what(held, reference):
    table = corpus.Table.after(f"Grab the {held}.")
    assert _stopped_while(table, f"Put the {held} on the {reference}.") == (
        f"Ok, I stopped placing the {held} on the {reference}.")
    assert table.replays()


@pytest.mark.parametrize("held, reference", PAIRS[:2])
def test_a_place_at_a_point_stopped_says_it_was_placing_it_there(held, reference):
    table = corpus.Table.after(f"Grab the {held}.")
    assert _stopped_while(table, f"Put the {held} next to the {reference}.") == f"Ok, I stopped placing the {held} there."
