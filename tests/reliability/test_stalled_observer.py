"""A subscriber to the journal stream (`events`) that stops reading (SIGSTOP) does not stall
the engine: `events` drops what that subscriber cannot take, and acks never wait behind it.

Before, every ack paused about 5 s once the stopped subscriber's link was full (Zenoh's
BLOCK congestion control on `events`).
"""

from __future__ import annotations

import os
import signal

from adapters.client import AdapterClient
from engine import session_keys
from engine.cli import session
from engine.settings import Settings
from schemas import inputs, keys
from tests.reliability.helpers import Peer, engine_bus, env, stop

SETTINGS = Settings()
S = SETTINGS.session
PERCEPTS = 20_000  # each ~1 KB on `events`: far more than the stopped subscriber's link holds
ACK_BOUND_S = 4.0  # a stall was 5 s (Zenoh blocking until it closes the link); a tick is answered in milliseconds


def scene(i: int) -> inputs.Percepts:
    objects = tuple(inputs.ObjectPercept(id=f"obj{k}", type="cup", colour="red", size=(0.1, 0.1, 0.1),
                                         pose=(0.001 * i, 0.1 * k, 0.8, 1.0, 0.0, 0.0, 0.0)) for k in range(3))
    return inputs.Percepts(objects=objects)


def test_a_stopped_events_subscriber_does_not_stall_the_acks(tmp_path):
    log, endpoint = tmp_path / "journal", session.free_endpoint()
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", env=env())
    try:
        with engine_bus(endpoint) as bus:
            assert session.wait_for_engine(bus, S)
            sim = AdapterClient(bus, S, "sim").start()
            observing = dict(connect=session_keys.over_tls([endpoint]), config=session_keys.find(S).config("observer"))
            with Peer([["subscribe", keys.events_key(S), "reading"], ["wait_stdin"]], **observing) as observer:
                for t in range(1, 101):  # until the observer reads the journal stream
                    assert sim.send_and_wait(inputs.Tick(), time_ns=t).seq > 0
                    if observer.said("reading", 0.1):
                        break
                assert observer.said("reading", 0)
                flood(sim, observer)
            assert engine.poll() is None
    finally:
        stop(engine)


def flood(sim: AdapterClient, observer: Peer) -> None:
    """Percepts while the observer is stopped, a tick every thousand: each must be acknowledged
    within the bound (AckTimeout otherwise)."""
    os.kill(observer.proc.pid, signal.SIGSTOP)
    try:
        for i in range(1, PERCEPTS + 1):
            sim.send(scene(i), time_ns=i * 1_000_000)
            if i % 1000 == 0:
                ack = sim.send_and_wait(inputs.Tick(), time_ns=i * 1_000_000, timeout_s=ACK_BOUND_S, retries=0)
                assert ack.accepted
    finally:
        os.kill(observer.proc.pid, signal.SIGCONT)
