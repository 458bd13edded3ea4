"""Where an agent looks, what the robot can grasp and how it sets an object down at a place:
geometry that both the primitives (to act) and the observers (to check) use, so neither
imports the other's module for it.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np
import sapien

from .geometry import box_extent_along, pose_from_axes, rotation_matrix, yaw_quat
from .panda import FINGER_OPEN, MAX_GRASP_WIDTH
from .specs import parse_location, pointed_location
from .support import PLACE_GAP, crowded_by, gripper_blocker, half_height, reaches_place, rest_height, square_footprint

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


def place_point(w: "World", actor: str, obj: str, location: str) -> np.ndarray | str:
    """Where obj's centre is let go when the robot sets it down at location ("x,y", "x,y,z",
    an xyz_ atom, "pointed", or an object id: on top of that object), or why it cannot be.

    The object rests on whatever is highest under the place: the table, or an object there
    (so "x,y" over the plate puts it on the plate, as an object id does); a given z is not
    needed to find that, so it is not used."""
    if location == obj:
        return f"I cannot put the {w.spoken(obj)} on itself"
    if location == "pointed":
        location = pointed_location({a: v for a, v in w.pointing.items() if a != actor}) or ""
    if location in w.agent_specs:
        return f"I can put the {w.spoken(obj)} on the table or on something, not on {w.agent_specs[location].name}"
    if location in w.entities and w.holder_of(location) is not None:
        return f"I cannot put the {w.spoken(obj)} on the {w.spoken(location)} while it is held"
    point = point_of(w, location) if location else None
    if point is None:
        return f"I do not know where {location or 'that'} is"
    x, y = float(point[0]), float(point[1])
    rest = rest_height(w.support_top(x, y), _resting_boxes(w, obj), x, y)
    if rest == -math.inf:
        return "there is no table there"
    pose = w.entities[obj].pose
    half = np.array(w.object_specs[obj].size) / 2
    centre = np.array([x, y, rest + box_extent_along(pose.q, half, UP)])
    if not reaches_place(w.agent_specs[actor], centre):
        return out_of_reach(w, location)
    crowd = crowded_by((centre, rotation_matrix(pose.q), half), rest, zip(_resting_ids(w, obj), _resting_boxes(w, obj)))
    if crowd is not None:
        return knocking(w.spoken(obj), w.spoken(crowd))
    return centre + UP * PLACE_GAP


def knocking(what: str, other: str) -> str:
    return f"I cannot put the {what} there without knocking the {other}"


def out_of_reach(w: "World", location: str) -> str:
    return f"the {w.spoken(location)} is out of my reach" if location in w.entities else "I cannot reach that place"


def _resting_ids(w: "World", obj: str) -> list[str]:
    """Every other object that is not held: what obj may be set down on, or knock."""
    return [oid for oid in sorted(w.entities) if oid != obj and w.holder_of(oid) is None]


def _resting_boxes(w: "World", obj: str):
    """The boxes of `_resting_ids`: centre, rotation and half extents."""
    for oid in _resting_ids(w, obj):
        pose = w.entities[oid].pose
        yield np.array(pose.p, dtype=np.float64), rotation_matrix(pose.q), np.array(w.object_specs[oid].size) / 2


def tcp_at(w: "World", q: np.ndarray) -> sapien.Pose:
    """The world pose of the robot's TCP with the arm at joints q (forward kinematics)."""
    r = w.robot
    r.pin.compute_forward_kinematics(np.concatenate([q, [FINGER_OPEN, FINGER_OPEN]]))
    return r.base * r.pin.get_link_pose(r.tcp_index)


CARRY_CLEARANCE = 0.03  # a carried object passes this far above the tops of the others


def carry_plan(w: "World", obj: str, centre: np.ndarray, tcp: sapien.Pose, q: np.ndarray, held_at: np.ndarray,
               speed: float) -> list[list[np.ndarray]] | str | None:
    """Arm targets carrying obj, held at held_at with the TCP at (tcp, q), up, across above
    the other objects and down until its centre is at `centre`; the other object the gripper
    would knock there (as a sentence); None if the arm cannot get there.

    The way down is a straight line with the gripper pointing down; where the gripper would
    hit another object on it, an object with a square footprint is turned a quarter on the way
    (the gripper then closes along the other axis)."""
    r = w.robot
    offset = held_at - np.array(tcp.p, dtype=np.float64)  # from the TCP to the object's centre
    goal = centre - offset
    half = np.array(w.object_specs[obj].size) / 2
    obj_q = w.entities[obj].pose.q
    half_h = box_extent_along(obj_q, half, UP)
    tops = [float(c[2]) + half_height(rot, h) for c, rot, h in _resting_boxes(w, obj)]
    clear = max([w.support_top(float(goal[0]), float(goal[1]))] + tops) + CARRY_CLEARANCE
    low = max(float(tcp.p[2]), float(goal[2])) + 0.05
    blocker = None
    for turn in _turns(obj_q, half):
        down_q = (sapien.Pose([0, 0, 0], yaw_quat(turn)) * sapien.Pose([0, 0, 0], list(tcp.q))).q
        width = 2 * box_extent_along(obj_q, half, rotation_matrix(tcp.q)[:, 1])
        blocker = in_the_way(w, obj, goal, rotation_matrix(down_q), width)
        if blocker is not None:
            continue
        for carry_z in (max(low, clear + half_h - float(offset[2])), low):
            ways = [sapien.Pose([tcp.p[0], tcp.p[1], carry_z], list(tcp.q)),
                    sapien.Pose([goal[0], goal[1], carry_z], list(tcp.q)),
                    sapien.Pose([goal[0], goal[1], carry_z], list(down_q)),
                    sapien.Pose(list(goal), list(down_q))]
            plan = _segments(r, w.dt, speed, tcp, q, ways)
            if plan is not None:
                return plan
    return None if blocker is None else knocking(w.spoken(obj), w.spoken(blocker))


def _turns(obj_q, half: np.ndarray) -> tuple[float, ...]:
    """Quarter turns about the vertical that leave the object's footprint as it is."""
    return (0.0, math.pi / 2, -math.pi / 2) if square_footprint(rotation_matrix(obj_q), half) else (0.0,)


def in_the_way(w: "World", obj: str, tcp_at_goal: np.ndarray, tcp_rot: np.ndarray, width: float) -> str | None:
    """The first other object the gripper would touch holding obj (its fingers `width` apart)
    with the TCP at tcp_at_goal, pointing down and turned as tcp_rot, or None."""
    return gripper_blocker(tcp_at_goal, tcp_rot[:, 1], width, zip(_resting_ids(w, obj), _resting_boxes(w, obj)))


def _segments(r, dt: float, speed: float, start: sapien.Pose, q: np.ndarray, ways: list[sapien.Pose]):
    """Arm targets from start (joints q) through the poses `ways`: up and down in straight
    lines; across and turning in a line where one exists, else in joint space; None if IK fails."""
    out = []
    here = start
    for k, pose in enumerate(ways):
        if float(np.linalg.norm(np.array(pose.p) - np.array(here.p))) < 1e-4 and np.allclose(pose.q, here.q, atol=1e-6):
            continue
        turning = not np.allclose(pose.q, here.q, atol=1e-6)
        seg = None if turning else r.plan_line(pose, dt, speed, start=here, q_start=q)
        if seg is None and k in (1, 2):
            q_end = r.ik(pose, q)
            seg = r.plan_joint(q_end, dt, q_from=q) if q_end is not None else None
        if seg is None:
            return None
        out.append(seg)
        q, here = seg[-1], pose
    return out
