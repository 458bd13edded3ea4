"""Inputs: facts from outside the engine, each in an `Input` envelope.

An input's `kind` (its tag) is also the last part of its bus key `teachbus/<session>/in/<kind>`.
`input_id` is a positive integer that rises per source; the engine accepts each once.
`time_ns` is the sender's simulated time (0: the sender has no clock; the engine's clock applies).
"""

from __future__ import annotations

import hashlib
import re
from typing import Annotated, Iterable, Iterator, Literal, Union

import msgspec

from schemas import SCHEMA_VERSION
from schemas.scripts import Script
from schemas.terms import Predicate, Term

# Names (sources, ids, types, colours, primitives) become atoms of logic terms, so they must
# match NAME_PATTERN; `first_bad_name` checks that after decoding (a schema pattern would make
# every decode, replay included, four times slower).
NAME_PATTERN = re.compile(r"[A-Za-z0-9_.\-?]+")
Name = Annotated[str, msgspec.Meta(min_length=1, max_length=128)]
Text = Annotated[str, msgspec.Meta(max_length=4096)]
Coordinate = Annotated[float, msgspec.Meta(ge=-1.0e4, le=1.0e4)]  # rejects NaN and infinities too
Pose = tuple[Coordinate, Coordinate, Coordinate, Coordinate, Coordinate, Coordinate, Coordinate]
Size = tuple[Coordinate, Coordinate, Coordinate]
# Every integer fits the journal: MCAP's log_time and publish_time are unsigned 64 bits, and
# the engine adds timeouts to times, so integers stay within a signed 64-bit range.
INT_MAX = (1 << 63) - 1
Count = Annotated[int, msgspec.Meta(ge=0, le=INT_MAX)]
Names = Annotated[tuple[Name, ...], msgspec.Meta(max_length=64)]


class Body(msgspec.Struct, frozen=True, tag_field="kind", forbid_unknown_fields=True, gc=False):
    """Base of every input body; the tag names its kind."""


class Utterance(Body, tag="utterance"):
    speaker: Name
    text: Text


class ObjectPercept(msgspec.Struct, frozen=True, forbid_unknown_fields=True, gc=False):
    id: Name
    type: Name
    colour: Name
    size: Size
    pose: Pose  # x, y, z, qw, qx, qy, qz in the scene frame


class LinkPose(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    name: Name  # e.g. panda_link3
    pose: Pose  # in the scene frame


class AgentPercept(msgspec.Struct, frozen=True, forbid_unknown_fields=True, omit_defaults=True, gc=False):
    id: Name
    kind: Name  # robot | human
    name: Name
    pose: Pose  # of the agent's hand or gripper
    # The robot's links, when the simulation exposes them (for Foxglove's transforms); empty
    # links are left out of the encoding, so records without them encode as before.
    links: Annotated[tuple[LinkPose, ...], msgspec.Meta(max_length=64)] = ()


class Percepts(Body, tag="percepts"):
    objects: Annotated[tuple[ObjectPercept, ...], msgspec.Meta(max_length=1024)] = ()
    agents: Annotated[tuple[AgentPercept, ...], msgspec.Meta(max_length=64)] = ()


class ActionResult(Body, tag="action_result"):
    request_id: Count
    ok: bool
    reason: Text = ""


class ObservationResult(Body, tag="observation_result"):
    request_id: Count
    holds: bool


# An advert's conditions are terms (`schemas.terms`: `["p","holding",[["v","?actor"],["v","?object"]]]`),
# as the goal manager checks them; their names are checked as every name of an input is (`first_bad_name`),
# and how deep they nest by `TERM_DEPTH` (version 8 and before: their text, parsed where used).
Terms = Annotated[tuple[Term, ...], msgspec.Meta(max_length=64)]
TERM_DEPTH = 8  # nested predicates in an advert's term: not(holding(?actor,?object)) is 2


class PrimitiveSpec(msgspec.Struct, frozen=True, forbid_unknown_fields=True, gc=False):
    name: Name
    args: Names  # "?actor", "?object", "?direction"
    preconditions: Terms = ()  # holding(?actor,?object)
    effects: Terms = ()  # not(holding(?actor,?object))


class ObserverSpec(msgspec.Struct, frozen=True, forbid_unknown_fields=True, gc=False):
    predicate: Predicate  # the facts it observes, as a pattern: touching(?x,?y)


class ConsultantSpec(msgspec.Struct, frozen=True, forbid_unknown_fields=True, gc=False):
    name: Name  # e.g. "object" (vision), "agent"
    types: Names = ()
    properties: Names = ()


class Capabilities(Body, tag="capabilities"):
    """An adapter announces what it offers; a new advert from the same adapter replaces the old."""

    adapter: Name
    primitives: Annotated[tuple[PrimitiveSpec, ...], msgspec.Meta(max_length=256)] = ()
    observers: Annotated[tuple[ObserverSpec, ...], msgspec.Meta(max_length=256)] = ()
    consultants: Annotated[tuple[ConsultantSpec, ...], msgspec.Meta(max_length=16)] = ()
    agents: Annotated[tuple[AgentPercept, ...], msgspec.Meta(max_length=64)] = ()


class AdapterLeft(Body, tag="adapter_left"):
    """The engine's shell records that an adapter's liveliness token disappeared."""

    adapter: Name


class Tick(Body, tag="tick"):
    """The simulation clock advanced to the envelope's time_ns."""


class TutorCommand(Body, tag="tutor_command"):
    """A tele-operation command from a tutor driving the robot (seed 001)."""

    command: Name
    args: Annotated[tuple[Name, ...], msgspec.Meta(max_length=16)] = ()


class UnreadScript(msgspec.Struct, frozen=True):
    """A script's text that did not parse where it came from (another engine's answer), kept with why:
    the goal manager journals its rejection."""

    text: Annotated[str, msgspec.Meta(max_length=1 << 18)]
    reason: Text


class Knowledge(Body, tag="knowledge"):
    """Action scripts learned elsewhere: an earlier session's journal, an .asl file, or another robot;
    read where they came from (version 9 and before: their text, parsed by the goal manager's decider)."""

    origin: Text
    # made by the engine only (from a file or another engine's answer, never taken from the bus),
    # so bounded by what a journal record holds well rather than by `max_input_bytes`
    scripts: Annotated[tuple[Script, ...], msgspec.Meta(max_length=4096)] = ()
    unread: Annotated[tuple[UnreadScript, ...], msgspec.Meta(max_length=4096)] = ()



class BodyAction(Body, tag="body_action"):
    """An agent's body acting without the engine asking: a person's scripted or typed action (a
    script's '@human graspObject cup' line), reported by the world that performs it when it
    starts and again when it ends, with its result."""

    agent: Name
    primitive: Name
    args: Annotated[tuple[Annotated[str, msgspec.Meta(max_length=128)], ...], msgspec.Meta(max_length=16)] = ()  # ids, "x,y"
    outcome: Literal["started", "succeeded", "failed"] = "started"
    reason: Text = ""


class Observed(Body, tag="observed"):
    """What the world sees hold now, for the predicates it names over the things it names (its
    agents and objects): every such fact that holds is listed, any other is false. Sent when it changes."""

    predicates: Annotated[tuple[Name, ...], msgspec.Meta(max_length=16)]
    things: Annotated[tuple[Name, ...], msgspec.Meta(max_length=1024)] = ()
    # predicates over the things, holding(self,cup); their names are checked as an advert's are
    # (version 9 and before: their text, parsed where the beliefs were changed)
    facts: Annotated[tuple[Predicate, ...], msgspec.Meta(max_length=4096)] = ()

InputBody = Union[
    Utterance, Percepts, ActionResult, ObservationResult, Capabilities, AdapterLeft, Tick, TutorCommand, Knowledge,
    BodyAction, Observed,
]
INPUT_KINDS: tuple[str, ...] = tuple(sorted(t.__struct_config__.tag for t in InputBody.__args__))


class Input(msgspec.Struct, frozen=True, forbid_unknown_fields=True, gc=False):
    source: Name
    input_id: Annotated[int, msgspec.Meta(ge=1, le=INT_MAX)]
    body: InputBody
    time_ns: Count = 0
    v: Annotated[int, msgspec.Meta(ge=0, le=INT_MAX)] = SCHEMA_VERSION
    # the id space the input's id counts in, chosen by the adapter when it starts: an input of
    # another epoch than its source's last starts a fresh one (`engine.intake`), so no earlier
    # put can take a starting adapter's ids. Unset (never encoded): the one space of journals
    # recorded before epochs, which decode and encode as they were.
    epoch: Annotated[int, msgspec.Meta(ge=1, le=INT_MAX)] | msgspec.UnsetType = msgspec.UNSET

    @property
    def kind(self) -> str:
        return self.body.__struct_config__.tag

    @property
    def id_space(self) -> int:
        """The epoch, or 0 for an input without one."""
        return 0 if self.epoch is msgspec.UNSET else self.epoch


_sha256 = hashlib.sha256
DIGEST_BYTES = 8


def payload_digests(payloads: Iterable[bytes]) -> bytes:
    """What an ack names inputs by (`Ack.digests`): for each payload in turn, the first 64 bits
    of the SHA-256 of the bytes it was published (and journaled) as, end to end. A forger cannot
    make another input with the digest of one it did not write."""
    sha256 = _sha256
    return b"".join([sha256(payload).digest()[:DIGEST_BYTES] for payload in payloads])


class Ack(msgspec.Struct, frozen=True, gc=False):
    """Published on `out/<source>/ack` once an input is journaled and flushed (or was already).

    One ack may stand for `count` inputs of one source accepted in a row: ids `input_id`
    to `input_id + count - 1`, journaled at `seq` to `seq + count - 1` (a stream of percepts
    is acknowledged a batch at a time). `each_ack` gives the acks one by one.

    `digests` names what was taken: the `payload_digests` of the inputs acknowledged, in id
    order, when `seq > 0` (empty for a rejection or a duplicate, which took nothing; one bytes
    value, as a tuple of them cost the ingest figure a third), and `digest_of` gives an input's.
    A sender that finds its id acknowledged with another payload's digest knows another
    publisher's input took that id (`adapters/client.py`). Acks are published, never journaled."""

    source: str
    input_id: Annotated[int, msgspec.Meta(ge=1, le=INT_MAX)]
    seq: Count  # 0 when the input was rejected
    accepted: bool
    reason: str = ""
    quiescent: bool = True  # after this input the engine waits on nothing but other agents
    idle: bool = True  # after this input no goal is running at all
    count: Annotated[int, msgspec.Meta(ge=1, le=INT_MAX)] = 1
    digests: bytes = b""  # an engine before them sent none: such an ack names nothing
    # the id space the input was counted in (`Input.epoch`; 0: the inputs without one). An
    # adapter that began a space of its own (its first id 1) takes no ack of another space as an
    # answer to its inputs: a forged id 1 in another space took none of its ids (issue 30.3).
    epoch: int = 0

    @property
    def last_id(self) -> int:
        return self.input_id + self.count - 1

    def covers(self, input_id: int) -> bool:
        return self.input_id <= input_id < self.input_id + self.count

    def digest_of(self, input_id: int) -> bytes:
        """The digest of input `input_id`'s payload (b"" if the ack names none)."""
        at = (input_id - self.input_id) * DIGEST_BYTES
        return self.digests[at:at + DIGEST_BYTES]

    def of(self, input_id: int) -> "Ack":
        """The ack of one input this ack covers."""
        if self.count == 1:
            return self
        return self.part(input_id, 1)

    def part(self, input_id: int, count: int) -> "Ack":
        """The ack of the `count` inputs from `input_id` on, which this ack covers."""
        at = input_id - self.input_id
        return msgspec.structs.replace(self, input_id=input_id, seq=self.seq + at if self.seq else 0, count=count,
                                       digests=self.digests[at * DIGEST_BYTES:(at + count) * DIGEST_BYTES])


def each_ack(acks: Iterable[Ack]) -> list[Ack]:
    """Acks one input at a time, an ack of several inputs taken apart."""
    return [ack.of(i) for ack in acks for i in range(ack.input_id, ack.input_id + ack.count)]


def _names(record: Input) -> Iterator[str]:
    yield record.source
    b = record.body
    if isinstance(b, Utterance):
        yield b.speaker
    elif isinstance(b, Percepts):
        for o in b.objects:
            yield o.id
            yield o.type
            yield o.colour
        for a in b.agents:
            yield a.id
    elif isinstance(b, Capabilities):
        yield b.adapter
        for p in b.primitives:
            yield p.name
            yield from p.args
            for term in p.preconditions + p.effects:
                yield from _term_names(term)
        for o in b.observers:
            yield from _term_names(o.predicate)
        for a in b.agents:
            yield a.id
    elif isinstance(b, AdapterLeft):
        yield b.adapter
    elif isinstance(b, TutorCommand):
        yield b.command
        yield from b.args
    elif isinstance(b, BodyAction):  # its args are as the script wrote them, places too
        yield b.agent
        yield b.primitive
    elif isinstance(b, Observed):
        yield from b.predicates
        yield from b.things
        for term in b.facts:
            yield from _term_names(term)


def _term_names(term: Term, depth: int = 1) -> Iterator[str]:
    """A term's names, predicates' too; a predicate below `TERM_DEPTH` others yields what is no name,
    so that an input nesting deeper is refused, saying so."""
    if not isinstance(term, Predicate):
        yield term.name
    elif depth > TERM_DEPTH:
        yield f"{term.name}(...) nested more than {TERM_DEPTH} deep"
    else:
        yield term.name
        for arg in term.args:
            yield from _term_names(arg, depth + 1)


def first_bad_name(record: Input) -> str | None:
    """The first name in an input that could not stand in a logic term, if any (pure; the
    engine keeps the names it found good in a bounded cache, `engine.names`)."""
    match = NAME_PATTERN.fullmatch
    for name in _names(record):
        if match(name) is None:
            return name
    return None
