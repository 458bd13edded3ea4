"""Belief objects per object id (section 4.3): type, colour, shape, pose; percepts merge in."""

from __future__ import annotations

import math
from typing import Iterable, Mapping

import msgspec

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


class Belief(msgspec.Struct, frozen=True):
    """What the robot believes about one object (one fiducial tag)."""

    id: str
    type: str = ""
    colour: str = ""
    shape: str = ""
    position: Position = (0.0, 0.0, 0.0)
    orientation: float = 0.0
    time: float = 0.0

    @property
    def label(self) -> str:
        """Spoken name: 'the blue block', 'tag 17'."""
        return describe(self)


class Beliefs(msgspec.Struct, frozen=True):
    """The belief set B, sorted by object id."""

    objects: tuple[Belief, ...] = ()

    def get(self, object_id: str) -> Belief | None:
        """The belief about `object_id`, if any."""
        for b in self.objects:
            if b.id == object_id:
                return b
        return None

    def positions(self) -> dict[str, Position]:
        """Object id → position, inserted in sorted id order."""
        return {b.id: b.position for b in self.objects}

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(b.id for b in self.objects)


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


def describe(belief: Belief) -> str:
    """The spoken noun phrase for an object."""
    if belief.type == "tag" or not (belief.colour or belief.shape or belief.type):
        return belief.id.replace("_", " ")
    noun = belief.shape or belief.type
    return f"the {belief.colour} {noun}".replace("  ", " ")
