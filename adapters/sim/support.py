"""Where an agent can set an object down: the shared rule of what it rests on and what it would
knock (`common.placing_geometry`, which the engine's placement decider uses too), and whether
the agent reaches the place.
"""

from __future__ import annotations

import numpy as np

from common.placing_geometry import (GRIPPER_MAX_WIDTH, PLACE_GAP, UP, Box, close_axes, covers, crowded_by,  # noqa: F401
                                      footprint, gripper_blocker, half_height, rects_overlap, rest_height,
                                      square_footprint, tcp_above_centre, upright_blocker)

from .handover import forward_of, within_reach
from .scene import AgentSpec

# A robot's gripper cannot point down closer to its own base than this (measured on the Panda
# in the handover scene: every place from 0.3 m out is planned, none nearer), so both worlds
# refuse those places alike.
ROBOT_NEAREST_PLACE_M = 0.31


def reaches_place(agent: AgentSpec, centre) -> bool:
    """The agent reaches where an object's centre comes to rest: within its reach, and for a
    robot, neither over its own base nor behind it (where the Panda's planner fails on one side)."""
    c = np.asarray(centre, dtype=np.float64)
    if agent.kind == "robot":
        offset = c - np.asarray(agent.base[:3], dtype=np.float64)
        offset[2] = 0.0
        if float(np.linalg.norm(offset)) < ROBOT_NEAREST_PLACE_M or float(offset @ forward_of(agent)) < 0.0:
            return False
    return within_reach(agent, c)
