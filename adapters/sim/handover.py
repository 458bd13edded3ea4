"""Where an agent holds an object out to another: the handover pose, computed from the scene.

Moving a held object "forward" during an interaction ends inside the receiving agent's reach
(`forward_destination`): the move's fixed offset when that already does, else the handover
point, the middle of where both agents reach on the line between them (seed 000's handover
location), wherever the object started. Reach is measured as the worlds measure it: from the
robot's shoulder, from a person's eye. No SAPIEN here: the kinematic tabletop uses it too.
"""

from __future__ import annotations

import math

import numpy as np

from .scene import AgentSpec, SceneSpec

PANDA_SHOULDER_M = 0.333  # the Panda's second joint above its base
MARGIN_M = 0.06  # held out this far inside the taker's reach, not on its edge
GIVER_MARGIN_M = 0.02  # and inside the giver's (whose own planner has the last word)
MIN_SHIFT_M = 0.06  # the handover point is at least this far forward of where a move starts
# (a move forward is observed past 4 cm; the shortest candidate move is 4.5 cm)


def reach_origin(agent: AgentSpec) -> np.ndarray:
    """Where an agent's reach is measured from: a robot's shoulder, a person's eye."""
    if agent.kind == "robot":
        bx, by, bz = agent.base[:3]
        return np.array([bx, by, bz + PANDA_SHOULDER_M], dtype=np.float64)
    return np.array(agent.eye, dtype=np.float64)


def within_reach(agent: AgentSpec, point, margin: float = 0.0) -> bool:
    return float(np.linalg.norm(np.asarray(point, dtype=np.float64) - reach_origin(agent))) <= agent.reach - margin


def forward_of(agent: AgentSpec) -> np.ndarray:
    """The horizontal unit vector an agent faces, from its base pose."""
    base = tuple(agent.base)
    yaw = 0.0
    if len(base) == 4:
        yaw = math.radians(base[3])
    elif len(base) == 7:
        qw, qx, qy, qz = base[3:]
        yaw = math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return np.array([math.cos(yaw), math.sin(yaw), 0.0])


def receiver(spec: SceneSpec, giver: str) -> AgentSpec | None:
    """The agent in front of the giver (the nearest one ahead of it), if any."""
    agents = {a.id: a for a in spec.agents}
    me = agents[giver]
    ahead = []
    for a in spec.agents:
        if a.id == giver:
            continue
        offset = np.array(a.base[:3], dtype=np.float64) - np.array(me.base[:3], dtype=np.float64)
        along = float(offset @ forward_of(me))
        if along > 0:
            ahead.append((float(np.linalg.norm(offset)), a.id))
    return agents[min(ahead)[1]] if ahead else None


def handover_point(giver: AgentSpec, taker: AgentSpec) -> np.ndarray | None:
    """The middle of the stretch between the two agents that both reach (with a margin), or None."""
    a, b = reach_origin(giver), reach_origin(taker)
    length = float(np.linalg.norm(b - a))
    if length < 1e-6:
        return a
    near, far = max(length - (taker.reach - MARGIN_M), 0.0), min(giver.reach - MARGIN_M, length)
    if near > far:
        return None
    return a + (b - a) / length * ((near + far) / 2)


def forward_destinations(spec: SceneSpec, giver: str, start, straight) -> list[np.ndarray]:
    """Where a held object moved forward from `start` may end, best first, each inside both
    agents' reach: `straight` (the fixed offset), the handover point, then shorter moves
    forward (and up, toward the agent in front's eyes). Just `straight` with nobody in front."""
    taker = receiver(spec, giver)
    straight = np.asarray(straight, dtype=np.float64)
    if taker is None:
        return [straight]
    me = {a.id: a for a in spec.agents}[giver]
    fwd, up = forward_of(me), np.array([0.0, 0.0, 1.0])
    start = np.asarray(start, dtype=np.float64)
    candidates = [straight]
    point = handover_point(me, taker)
    if point is not None and float((point - start) @ fwd) >= MIN_SHIFT_M:
        candidates.append(point)
    candidates += [start + fwd * shift + up * lift for lift in (0.0, 0.1, 0.15, 0.2) for shift in (0.1, MIN_SHIFT_M, 0.045)]
    if point is not None:
        candidates.append(point + fwd * max(MIN_SHIFT_M - float((point - start) @ fwd), 0.0))
    return [c for c in candidates if within_reach(me, c, GIVER_MARGIN_M) and within_reach(taker, c, MARGIN_M)]


def forward_destination(spec: SceneSpec, giver: str, what: str, start, straight) -> np.ndarray | str:
    """The best of `forward_destinations`, or the reason there is none."""
    found = forward_destinations(spec, giver, start, straight)
    if not found:
        return cannot_hold_out(spec, giver, what)
    return found[0]


def cannot_hold_out(spec: SceneSpec, giver: str, what: str) -> str:
    taker = receiver(spec, giver)
    return f"I cannot hold the {what} out where {_name(taker) if taker else 'anyone'} can reach it"


def _name(agent: AgentSpec) -> str:
    return "you" if agent.kind == "human" else agent.name
