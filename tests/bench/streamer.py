"""A simulation adapter in its own process, streaming in real time (the latency-under-load figure):

    python -m tests.bench.streamer ENDPOINT [SCENE [--ticks-only]]

The kinematic tabletop on SCENE (default `soak`: 30 objects) behind a `SimAdapter`, as
`teachbus sim` runs it, stepped in lockstep with the engine at 30 Hz of wall-clock time: each
control period it steps the world, reports finished actions, sends the percepts of every
object, sends a tick and waits for its ack, then starts the actions the engine requested
(so it answers the bench's "Look up." the way a simulation does).

It prints `ready` once the engine acknowledged its capabilities and it has streamed a second,
streams until its standard input closes, then prints one JSON line about the stream: periods,
the rate it achieved, how late the periods started (a period that cannot keep up is late).
"""

from __future__ import annotations

import json
import sys
import threading
import time

from adapters.bus import BusConfig, ZenohBus
from schemas import inputs

SESSION = "bench"
WARMUP_S = 1.0


def main(argv: list[str]) -> int:
    from adapters.client import AdapterClient
    from adapters.sim_adapter import SimAdapter
    from engine.cli.session import load_world

    endpoint = argv[0]
    scene = argv[1] if len(argv) > 1 else "soak"
    ticks_only = "--ticks-only" in argv[2:]  # for comparisons: the lockstep without the percepts
    world = load_world(scene, 0, physics=False)
    stop = threading.Event()
    threading.Thread(target=lambda: (sys.stdin.read(), stop.set()), daemon=True).start()
    with ZenohBus(BusConfig(connect=(endpoint,))) as bus:
        client = AdapterClient(bus, SESSION, "sim").start()
        sim = SimAdapter(world, client)
        if ticks_only:
            sim.percepts = lambda: inputs.Percepts()
        sim.start()  # capabilities, acknowledged
        period_s = world.dt_ns * sim.steps_per_period / 1e9
        objects = len(world.objects())
        started = time.perf_counter()
        periods, late, worst_late, last_start = 0, 0, 0.0, started
        said_ready = False
        while not stop.is_set():
            due = started + periods * period_s
            now = time.perf_counter()
            if now < due:
                time.sleep(due - now)
            elif now - due > period_s / 2:
                late += 1
            last_start = time.perf_counter()
            worst_late = max(worst_late, last_start - due)
            sim.period()
            periods += 1
            if not said_ready and periods * period_s >= WARMUP_S:
                print("ready", flush=True)
                said_ready = True
        span = last_start - started  # from the first period's start to the last one's
    print(json.dumps({"periods": periods, "objects": objects, "hz": round((periods - 1) / span, 2) if span > 0 else None,
                      "target_hz": round(1 / period_s, 2), "late_periods": late,
                      "worst_start_late_ms": round(worst_late * 1000, 2), "resent": client.resent}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
