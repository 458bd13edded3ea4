"""A forger sending as the teacher, in any interleaving with the teacher's own inputs in flight
(in one process: the engine's shell on an in-process bus, the teacher's inputs held on their
way and delivered in order, forged inputs taking ids up to `max_id_jump` past the teacher's, or
exactly the id of one of the teacher's inputs still on its way).

Whatever the interleaving: no input of the teacher is applied twice; a forged input takes no
input's place (its ack names its payload, so the teacher, whose id it took, renumbers its own
and sends it again), though it may make the engine refuse a few, which the teacher is told of (a
rejection, never a duplicate's ack: an input renumbered but sent again only after a later one);
and afterwards the teacher is not locked out, its next input is applied. The same attacks on a real bus, as a program of its own, are in
`test_hostile_peers.py`."""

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
                           st.tuples(st.just("forge"), st.sampled_from([1, 2, 3, JUMP // 2, JUMP])),
                           st.tuples(st.just("forge_in_flight"), st.integers(0, 7))),
                 max_size=40)


def ids_on_the_way(link: HeldLink, source: str, above: int) -> list[int]:
    """The ids of `source`'s inputs held on the link that the engine has not taken (above its mark)."""
    held = [codec.decode_input(payload) for key, payload in link.queue]
    return sorted({r.input_id for r in held if r.source == source and r.input_id > above})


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
            high = mark.high if mark else 0
            if step[0] == "forge":
                input_id = high + step[1]
            else:  # exactly the id of one of the teacher's inputs still on its way
                on_the_way = ids_on_the_way(link, "teacher", high)
                if not on_the_way:
                    continue
                input_id = on_the_way[step[1] % len(on_the_way)]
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
    assert believed_lost == [], "an input of the teacher was acknowledged but a forged one applied in its place"
    assert refused == []
    assert sorted(real) == sorted(r.body.text for r in sent)
    if not forged:
        assert real == [r.body.text for r in sent]
    # not locked out: the teacher's next input is applied
    last = teacher.send(inputs.Utterance(speaker="human", text="last"))
    link.deliver(len(link.queue))
    ack = teacher.wait_ack(last.input_id, 0)
    assert ack is not None and ack.accepted and ack.seq > 0
    assert journaled_texts(journal, "teacher")[-1] == "last"


def block(name: str, x: float) -> inputs.ObjectPercept:
    return inputs.ObjectPercept(name, "block", "red", (0.05, 0.05, 0.05), (x, 0.0, 0.025, 1, 0, 0, 0))


def test_a_forged_percept_inside_a_run_takes_only_its_own_id_and_the_real_one_is_applied():
    """The simulation streams five percepts; a forged one with the id of the third overtakes it
    into the engine's batch. The run's one ack names each input's payload: the simulation takes
    it for its four, renumbers only the third and sends it again with its next input; every real
    percept is applied once, and the block the third was about ends where the third put it."""
    hub = buses.LocalHub()
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    shell = EngineShell(engine, buses.LocalBus(hub))
    shell.start()  # inputs wait in the shell's inbox until `process`
    sim = AdapterClient(buses.LocalBus(hub), S, "sim").start()
    sent = [sim.send(inputs.Percepts(objects=(block(f"b{i}", 0.1 * i),)), time_ns=i) for i in range(1, 6)]
    on_the_way = [shell.inbox.get_nowait() for _ in sent]
    forged = inputs.Input(source="sim", input_id=3, time_ns=3, body=inputs.Percepts(objects=(block("b3", 0.9),)))
    overtaking = (keys.source_input_key(S, "percepts", "sim"), codec.encode(forged))
    shell.process(on_the_way[:2] + [overtaking] + on_the_way[3:] + on_the_way[2:3])
    assert sim.renumbered == 1 and sim.current_id(3) == 6
    assert [r.input_id for r in sim.unacknowledged()] == [6]
    tick = sim.send(inputs.Tick(), time_ns=10)  # the renumbered percept goes first
    shell.process([shell.inbox.get_nowait() for _ in range(shell.inbox.qsize())])
    assert sim.unacknowledged() == []
    seq_of = {e.record.input_id: e.seq for e in journal.entries if e.is_input and e.record.source == "sim"}
    for record in sent:  # each told where it was journaled: the third under its new id
        ack = sim.ack_of(record.input_id)
        assert ack is not None and ack.accepted and ack.seq == seq_of[sim.current_id(record.input_id)]
    assert sim.wait_ack(tick.input_id, 0).accepted
    taken = [(e.record.input_id, e.record.body) for e in journal.entries if e.is_input and e.record.source == "sim"]
    assert [input_id for input_id, _ in taken] == [1, 2, 3, 4, 5, 6, 7]
    assert [body for _, body in taken[:6]] == [s.body for s in sent[:2]] + [forged.body] + [s.body for s in sent[3:]] + [sent[2].body]
    assert engine.state["world"].objects["b3"] == sent[2].body.objects[0]
