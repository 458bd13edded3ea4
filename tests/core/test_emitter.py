"""`fold.Emitter`: a decider's working value, changed only by the events it emits, is the value
the journal's fold gives once those events are journaled: the same seqs (the engine stamps a
decider's events one after another from the seq it was told) and the same time."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from engine import fold, intake
from engine.core import Engine
from engine.journal import MemoryJournal
from engine.settings import Settings
from schemas import codec, events, inputs
from schemas.terms import pred


class Stamped(events.Base, tag="test_stamped"):
    count: int


class Noise(events.Base, tag="test_noise"):
    pass


class Seen(events.Base, tag="test_seen"):
    stamps: tuple[tuple[int, int], ...]


def _stamp(value: tuple, seq: int, time_ns: int, event: Stamped) -> tuple:
    return value + ((seq, time_ns),)


def _seen(value: tuple, seq: int, time_ns: int, event: Seen) -> tuple:
    return event.stamps


STAMP_FOLDS = {Stamped: _stamp}


def _decide_stamps(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    """Emit one to three stamps, then say what the working value became."""
    emitter = fold.Emitter.deciding(state, "stamps", STAMP_FOLDS, time_ns)
    for i in range(1 + record.input_id % 3):
        emitter.emit(Stamped(cause=seq, count=i))
    return emitter.out + [Seen(cause=seq, stamps=emitter.value)]


def _noise(state, seq: int, time_ns: int, record) -> list:
    return [Noise(cause=seq)]


# noise is decided first on each tick and on each stamp (breadth first): the seqs the stamper's
# events get are neither its record's seq + 1 nor consecutive from one tick to the next
NOISE = fold.Subsystem(name="noise", initial=lambda: 0, deciders={inputs.Tick: _noise, Stamped: _noise})
STAMPS = fold.Subsystem(name="stamps", initial=tuple, folds=STAMP_FOLDS, deciders={inputs.Tick: _decide_stamps})
SEEN = fold.Subsystem(name="seen", initial=tuple, folds={Seen: _seen})


@given(st.lists(st.integers(0, 5_000), min_size=1, max_size=12))
def test_the_working_value_is_what_the_journal_folds(gaps):
    engine = Engine(fold.Registry([intake.SUBSYSTEM, NOISE, STAMPS, SEEN]), MemoryJournal(), Settings())
    time_ns = 0
    for input_id, gap in enumerate(gaps, start=1):
        time_ns += gap
        engine.accept_input(inputs.Input(source="sim", input_id=input_id, time_ns=time_ns, body=inputs.Tick()))
        assert engine.state["seen"] == engine.state["stamps"]
    stamped = [(e.seq, e.time_ns) for e in engine.journal.entries if isinstance(e.record, Stamped)]
    assert engine.state["stamps"] == tuple(stamped)


def test_a_decider_is_told_the_seq_its_first_event_gets():
    told = []

    def decide(state, seq: int, time_ns: int, record) -> list:
        told.append(state.next_seq)
        return [Noise(cause=seq)]

    engine = Engine(fold.Registry([intake.SUBSYSTEM, NOISE, fold.Subsystem(name="told", initial=lambda: 0,
                                                         deciders={inputs.Tick: decide})]),
                    MemoryJournal(), Settings())
    engine.accept_input(inputs.Input(source="sim", input_id=1, time_ns=5, body=inputs.Tick()))
    noise_of_tick = [e.seq for e in engine.journal.entries if isinstance(e.record, Noise)]
    assert told == [noise_of_tick[1]]  # after the input and the noise decided first on it


def test_an_event_that_would_not_read_back_fails_where_it_is_emitted():
    emitter = fold.Emitter((), {}, first_seq=1, time_ns=0)
    with pytest.raises(codec.RoundTripError, match="GoalSubmitted"):
        emitter.emit(events.GoalSubmitted(cause=0, goal="holding(self,cup)", by="human"))  # text where a term belongs
    emitter.emit(events.GoalSubmitted(cause=0, goal=pred("holding", "self", "cup"), by="human"))
    assert len(emitter.out) == 1


def test_an_engine_whose_decider_makes_such_an_event_stops_rather_than_rejecting_the_input():
    def text_goal(state, seq: int, time_ns: int, record: inputs.Input) -> list:
        return [events.GoalSubmitted(cause=seq, goal=f"holding(self,{record.body.text})", by="human")]

    registry = fold.Registry([intake.SUBSYSTEM, fold.Subsystem(name="texts", initial=tuple,
                                                                deciders={inputs.Utterance: text_goal})])
    engine = Engine(registry, MemoryJournal(), Settings())
    with pytest.raises(codec.RoundTripError):
        engine.accept_input(inputs.Input(source="teacher", input_id=1, body=inputs.Utterance(speaker="human", text="cup")))
