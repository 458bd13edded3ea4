"""The `contexts` projection (seed 001): demonstrations, learned contexts and goals, the goal
being carried out, what the robot holds and has read, folded from the contexts events.

Each fold records what its event says: no ANOVA, no spreading activation, no network file
(the activation's nodes are named by the value's own `learning.names`, which the journal's
`network_activated` and `goal_selected` events give). The deciders
(`engine.contexts.subsystem`) emit these events and work out their next value by folding them
here (`fold.emit`), so each transition is written once, in this module."""

from __future__ import annotations

import msgspec

from engine import fold
from schemas import events
from schemas.execution import Teleoperation
from schemas.terms import Term
from schemas.contexts import (Carrying, ContextTable, Demonstration, LearningState, NetworkState, Segment, Selected,
                              Sighting)

NAME = "contexts"
CARRY = "carry"  # purpose of a goal-manager goal of carrying out


class Contexts(msgspec.Struct, frozen=True):
    """The subsystem's projection."""

    learning: LearningState
    robot: tuple[float, float] = (0.0, 0.0)
    holding: str | None = None
    label: str | None = None  # the tutor's name for the context the next command starts
    sightings: tuple[Sighting, ...] = ()
    tables: tuple[ContextTable, ...] = ()  # the last contexts_learned tables
    selected: Selected | None = None
    carrying: Carrying | None = None  # the selected goal being carried out
    teleop: tuple[tuple[int, Term, str], ...] = ()  # (goal id, goal, tutor) of tele-operation goals still running
    released: str | None = None  # what the last tele-operation command let go of (a release)
    # The tele-operation goal whose end was folded last (goal id, goal, tutor): the deciders on
    # that goal_succeeded / goal_failed run after its fold took it out of `teleop`.
    teleop_ended: tuple[int, Term, str] | None = None
    # The running context's conditions at the last check that came out differently
    # (context_checked): (context, satisfied, gripper_ok, attention).
    checked: tuple[str, bool, bool, str] | None = None
    checked_ns: int = 0  # when that check came out so (a result must hold a while before it cuts a step short)
    # The step being cut short (context_preempted): (goal id, because, the goal to run instead);
    # when that goal ends cancelled, the next context is chosen.
    preempted: tuple[int, str, str] | None = None


def initial() -> Contexts:
    """Nothing demonstrated, nothing learned, no network named yet (its first activation names it)."""
    return Contexts(learning=LearningState(names=(), network=NetworkState(time_ns=0)))


def named(learning: LearningState, names: tuple[str, ...]) -> LearningState:
    """The learning state with the network's node names an event gives (none given: as it was)."""
    return msgspec.structs.replace(learning, names=names) if names else learning


# --- the learning state's transitions ----------------------------------------------------------
def demonstration_started(state: LearningState, goal: str, time_ns: int) -> LearningState:
    """What a demonstration's start records: a fresh network (nothing activated) and an empty demonstration."""
    return msgspec.structs.replace(state, network=NetworkState(time_ns=time_ns), current=Demonstration(goal=goal))


def _close_segment(seg: Segment, time_ns: int) -> Segment:
    return seg if seg.end_ns is not None else msgspec.structs.replace(seg, end_ns=time_ns)


def context_begun(state: LearningState, context: str, action: str, time_ns: int) -> LearningState:
    """A new context of the demonstration in progress: the open one closes at `time_ns` and the
    new one starts there (no demonstration in progress: nothing changes)."""
    demo = state.current
    if demo is None:
        return state
    segs = demo.segments
    if segs:
        segs = segs[:-1] + (_close_segment(segs[-1], time_ns),)
    segs = segs + (Segment(context=context, action=action, start_ns=time_ns),)
    return msgspec.structs.replace(state, current=msgspec.structs.replace(demo, segments=segs))


def activated(state: LearningState, network: NetworkState) -> LearningState:
    """The network after a read-out and, while a context is being taught (the demonstration's
    last segment open), its activation as one sample of that context."""
    demo = state.current
    if demo is None or not demo.segments or demo.segments[-1].end_ns is not None:
        return msgspec.structs.replace(state, network=network)
    last = demo.segments[-1]
    last = msgspec.structs.replace(last, samples=last.samples + ((network.nodes, network.activation),))
    demo = msgspec.structs.replace(demo, segments=demo.segments[:-1] + (last,))
    return msgspec.structs.replace(state, network=network, current=demo)


def end_demonstration(state: LearningState, time_ns: int) -> LearningState:
    """Finish the demonstration in progress."""
    demo = state.current
    if demo is None:
        raise ValueError("no demonstration in progress")
    segs = tuple(_close_segment(s, time_ns) for s in demo.segments)
    done = msgspec.structs.replace(demo, segments=segs, end_ns=time_ns)
    return msgspec.structs.replace(state, demonstrations=state.demonstrations + (done,), current=None)


# --- folds: each records what its event says -------------------------------------------------
def _with_learning(value: Contexts, learning: LearningState, **changes) -> Contexts:
    return msgspec.structs.replace(value, learning=learning, **changes)


def _demonstration_started(value: Contexts, seq: int, time_ns: int, event: events.DemonstrationStarted) -> Contexts:
    return _with_learning(value, demonstration_started(value.learning, event.goal, time_ns), label=None)


def _context_demonstrated(value: Contexts, seq: int, time_ns: int, event: events.ContextDemonstrated) -> Contexts:
    return _with_learning(value, context_begun(value.learning, event.context, event.action, time_ns))


def _network_activated(value: Contexts, seq: int, time_ns: int, event: events.NetworkActivated) -> Contexts:
    return _with_learning(value, activated(named(value.learning, event.names), event.network), robot=tuple(event.robot),
                          sightings=event.sightings)


def _demonstration_recorded(value: Contexts, seq: int, time_ns: int, event: events.DemonstrationRecorded) -> Contexts:
    if value.learning.current is None:
        return value
    return _with_learning(value, end_demonstration(value.learning, time_ns), label=None)


def _contexts_learned(value: Contexts, seq: int, time_ns: int, event: events.ContextsLearned) -> Contexts:
    """The contexts and goals learned, in place of those of the same names (in name order)."""
    contexts = {c.name: c for c in value.learning.contexts}
    contexts.update((c.name, c) for c in event.learned)
    goals = {g.name: g for g in value.learning.goals}
    goals.update((g.name, g) for g in event.sequences)
    learning = msgspec.structs.replace(value.learning, contexts=tuple(contexts[n] for n in sorted(contexts)),
                                       goals=tuple(goals[n] for n in sorted(goals)))
    return _with_learning(value, learning, tables=event.tables)


def _goal_selected(value: Contexts, seq: int, time_ns: int, event: events.GoalSelected) -> Contexts:
    if event.network is not None:
        value = _with_learning(value, msgspec.structs.replace(named(value.learning, event.names), network=event.network))
    if not event.goal:
        return value  # nothing came to mind
    chosen = Selected(goal=event.goal, explicit=event.explicit, by=event.by, pending=event.pending,
                      skipped=event.skipped, seq=event.cause)
    return msgspec.structs.replace(value, selected=chosen)


def _context_named(value: Contexts, seq: int, time_ns: int, event: events.ContextNamed) -> Contexts:
    return msgspec.structs.replace(value, label=event.name)


def _teleoperated(value: Contexts, seq: int, time_ns: int, event: events.Teleoperated) -> Contexts:
    return msgspec.structs.replace(value, holding=event.holding, label=None, released=event.released)


def _holding_believed(value: Contexts, seq: int, time_ns: int, event: events.HoldingBelieved) -> Contexts:
    return value if event.holding == value.holding else msgspec.structs.replace(value, holding=event.holding)


def _carrying_updated(value: Contexts, seq: int, time_ns: int, event: events.CarryingUpdated) -> Contexts:
    checked = value.checked if event.carrying is not None else None  # nothing runs: nothing to re-check
    return msgspec.structs.replace(value, carrying=event.carrying, checked=checked, preempted=None)


def _context_preempted(value: Contexts, seq: int, time_ns: int, event: events.ContextPreempted) -> Contexts:
    return msgspec.structs.replace(value, preempted=(event.goal_id, event.because, event.next_goal))


def _context_checked(value: Contexts, seq: int, time_ns: int, event: events.ContextChecked) -> Contexts:
    return msgspec.structs.replace(value, checked=(event.context, event.satisfied, event.gripper_ok, event.attention),
                                   checked_ns=time_ns)


def _goal_submitted(value: Contexts, seq: int, time_ns: int, event: events.GoalSubmitted) -> Contexts:
    """One of our goals reached the goal manager: its id is this event's sequence number."""
    if event.requester != NAME:
        return value
    if event.purpose == CARRY:
        c = value.carrying
        if c is not None and c.step == event.goal:
            return msgspec.structs.replace(value, carrying=msgspec.structs.replace(c, goal_id=seq))
        return value
    if isinstance(event.purpose, Teleoperation):
        return msgspec.structs.replace(value, teleop=value.teleop + ((seq, event.goal, event.purpose.tutor),))
    return value


def _goal_ended(value: Contexts, seq: int, time_ns: int, event) -> Contexts:
    """A tele-operation's goal ended: no longer running (kept as `teleop_ended` for the deciders)."""
    for entry in value.teleop:
        if entry[0] == event.goal_id:
            return msgspec.structs.replace(value, teleop=tuple(t for t in value.teleop if t[0] != event.goal_id),
                                           teleop_ended=entry)
    return value


FOLDS = {
    events.DemonstrationStarted: _demonstration_started,
    events.ContextDemonstrated: _context_demonstrated,
    events.NetworkActivated: _network_activated,
    events.DemonstrationRecorded: _demonstration_recorded,
    events.ContextsLearned: _contexts_learned,
    events.GoalSelected: _goal_selected,
    events.ContextNamed: _context_named,
    events.Teleoperated: _teleoperated,
    events.HoldingBelieved: _holding_believed,
    events.CarryingUpdated: _carrying_updated,
    events.ContextChecked: _context_checked,
    events.ContextPreempted: _context_preempted,
    events.GoalSubmitted: _goal_submitted,
    events.GoalSucceeded: _goal_ended,
    events.GoalFailed: _goal_ended,
}


# --- questions and view ----------------------------------------------------------------------
def busy(value: Contexts) -> bool:
    """Carrying out a goal (its goal-manager goals follow one another without a gap)."""
    return value.carrying is not None


def running(value: Contexts) -> bool:
    return value.carrying is not None


def node_name(names: tuple[str, ...], index: int) -> str:
    """The name of the node at `index` of the network, as the journal named them ("node 7" when it
    named none there: a journal cut before its first activation's names)."""
    return names[index] if 0 <= index < len(names) else f"node {index}"


def activation(learning: LearningState) -> dict[str, float]:
    """Activated node name -> activation, named by the learning state's own node names."""
    return {node_name(learning.names, i): a for i, a in zip(learning.network.nodes, learning.network.activation)}


ANOVA_COLUMNS = ("BG", "WG", "T", "BDF", "WDF", "TDF", "F", "F_crit", "kept", "weight")


def _text(term: Term | None) -> str:
    return "" if term is None else str(term)


def state_view(value: Contexts) -> dict:
    """`teachbus state --json`: learned contexts (with their ANOVA rows) and seed-001 goals."""
    tables = {tb.context: tb for tb in value.tables}
    contexts = {}
    for c in value.learning.contexts:
        tb = tables.get(c.name)
        contexts[c.name] = {
            "goal": tb.goal if tb is not None else None,
            "action": c.action,
            "attention": c.attention,
            "demonstrations": c.demonstrations,
            "samples": list(tb.samples) if tb is not None else [],
            "F_crit": tb.F_crit if tb is not None else None,
            "kept": {n: w for n, w in c.kept},
            "disconnected": list(c.disconnected),
            "anova": {r.node: {k: getattr(r, k) for k in ANOVA_COLUMNS} for r in (tb.rows if tb is not None else ())},
        }
    demos: dict[str, int] = {}
    for d in value.learning.demonstrations:
        demos[d.goal] = demos.get(d.goal, 0) + 1
    sel = value.selected
    current = value.learning.current
    return {
        "contexts": contexts,
        "seed001_goals": {
            "learned": {g.name: list(g.contexts) for g in value.learning.goals},
            "demonstrations": dict(sorted(demos.items())),
            "recording": None if current is None else {"goal": current.goal,
                                                       "contexts": [s.context for s in current.segments]},
            "selected": None if sel is None else {"goal": sel.goal, "explicit": sel.explicit, "by": sel.by,
                                                  "pending": list(sel.pending), "skipped": list(sel.skipped)},
            "carrying": None if value.carrying is None else {
                "goal": value.carrying.goal, "remaining": list(value.carrying.remaining), "done": list(value.carrying.done),
                "phase": value.carrying.phase, "step": _text(value.carrying.step), "goal_id": value.carrying.goal_id},
            "holding": value.holding,
            "activation": {k: round(v, 4) for k, v in activation(value.learning).items()},
        },
    }


PROJECTION = fold.Subsystem(name=NAME, initial=initial, folds=FOLDS, busy=busy, running=running,
                            state_view=state_view)
