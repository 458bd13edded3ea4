"""A full hand in both worlds (issue 27.6): asked to take something while it holds another thing,
the robot puts that down first and says so, the same on SAPIEN as on the kinematic tabletop."""

from __future__ import annotations

import pytest

from adapters.sim.world import World as SapienWorld
from engine import world
from tests.nlu.corpus import Table

LINES = ("Grab the knife.", "Move it up.", "Grab the cup.", "What are you holding?")
QUEUED = ("!Grab the knife.", "Grab the cup.", "What are you holding?")  # the second said while the first runs


def _session(table: Table, lines: tuple[str, ...] = LINES) -> tuple[list, list, tuple]:
    for line in lines:
        assert table.line(line), line
    held = world.held_by(table.engine.state[world.NAME], "self")
    return table.said(), [name for name, _ in table.requested()], held


@pytest.mark.slow
def test_a_full_hand_is_put_down_first_alike_in_both_worlds():
    tabletop, sapien = _session(Table()), _session(Table(world=SapienWorld.from_scene_file("handover")))
    assert tabletop == sapien
    said, requested, held = sapien
    assert "I will put the knife down first." in said and said[-1] == "I am holding the blue cup."
    assert requested == ["graspObject", "moveObject", "releaseObject", "graspObject"] and held == ("cup",)


@pytest.mark.slow
def test_a_grasp_said_while_another_runs_puts_that_down_first_alike_in_both_worlds():
    tabletop = _session(Table(), QUEUED)
    sapien = _session(Table(world=SapienWorld.from_scene_file("handover")), QUEUED)
    assert tabletop == sapien
    said, requested, held = sapien
    assert "I will put the knife down first." in said and said[-1] == "I am holding the blue cup."
    assert requested == ["graspObject", "releaseObject", "graspObject"] and held == ("cup",)


MOVED_ANOTHER = ("Grab the knife.", "Move the cup to the left.", "What are you holding?")
NEXT_IN_SERIES = ("Grab the knife.", "The cup now.", "What are you holding?")


def _alike(lines: tuple[str, ...]) -> tuple[list, list, tuple]:
    """The session on the tabletop and on SAPIEN, which must say and ask for the same."""
    tabletop, sapien = _session(Table(), lines), _session(Table(world=SapienWorld.from_scene_file("handover")), lines)
    assert tabletop == sapien
    return sapien


@pytest.mark.slow
def test_moving_another_thing_puts_the_held_one_down_first_alike_in_both_worlds():
    """'Move the cup to the left.' while it holds the knife is a placement of the cup, which grasps it."""
    said, requested, _ = _alike(MOVED_ANOTHER)
    assert "I will put the knife down first." in said
    assert requested == ["graspObject", "releaseObject", "placeObject"]


@pytest.mark.slow
def test_the_next_thing_of_a_series_puts_the_held_one_down_first_alike_in_both_worlds():
    """'The cup now.' after 'Grab the knife.' is grab the cup: the knife is put down first."""
    said, requested, held = _alike(NEXT_IN_SERIES)
    assert "I will put the knife down first." in said and said[-1] == "I am holding the blue cup."
    assert requested == ["graspObject", "releaseObject", "graspObject"] and held == ("cup",)
