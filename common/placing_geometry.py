"""Where an object can be set down without knocking another: what it rests on at (x, y), whether
its footprint or the robot's gripper, coming down there, would touch another object.

The one rule the worlds enforce (adapters/tabletop.py, adapters/sim/aim.py for SAPIEN) and the
engine's placement decider (engine/goals/placing.py) looks ahead with, so a point the engine
chooses is one the world accepts. It is part of the contract between the two, like a message's
bounds: both import it, neither imports the other (it sits below both, in `common`).

Boxes are given as (centre, rotation matrix, half extents): the SAPIEN world with its bodies'
poses, the kinematic tabletop and the engine with upright boxes. numpy only.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

Box = tuple[np.ndarray, np.ndarray, np.ndarray]  # centre, 3x3 rotation (columns: box axes), half extents

UP = np.array([0.0, 0.0, 1.0])


def half_height(rotation: np.ndarray, half: np.ndarray) -> float:
    """Half the vertical extent of an oriented box."""
    return float(sum(abs(float(rotation[2, i])) * float(half[i]) for i in range(3)))


def covers(box: Box, x: float, y: float) -> bool:
    """(x, y) lies over the box's footprint (exact for a box lying on a face)."""
    centre, rotation, half = box
    local = rotation.T @ (np.array([x, y, centre[2]]) - centre)
    return all(abs(float(local[i])) <= float(half[i]) + 1e-9 for i in range(3) if abs(float(rotation[2, i])) < 0.5)


def rest_height(table_top: float, boxes: Iterable[Box], x: float, y: float) -> float:
    """Where something set down at (x, y) rests: the fixture top there (-inf: none) or the
    highest top of the given boxes covering (x, y)."""
    best = table_top
    for box in boxes:
        if covers(box, x, y):
            best = max(best, float(box[0][2]) + half_height(box[1], box[2]))
    return best


PLACE_GAP = 0.003  # an object is let go this far above what it will rest on


def crowded_by(box: Box, rest: float, others: Iterable[tuple[str, Box]]) -> str | None:
    """The first of `others` (id, box) that stands higher than `rest` where the box, set down
    on `rest`, would be (its footprint overlaps): it has no room there; None if none does."""
    mine = footprint(box)
    for oid, other in others:
        if float(other[0][2]) + half_height(other[1], other[2]) > rest + 0.002 and rects_overlap(mine, footprint(other)):
            return oid
    return None


Rect = tuple[np.ndarray, np.ndarray, float, float]  # centre (x, y), first axis (unit, 2D), half along it, half across


def footprint(box: Box) -> Rect:
    """The horizontal footprint of a box lying on a face."""
    centre, rotation, half = box
    i, j = sorted(range(3), key=lambda k: (abs(float(rotation[2, k])), k))[:2]  # the two most level axes
    axis = rotation[:2, i] / np.linalg.norm(rotation[:2, i])
    return np.asarray(centre[:2], dtype=np.float64), axis, float(half[i]), float(half[j])


def rects_overlap(a: Rect, b: Rect) -> bool:
    """Two oriented rectangles overlap (separating axis test)."""
    def corners_half(r: Rect, d: np.ndarray) -> float:
        _, u, hu, hv = r
        v = np.array([-u[1], u[0]])
        return abs(float(u @ d)) * hu + abs(float(v @ d)) * hv

    gap = b[0] - a[0]
    for r in (a, b):
        for d in (r[1], np.array([-r[1][1], r[1][0]])):
            if abs(float(gap @ d)) > corners_half(a, d) + corners_half(b, d):
                return False
    return True


# The Panda's gripper about its TCP (measured from its collision shapes), pointing down, in the
# TCP's own x (across the fingers) and y (the way the fingers close):
HAND_HALF_X, HAND_HALF_Y, HAND_ABOVE_TCP = 0.032, 0.104, 0.037  # the hand's housing
FINGER_HALF_X, FINGER_DEPTH, FINGER_BELOW_TCP = 0.011, 0.032, 0.01  # a finger beside the object
SQUARE_M = 0.01  # a footprint this close to square looks the same turned a quarter
GRIPPER_MAX_WIDTH = 0.074  # `panda.MAX_GRASP_WIDTH`, here for the world without SAPIEN
GRASP_BELOW_TOP, GRASP_ABOVE_TABLE = 0.018, 0.011  # where `aim.grasp_plan` puts the TCP


def gripper_blocker(tcp: np.ndarray, close_axis: np.ndarray, width: float, others: Iterable[tuple[str, Box]]) -> str | None:
    """The first of `others` (id, box) the gripper touches with its TCP at `tcp`, pointing
    down, fingers `width` apart along the horizontal `close_axis`; None if it touches none."""
    xy = np.asarray(tcp[:2], dtype=np.float64)
    y_axis = np.asarray(close_axis[:2], dtype=np.float64) / np.linalg.norm(close_axis[:2])
    x_axis = np.array([y_axis[1], -y_axis[0]])
    hand = (xy, x_axis, HAND_HALF_X, HAND_HALF_Y)
    fingers = [(xy + side * y_axis * (width / 2 + FINGER_DEPTH / 2), x_axis, FINGER_HALF_X, FINGER_DEPTH / 2)
               for side in (1.0, -1.0)]
    z = float(tcp[2])
    for oid, box in others:
        top, rect = float(box[0][2]) + half_height(box[1], box[2]), footprint(box)
        if top > z + HAND_ABOVE_TCP and rects_overlap(hand, rect):
            return oid
        if top > z - FINGER_BELOW_TCP and any(rects_overlap(f, rect) for f in fingers):
            return oid
    return None


def square_footprint(rotation: np.ndarray, half: np.ndarray) -> bool:
    """The box lies with a (nearly) square face up: turned a quarter, it covers the same."""
    flat = sorted(float(half[i]) for i in range(3) if abs(float(rotation[2, i])) < 0.5)
    return len(flat) == 2 and 2 * (flat[1] - flat[0]) <= SQUARE_M


def tcp_above_centre(half_h: float) -> float:
    """How far above an upright object's centre the TCP holds it, as `aim.grasp_plan` grasps
    an object lying on the table (its finger pads kept off the table top)."""
    return max(half_h - GRASP_BELOW_TOP, 0.0, GRASP_ABOVE_TABLE - half_h)


def close_axes(half: np.ndarray, forward: np.ndarray) -> list[np.ndarray]:
    """The horizontal axes an upright, axis-aligned box may be gripped across, best first as
    `aim.grasp_plan` chooses: across the agent's forward direction, then the narrower; both
    for a square footprint (the gripper may turn it a quarter)."""
    axes = [(np.array([1.0, 0.0]), 2 * float(half[0])), (np.array([0.0, 1.0]), 2 * float(half[1]))]
    fits = sorted((t for t in axes if t[1] <= GRIPPER_MAX_WIDTH),
                  key=lambda t: (round(abs(float(t[0] @ forward[:2])), 1), t[1]))
    if not fits:
        return []
    square = abs(axes[0][1] - axes[1][1]) <= SQUARE_M
    return [a for a, _ in fits] if square else [fits[0][0]]


def upright_blocker(size, centre, rest: float, others: Iterable[tuple[str, tuple]], forward,
                    margin: float = 0.0) -> str | None:
    """The first of `others` (id, (centre, size) of an upright box) that an upright object of
    `size`, set down with its centre at `centre` on a surface at height `rest`, would land on
    or the robot's gripper (facing `forward`) would touch on every way it may grip it; None if
    it has room. `margin` widens the others, for one who looks ahead of the world.

    `crowded_by` and `gripper_blocker`'s rule for boxes that are all axis-aligned, on floats: their
    axes are unit vectors along x and y, so every product with one is exact and each separating-axis
    test comes down to |gap| > a's extent + b's along x or y, the same sums numpy makes (a placement's
    search for room asks this of hundreds of points; tests/core/test_placing_geometry.py compares)."""
    boxes = [(oid, _Upright(tuple(map(float, c)), (float(s[0]) / 2 + margin, float(s[1]) / 2 + margin, float(s[2]) / 2 + 0.0)))
             for oid, (c, s) in others]
    half = tuple(float(v) / 2 for v in size)
    mine = _Upright(tuple(map(float, centre)), half)
    for oid, other in boxes:  # crowded_by
        if other.top > rest + 0.002 and _overlap(mine.rect, other.rect):
            return oid
    blocker = None
    tcp_z = mine.centre[2] + (PLACE_GAP + tcp_above_centre(half[2]))
    for axis in close_axes(np.asarray(half), np.asarray(forward, dtype=np.float64)):
        blocker = _gripper_blocker((mine.centre[0], mine.centre[1], tcp_z), axis[0] == 1.0, 2 * half[0 if axis[0] == 1.0 else 1], boxes)
        if blocker is None:
            return None
    return blocker


class _Upright:
    """An axis-aligned box: its centre, its top, and its footprint as (x, y, half along x, half along y)."""

    __slots__ = ("centre", "top", "rect")

    def __init__(self, centre: tuple[float, float, float], half: tuple[float, float, float]) -> None:
        self.centre = centre
        self.top = centre[2] + half[2]
        self.rect = (centre[0], centre[1], half[0], half[1])


def _overlap(a: tuple[float, float, float, float], b: tuple[float, float, float, float]) -> bool:
    """`rects_overlap` of two axis-aligned rectangles (x, y, half along x, half along y)."""
    return not (abs(b[0] - a[0]) > a[2] + b[2] or abs(b[1] - a[1]) > a[3] + b[3])


def _gripper_blocker(tcp: tuple[float, float, float], closes_along_x: bool, width: float,
                     boxes: list[tuple[str, _Upright]]) -> str | None:
    """`gripper_blocker` for a gripper closing along x or y among axis-aligned boxes: the hand's
    housing is long the way the fingers close, each finger beside the object on that axis."""
    x, y, z = tcp
    offset = width / 2 + FINGER_DEPTH / 2
    if closes_along_x:
        hand = (x, y, HAND_HALF_Y, HAND_HALF_X)
        fingers = [(x + side * 1.0 * offset, y + side * 0.0 * offset, FINGER_DEPTH / 2, FINGER_HALF_X) for side in (1.0, -1.0)]
    else:
        hand = (x, y, HAND_HALF_X, HAND_HALF_Y)
        fingers = [(x + side * 0.0 * offset, y + side * 1.0 * offset, FINGER_HALF_X, FINGER_DEPTH / 2) for side in (1.0, -1.0)]
    for oid, box in boxes:
        if box.top > z + HAND_ABOVE_TCP and _overlap(hand, box.rect):
            return oid
        if box.top > z - FINGER_BELOW_TCP and any(_overlap(f, box.rect) for f in fingers):
            return oid
    return None
