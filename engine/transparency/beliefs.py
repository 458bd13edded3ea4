"""Belief objects per object id (section 4.3): type, colour, shape, pose; percepts merge in."""

from __future__ import annotations

import math
from typing import Iterable, Mapping

import msgspec
from schemas.tasks import Belief, Beliefs, describe  # noqa: F401 - the studies take describe here

Position = tuple[float, float, float]


class Percept(msgspec.Struct, frozen=True):
    """One observation of a tagged object; None fields were not observed."""

    id: str
    type: str | None = None
    colour: str | None = None
    shape: str | None = None
    position: Position | None = None
    orientation: float | None = None
    time: float = 0.0


def _merge_one(old: Belief | None, p: Percept) -> Belief:
    base = old or Belief(id=p.id)
    changes = {
        f: getattr(p, f)
        for f in ("type", "colour", "shape", "position", "orientation")
        if getattr(p, f) is not None
    }
    if "position" in changes:
        changes["position"] = tuple(float(v) for v in changes["position"])
    return msgspec.structs.replace(base, time=max(base.time, p.time), **changes)


def merge(beliefs: Beliefs, percepts: Iterable[Percept]) -> Beliefs:
    """Merge a percept set into the beliefs: newer observed fields replace older ones."""
    by_id = {b.id: b for b in beliefs.objects}
    for p in percepts:
        by_id[p.id] = _merge_one(by_id.get(p.id), p)
    return Beliefs(objects=tuple(by_id[k] for k in sorted(by_id)))


def from_positions(positions: Mapping[str, Position], kinds: Mapping[str, Mapping[str, str]] | None = None) -> Beliefs:
    """Beliefs for a kinematic world: positions plus optional type/colour/shape per id."""
    kinds = kinds or {}
    objects = []
    for oid in sorted(positions):
        k = kinds.get(oid, {})
        objects.append(Belief(
            id=oid, type=k.get("type", ""), colour=k.get("colour", ""), shape=k.get("shape", ""),
            position=tuple(float(v) for v in positions[oid]),
        ))
    return Beliefs(objects=tuple(objects))


def displacement(before: Belief, after: Belief) -> float:
    """How far an object's pose changed: translation in metres plus 0.05 m per radian turned."""
    d = math.dist(before.position, after.position)
    turn = abs(math.remainder(after.orientation - before.orientation, 2 * math.pi))
    return d + 0.05 * turn


