"""What the robot believes about the world: objects and agents from percepts, facts, and
which adapters offer which primitives, observers and consultants."""

from __future__ import annotations

import msgspec

from engine.fold import SnapshotForm, Subsystem
from schemas import events, inputs
from schemas.terms import Predicate, Term

NAME = "world"


class World(msgspec.Struct, frozen=True):
    objects: dict[str, inputs.ObjectPercept] = {}
    agents: dict[str, inputs.AgentPercept] = {}
    adapters: dict[str, inputs.Capabilities] = {}
    # believed fact (a predicate over things) -> how it came to be believed; in no meaningful order
    # (a snapshot writes them in `fact_order`), so whoever lists them sorts them by `fact_order`
    facts: dict[Term, str] = {}


def initial() -> World:
    return World()


class Fact(msgspec.Struct, frozen=True, array_like=True):
    """A believed fact and how it came to be believed."""

    term: Term
    how: str


class WorldSnapshot(msgspec.Struct, frozen=True):
    """The world as a snapshot writes it: JSON keys must be text, so the facts are pairs in text order."""

    objects: dict[str, inputs.ObjectPercept] = {}
    agents: dict[str, inputs.AgentPercept] = {}
    adapters: dict[str, inputs.Capabilities] = {}
    facts: tuple[Fact, ...] = ()


def _to_snapshot(world: World) -> WorldSnapshot:
    facts = tuple(Fact(term, world.facts[term]) for term in sorted(world.facts, key=fact_order))
    return WorldSnapshot(world.objects, world.agents, world.adapters, facts)


def _from_snapshot(snapshot: WorldSnapshot) -> World:
    return World(snapshot.objects, snapshot.agents, snapshot.adapters, {f.term: f.how for f in snapshot.facts})


def held_by(world: World, agent: str) -> tuple[str, ...]:
    """The objects `agent` is believed to hold (`holding(agent,X)` facts), in id order."""
    held = []
    for fact in world.facts:
        if isinstance(fact, Predicate) and fact.name == "holding" and fact.arity == 2 and str(fact.args[0]) == agent:
            held.append(str(fact.args[1]))
    return tuple(sorted(held))


def fact_order(fact: Term) -> str:
    """Facts in the order of their text form, as the journal has always listed them."""
    return str(fact)


# --- folds -------------------------------------------------------------------------------
def _percepts(world: World, seq: int, time_ns: int, record: inputs.Input) -> World:
    return _percepts_run(world, [(seq, time_ns, record)])


def _percepts_run(world: World, run) -> World:
    """The latest percept of each object and agent seen in a run of percepts, copying the
    belief once for the whole run. A body that is the one before it (a scene at rest, read
    back from a journal: `replay.decoding`) changes nothing and is passed over."""
    objects = dict(world.objects)
    agents = None
    last = None
    for _, _, record in run:
        body: inputs.Percepts = record.body
        if body is last:
            continue
        last = body
        for o in body.objects:
            objects[o.id] = o
        if body.agents:
            if agents is None:
                agents = dict(world.agents)
            for a in body.agents:
                agents[a.id] = a
    return World(objects, world.agents if agents is None else agents, world.adapters, world.facts)


def _capabilities(world: World, seq: int, time_ns: int, record: inputs.Input) -> World:
    body: inputs.Capabilities = record.body
    adapters = dict(world.adapters)
    adapters[body.adapter] = body
    agents = dict(world.agents)
    for a in body.agents:
        agents[a.id] = a
    return World(world.objects, agents, adapters, world.facts)


def _withdrawal(world: World, seq: int, time_ns: int, event: events.AdapterWithdrawn) -> World:
    name = event.adapter
    if name not in world.adapters:
        return world
    adapters = {k: v for k, v in world.adapters.items() if k != name}
    return World(world.objects, world.agents, adapters, world.facts)


def _facts_changed(world: World, seq: int, time_ns: int, event: events.FactsChanged) -> World:
    facts = {k: v for k, v in world.facts.items() if k not in event.removed}
    for fact in event.added:
        facts[fact] = event.how
    return World(world.objects, world.agents, world.adapters, facts)


FOLDS = {
    inputs.Percepts: _percepts,
    inputs.Capabilities: _capabilities,
    events.AdapterWithdrawn: _withdrawal,
    events.FactsChanged: _facts_changed,
}
RUN_FOLDS = {inputs.Percepts: _percepts_run}


# --- deciders ----------------------------------------------------------------------------
def _advertised(world: World, name: str) -> tuple[tuple[str, ...], tuple[Predicate, ...]]:
    caps = world.adapters.get(name)
    if caps is None:
        return (), ()
    return tuple(p.name for p in caps.primitives), tuple(o.predicate for o in caps.observers)


def _joined(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    primitives, observers = _advertised(state.world, record.body.adapter)
    return [events.AdapterJoined(cause=seq, adapter=record.body.adapter, primitives=primitives, observers=observers)]


def _withdrawn(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    primitives, observers = _advertised(state.world, record.body.adapter)
    return [events.AdapterWithdrawn(cause=seq, adapter=record.body.adapter, primitives=primitives, observers=observers)]


def _observed(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    """Beliefs follow the world: a believed fact of a predicate the world reported on, over
    things it reported on, that it no longer sees is retracted; what it sees is believed."""
    return belief_changes(state.world, record.body, seq)


def belief_changes(world: World, report: inputs.Observed, seq: int) -> list:
    covered = frozenset(report.predicates)
    known = frozenset(report.things)
    seen = {term for term in report.facts if _about(term, covered, known)}
    removed = tuple(fact for fact in sorted(world.facts, key=fact_order) if fact not in seen and _about(fact, covered, known))
    added = tuple(fact for fact in sorted(seen, key=fact_order) if fact not in world.facts)
    if not removed and not added:
        return []
    return [events.FactsChanged(cause=seq, added=added, removed=removed, how="observed")]


def _about(term: Term, predicates: frozenset[str], things: frozenset[str]) -> bool:
    """Whether a fact is one of `predicates` over `things` only (a report speaks for no other)."""
    return (isinstance(term, Predicate) and term.name in predicates and bool(term.args)
            and all(not isinstance(a, Predicate) and str(a) in things for a in term.args))


DECIDERS = {inputs.Capabilities: _joined, inputs.AdapterLeft: _withdrawn, inputs.Observed: _observed}
SUBSYSTEM = Subsystem(name=NAME, initial=initial, folds=FOLDS, run_folds=RUN_FOLDS, deciders=DECIDERS,
                      snapshot_form=SnapshotForm(WorldSnapshot, _to_snapshot, _from_snapshot))


# --- queries -----------------------------------------------------------------------------
def primitive(world: World, name: str) -> tuple[str, inputs.PrimitiveSpec] | None:
    """The adapter offering a primitive of that name, and its spec (adapters in name order)."""
    for adapter in sorted(world.adapters):
        for spec in world.adapters[adapter].primitives:
            if spec.name == name:
                return adapter, spec
    return None


def observer(world: World, predicate: str, arity: int) -> str | None:
    """The adapter that can observe `predicate` with that many arguments, if any."""
    for adapter in sorted(world.adapters):
        for spec in world.adapters[adapter].observers:
            if spec.predicate.name == predicate and spec.predicate.arity == arity:
                return adapter
    return None


def agent_ids(world: World) -> tuple[str, ...]:
    return tuple(sorted(world.agents))
