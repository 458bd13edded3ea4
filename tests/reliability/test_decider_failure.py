"""A decider that raises: the input is journaled with a rejection naming the exception, the
engine goes on, and deciding the journal's inputs again rejects the same, byte for byte."""

from __future__ import annotations

from engine import fold, subsystems
from engine.core import Engine, input_key
from engine.journal import MemoryJournal
from engine.settings import Settings
from schemas import codec, events, inputs

SETTINGS = Settings()


def _fails_on_boom(state, seq, time_ns, record) -> list:
    if record.body.text == "boom":
        raise ZeroDivisionError("the decider divided by zero")
    return []


def engine() -> Engine:
    broken = fold.Subsystem(name="broken", initial=lambda: None, deciders={inputs.Utterance: _fails_on_boom})
    return Engine(subsystems.build(SETTINGS, subsystems.default_subsystems(SETTINGS) + [broken]), MemoryJournal(), SETTINGS)


def say(input_id: int, text: str) -> tuple[str, bytes]:
    record = inputs.Input(source="teacher", input_id=input_id, body=inputs.Utterance(speaker="human", text=text))
    return input_key(SETTINGS.session, "utterance"), codec.encode(record)


def test_a_decider_that_raises_rejects_its_input_and_the_engine_goes_on():
    live = engine()
    first = live.accept(*say(1, "boom"))
    assert not first.ack.accepted and first.ack.seq > 0  # journaled: a resend is a duplicate
    rejection = first.entries[-1].record
    assert isinstance(rejection, events.InputRejected) and rejection.cause == first.ack.seq
    assert rejection.reason == f"deciding on record {first.ack.seq} failed: ZeroDivisionError: the decider divided by zero"
    assert live.accept(*say(1, "boom")).ack.reason == "duplicate"
    after = live.accept(*say(2, "Look up."))
    assert after.ack.accepted and any(isinstance(e.record, events.Said) for e in after.entries)

    again = engine()  # replay: the journal's inputs decided afresh
    for entry in live.journal.entries:
        if entry.is_input:
            again.accept_input(entry.record, payload=entry.data)
    assert [(e.seq, e.data) for e in again.journal.entries] == [(e.seq, e.data) for e in live.journal.entries]
