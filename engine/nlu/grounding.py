"""What a noun phrase's modifiers mean in the scene: a relation between two seen objects (the
spatial relation models the placement uses, engine/transparency/relations.py, in the person's
view as placing.py takes it), and size words grounded in the objects' dimensions."""

from __future__ import annotations

import functools

import numpy as np

from engine.transparency import relations as rel
from schemas.references import Percept
from schemas.tasks import Relation

# The placement's relations -> the relation model that decides them in the person's view.
_MODEL = {"next_to": rel.NEXT_TO, "left_of": rel.LEFT_OF, "right_of": rel.RIGHT_OF,
          "in_front_of": rel.BOTTOM_OF, "behind": rel.TOP_OF}
# The person's view from the scene frame (the robot's: x toward the person, y to the robot's left).
_RIGHT, _AWAY = np.array([0.0, 1.0]), np.array([-1.0, 0.0])
ON_REACH_M = 0.06  # "on": within this of the reference's centre on the table plane (or its half-size)
STACK_M = 0.005  # and at least this higher


@functools.lru_cache(maxsize=1)
def _models() -> rel.RelationModels:
    return rel.load_models()


def _view(p: Percept) -> tuple[float, float, float]:
    xy = np.asarray(p.position[:2], float)
    return float(xy @ _RIGHT), float(xy @ _AWAY), 0.0


def related(relation: str, a: Percept, b: Percept) -> bool:
    """Whether `a` stands in `relation` (a placement relation, or above/below) to `b`."""
    if a.id == b.id:
        return False
    reach = max(ON_REACH_M, *(s / 2 for s in b.size[:2])) if b.size else ON_REACH_M
    flat = float(np.hypot(a.position[0] - b.position[0], a.position[1] - b.position[1]))
    if relation == "on":
        return flat <= reach and a.position[2] > b.position[2] + STACK_M
    if relation in ("above", "below"):
        higher = a.position[2] > b.position[2] + STACK_M
        return flat <= 2 * reach and (higher if relation == "above" else b.position[2] > a.position[2] + STACK_M)
    model = _MODEL.get(relation)
    if model is None:
        return False
    return rel.holds(_models(), Relation(model, "a", "b"), {"a": _view(a), "b": _view(b)})


# In a referring expression a relation is said loosely ("the thing next to the knife" is the
# nearest thing, even 25 cm away): when no candidate fits the model, one that fits these does.
LOOSE_NEAR_M = 0.35
_AXIS = {"left_of": (-1, 0), "right_of": (1, 0), "in_front_of": (0, -1), "behind": (0, 1)}


def loosely(relation: str, a: Percept, b: Percept) -> bool:
    """Whether `a` is roughly in `relation` to `b`: within reach of it for next to, mostly on the
    relation's side of it in the person's view for left, right, in front and behind."""
    if a.id == b.id:
        return False
    va, vb = _view(a), _view(b)
    dx, dy = va[0] - vb[0], va[1] - vb[1]
    if relation == "next_to":
        return float(np.hypot(dx, dy)) <= LOOSE_NEAR_M
    axis = _AXIS.get(relation)
    if axis is None:
        return related(relation, a, b)
    along = dx * axis[0] + dy * axis[1]
    across = abs(dx * axis[1] - dy * axis[0])
    return along > 0 and along >= across


def distance(a: Percept, b: Percept) -> float:
    return float(np.hypot(a.position[0] - b.position[0], a.position[1] - b.position[1]))


def measure(p: Percept, what: str) -> float | None:
    """A percept's size on one measure: volume, height, length (the longer side), width; or its
    distance from the robot."""
    if what == "distance":  # from the robot, at the scene frame's origin
        return float(np.hypot(p.position[0], p.position[1]))
    return of_size(p.size, what)


def of_size(size, what: str) -> float | None:
    """A box's (x, y, z extents) size on one measure: volume, height, length (the longer side), width,
    extent (the longest side, standing or lying: what "short" is short of)."""
    if len(size) < 3:
        return None
    x, y, z = (float(v) for v in size[:3])
    return {"volume": x * y * z, "height": z, "length": max(x, y), "width": min(x, y), "extent": max(x, y, z)}.get(what)


COMPARED_MARGIN = 0.05  # "taller than the cup": by more than this share of the cup's height (less is as tall)


def exceeds(mine: float, theirs: float, more: bool) -> bool:
    """Whether a size is more (or less) than another by more than the margin."""
    return mine > theirs * (1 + COMPARED_MARGIN) if more else mine < theirs * (1 - COMPARED_MARGIN)


def by_size(percepts: list[Percept], what: str, more: bool) -> list[Percept]:
    """The percepts in order of the measure, the most first when `more`; those without a size left out."""
    sized = [(m, p.id, p) for p in percepts if (m := measure(p, what)) is not None]
    sized.sort(key=lambda t: (-t[0], t[1]) if more else (t[0], t[1]))
    return [p for _, _, p in sized]


def of_that_size(percepts: list[Percept], what: str, more: bool) -> list[Percept]:
    """The percepts a plain size word fits as a class ("the big ones", "a small block"): those on
    its side of the widest gap between the sizes (by ratio), all of them when they are one size;
    those without a size left out."""
    ordered = by_size(percepts, what, more)
    values = [measure(p, what) for p in ordered]
    if len(ordered) < 2 or min(values) <= 0:  # type: ignore[type-var]
        return ordered
    ratios = [max(a, b) / min(a, b) for a, b in zip(values, values[1:])]  # type: ignore[type-var]
    widest = max(ratios)
    if widest <= 1 + SAME_SIZE:
        return ordered
    cut = ratios.index(widest)
    within = ratios[: len(ordered) // 2]  # the big ones are the few, when a clear gap leaves them so
    if cut >= len(within) and within and max(within) >= CLEAR_GAP:
        cut = within.index(max(within))
    return ordered[: cut + 1]


SAME_SIZE = 0.05  # sizes within this share of each other are one size
CLEAR_GAP = 1.5  # a gap of this ratio parts the big from the rest
