"""One fold contract: a fold sees only its own value and the record, so folding a journal in
one pass (`Registry.fold`, runs included) and record by record (`Registry.evolve`) give the
same state, and that state is the live engine's."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine import app, fold
from engine.core import Engine
from engine.journal import MemoryJournal
from engine.settings import Settings
from schemas import events, inputs
from tests.core.sessions import sessions


class Counted(events.Base, tag="test_counted"):
    total: int


class Doubled(events.Base, tag="test_doubled"):
    value: int


def _count(value: int, seq: int, time_ns: int, record) -> int:
    return value + 1


def _total_counted(value: int, seq: int, time_ns: int, event: Counted) -> int:
    return event.total


def _decide_count(state, seq: int, time_ns: int, record) -> list:
    # the counter's decider reads the tick count another subsystem folded
    return [Counted(cause=seq, total=state["ticks"])]


def _decide_double(state, seq: int, time_ns: int, event: Counted) -> list:
    # and a third reads what the second decided
    return [Doubled(cause=seq, value=2 * state["counter"])]


def _keep_doubled(value: int, seq: int, time_ns: int, event: Doubled) -> int:
    return event.value


TICKS = fold.Subsystem(name="ticks", initial=lambda: 0, folds={inputs.Tick: _count})
COUNTER = fold.Subsystem(name="counter", initial=lambda: 0, folds={Counted: _total_counted},
                         deciders={inputs.Tick: _decide_count})
DOUBLER = fold.Subsystem(name="doubler", initial=lambda: 0, folds={Doubled: _keep_doubled},
                         deciders={Counted: _decide_double})


def _one_by_one(registry: fold.Registry, entries) -> fold.State:
    state = registry.initial()
    for entry in entries:
        state = registry.evolve(state, entry.seq, entry.time_ns, entry.record)
    return state


def _in_one_pass(registry: fold.Registry, entries) -> fold.State:
    return registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in entries))


def _run(registry: fold.Registry, records) -> tuple[Engine, list]:
    journal = MemoryJournal()
    engine = Engine(registry, journal, Settings())
    for record in records:
        engine.accept_input(record)
    return engine, journal.entries


@given(st.lists(st.integers(1, 3), max_size=20))
def test_subsystems_reading_each_others_results_fold_alike_in_one_pass_and_one_by_one(ticks):
    from engine import subsystems

    registry = fold.Registry(subsystems.core_subsystems() + [TICKS, COUNTER, DOUBLER])
    records = [inputs.Input(source="sim", input_id=i, time_ns=i, body=inputs.Tick()) for i in range(1, len(ticks) + 1)]
    engine, entries = _run(registry, records)
    assert engine.state["doubler"] == 2 * len(records)
    assert registry.snapshot(_in_one_pass(registry, entries)) == registry.snapshot(_one_by_one(registry, entries))
    assert registry.snapshot(_in_one_pass(registry, entries)) == registry.snapshot(engine.state)


@settings(max_examples=40, deadline=None)
@given(sessions())
def test_the_journal_folds_to_the_live_state_in_one_pass_and_one_by_one(session):
    engine = app.fresh_engine(Settings())
    for record in session:
        engine.accept_input(record)
    entries = engine.journal.entries
    registry = engine.registry
    live = registry.snapshot(engine.state)
    assert registry.snapshot(_in_one_pass(registry, entries)) == live
    assert registry.snapshot(_one_by_one(registry, entries)) == live


def test_inputs_fold_only_into_the_projections_of_outside_facts():
    from engine import subsystems

    for sub in subsystems.default_subsystems(Settings()):
        folded_inputs = [t.__name__ for t in sub.folds if t in inputs.InputBody.__args__]
        if sub.name not in ("intake", "world"):
            assert folded_inputs == [], f"{sub.name} folds inputs {folded_inputs}"
