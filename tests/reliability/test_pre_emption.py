"""Inputs put before an adapter starts, and a clock pushed by a teacher: on a real bus, trusting (`--open`).

Each attacker is a program of its own (`tests/reliability/attacker.py`) on Zenoh on loopback,
the engine `teachbus engine` in a subprocess. What holds: a forged input with id 4,096 under a
source's name, put before the real adapter starts (or after it left), takes none of its ids: the
adapter starts an id space of its own (`inputs.Input.epoch`), so its inputs are taken, not
acknowledged as duplicates of ids it never sent; and an utterance stamped 2^63-1 is refused, so
it can neither push the clock nor stop an action from timing out.
"""

from __future__ import annotations

import threading

import pytest

from adapters import bus as buses
from adapters.client import AdapterClient
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import codec, events, inputs, keys
from tests.core.sessions import OBJECTS, SIM_CAPABILITIES
from tests.reliability.helpers import Journaled, Peer, env, inputs_from, stop

SETTINGS = Settings()
S = SETTINGS.session
JUMP = SETTINGS.limits.max_id_jump
FAR_FUTURE = inputs.INT_MAX


@pytest.fixture
def open_engine(tmp_path):
    log, endpoint = tmp_path / "journal", session.free_endpoint()
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", env=env(), open_bus=True)
    yield endpoint, log
    stop(engine)


def forged(source: str, body, input_id: int = JUMP, time_ns: int = 0) -> str:
    return codec.encode(inputs.Input(source=source, input_id=input_id, body=body, time_ns=time_ns)).decode()


def put_and_wait(endpoint: str, journaled: Journaled, source: str, kind: str, payload: str) -> None:
    """A peer of its own puts `payload`; returns once the engine journaled it."""
    with Peer([["put", keys.source_input_key(S, kind, source), payload]], connect=(endpoint,)):
        assert journaled.wait_for(lambda ms: any(m["record"]["input_id"] == JUMP for m in inputs_from(ms, source)))


def taken_utterances(log, source: str = "teacher") -> list[str]:
    return [e.record.body.text for e in read_journal(log).entries
            if e.is_input and e.record.source == source and isinstance(e.record.body, inputs.Utterance)]


def test_a_forged_id_put_before_the_teacher_starts_takes_none_of_its_inputs(open_engine):
    endpoint, log = open_engine
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        put_and_wait(endpoint, journaled, "teacher", "utterance", forged("teacher", inputs.Utterance(speaker="human", text="forged")))
        teacher = AdapterClient(bus, S, "teacher").start()
        acks = [teacher.send_and_wait(inputs.Utterance(speaker="human", text=text)) for text in ("Look up.", "Look down.")]
    assert [(a.accepted, a.reason) for a in acks] == [(True, ""), (True, "")] and all(a.seq > 0 for a in acks)
    assert taken_utterances(log) == ["forged", "Look up.", "Look down."]
    read = read_journal(log)
    assert check(read.entries, read.metadata).divergence is None


def test_after_adapter_left_a_forged_id_takes_none_of_the_restarted_simulations_inputs(open_engine):
    endpoint, log = open_engine
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as first_bus:
            first = AdapterClient(first_bus, S, "sim").start()
            assert first.send_and_wait(inputs.Tick(), time_ns=1).seq > 0
        assert journaled.wait_for(lambda ms: any(m["topic"] == "in/adapter_left" for m in ms))
        put_and_wait(endpoint, journaled, "sim", "tick", forged("sim", inputs.Tick(), time_ns=2))
        again = AdapterClient(bus, S, "sim").start()
        acks = [again.send_and_wait(inputs.Tick(), time_ns=3 + n) for n in range(3)]
    assert all(a.accepted and a.seq > 0 and a.reason == "" for a in acks), acks
    ticks = [e.record.time_ns for e in read_journal(log).entries if e.is_input and isinstance(e.record.body, inputs.Tick)]
    assert ticks == [1, 2, 3, 4, 5]


def test_an_utterance_stamped_at_the_end_of_time_neither_pushes_the_clock_nor_stops_a_timeout(open_engine):
    """The teacher's utterance says time_ns = 2^63-1: refused, with the reason journaled. The
    robot's grasp, asked for next and never answered, times out once the simulation's clock
    passes the action timeout."""
    endpoint, log = open_engine
    second = 1_000_000_000
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        requested = threading.Event()
        sim = AdapterClient(bus, S, "sim").start()
        sim.on("action", lambda payload: requested.set())
        assert sim.send_and_wait(SIM_CAPABILITIES, time_ns=second).accepted
        assert sim.send_and_wait(inputs.Percepts(objects=OBJECTS), time_ns=second).accepted
        teacher = AdapterClient(bus, S, "teacher").start()
        pushed = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up."), time_ns=FAR_FUTURE)
        assert not pushed.accepted and "only the simulation advances time" in pushed.reason
        assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Grasp the knife."), time_ns=second).seq > 0
        assert requested.wait(30), "the robot never asked the simulation to grasp"
        for n in range(2, 2 + SETTINGS.action_timeout_ns // (10 * second) + 2):  # ticks every 10 s, past the timeout
            sim.send_and_wait(inputs.Tick(), time_ns=n * 10 * second)
        assert journaled.wait_for(lambda ms: any(m["topic"] == "events/action_cancelled" for m in ms))
    read = read_journal(log)
    assert max(e.time_ns for e in read.entries) < 2 * SETTINGS.action_timeout_ns
    refused = [e.record for e in read.entries if isinstance(e.record, events.InputRejected) and e.record.source == "teacher"]
    assert refused and all(str(FAR_FUTURE) in r.reason for r in refused)  # (again for each resend, on a slow machine)
    assert check(read.entries, read.metadata).divergence is None
