"""The Zenoh bus as the engine uses it: its queue of inputs, taken in batches; and the one
`Bus` protocol both buses keep."""

from __future__ import annotations

import inspect
import threading

import pytest

from adapters.bus import BusConfig, LocalBus, ZenohBus
from engine.cli.session import free_endpoint
from schemas.bus import Bus

BUS_CALLS = sorted(name for name, value in vars(Bus).items() if callable(value) and not name.startswith("_"))


@pytest.mark.parametrize("implementation", [ZenohBus, LocalBus])
def test_each_bus_has_every_call_of_the_bus_protocol_with_its_parameters(implementation):
    assert BUS_CALLS  # the protocol declares its calls
    for name in BUS_CALLS:
        expected = list(inspect.signature(getattr(Bus, name)).parameters)
        assert list(inspect.signature(getattr(implementation, name)).parameters) == expected, name


def test_taking_in_batches_keeps_every_sample_in_order_within_the_limit_and_leaves_out_wake_ups():
    endpoint = free_endpoint()
    with ZenohBus(BusConfig(listen=(endpoint,))) as engine_side, ZenohBus(BusConfig(connect=(endpoint,))) as adapter:
        fifo = engine_side.subscribe_fifo("t/in/**")
        ready, ended = threading.Event(), threading.Event()
        engine_side.subscribe("t/ready", lambda k, d: ready.set())
        engine_side.subscribe("t/in/end", lambda k, d: ended.set())
        while not ready.wait(0.05):  # the adapter's samples reach the engine's session from here on
            adapter.put("t/ready", b"")
        sent = []
        for i in range(40):
            adapter.put("t/in/percepts", str(i).encode())
            sent.append(("t/in/percepts", str(i).encode()))
            if i % 10 == 0:
                adapter.put("t/in/_wake", b"")
        adapter.put("t/in/end", b"")
        assert ended.wait(10)  # so every sample waits in the queue: the limit must cut the takes
        taken, sizes = [], []

        def take_all() -> None:
            while not taken or taken[-1][0] != "t/in/end":
                batch = fifo.take(6, leave_out="t/in/_wake")
                sizes.append(len(batch))
                taken.extend(batch)

        taker = threading.Thread(target=take_all, daemon=True)
        taker.start()
        taker.join(10)
        assert not taker.is_alive(), f"took only {len(taken)} samples"
    assert taken == sent + [("t/in/end", b"")]
    assert max(sizes) == 6
