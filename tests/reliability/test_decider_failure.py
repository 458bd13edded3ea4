"""A decider that raises: the input is journaled with a rejection naming the exception, the
robot says in one sentence that something went wrong on its side, the engine goes on with
what it had, and deciding the journal's inputs again rejects and says the same, byte for byte."""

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


def _fails_on_a_ball(state, seq, time_ns, record) -> list:
    if any(o.type == "ball" for o in record.body.objects):
        raise KeyError("ball")
    return []


def _fails_on_the_hour(state, seq, time_ns, record) -> list:
    if record.time_ns == HOUR_NS:
        raise RuntimeError("a tick on the hour")
    return []


HOUR_NS = 3_600_000_000_000


def engine() -> Engine:
    broken = fold.Subsystem(name="broken", initial=lambda: None, deciders={
        inputs.Utterance: _fails_on_boom, inputs.Percepts: _fails_on_a_ball, inputs.Tick: _fails_on_the_hour})
    return Engine(subsystems.build(SETTINGS, subsystems.default_subsystems(SETTINGS) + [broken]), MemoryJournal(), SETTINGS)


def say(input_id: int, text: str) -> tuple[str, bytes]:
    record = inputs.Input(source="teacher", input_id=input_id, body=inputs.Utterance(speaker="human", text=text))
    return input_key(SETTINGS.session, "utterance"), codec.encode(record)


def test_a_decider_that_raises_rejects_its_input_and_the_engine_goes_on():
    live = engine()
    first = live.accept(*say(1, "boom"))
    assert not first.ack.accepted and first.ack.seq > 0  # journaled: a resend is a duplicate
    rejection = first.entries[-2].record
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


def sense(input_id: int, kind: str, time_ns: int) -> tuple[str, bytes]:
    seen = inputs.ObjectPercept(id=f"{kind}1", type=kind, colour="red", size=(0.05, 0.05, 0.05),
                                pose=(0.3, 0.0, 0.02, 1.0, 0.0, 0.0, 0.0))
    record = inputs.Input(source="sim", input_id=input_id, time_ns=time_ns, body=inputs.Percepts(objects=(seen,)))
    return input_key(SETTINGS.session, "percepts"), codec.encode(record)


def tick(input_id: int, time_ns: int) -> tuple[str, bytes]:
    record = inputs.Input(source="clock", input_id=input_id, time_ns=time_ns, body=inputs.Tick())
    return input_key(SETTINGS.session, "tick"), codec.encode(record)


def _said(outcome) -> list[tuple[str, str]]:
    return [(e.record.text, e.record.to) for e in outcome.entries if isinstance(e.record, events.Said)]


def test_a_fault_on_what_the_robot_senses_is_said_in_its_own_words_and_what_it_had_is_kept():
    live = engine()
    assert live.accept(*say(1, "Look up.")).ack.accepted
    had = live.state.dialogue
    assert live.accept(*sense(1, "cup", 1_000)).ack.accepted
    faulty = live.accept(*sense(2, "ball", 2_000))
    assert not faulty.ack.accepted and "KeyError" in faulty.ack.reason
    assert _said(faulty) == [("Something went wrong on my side while handling what I sensed; I kept everything so far.", "")]
    assert live.state.dialogue == had  # nothing it knew was lost
    assert live.accept(*sense(3, "cup", 3_000)).ack.accepted  # and it goes on taking what it senses
    assert live.accept(*say(2, "Look up.")).ack.accepted


def test_a_fault_on_another_input_names_what_it_was_handling_and_replays_the_same():
    live = engine()
    assert _said(live.accept(*tick(1, HOUR_NS - 1))) == []
    faulty = live.accept(*tick(2, HOUR_NS))
    assert _said(faulty) == [("Something went wrong on my side while handling the time going on; I kept everything so far.", "")]
    said = _said(live.accept(*say(1, "boom")))  # the dialogue's answer first, kept; then the fault, to whoever spoke
    assert said[-1] == ("Something went wrong on my side while handling what was said; I kept everything so far.", "human")
    again = engine()
    for entry in live.journal.entries:
        if entry.is_input:
            again.accept_input(entry.record, payload=entry.data)
    assert [(e.seq, e.data) for e in again.journal.entries] == [(e.seq, e.data) for e in live.journal.entries]
