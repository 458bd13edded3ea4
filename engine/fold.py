"""Projections as pure folds, and the registry that dispatches records to them.

A subsystem is a module-like object with:
    NAME: str
    initial() -> value                       the projection before any record
    FOLDS: {record type: fn(value, seq, time_ns, record, state) -> value}  pure, never raise;
                                             `state` is the whole state before the record
    DECIDERS: {record type: fn(state, seq, time_ns, record) -> [event]} pure, may be absent
    RUN_FOLDS: {record type: fn(value, run, state) -> value}  optional: folds a run of
                                             consecutive records of that type, `run` a list of
                                             (seq, time_ns, record); must equal folding each in
                                             turn, and may read from `state` only what no fold
                                             of that type changes (the settings)
For an input, the record type is the type of its body; the function receives the Input.
A type has run folds only if every subsystem that folds it has one (`Registry` checks).

State is an immutable mapping from subsystem name to its value: `evolve` returns a new
mapping and never changes the old one, so a state taken at any sequence number is a snapshot.
"""

from __future__ import annotations

import contextlib
import gc
from types import MappingProxyType

import msgspec
from typing import Any, Callable, Iterable, Mapping, Sequence

from schemas import events, inputs

Record = inputs.Input | events.Base


def outbox_decider(name: str) -> DecideFn:
    """A decider that hands out what the subsystem's fold put in its outbox for this record.

    Some subsystems (the goal interpreter, language) compute their next state and the events
    that state implies in one pure step; the fold keeps those events with the sequence number
    of the record that caused them, and this decider returns them, so nothing runs twice.
    """

    def decide(state: "State", seq: int, time_ns: int, record: "Record") -> list:
        value = state[name]
        return list(value.outbox) if value.outbox_seq == seq else []

    return decide
State = Mapping[str, Any]
FoldFn = Callable[[Any, int, int, Record, "State"], Any]
DecideFn = Callable[[State, int, int, Record], list]
Run = list[tuple[int, int, Record]]
RunFoldFn = Callable[[Any, Run, "State"], Any]


_INPUT = inputs.Input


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


def record_type(record: Record) -> type:
    t = type(record)
    return type(record.body) if t is _INPUT else t


class Registry:
    """The subsystems of one engine, with dispatch tables built once."""

    def __init__(self, subsystems: Sequence[Any], settings: Any = None) -> None:
        self.subsystems = tuple(subsystems)
        self.settings = settings
        self.folds: dict[type, tuple[tuple[str, FoldFn], ...]] = {}
        self.deciders: dict[type, tuple[DecideFn, ...]] = {}
        fold_lists: dict[type, list[tuple[str, FoldFn]]] = {}
        decide_lists: dict[type, list[DecideFn]] = {}
        for sub in self.subsystems:
            for rtype, fn in getattr(sub, "FOLDS", {}).items():
                fold_lists.setdefault(rtype, []).append((sub.NAME, fn))
            for rtype, fn in getattr(sub, "DECIDERS", {}).items():
                decide_lists.setdefault(rtype, []).append(fn)
        self.folds = {t: tuple(v) for t, v in fold_lists.items()}
        self.deciders = {t: tuple(v) for t, v in decide_lists.items()}
        self.run_folds = self._run_folds()

    def _run_folds(self) -> dict[type, tuple[tuple[str, RunFoldFn], ...]]:
        """For each record type that every subsystem folding it can fold as a run."""
        runs: dict[type, tuple[tuple[str, RunFoldFn], ...]] = {}
        for rtype, handlers in self.folds.items():
            by_name = {sub.NAME: getattr(sub, "RUN_FOLDS", {}).get(rtype) for sub in self.subsystems}
            if all(by_name[name] is not None for name, _ in handlers):
                runs[rtype] = tuple((name, by_name[name]) for name, _ in handlers)
        return runs

    def initial(self) -> State:
        parts = {sub.NAME: sub.initial() for sub in self.subsystems}
        parts["settings"] = self.settings  # read-only: the robot's id and the timeouts
        return MappingProxyType(parts)

    def snapshot(self, state: State) -> bytes:
        """The state as deterministic JSON (without settings): a value that `restore` reads."""
        parts = {sub.NAME: state[sub.NAME] for sub in self.subsystems}
        return msgspec.json.encode(parts, order="deterministic")

    def restore(self, data: bytes) -> State:
        raw = msgspec.json.decode(data, type=dict[str, msgspec.Raw])
        parts = {sub.NAME: msgspec.json.decode(raw[sub.NAME], type=type(sub.initial())) for sub in self.subsystems}
        parts["settings"] = self.settings
        return MappingProxyType(parts)

    def evolve(self, state: State, seq: int, time_ns: int, record: Record) -> State:
        handlers = self.folds.get(record_type(record))
        if not handlers:
            return state
        changed: dict[str, Any] | None = None
        for name, fn in handlers:
            old = state[name] if changed is None else changed[name]
            new = fn(old, seq, time_ns, record, state)
            if new is not old:
                if changed is None:
                    changed = dict(state)
                changed[name] = new
        return state if changed is None else MappingProxyType(changed)

    def fold(self, state: State, entries: Iterable[tuple[int, int, Record]]) -> State:
        """Fold many records. Equal to repeated `evolve`, but the intermediate mappings are
        never seen by anyone, so one working dict is updated in place and frozen at the end;
        consecutive records of a type with run folds (percepts) are folded as one run."""
        parts = dict(state)
        folds, run_folds = self.folds, self.run_folds
        run: Run = []
        run_type: type | None = None
        with gc_paused():
            for entry in entries:
                record = entry[2]
                t = type(record)
                if t is _INPUT:
                    t = type(record.body)
                if t is run_type:
                    run.append(entry)
                    continue
                if run:
                    _fold_run(parts, run_folds[run_type], run)
                    run = []
                if t in run_folds:
                    run_type = t
                    run.append(entry)
                    continue
                run_type = None
                handlers = folds.get(t)
                if handlers:
                    seq, time_ns = entry[0], entry[1]
                    for name, fn in handlers:
                        parts[name] = fn(parts[name], seq, time_ns, record, parts)
            if run:
                _fold_run(parts, run_folds[run_type], run)
        return MappingProxyType(parts)

    def quiescent(self, state: State) -> bool:
        """True when no subsystem waits on the robot's own doing (see each `busy`)."""
        return not any(sub.busy(state[sub.NAME]) for sub in self.subsystems if hasattr(sub, "busy"))

    def idle(self, state: State) -> bool:
        """True when no subsystem has anything running (see each `running`)."""
        return not any(sub.running(state[sub.NAME]) for sub in self.subsystems if hasattr(sub, "running"))

    def deciders_for(self, record: Record) -> tuple[DecideFn, ...]:
        return self.deciders.get(record_type(record), ())


def _fold_run(parts: dict, handlers: tuple[tuple[str, RunFoldFn], ...], run: Run) -> None:
    for name, fn in handlers:
        parts[name] = fn(parts[name], run, parts)

