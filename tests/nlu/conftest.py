"""Fixtures for the NLU tests: the fixed scene (knife, plate, cup, spoon, red_block, blue_block)."""

from __future__ import annotations

from typing import Callable

import pytest

from engine.nlu.references import ReferenceState, observe_objects

# Left/right in the robot's frame: +y is left.
SCENE = [
    ("knife", "knife", "silver", (0.5, 0.2, 0.8)),
    ("plate", "plate", "white", (0.5, -0.2, 0.8)),
    ("cup", "cup", "red", (0.6, 0.35, 0.8)),
    ("spoon", "spoon", "silver", (0.6, -0.35, 0.8)),
    ("red_block", "block", "red", (0.7, 0.1, 0.8)),
    ("blue_block", "block", "blue", (0.7, -0.1, 0.8)),
]


@pytest.fixture
def make_scene() -> Callable[[], ReferenceState]:
    """A factory of fresh reference states that see the fixed scene (agents human and self)."""
    return lambda: observe_objects(ReferenceState(), SCENE)


@pytest.fixture
def scene(make_scene) -> ReferenceState:
    return make_scene()
