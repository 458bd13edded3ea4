"""What every tabletop world answers, and how a location is written: the primitives (with their
arities) and observers of `adapters.sim.world.World` and of the kinematic `adapters.tabletop`.

No SAPIEN here (the tabletop world must not load it): geometry that needs bodies lives in `aim`.
"""

from __future__ import annotations

import numpy as np

from common.points import point_of
from schemas.terms import pred

from .states import ObserverSpec, PrimitiveSpec

ARITY = {
    "findObject": 1,
    "graspObject": 1,
    "moveObject": 2,
    "releaseObject": 1,
    "look": 1,
    "pointTo": 1,
    "placeObject": 2,
}

PRIMITIVES: tuple[PrimitiveSpec, ...] = (
    PrimitiveSpec("findObject", (("?actor", "agent"), ("?object", "object")), (), (pred("visible", "?actor", "?object"),)),
    PrimitiveSpec(
        "graspObject",
        (("?actor", "agent"), ("?object", "object")),
        (pred("reachable", "?actor", "?object"),),
        (pred("touching", "?actor", "?object"), pred("holding", "?actor", "?object")),
    ),
    PrimitiveSpec(
        "moveObject",
        (("?actor", "agent"), ("?object", "object"), ("?direction", "direction")),
        (pred("holding", "?actor", "?object"),),
        (pred("moved", "?object", "?direction"),),
    ),
    PrimitiveSpec(
        "releaseObject",
        (("?actor", "agent"), ("?object", "object")),
        (pred("holding", "?actor", "?object"),),
        (pred("not", pred("holding", "?actor", "?object")),),
    ),
    PrimitiveSpec("look", (("?actor", "agent"), ("?direction", "direction")), (), (pred("looking", "?actor", "?direction"),)),
    PrimitiveSpec("pointTo", (("?actor", "agent"), ("?location", "location")), (), (pred("pointing", "?actor", "?location"),)),
    # An agent puts an object down at an exact place; the location is "x,y", "x,y,z", an xyz_
    # atom, "pointed" (where another agent last pointed) or an object id (on top of it). People
    # always do it (seed 002: the teacher places what the robot points at); the robot only where
    # its scene says `places = true` (observer places(?actor)): it grasps the object unless it
    # holds it, carries it there and lets go. Elsewhere it answers "I ask a person to place objects".
    PrimitiveSpec("placeObject", (("?actor", "agent"), ("?object", "object"), ("?location", "location")), (), ()),
)

OBSERVERS: tuple[ObserverSpec, ...] = (
    ObserverSpec(pred("touching", "?x", "?y"), "a body of agent/object/fixture ?x is in contact with one of ?y"),
    ObserverSpec(pred("holding", "?actor", "?object"), "?actor's gripper or hand holds ?object"),
    ObserverSpec(
        pred("moved", "?object", "?direction"),
        "?object moved >= 5 cm in ?direction (frame of the agent that last moved it) since that "
        "moveObject began or since its marked reference pose",
    ),
    ObserverSpec(pred("visible", "?object"), "?object is in the robot's view and not occluded"),
    ObserverSpec(pred("visible", "?actor", "?object"), "?object is in ?actor's view and not occluded, or in ?actor's hand"),
    ObserverSpec(pred("reachable", "?actor", "?object"), "?actor could grasp ?object from where it is"),
    ObserverSpec(pred("looking", "?actor", "?direction"), "?actor's gaze is within 10 degrees of ?direction (word, id or x,y,z)"),
    ObserverSpec(pred("pointing", "?actor", "?location"), "?actor's last pointTo was at ?location and it has not moved since"),
    ObserverSpec(pred("places", "?actor"), "?actor puts objects down at a place itself (placeObject) in this scene"),
)


def parse_point(text: str) -> np.ndarray | None:
    """Parse "x,y,z" in metres; None if it is not three numbers."""
    parts = text.split(",")
    if len(parts) != 3:
        return None
    try:
        return np.array([float(v) for v in parts])
    except ValueError:
        return None


def parse_location(text: str) -> np.ndarray | None:
    """ "x,y,z", "x,y" (z = 0) or a point's name (`common.points`: xyz_0.45_m0.12_0.01) as a point."""
    named = point_of(text)
    if named is not None:
        return np.array(named)
    point = parse_point(text)
    if point is None and text.count(",") == 1:
        point = parse_point(text + ",0")
    return point


def pointed_location(pointing: dict[str, str]) -> str | None:
    """Where some agent last pointed (agents in id order), for placeObject ... pointed."""
    for agent in sorted(pointing):
        return pointing[agent]
    return None
