"""Projections as pure folds, and the registry that dispatches records to them.

A subsystem is declared once, as a `Subsystem`: its name, initial value, folds, run folds,
deciders, the dialogue commands it takes, its admission rule and its state view.

    folds:     {record type: fn(value, seq, time_ns, record) -> value}
               pure, never raise; a fold sees only its own value and the record. What needs
               another projection is a decider's work, recorded in the event it emits.
    run_folds: {record type: fn(value, run) -> value}
               optional: fold a run of consecutive records of that type at once, `run` a list
               of (seq, time_ns, record); must equal folding each in turn. One function may
               stand for several types (intake's for percepts and ticks): it is then given
               the records of all of them in a row.
    deciders:  {record type: fn(state, seq, time_ns, record) -> [event]}
               pure; they read the whole state and do the work (parse, plan, learn) once.
    decides_when: {record type: fn(record) -> bool}
               optional filter: that type's decider runs only for records it accepts (so the
               percepts no decider looks at can still be folded later, as runs).
    commands:  the dialogue commands (`command_understood`, by name: "forget" of
               forget(object_3)) it takes, each a name of `schemas.commands.CommandName`. The
               registry routes each command to the decider for `CommandUnderstood` of the one
               subsystem that declares its name; no decider matches command names itself.
    admit:     {record type: fn(value, record) -> reason | None}
               an input that means nothing in the current state (a result no goal waits on)
               is journaled and answered only by a rejection with the reason.
    snapshot_form: optional, for a value JSON cannot hold as it is (a dict keyed by terms):
               the type it takes in a snapshot and the functions to and from it.

For an input, the record type is the type of its body; the functions receive the Input.
A type has run folds only if every subsystem that folds it has one (`Registry` checks).
Inputs fold only into the projections of outside facts (intake, world); every other
subsystem folds events.

The state is a frozen `State` Struct with one typed field per subsystem (the engine's is
`engine.state.State`; any other registry's is made from its subsystems, `state_type`) and
`next_seq`: `evolve`
returns a new state and never changes the old one, so a state taken at any sequence number is
a snapshot. In the state a decider gets, `next_seq` is the seq its first event will be
journaled at (the engine stamps a decider's events one after another from there).

A decider changes its working value only by emitting events (`Emitter`): each event is folded
by the subsystem's own fold, so each transition is written once, in the projection.
"""

from __future__ import annotations

import contextlib
import gc
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Mapping, Sequence

import msgspec

from schemas import codec, events, inputs
from schemas.commands import COMMAND_NAMES

Record = inputs.Input | events.Base


class State(msgspec.Struct, frozen=True, kw_only=True, gc=False):
    """What every registry's state holds besides its subsystems' values (the fields of a subclass)."""

    next_seq: int = 0  # in the state a decider gets: the seq its first event will be journaled at

    def __getitem__(self, name: str) -> Any:
        """A subsystem's value by its name (`state["world"]` is `state.world`), for code that takes a
        subsystem by name (the tests'); the engine's own code reads the typed fields
        (tests/core/test_typed_state.py)."""
        return getattr(self, name)


FoldFn = Callable[[Any, int, int, Record], Any]
DecideFn = Callable[[State, int, int, Record], list]
Run = list[tuple[int, int, Record]]
RunFoldFn = Callable[[Any, Run], Any]
WhenFn = Callable[[Record], bool]
AdmitFn = Callable[[Any, inputs.Input], "str | None"]


@dataclass(frozen=True)
class SnapshotForm:
    """How a subsystem's value is written in a snapshot when JSON cannot hold it as it is."""

    type: type
    write: Callable[[Any], Any]  # the value -> a value of `type`
    read: Callable[[Any], Any]  # a value of `type` -> the value


@dataclass(frozen=True)
class Subsystem:
    """Everything the engine needs to know of one subsystem."""

    name: str
    initial: Callable[[], Any]
    folds: Mapping[type, FoldFn] = field(default_factory=dict)
    run_folds: Mapping[type, RunFoldFn] = field(default_factory=dict)
    deciders: Mapping[type, DecideFn] = field(default_factory=dict)
    decides_when: Mapping[type, WhenFn] = field(default_factory=dict)
    commands: tuple[str, ...] = ()  # dialogue commands (`command_understood`, by name) it takes
    admit: Mapping[type, AdmitFn] = field(default_factory=dict)
    busy: Callable[[Any], bool] | None = None  # waiting on the robot's own doing
    running: Callable[[Any], bool] | None = None  # anything running at all
    state_view: Callable[[Any], dict] | None = None  # merged into `teachbus state --json`
    snapshot_form: SnapshotForm | None = None


_INPUT = inputs.Input
_COMMAND = events.CommandUnderstood
_MIXED = object()  # the type of a run of records of several types
RUN_MAX = 4096  # records folded as one run at most, so that reading a long stream keeps few in memory


def deciding(state: State, next_seq: int) -> State:
    """The state a decider gets: `state`, and the seq its first event will be journaled at."""
    return msgspec.structs.replace(state, next_seq=next_seq)


def state_type(subsystems: Sequence[Subsystem]) -> type[State]:
    """A `State` with one field per subsystem, typed by its initial value, in their order."""
    return msgspec.defstruct("State", [(sub.name, type(sub.initial())) for sub in subsystems], bases=(State,),
                             frozen=True, gc=False)


class Emitter:
    """A decider's working value, changed only by the events it emits.

    `emit(event)` keeps the event (`out`, in order) and folds it into `value` with the
    subsystem's `folds`, as the journal will fold it: at the seq it will be journaled at
    (`first_seq`, one more for each event emitted before it) and at `time_ns`, the time of the
    record decided on (the engine stamps a decider's events with that record's time)."""

    __slots__ = ("value", "out", "_folds", "_first_seq", "_time_ns")

    def __init__(self, value: Any, folds: Mapping[type, FoldFn], first_seq: int, time_ns: int) -> None:
        self.value = value
        self.out: list = []
        self._folds = folds
        self._first_seq = first_seq
        self._time_ns = time_ns

    @classmethod
    def deciding(cls, state: State, name: str, folds: Mapping[type, FoldFn], time_ns: int) -> "Emitter":
        """An emitter over subsystem `name`'s value in the state a decider got (`deciding`)."""
        return cls(getattr(state, name), folds, state.next_seq, time_ns)

    def emit(self, event: events.Base) -> None:
        if codec.CHECK_ROUND_TRIP:  # under tests: an event that would not read back fails where it is made
            codec.encode_event(event)
        fold = self._folds.get(type(event))
        if fold is not None:
            self.value = fold(self.value, self._first_seq + len(self.out), self._time_ns, event)
        self.out.append(event)


@contextlib.contextmanager
def gc_paused():
    """No cyclic garbage collection while a long fold or read runs: it makes only acyclic
    values, and a collection would walk every record already in memory, again and again."""
    was_enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if was_enabled:
            gc.enable()


def projection_of(sub: Subsystem) -> Subsystem:
    """A subsystem's projection alone: its value, folds and questions, no deciders, commands or admission."""
    return Subsystem(name=sub.name, initial=sub.initial, folds=sub.folds, run_folds=sub.run_folds, busy=sub.busy,
                     running=sub.running, state_view=sub.state_view, snapshot_form=sub.snapshot_form)


def record_type(record: Record) -> type:
    t = type(record)
    return type(record.body) if t is _INPUT else t


class Registry:
    """The subsystems of one engine, with dispatch tables built once."""

    def __init__(self, subsystems: Sequence[Subsystem], state: type[State] | None = None) -> None:
        """`state`: the type of the state, with a field for each subsystem (by default made from them)."""
        self.subsystems = tuple(subsystems)
        self.state_type = state_type(self.subsystems) if state is None else state
        self._names = tuple(sub.name for sub in self.subsystems)
        fields = set(self.state_type.__struct_fields__) - set(State.__struct_fields__)
        if fields != set(self._names):
            raise ValueError(f"the state's fields {sorted(fields)} are not the subsystems {sorted(self._names)}")
        fold_lists: dict[type, list[tuple[str, FoldFn]]] = {}
        decide_lists: dict[type, list[tuple[DecideFn, WhenFn | None]]] = {}
        admit_lists: dict[type, list[tuple[str, AdmitFn]]] = {}
        for sub in self.subsystems:
            for rtype, fn in sub.folds.items():
                fold_lists.setdefault(rtype, []).append((sub.name, fn))
            for rtype, fn in sub.deciders.items():
                if rtype is not _COMMAND:
                    decide_lists.setdefault(rtype, []).append((fn, sub.decides_when.get(rtype)))
            for rtype, fn in sub.admit.items():
                admit_lists.setdefault(rtype, []).append((sub.name, fn))
        self.folds = {t: tuple(v) for t, v in fold_lists.items()}
        self.deciders = {t: tuple(v) for t, v in decide_lists.items()}
        self.admissions = {t: tuple(v) for t, v in admit_lists.items()}
        self.run_folds = self._run_folds()
        # each subsystem that folds some of those types, with its run fold of each
        self._run_takers = tuple((sub.name, {t: fn for t, fn in sub.run_folds.items() if t in self.run_folds})
                                 for sub in self.subsystems if any(t in self.run_folds for t in sub.run_folds))
        self.commands = _command_routes(self.subsystems)  # command name -> (its taker's decider, filter)

    def _run_folds(self) -> dict[type, tuple[tuple[str, RunFoldFn], ...]]:
        """For each record type that every subsystem folding it can fold as a run."""
        runs: dict[type, tuple[tuple[str, RunFoldFn], ...]] = {}
        by_name = {sub.name: sub.run_folds for sub in self.subsystems}
        for rtype, handlers in self.folds.items():
            if all(rtype in by_name[name] for name, _ in handlers):
                runs[rtype] = tuple((name, by_name[name][rtype]) for name, _ in handlers)
        return runs

    # --- state -------------------------------------------------------------------------
    def initial(self) -> State:
        return self.state_type(**{sub.name: sub.initial() for sub in self.subsystems})

    def snapshot(self, state: State) -> bytes:
        """The subsystems' values as deterministic JSON: a value that `restore` reads."""
        parts = {}
        for sub in self.subsystems:
            value = getattr(state, sub.name)
            parts[sub.name] = value if sub.snapshot_form is None else sub.snapshot_form.write(value)
        return msgspec.json.encode(parts, order="deterministic")

    def restore(self, data: bytes) -> State:
        raw = msgspec.json.decode(data, type=dict[str, msgspec.Raw])
        parts = {}
        for sub in self.subsystems:
            form = sub.snapshot_form
            if form is None:
                parts[sub.name] = msgspec.json.decode(raw[sub.name], type=type(sub.initial()))
            else:
                parts[sub.name] = form.read(msgspec.json.decode(raw[sub.name], type=form.type))
        return self.state_type(**parts)

    def evolve(self, state: State, seq: int, time_ns: int, record: Record) -> State:
        """Fold one record."""
        handlers = self.folds.get(record_type(record))
        if not handlers:
            return state
        changed: dict[str, Any] | None = None
        for name, fn in handlers:
            old = getattr(state, name)
            new = fn(old, seq, time_ns, record)
            if new is not old:
                if changed is None:
                    changed = {}
                changed[name] = new
        return state if changed is None else msgspec.structs.replace(state, **changed)

    def fold(self, state: State, entries: Iterable[tuple[int, int, Record]]) -> State:
        """Fold many records. Equal to repeated `evolve` (a fold sees only its own value), but
        one working dict is updated in place and made a state at the end; consecutive records of
        types with run folds (percepts, and the ticks between them) are folded as one run."""
        parts = {name: getattr(state, name) for name in self._names}
        folds, run_folds = self.folds, self.run_folds
        run: Run = []
        run_type: type | None = None  # the type of every record of the run, or _MIXED
        with gc_paused():
            for entry in entries:
                record = entry[2]
                t = type(record)
                if t is _INPUT:
                    t = type(record.body)
                if t is run_type or t in run_folds:
                    if len(run) == RUN_MAX:  # a run can be cut anywhere: let a long one's records go
                        self._fold_run(parts, run, run_type)
                        run = []
                    if t is not run_type:
                        run_type = t if not run else _MIXED
                    run.append(entry)
                    continue
                if run:
                    self._fold_run(parts, run, run_type)
                    run = []
                run_type = None
                handlers = folds.get(t)
                if handlers:
                    seq, time_ns = entry[0], entry[1]
                    for name, fn in handlers:
                        parts[name] = fn(parts[name], seq, time_ns, record)
            if run:
                self._fold_run(parts, run, run_type)
        return msgspec.structs.replace(state, **parts)

    def _fold_run(self, parts: dict, run: Run, run_type: type) -> None:
        """A run of records with run folds: each subsystem gets its own records of it, in
        order, each stretch of them that one run fold takes at once. Equal to folding them in
        turn, as a fold sees only its own value."""
        if run_type is not _MIXED:
            for name, fn in self.run_folds[run_type]:
                parts[name] = fn(parts[name], run)
            return
        types = [record_type(entry[2]) for entry in run]
        present = dict.fromkeys(types)
        for name, fns in self._run_takers:
            takers = {fns[t] for t in present if t in fns}
            if not takers:
                continue
            if len(takers) == 1:  # one run fold for every record of the run it folds: one call
                fn = takers.pop()
                mine = run if all(t in fns for t in present) else [e for t, e in zip(types, run) if t in fns]
                parts[name] = fn(parts[name], mine)
                continue
            fn, stretch = None, []
            for t, entry in zip(types, run):
                taker = fns.get(t)
                if taker is None:
                    continue
                if taker is not fn and stretch:
                    parts[name] = fn(parts[name], stretch)
                    stretch = []
                fn = taker
                stretch.append(entry)
            if stretch:
                parts[name] = fn(parts[name], stretch)

    # --- questions the engine asks ---------------------------------------------------
    def quiescent(self, state: State) -> bool:
        """True when no subsystem waits on the robot's own doing (see each `busy`)."""
        return not any(sub.busy(getattr(state, sub.name)) for sub in self.subsystems if sub.busy is not None)

    def idle(self, state: State) -> bool:
        """True when no subsystem has anything running (see each `running`)."""
        return not any(sub.running(getattr(state, sub.name)) for sub in self.subsystems if sub.running is not None)

    def _candidates(self, record: Record) -> tuple[tuple[DecideFn, WhenFn | None], ...]:
        if type(record) is _COMMAND:
            route = self.commands.get(record.command.name)
            return () if route is None else (route,)
        return self.deciders.get(record_type(record), ())

    def deciders_for(self, record: Record) -> tuple[DecideFn, ...]:
        return tuple(fn for fn, when in self._candidates(record) if when is None or when(record))

    def decides_on(self, record: Record) -> bool:
        """Whether any decider looks at this record (if none does, it may be folded later)."""
        return any(when is None or when(record) for _, when in self._candidates(record))

    def filtered_types(self) -> frozenset[type]:
        """Types whose every decider has a `decides_when` filter (or that have none); a
        dialogue command is routed by its name, which filters it too."""
        return frozenset(t for t in set(self.folds) | set(self.deciders) | {_COMMAND}
                         if all(when is not None for _, when in self.deciders.get(t, ())))

    def admit(self, state: State, record: inputs.Input) -> str | None:
        """None when the input means something in `state`, else why it is pointless."""
        for name, fn in self.admissions.get(record_type(record), ()):
            reason = fn(getattr(state, name), record)
            if reason is not None:
                return reason
        return None

    def views(self, state: State) -> dict:
        out: dict = {}
        for sub in self.subsystems:
            if sub.state_view is not None:
                out.update(sub.state_view(getattr(state, sub.name)))
        return out


def _command_routes(subsystems: Sequence[Subsystem]) -> dict[str, tuple[DecideFn, WhenFn | None]]:
    """Each declared command name -> the decider for `CommandUnderstood` of the subsystem that
    declares it. A name declared twice or not in `schemas.commands`, or a command decider with no
    commands, is a mistake."""
    routes: dict[str, tuple[DecideFn, WhenFn | None]] = {}
    takers: dict[str, str] = {}
    for sub in subsystems:
        fn = sub.deciders.get(_COMMAND)
        if fn is None and sub.commands:
            raise ValueError(f"subsystem {sub.name!r} declares commands but decides on no command_understood")
        if fn is not None and not sub.commands:
            raise ValueError(f"subsystem {sub.name!r} decides on command_understood but declares no commands")
        for name in sub.commands:
            if name not in COMMAND_NAMES:
                raise ValueError(f"subsystem {sub.name!r} declares the command {name!r}, which schemas.commands does not name")
            if name in takers:
                raise ValueError(f"the command {name!r} is declared by both {takers[name]!r} and {sub.name!r}")
            takers[name] = sub.name
            routes[name] = (fn, sub.decides_when.get(_COMMAND))
    return routes
