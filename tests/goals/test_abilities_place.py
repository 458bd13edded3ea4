"""'What can you do?' says the robot puts things on, next to, left of... other things where its
scene lets it place objects (handover: `places = true`), and not in the seed-002 scenes (cleanup,
door) where it points and asks a person. The answer comes from the beliefs: the world reports
places(<agent>) with its other facts (adapters/sim/reports.py), no observation is asked for it."""

from __future__ import annotations

import pytest

from engine.dialogue import answers
from schemas import events
from schemas.terms import pred
from tests.nlu.corpus import Table


def _asked(table: Table, question: str) -> str:
    mark = len(table.journal.entries)
    assert table.line(question)
    [said] = table.said(mark)
    assert not table.records(events.ObservationRequested, mark), "answered from the state"
    return said


def test_in_the_handover_scene_the_robot_says_it_puts_things_next_to_other_things():
    table = Table(scene="handover")
    assert pred("places", "self") in table.engine.state["world"].facts
    said = _asked(table, "What can you do?")
    assert said.startswith("I can find, grasp, move, release, look and point to things, and put things on, next to, "
                           "to the left or right of, in front of or behind other things")
    assert _asked(table, "Do you know how to put the cup on the plate?") == f"Yes, I can {answers.PLACING_WORDS}."
    assert _asked(table, "Do you know how to put the cup down?") == "Yes, I can release things."
    assert table.replays()


@pytest.mark.parametrize("scene", ["cleanup", "door"])
def test_in_the_seed_002_scenes_the_robot_does_not_say_it_places(scene):
    table = Table(scene=scene)
    facts = table.engine.state["world"].facts
    assert pred("places", "self") not in facts and pred("places", "human") in facts  # people always place
    said = _asked(table, "What can you do?")
    assert said.startswith("I can find, grasp, move, release, look and point to things.")
    assert "put" not in said and "place" not in said
    assert "put things on" not in _asked(table, "Do you know how to put the cup on the plate?")
    assert table.replays()
