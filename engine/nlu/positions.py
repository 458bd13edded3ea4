"""Where a seen thing is relative to an agent or another thing, as a noun phrase says it: "the
block to my left", "the cup in front of you", "the block closest to you", "the second block from
the left". An agent's place is where placing takes it to be (engine/goals/placing.py: the robot a
spot in front of its base, a person their hand), and its frame is the viewer's frame placing uses:
the robot looks along +x with its left at +y, a person across the table looks back along -x.

A superlative (`most(MEASURE, x, REF)`, with `rank_N(x)` for "the second ...") orders the
candidates by one measure: near or far (the distance to REF), left or right (across REF's view,
or, of a thing, across the person's view), front or back (along REF's view).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np

from schemas.references import Percept

MEASURES = ("near", "far", "left", "right", "front", "back", "top", "bottom", "top_left", "top_right", "bottom_left",
            "bottom_right", "corner")
# Top and bottom of a layout, as the viewer sees the table: the top its far side ("the top row", "the
# top right block"), the bottom its near side; of things stacked, the highest and the lowest.
# A corner is most both ways: the top right the furthest along far + right.
CORNERS = {"top_left": ("top", "left"), "top_right": ("top", "right"), "bottom_left": ("bottom", "left"),
           "bottom_right": ("bottom", "right")}
STACKED_M = 0.01  # things whose bottoms differ by more than this stand one above another
# A viewer's axes in the scene frame: (its right, the way it looks).
ROBOT_AXES = (np.array([0.0, -1.0]), np.array([1.0, 0.0]))
PERSON_AXES = (np.array([0.0, 1.0]), np.array([-1.0, 0.0]))


class Anchor(NamedTuple):
    """What a position is said from: a place, and the axes of whoever stands there (a thing's
    are the person's: "left of the plate" is as the person sees it)."""

    position: tuple[float, ...]
    axes: tuple[np.ndarray, np.ndarray]
    agent: bool = False


def anchor_of(place: Percept, robot: bool, agent: bool = True) -> Anchor:
    return Anchor(place.position, ROBOT_AXES if robot else PERSON_AXES, agent)


def _offset(p: Percept, anchor: Anchor) -> tuple[float, float]:
    """(to the right, ahead) of `p` from the anchor, in the anchor's view."""
    d = np.asarray(p.position[:2], float) - np.asarray(anchor.position[:2], float)
    right, ahead = anchor.axes
    return float(d @ right), float(d @ ahead)


def score(p: Percept, measure: str, anchor: Anchor, stacked: bool = False) -> float:
    """Less is more of the measure: the nearest, the leftmost, the one most in front first.
    `stacked`: top and bottom are heights (the things stand one above another)."""
    if measure in CORNERS:
        return sum(score(p, m, anchor) for m in CORNERS[measure])
    if measure in ("top", "bottom") and stacked:
        return -_base(p) if measure == "top" else _base(p)
    right, ahead = _offset(p, anchor)
    return {"near": float(np.hypot(right, ahead)), "far": -float(np.hypot(right, ahead)),
            "left": right, "right": -right, "front": -ahead, "back": ahead, "top": -ahead, "bottom": ahead}[measure]


def _base(p: Percept) -> float:
    """The height of a thing's bottom (its centre's, without a size)."""
    return p.position[2] - (p.size[2] / 2 if len(p.size) >= 3 else 0.0)


def stacked(percepts: list[Percept]) -> bool:
    bases = [_base(p) for p in percepts]
    return bool(bases) and max(bases) - min(bases) > STACKED_M


def ranked(percepts: list[Percept], measure: str, anchor: Anchor, rank: int = 1, count: int = 1) -> list[str]:
    """The ids of the `count` candidates from the `rank`-th most of the measure on; those tied
    with the last one taken are kept (the dialogue asks which). "corner": those most of any corner."""
    if len(percepts) <= 1 or measure not in MEASURES:
        return [p.id for p in percepts]
    if measure == "corner":
        ends = {i for corner in CORNERS for i in ranked(percepts, corner, anchor)}
        return [p.id for p in percepts if p.id in ends]
    high = measure in ("top", "bottom") and stacked(percepts)
    order = sorted(percepts, key=lambda p: (round(score(p, measure, anchor, high), 3), p.id))
    start = min(rank, len(order)) - 1
    taken = order[start:start + count]
    last = round(score(taken[-1], measure, anchor, high), 3)
    ties = [p for p in order[start + count:] if round(score(p, measure, anchor, high), 3) == last]
    return [p.id for p in taken + ties]


def best_together(percepts: list[Percept], measures: list[tuple[str, Anchor]]) -> list[str]:
    """The ids of the candidates most of several measures at once ("the block closest to you and
    furthest to the left"): each measure scaled from 0 (the most) to 1 (the least) over the
    candidates, the least sum first; ties kept."""
    if len(percepts) <= 1:
        return [p.id for p in percepts]
    total = {p.id: 0.0 for p in percepts}
    for measure, anchor in measures:
        scores = {p.id: score(p, measure, anchor) for p in percepts}
        low, high = min(scores.values()), max(scores.values())
        for pid, value in scores.items():
            total[pid] += (value - low) / (high - low) if high - low > 1e-9 else 0.0
    best = min(round(v, 3) for v in total.values())
    return [p.id for p in percepts if round(total[p.id], 3) == best]


# Rows of a layout: the things at about the same distance ahead of the viewer, a row wherever the
# next thing is more than `ROW_GAP_M` further; the first row the nearest the viewer ("the first row",
# "the front row"), the last the furthest ("the back row").
ROW_GAP_M = 0.06
ROWS = ("first", "second", "third", "fourth", "last", "middle")


def rows(layout: list[Percept], anchor: Anchor) -> list[list[str]]:
    """The ids of the layout's things, row by row from the viewer."""
    order = sorted(layout, key=lambda p: (round(_offset(p, anchor)[1], 3), p.id))
    out: list[list[str]] = []
    last = None
    for p in order:
        ahead = _offset(p, anchor)[1]
        if last is None or ahead - last > ROW_GAP_M:
            out.append([])
        out[-1].append(p.id)
        last = ahead
    return out


def in_row(which: str, p: Percept, layout: list[Percept], anchor: Anchor) -> bool:
    found = rows(layout, anchor)
    if which == "middle":
        row = found[len(found) // 2] if len(found) % 2 == 1 else []
    elif which == "last":
        row = found[-1] if found else []
    else:
        index = ROWS.index(which) if which in ROWS else -1
        row = found[index] if 0 <= index < len(found) else []
    return p.id in row


# A thing's side in the person's view: "left of the plate" at all, however far in front or behind.
SIDES = ("left_of", "right_of", "in_front_of", "behind")
_THING_SIDE = {"left_of": (-1.0, 0.0), "right_of": (1.0, 0.0), "in_front_of": (0.0, -1.0), "behind": (0.0, 1.0)}


def _along(relation: str, p: Percept, thing: Percept) -> float:
    """How far `p` is on the relation's side of `thing`, in the person's view."""
    right, ahead = _offset(p, anchor_of(thing, robot=False, agent=False))
    side = _THING_SIDE[relation]
    return right * side[0] + ahead * side[1]


def beyond(relation: str, p: Percept, thing: Percept) -> bool:
    return p.id != thing.id and _along(relation, p, thing) > 0


def most_beyond(relation: str, percepts: list[Percept], thing: Percept) -> list[str]:
    order = sorted(percepts, key=lambda p: (-round(_along(relation, p, thing), 3), p.id))
    best = round(_along(relation, order[0], thing), 3)
    return [p.id for p in order if round(_along(relation, p, thing), 3) == best]


# An agent's side, as people say it: "in front of you" is ahead of it and more ahead than
# aside; "to your left" more to its left than ahead or behind of it.
_SIDE = {"in_front_of": (0.0, 1.0), "behind": (0.0, -1.0), "left_of": (-1.0, 0.0), "right_of": (1.0, 0.0)}


def on_side(relation: str, p: Percept, anchor: Anchor) -> bool:
    """Whether `p` is on that side of an agent (in front of it, to its left ...), in its view."""
    right, ahead = _offset(p, anchor)
    side = _SIDE.get(relation)
    if side is None:
        return False
    along = right * side[0] + ahead * side[1]
    across = abs(right * side[1] - ahead * side[0])
    return along > 0 and (relation in ("in_front_of", "behind") or along >= across)


def most_on_side(relation: str, percepts: list[Percept], anchor: Anchor) -> list[str]:
    """Of those on an agent's side, the one most squarely there: for in front of or behind, the
    nearest to the line it looks along; for left or right, the one furthest that way."""
    if relation in ("in_front_of", "behind"):
        key = lambda p: (round(abs(_offset(p, anchor)[0]), 3), p.id)  # noqa: E731
    else:
        key = lambda p: (round(score(p, "left" if relation == "left_of" else "right", anchor), 3), p.id)  # noqa: E731
    order = sorted(percepts, key=key)
    best = [p for p in order if key(p)[0] == key(order[0])[0]] if order else []
    return [p.id for p in best]


# "Between the cup and the plate": across the line from one to the other (not beyond either end),
# and near that line for its length: within `BETWEEN_BAND` of it strictly, twice that loosely.
BETWEEN_BAND = 0.35
APART_M = 0.001  # two things closer than this are at one place: nothing is between them


def between(p: Percept, a: Percept, b: Percept, band: float = BETWEEN_BAND) -> bool:
    if p.id in (a.id, b.id) or a.id == b.id:
        return False
    pa, ab = np.asarray(p.position[:2], float) - np.asarray(a.position[:2], float), np.asarray(b.position[:2], float) - np.asarray(a.position[:2], float)
    length = float(np.hypot(*ab))
    if length < APART_M:
        return False
    along = float(pa @ ab) / length
    aside = abs(float(pa[0] * ab[1] - pa[1] * ab[0])) / length
    return 0.0 < along < length and aside <= band * length


def between_two_of(p: Percept, group: Sequence[Percept], band: float = BETWEEN_BAND) -> bool:
    """Whether `p` is between some two of the group ("between two red blocks"), in the order seen."""
    others = [g for g in group if g.id != p.id]
    return any(between(p, a, b, band) for i, a in enumerate(others) for b in others[i + 1:])


# A part of a group: the half of it on one side (in the robot's view, as "on the left" is), its
# middle (the ones nearest the group's centre), its outside (the ones furthest from the centre).
PARTS = ("left", "right", "middle", "outside", "among")  # among: any one of the group ("the one of the two cups")


def in_part(side: str, candidates: list[Percept], group: list[Percept], anchor: Anchor | None) -> list[str]:
    """The ids of the candidates in that part of the group."""
    if side == "among":
        members = {p.id for p in group}
        return [p.id for p in candidates if p.id in members]
    if len(group) < 2 or side not in PARTS:
        return [p.id for p in candidates]
    if side in ("left", "right"):
        view = anchor or Anchor((0.0, 0.0, 0.0), ROBOT_AXES, True)
        order = sorted(group, key=lambda p: (round(score(p, side, view), 3), p.id))
        half = {p.id for p in order[: (len(order) + 1) // 2]}
        return [p.id for p in candidates if p.id in half]
    centre = np.mean([np.asarray(p.position[:2], float) for p in group], axis=0)
    apart = {p.id: round(float(np.hypot(*(np.asarray(p.position[:2], float) - centre))), 3) for p in candidates}
    if not apart:
        return []
    best = min(apart.values()) if side == "middle" else max(apart.values())
    return [p.id for p in candidates if apart[p.id] == best]


# A part of the table as a landmark ("closest to the opposite end of the table", "nearest the left
# edge of the table", "furthest from the middle of the table"): the table is what things stand on,
# not a thing seen, so a superlative to one of its ends is one along the table in the robot's view
# (as a bare "left" is; its far end is the person's side): closest to the far end is the most far
# (top), furthest from it the most near; to the middle, the distance from the middle of the things
# on it.
TABLE_SPOT = "tableSpot_"
_ALONG_THE_TABLE = {"far": "top", "near": "bottom", "left": "left", "right": "right", "far_left": "top_left",
                    "far_right": "top_right", "near_left": "bottom_left", "near_right": "bottom_right"}
_OPPOSITE = {"top": "bottom", "bottom": "top", "left": "right", "right": "left", "top_left": "bottom_right",
             "bottom_right": "top_left", "top_right": "bottom_left", "bottom_left": "top_right"}


def toward_table_spot(measure: str, spot: str, robot: Anchor, on_table: list[Percept]) -> tuple[str, Anchor] | None:
    """The superlative `measure` (near or far) to a part of the table, as one of the measures
    above and whom it is said from; None for another measure or part."""
    part = spot[len(TABLE_SPOT):] if spot.startswith(TABLE_SPOT) else ""
    if measure not in ("near", "far") or not part:
        return None
    if part == "middle":
        if not on_table:
            return None
        centre = np.mean([np.asarray(p.position[:2], float) for p in on_table], axis=0)
        return measure, Anchor((float(centre[0]), float(centre[1]), 0.0), robot.axes)
    along = _ALONG_THE_TABLE.get(part)
    if along is None:
        return None
    return (along if measure == "near" else _OPPOSITE[along]), robot
