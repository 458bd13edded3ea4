"""Small pose and direction helpers in the scene frame (x forward from the robot, y left, z up)."""

from __future__ import annotations

import math

import numpy as np
import sapien

from adapters.sim.states import Pose7
from schemas.directions import split_degree

# Unit vectors in an agent's own frame (x forward, y left, z up).
AGENT_DIRECTIONS: dict[str, tuple[float, float, float]] = {
    "forward": (1.0, 0.0, 0.0),
    "back": (-1.0, 0.0, 0.0),
    "backward": (-1.0, 0.0, 0.0),
    "left": (0.0, 1.0, 0.0),
    "right": (0.0, -1.0, 0.0),
    "up": (0.0, 1e-12, 1.0),
    "down": (0.0, 1e-12, -1.0),
}


def to_pose7(p: sapien.Pose) -> Pose7:
    """A SAPIEN pose as a plain (x, y, z, qw, qx, qy, qz) tuple of Python floats."""
    x, y, z = (float(v) for v in p.p)
    qw, qx, qy, qz = (float(v) for v in p.q)
    return (x, y, z, qw, qx, qy, qz)


def to_sapien(p: Pose7) -> sapien.Pose:
    """A (x, y, z, qw, qx, qy, qz) tuple as a SAPIEN pose."""
    return sapien.Pose(list(p[:3]), list(p[3:]))


def yaw_of(q) -> float:
    """Heading (rotation about z) of a wxyz quaternion."""
    w, x, y, z = (float(v) for v in q)
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def yaw_quat(yaw: float) -> list[float]:
    """The wxyz quaternion of a pure rotation about z."""
    return [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]


def direction_in_world(direction: str, agent_yaw: float) -> np.ndarray | None:
    """An agent-frame direction word (perhaps with a degree: "up_a_bit") as a world unit vector,
    or None if the word is unknown."""
    v = AGENT_DIRECTIONS.get(split_degree(direction)[0])
    if v is None:
        return None
    c, s = math.cos(agent_yaw), math.sin(agent_yaw)
    return np.array([c * v[0] - s * v[1], s * v[0] + c * v[1], v[2]])


def rotation_matrix(q) -> np.ndarray:
    """3x3 rotation matrix of a wxyz quaternion."""
    return sapien.Pose([0, 0, 0], list(q)).to_transformation_matrix()[:3, :3]


def pose_from_axes(p, x_axis, y_axis, z_axis) -> sapien.Pose:
    """A pose at p whose local axes are the given (orthonormal) world vectors."""
    t = np.eye(4)
    t[:3, 0], t[:3, 1], t[:3, 2] = x_axis, y_axis, z_axis
    t[:3, 3] = p
    return sapien.Pose(t)


def box_extent_along(q, half: np.ndarray, d: np.ndarray) -> float:
    """Half-width of an oriented box (rotation q, half extents) along the unit vector d."""
    r = rotation_matrix(q)
    return float(sum(abs(float(r[:, i] @ d)) * half[i] for i in range(3)))


def min_jerk(s: float) -> float:
    """Smooth 0→1 time scaling with zero velocity and acceleration at both ends."""
    s = min(max(s, 0.0), 1.0)
    return s * s * s * (10 - 15 * s + 6 * s * s)
