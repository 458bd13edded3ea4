"""Where an agent looks and what the robot can grasp: geometry that both the primitives (to act)
and the observers (to check) use, so neither imports the other's module for it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from .geometry import box_extent_along, pose_from_axes, rotation_matrix
from .panda import MAX_GRASP_WIDTH
from .specs import parse_location

if TYPE_CHECKING:
    from .world import World

ARM_APPROACH_SPEED = 0.08  # m/s
UP = np.array([0.0, 0.0, 1.0])

# Gaze words: (yaw offset, pitch) in degrees in the agent's frame.
GAZE_WORDS = {
    "forward": (0.0, -40.0),
    "up": (0.0, 15.0),
    "down": (0.0, -75.0),
    "left": (60.0, -40.0),
    "right": (-60.0, -40.0),
}


def gaze_for_word(w: "World", agent: str, word: str) -> np.ndarray:
    """Unit gaze vector for a direction word in the agent's frame."""
    dyaw, pitch = GAZE_WORDS[word]
    yaw = w.agent_yaw(agent) + math.radians(dyaw)
    p = math.radians(pitch)
    return np.array([math.cos(p) * math.cos(yaw), math.cos(p) * math.sin(yaw), math.sin(p)])


def point_of(w: "World", text: str) -> np.ndarray | None:
    """An object id, an agent id, "x,y,z" or an xyz_ atom as a world point."""
    if text in w.entities:
        return np.array(w.entities[text].pose.p, dtype=np.float64)
    if text in w.agent_specs:
        return np.array(w.agent_specs[text].eye, dtype=np.float64)
    return parse_location(text)


def toward(w: "World", agent: str, point: np.ndarray) -> np.ndarray:
    v = point - np.array(w.agent_specs[agent].eye)
    n = float(np.linalg.norm(v))
    return v / n if n > 1e-9 else w.gaze[agent]


def gaze_target(w: "World", actor: str, direction: str) -> np.ndarray | None:
    """The gaze for a direction word, an object or agent id, or "x,y,z"; None if unknown."""
    if direction in GAZE_WORDS:
        return gaze_for_word(w, actor, direction)
    point = point_of(w, direction)
    return None if point is None else toward(w, actor, point)


def grasp_plan(w: "World", obj: str):
    """Pre-grasp and grasp TCP poses with their joint solutions, or a failure reason."""
    r = w.robot
    e = w.entities[obj]
    pose = e.pose
    c = np.array(pose.p, dtype=np.float64)
    half = np.array(w.object_specs[obj].size) / 2
    if float(np.linalg.norm(c - r.shoulder())) > w.agent_specs[w.robot_id].reach:
        return f"the {w.spoken(obj)} is out of my reach"
    rot = rotation_matrix(pose.q)
    axes = []
    for i in range(3):
        a = rot[:, i].copy()
        a[2] = 0.0
        n = float(np.linalg.norm(a))
        if n > 0.5:
            a /= n
            axes.append((2 * box_extent_along(pose.q, half, a), i, a))
    if not axes:
        return f"I cannot grasp the {w.spoken(obj)} the way it lies"
    fits = [t for t in axes if t[0] <= MAX_GRASP_WIDTH]
    if not fits:
        return f"the {w.spoken(obj)} is too wide for my gripper"
    # Prefer closing the fingers sideways (across the robot's forward axis), which leaves the
    # object's front and back faces free for another agent's hand; then the narrower side.
    yaw = w.agent_yaw(w.robot_id)
    fwd = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    holder = w.holder_of(obj)
    if holder in w.hands:  # held out by a hand: close on the two faces beside the hand's
        toward_hand = np.array(w.hands[holder].pose().p, dtype=np.float64) - c
        toward_hand[2] = 0.0
        if float(np.linalg.norm(toward_hand)) > 1e-6:
            fwd = toward_hand / np.linalg.norm(toward_hand)
    fits.sort(key=lambda t: (round(abs(float(t[2] @ fwd)), 1), t[0], t[1]))
    _, _, close_axis = fits[0]
    ez = box_extent_along(pose.q, half, UP)
    top, bottom = c[2] + ez, c[2] - ez
    support = w.support_top(c[0], c[1])
    tcp_z = max(top - 0.018, c[2])
    if bottom - support < 0.01:  # resting on a table: keep the finger pads off its surface
        tcp_z = max(tcp_z, support + 0.011)
    point = np.array([c[0], c[1], tcp_z])
    cur_y = rotation_matrix(r.tcp_pose().q)[:, 1]
    signs = (1.0, -1.0) if float(close_axis @ cur_y) >= 0 else (-1.0, 1.0)
    down = np.array([0.0, 0.0, -1.0])
    for s in signs:
        y = close_axis * s
        x = np.cross(y, down)
        grasp = pose_from_axes(point, x, y, down)
        pre = pose_from_axes(point + UP * 0.10, x, y, down)
        q_pre = r.ik(pre, r.arm_target)
        if q_pre is None:
            continue
        line = r.plan_line(grasp, w.dt, ARM_APPROACH_SPEED, start=pre, q_start=q_pre)
        if line is None:
            continue
        return q_pre, line
    return f"the {w.spoken(obj)} is out of my reach"
