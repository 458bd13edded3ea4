"""Properties of the engine loop over generated sessions: folds, replay, dedupe, bad bytes."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from engine import app
from engine.core import input_key
from engine.journal import MemoryJournal
from engine.settings import Settings
from replay.check import check
from schemas import codec, events, inputs
from schemas.terms import pred
from tests.core.sessions import OBJECTS, SIM_CAPABILITIES, THINGS, sessions

SETTINGS = Settings()


def run(session: list[inputs.Input], twice: bool = False):
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    for record in session:
        payload = codec.encode(record)
        for _ in range(2 if twice else 1):
            engine.accept(input_key(SETTINGS.session, record.kind), payload)
    return engine, journal.entries


@given(sessions(), st.data())
def test_a_snapshot_at_any_point_then_the_rest_equals_folding_everything(session, data):
    engine, entries = run(session)
    registry = engine.registry
    k = data.draw(st.integers(0, len(entries)))
    head = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in entries[:k]))
    restored = registry.restore(registry.snapshot(head))
    tail = registry.fold(restored, ((e.seq, e.time_ns, e.record) for e in entries[k:]))
    assert registry.snapshot(tail) == registry.snapshot(engine.state)


def test_a_snapshot_of_a_world_that_holds_facts_reads_back_as_that_world():
    seen = inputs.Observed(predicates=("holding", "visible"), things=THINGS, facts=(pred("visible", "cup"), pred("holding", "self", "knife")))
    session = [inputs.Input(source="sim", input_id=i, body=body, time_ns=0)
               for i, body in enumerate((SIM_CAPABILITIES, inputs.Percepts(objects=OBJECTS), seen), start=1)]
    engine, _ = run(session)
    registry = engine.registry
    restored = registry.restore(registry.snapshot(engine.state))
    assert restored.world == engine.state.world
    assert set(restored.world.facts) == {pred("holding", "self", "knife"), pred("visible", "cup")}


@given(sessions())
def test_replay_check_holds_for_every_generated_session(session):
    _, entries = run(session)
    assert check(entries, app.settings_metadata(SETTINGS)).divergence is None


@given(sessions())
def test_delivering_every_input_twice_gives_the_same_journal_as_once(session):
    _, once = run(session)
    _, twice = run(session, twice=True)
    assert [(e.seq, e.data) for e in once] == [(e.seq, e.data) for e in twice]


@given(st.sampled_from(inputs.INPUT_KINDS), st.binary(max_size=512))
def test_arbitrary_bytes_on_any_input_key_are_rejected_with_a_reason(kind, payload):
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    outcome = engine.accept(input_key(SETTINGS.session, kind), payload)
    assert len(outcome.entries) == 1
    rejection = outcome.entries[0].record
    assert isinstance(rejection, events.InputRejected) and rejection.reason


def test_an_input_over_the_size_limit_is_rejected_before_it_is_decoded():
    engine = app.fresh_engine(SETTINGS)
    big = b"{" * (SETTINGS.limits.max_input_bytes + 1)
    outcome = engine.accept(input_key(SETTINGS.session, "utterance"), big)
    assert "over the limit" in outcome.entries[0].record.reason


def test_an_input_on_the_wrong_key_or_from_a_newer_schema_is_rejected():
    engine = app.fresh_engine(SETTINGS)
    tick = inputs.Input(source="sim", input_id=1, body=inputs.Tick())
    wrong_key = engine.accept(input_key(SETTINGS.session, "utterance"), codec.encode(tick))
    assert "does not belong" in wrong_key.entries[0].record.reason
    future = inputs.Input(source="sim", input_id=2, body=inputs.Tick(), v=99)
    newer = engine.accept(input_key(SETTINGS.session, "tick"), codec.encode(future))
    assert "schema version 99" in newer.entries[0].record.reason


def test_an_input_that_skips_ahead_makes_the_skipped_ones_late_not_duplicates():
    engine = app.fresh_engine(SETTINGS)
    key = input_key(SETTINGS.session, "tick")
    send = lambda i: engine.accept(key, codec.encode(inputs.Input(source="sim", input_id=i, body=inputs.Tick())))
    assert send(1).ack.accepted and send(3).ack.accepted
    late = send(2)
    assert not late.ack.accepted and "out of order" in late.ack.reason
    again = send(3)
    assert again.ack.accepted and again.ack.reason == "duplicate" and again.entries == []
