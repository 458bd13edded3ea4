"""Discourse memory for GH-POWER reference resolution, as a value (see `engine.nlu.references`)."""

from __future__ import annotations

import msgspec

from schemas.terms import Term


class Percept(msgspec.Struct, frozen=True, omit_defaults=True):
    id: str
    type: str
    colour: str
    position: tuple[float, float, float]
    size: tuple[float, ...] = ()  # x, y, z extents in metres, when the world says them
    holder: str = ""  # the agent believed to hold it


class Entity(msgspec.Struct, frozen=True, omit_defaults=True):
    ref_id: str
    consultant: str
    properties: tuple[str, ...]
    percept: str | None = None


class Agent(msgspec.Struct, frozen=True, omit_defaults=True):
    id: str
    types: tuple[str, ...]


class Pending(msgspec.Struct, frozen=True, omit_defaults=True):
    """A resolution stopped on an ambiguous reference, waiting for the answer."""

    semantics: Term
    speaker: str
    variable: str
    properties: tuple[str, ...]
    candidates: tuple[str, ...]
    bindings: tuple[tuple[str, str], ...] = ()
    rest: tuple[Term, ...] = ()  # the commands said after it in the same utterance, done once it is answered
    otherwise: tuple[Term, ...] = ()  # "Do you mean pick up the cup?": the commands as said, done on "no"


DEFAULT_AGENTS = (Agent("human", ("human", "person", "agent")), Agent("self", ("robot", "agent")))


class ReferenceState(msgspec.Struct, frozen=True, omit_defaults=True):
    entities: tuple[Entity, ...] = ()
    percepts: tuple[Percept, ...] = ()
    agents: tuple[Agent, ...] = DEFAULT_AGENTS
    focus: tuple[str, ...] = ()
    activated: tuple[str, ...] = ()
    next_object: int = 0
    vision_types: tuple[str, ...] = ()
    pending: Pending | None = None
    group: tuple[str, ...] = ()  # the last several spoken of as one ("both blocks"), for "them" and "the rest"
    # Where each agent is (an agent's id, its place as placing takes it): brought up to date
    # before each resolution and, like the percepts, never journaled.
    places: tuple[Percept, ...] = ()
    # What the robot did, newest last: (actor, primitive, object id), for "the cup that you moved";
    # brought up to date from the dialogue's memory before each resolution and never journaled.
    deeds: tuple[tuple[str, str, str], ...] = ()

    def bound(self, ref_id: str, percept_id: str) -> "ReferenceState":
        """This memory with a reference id grounded in a percept (e.g. after findObject found it)."""
        entities = tuple(msgspec.structs.replace(e, percept=percept_id) if e.ref_id == ref_id else e for e in self.entities)
        return msgspec.structs.replace(self, entities=entities)

    def groundings(self) -> dict[str, str]:
        """Reference id -> the entity (object id) it is bound to, for the bound ones."""
        return {e.ref_id: e.percept for e in self.entities if e.percept is not None}

    def descriptions(self) -> dict[str, tuple[str, ...]]:
        """Reference id -> the words that describe it ("red", "block"), for every object reference."""
        return {e.ref_id: tuple(e.properties) for e in self.entities}
