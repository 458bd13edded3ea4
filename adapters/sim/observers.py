"""Observers: predicates the world can check at any step (touching, holding, moved, visible)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from . import aim
from .geometry import direction_in_world

if TYPE_CHECKING:
    from .world import World

MOVED_THRESHOLD = 0.05  # metres along the direction
VIEW_HALF_ANGLE = math.radians(50.0)
VIEW_RANGE = 3.0  # metres
LOOK_TOLERANCE = math.radians(10.0)


def evaluate(w: "World", predicate: str, args: list[str]) -> bool:
    """Evaluate one observer; unknown predicates, arities or ids are simply False."""
    if predicate == "touching" and len(args) == 2:
        return w.touching(args[0], args[1])
    if predicate == "holding" and len(args) == 2:
        actor, obj = args
        if actor == w.robot_id:
            return w.robot_holding(obj)
        hand = w.hands.get(actor)
        return hand is not None and hand.held == obj
    if predicate == "moved" and len(args) == 2:
        return moved(w, args[0], args[1])
    if predicate == "visible" and len(args) == 1:
        viewer = w.robot_id or next(iter(sorted(w.agent_specs)), None)
        return viewer is not None and visible_to(w, viewer, args[0])
    if predicate == "visible" and len(args) == 2:
        return args[0] in w.agent_specs and found_by(w, args[0], args[1])
    if predicate == "reachable" and len(args) == 2:
        return reachable(w, args[0], args[1])
    if predicate == "looking" and len(args) == 2:
        if args[0] not in w.agent_specs:
            return False
        gaze = aim.gaze_target(w, args[0], args[1])
        return gaze is not None and float(gaze @ w.gaze[args[0]]) >= math.cos(LOOK_TOLERANCE)
    if predicate == "pointing" and len(args) == 2:
        return w.pointing.get(args[0]) == args[1]
    if predicate == "places" and len(args) == 1:
        return args[0] in w.agent_specs and w.agent_specs[args[0]].can_place
    return False


def reachable(w: "World", actor: str, obj: str) -> bool:
    """The robot has a grasp plan for obj; a human has obj within arm's length of the eye."""
    if obj not in w.entities or actor not in w.agent_specs:
        return False
    if actor == w.robot_id:
        return not isinstance(aim.grasp_plan(w, obj), str)
    eye = np.array(w.agent_specs[actor].eye)
    return float(np.linalg.norm(np.array(w.entities[obj].pose.p) - eye)) <= w.agent_specs[actor].reach


def moved(w: "World", obj: str, direction: str) -> bool:
    """Displacement of obj along direction since its reference pose reaches the threshold."""
    if obj not in w.entities:
        return False
    ref, frame = w.refs[obj]
    d = direction_in_world(direction, w.agent_yaw(frame))
    if d is None:
        return False
    disp = np.array(w.entities[obj].pose.p, dtype=np.float64) - ref
    return float(disp @ d) >= MOVED_THRESHOLD


def found_by(w: "World", agent: str, obj: str) -> bool:
    """An agent has found obj: it is in the agent's view, or in its hand (a person who picks a
    thing up has found it, whatever the robot's camera sees)."""
    if obj in w.entities and (w.holder_of(obj) == agent or w.touching(agent, obj)):
        return True
    return visible_to(w, agent, obj)


def visible_to(w: "World", agent: str, obj: str) -> bool:
    """obj's centre is within the agent's view cone and the first non-agent body on the ray is obj."""
    if obj not in w.entities or agent not in w.agent_specs:
        return False
    eye = np.array(w.agent_specs[agent].eye, dtype=np.float64)
    v = np.array(w.entities[obj].pose.p, dtype=np.float64) - eye
    dist = float(np.linalg.norm(v))
    if dist < 1e-6 or dist > VIEW_RANGE:
        return dist < 1e-6
    u = v / dist
    if float(u @ w.gaze[agent]) < math.cos(VIEW_HALF_ANGLE):
        return False
    origin, remaining = eye, dist + 0.05
    for _ in range(64):
        hit = w.scene.physx_system.raycast(origin.astype(np.float32), u.astype(np.float32), float(remaining))
        if hit is None:
            return True
        name = hit.component.entity.name
        who = name.split("/", 1)[0]
        if who == obj:
            return True
        if who not in w.agent_specs:
            return False
        # Agents' own bodies (arm, hand) do not hide what they hold or reach past.
        # A ray starting inside a convex body hits it at distance 0: hop through in 1 cm steps.
        step = float(hit.distance) + (1e-3 if hit.distance > 1e-6 else 1e-2)
        origin, remaining = origin + u * step, remaining - step
        if remaining <= 0:
            return True
    return False
