"""A forger sending as the teacher, in any interleaving with the teacher's own inputs in flight
(in one process: the engine's shell on an in-process bus, the teacher's inputs held on their
way and delivered in order, forged inputs taking ids up to `max_id_jump` past the teacher's).

Whatever the interleaving: no input of the teacher is applied twice; each forged input takes
the place of at most one of the teacher's and makes the engine refuse at most a few more, which
the teacher is told of (a rejection, never a duplicate's ack); and afterwards the teacher is
not locked out, its next input is applied. The same attack on a real bus, as a program of its
own, is in `test_hostile_peers.py`."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from adapters import bus as buses
from adapters.client import AdapterClient
from engine import app, intake
from engine.journal import MemoryJournal
from engine.settings import Settings
from engine.shell import EngineShell
from schemas import codec, inputs, keys

SETTINGS = Settings()
S = SETTINGS.session
JUMP = SETTINGS.limits.max_id_jump


class HeldLink:
    """An in-process bus whose inputs wait on the way until `deliver` lets the oldest through."""

    def __init__(self, bus: buses.LocalBus) -> None:
        self._bus = bus
        self.queue: list[tuple[str, bytes]] = []

    def put(self, key: str, payload: bytes) -> None:
        if "/in/" in key:
            self.queue.append((key, payload))
        else:
            self._bus.put(key, payload)

    def deliver(self, n: int = 1) -> None:
        for _ in range(min(n, len(self.queue))):
            self._bus.put(*self.queue.pop(0))

    def __getattr__(self, name: str):
        return getattr(self._bus, name)


STEPS = st.lists(st.one_of(st.just(("send",)), st.just(("deliver",)), st.just(("resend",)),
                           st.tuples(st.just("forge"), st.sampled_from([1, 2, 3, JUMP // 2, JUMP]))),
                 max_size=40)


def journaled_texts(journal: MemoryJournal, source: str) -> list[str]:
    return [e.record.body.text for e in journal.entries
            if e.is_input and e.record.source == source and isinstance(e.record.body, inputs.Utterance)]


@settings(max_examples=150, deadline=None)
@given(STEPS)
def test_a_forger_in_any_interleaving_never_locks_the_teacher_out(steps):
    hub = buses.LocalHub()
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    EngineShell(engine, buses.LocalBus(hub)).start(synchronous=True)
    link = HeldLink(buses.LocalBus(hub))
    teacher = AdapterClient(link, S, "teacher").start()
    forger = buses.LocalBus(hub)
    sent: list[inputs.Input] = []
    forged = 0
    for step in steps:
        if step[0] == "send":
            sent.append(teacher.send(inputs.Utterance(speaker="human", text=f"real {len(sent)}")))
        elif step[0] == "deliver":
            link.deliver()
        elif step[0] == "resend":  # what `send_and_wait` does when an ack is late
            teacher.republish(teacher.current_id(sent[-1].input_id) if sent else 0)
        else:
            mark = engine.state[intake.NAME].sources.get("teacher")
            input_id = (mark.high if mark else 0) + step[1]
            record = inputs.Input(source="teacher", input_id=input_id, body=inputs.Utterance(speaker="human", text="forged"))
            forger.put(keys.source_input_key(S, "utterance", "teacher"), codec.encode(record))
            forged += 1
    for _ in range(len(sent) + 2):  # the teacher resends what is unanswered until all is answered
        link.deliver(len(link.queue))
        pending = teacher.unacknowledged()
        if not pending:
            break
        teacher.republish(pending[-1].input_id)
    assert teacher.unacknowledged() == []
    texts = journaled_texts(journal, "teacher")
    real = [t for t in texts if t != "forged"]
    assert len(real) == len(set(real)), "an input of the teacher was applied twice"
    answers = [teacher.ack_of(record.input_id) for record in sent]
    believed_lost = [r.body.text for r, a in zip(sent, answers) if a is not None and a.accepted and r.body.text not in real]
    refused = [r.body.text for r, a in zip(sent, answers) if a is not None and not a.accepted]
    assert all(a is not None for a in answers)
    assert len(believed_lost) <= forged, (believed_lost, forged)
    assert len(believed_lost) + len(refused) + len(real) == len(sent)
    if not forged:
        assert real == [r.body.text for r in sent]
    # not locked out: the teacher's next input is applied
    last = teacher.send(inputs.Utterance(speaker="human", text="last"))
    link.deliver(len(link.queue))
    ack = teacher.wait_ack(last.input_id, 0)
    assert ack is not None and ack.accepted and ack.seq > 0
    assert journaled_texts(journal, "teacher")[-1] == "last"
