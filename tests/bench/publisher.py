"""The adapter's side of the cross-process ingest figure, run as its own process:

    python -m tests.bench.publisher raw|engine ENDPOINT N

It publishes N percepts inputs as fast as it can and prints one number: inputs per second
from its first put until the engine acknowledged the last (`engine`), or until a raw
subscriber said it had them all (`raw`)."""

from __future__ import annotations

import sys
import threading
import time

from adapters.bus import BusConfig, ZenohBus
from schemas import codec, inputs

SESSION = "bench"
DONE_KEY, PING_KEY, PONG_KEY, RAW_KEY = "bench/done", "bench/ping", "bench/pong", "bench/raw"


def bench_objects(n: int = 30) -> list[inputs.ObjectPercept]:
    """The things every bench's percepts are about (`tests.bench.run` uses them too)."""
    return [inputs.ObjectPercept(f"o{i}", "block", "red", (0.05, 0.05, 0.05), (0.02 * i, 0.0, 0.025, 1, 0, 0, 0))
            for i in range(n)]


def percept_inputs(n: int, first_id: int = 1, per_event: int = 1, source: str = "sim") -> list[inputs.Input]:
    """n percepts inputs 33 ms apart, each about `per_event` of the bench objects in turn."""
    objects = bench_objects()
    return [inputs.Input(source=source, input_id=first_id + i, time_ns=i * 33_000_000,
                         body=inputs.Percepts(objects=tuple(objects[(i + k) % 30] for k in range(per_event))))
            for i in range(n)]


def percepts(n: int, first_id: int) -> list[bytes]:
    return [codec.encode(r) for r in percept_inputs(n, first_id)]


def _raw(bus: ZenohBus, n: int) -> float:
    done, ready = threading.Event(), threading.Event()
    bus.subscribe(DONE_KEY, lambda k, d: done.set())
    bus.subscribe(PONG_KEY, lambda k, d: ready.set())
    while not ready.wait(0.05):  # the subscriber hears us from here on
        bus.put(PING_KEY, b"")
    payload = percepts(1, 1)[0]
    start = time.perf_counter()
    for _ in range(n):
        bus.put(RAW_KEY, payload)
    if not done.wait(120):
        raise TimeoutError("the raw subscriber did not get every sample")
    return n / (time.perf_counter() - start)


def _engine(bus: ZenohBus, n: int) -> float:
    from adapters.client import AdapterClient
    from engine.core import input_key

    client = AdapterClient(bus, SESSION, "sim").start()
    client.send_and_wait(inputs.Tick(), timeout_s=10)  # the link is up and the engine answers
    payloads, key = percepts(n, 2), input_key(SESSION, "percepts")
    client.published(n + 1)
    start = time.perf_counter()
    for payload in payloads:
        bus.put(key, payload)
    if client.wait_ack(n + 1, timeout_s=120) is None:
        raise TimeoutError("the engine did not acknowledge the last input")
    return n / (time.perf_counter() - start)


def main(argv: list[str]) -> int:
    mode, endpoint, n = argv[0], argv[1], int(argv[2])
    with ZenohBus(BusConfig(connect=(endpoint,))) as bus:
        print(round(_raw(bus, n) if mode == "raw" else _engine(bus, n)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
