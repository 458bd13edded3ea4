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

from typing import NamedTuple

import numpy as np

from schemas.references import Percept

MEASURES = ("near", "far", "left", "right", "front", "back")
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


def score(p: Percept, measure: str, anchor: Anchor) -> float:
    """Less is more of the measure: the nearest, the leftmost, the one most in front first."""
    right, ahead = _offset(p, anchor)
    return {"near": float(np.hypot(right, ahead)), "far": -float(np.hypot(right, ahead)),
            "left": right, "right": -right, "front": -ahead, "back": ahead}[measure]


def ranked(percepts: list[Percept], measure: str, anchor: Anchor, rank: int = 1, count: int = 1) -> list[str]:
    """The ids of the `count` candidates from the `rank`-th most of the measure on; those tied
    with the last one taken are kept (the dialogue asks which)."""
    if len(percepts) <= 1 or measure not in MEASURES:
        return [p.id for p in percepts]
    order = sorted(percepts, key=lambda p: (round(score(p, measure, anchor), 3), p.id))
    start = min(rank, len(order)) - 1
    taken = order[start:start + count]
    last = round(score(taken[-1], measure, anchor), 3)
    ties = [p for p in order[start + count:] if round(score(p, measure, anchor), 3) == last]
    return [p.id for p in taken + ties]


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


# A part of a group: the half of it on one side (in the robot's view, as "on the left" is), its
# middle (the ones nearest the group's centre), its outside (the ones furthest from the centre).
PARTS = ("left", "right", "middle", "outside")


def in_part(side: str, candidates: list[Percept], group: list[Percept], anchor: Anchor | None) -> list[str]:
    """The ids of the candidates in that part of the group."""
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
