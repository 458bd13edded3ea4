"""Plain value types the world hands out: object and agent states, action results, capabilities."""

from __future__ import annotations

from dataclasses import dataclass, field

from schemas.terms import Predicate, Term

Pose7 = tuple[float, float, float, float, float, float, float]  # x, y, z, qw, qx, qy, qz


@dataclass(frozen=True)
class ObjectState:
    """A scene object as perceived: id, type, colour, size (full box dims, m) and pose."""

    id: str
    type: str
    colour: str
    size: tuple[float, float, float]
    pose: Pose7


@dataclass(frozen=True)
class AgentState:
    """An agent: id, kind (robot|human), spoken name, and the pose of its hand or gripper."""

    id: str
    kind: str
    name: str
    pose: Pose7


@dataclass(frozen=True)
class ActionResult:
    """Outcome of a started primitive; reason is a sentence a robot can say when ok is False."""

    ok: bool
    reason: str = ""


@dataclass(frozen=True)
class PrimitiveSpec:
    """A primitive's signature with its preconditions and effects as terms (`schemas.terms`)."""

    name: str
    args: tuple[tuple[str, str], ...]
    preconditions: tuple[Term, ...] = ()
    effects: tuple[Term, ...] = ()


@dataclass(frozen=True)
class ObserverSpec:
    """An observable predicate such as touching(?x,?y) with a one-line description."""

    predicate: Predicate
    description: str


@dataclass(frozen=True)
class Capabilities:
    """What the world offers: primitives and observers."""

    primitives: tuple[PrimitiveSpec, ...] = field(default_factory=tuple)
    observers: tuple[ObserverSpec, ...] = field(default_factory=tuple)
