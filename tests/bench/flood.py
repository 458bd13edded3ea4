"""The engine's memory under a flood: `teachbus engine` in its own process, and a publisher in
another that sends 3-object percepts as fast as Zenoh lets it (unpaced), or waiting for the
ack of every thousandth (paced, window 1,000: the baseline). The figure is the engine's
resident memory before, at its peak and after; bounded intake means the unpaced flood slows
the publisher (congestion control BLOCK on a bounded queue) instead of growing the engine.

    python -m tests.bench.flood publish ENDPOINT N paced|unpaced   (the publisher's side)
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

from schemas import codec, inputs, keys

SESSION = "default"
WINDOW = 1000
LIMIT_MB = 400
RETURN_MB = 50  # after the flood, the engine's memory within this of what it was before


LARGE_OBJECTS = 1024  # the most a percepts input may hold: with long names, just under the engine's byte limit


def _payload_template(objects: int = 3) -> tuple[bytes, bytes]:
    """A percepts input of `objects` objects split where its id goes; the large one's names are
    long enough to bring it within a few KB of `Limits.max_input_bytes` (256 KB)."""
    long = objects > 3
    name = "object-with-a-long-name-of-sixty-characters-or-so-number-" if long else "o"
    kind = "a-block-of-wood-painted-in-a-colour-and-long-named-kind" if long else "block"
    colour = "a-shade-of-red-between-scarlet-and-crimson" if long else "red"
    found = tuple(inputs.ObjectPercept(f"{name}{k}", kind, colour, (0.05, 0.05, 0.05), (0.02 * k, 0.0, 0.025, 1, 0, 0, 0))
                  for k in range(objects))
    data = codec.encode(inputs.Input(source="sim", input_id=123456789, body=inputs.Percepts(objects=found)))
    head, tail = data.split(b"123456789")
    return head, tail


def publish(endpoint: str, n: int, paced: bool, objects: int = 3) -> int:
    from adapters.bus import BusConfig, ZenohBus
    from adapters.client import AdapterClient

    with ZenohBus(BusConfig(connect=(endpoint,))) as bus:
        client = AdapterClient(bus, SESSION, "sim").start()
        client.send_and_wait(inputs.Tick(), timeout_s=10)  # the link is up: id 1
        head, tail = _payload_template(objects)
        key, put = keys.source_input_key(SESSION, "percepts", "sim"), bus.put
        client.published(n + 1)
        for input_id in range(2, n + 2):
            put(key, b"%s%d%s" % (head, input_id, tail))
            if paced and input_id % WINDOW == 0 and client.wait_ack(input_id, 60) is None:
                raise TimeoutError(f"no ack for input {input_id}")
        if client.wait_ack(n + 1, 300) is None:
            raise TimeoutError("the engine did not acknowledge the last input")
    return 0


def _rss_mb(pid: int) -> float:
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024
    return 0.0


def flood_round(n: int, paced: bool, objects: int = 3) -> dict:
    """One engine, one flood: its RSS before, at the peak and after (MB), and the rate."""
    from engine.cli import session
    from engine.settings import Settings
    from tests.reliability.helpers import env

    with tempfile.TemporaryDirectory() as tmp:
        endpoint = session.free_endpoint()
        engine = session.spawn_engine(Settings(), Path(tmp) / "journal", endpoint, "handover", env=env(),
                                      stderr=subprocess.DEVNULL, open_bus=True)  # as measured before the session's keys
        try:
            from adapters.bus import BusConfig, ZenohBus

            with ZenohBus(BusConfig(connect=(endpoint,))) as bus:
                if not session.wait_for_engine(bus, SESSION):
                    raise TimeoutError("the engine did not start")
            before = _rss_mb(engine.pid)
            peak = [before]
            done = threading.Event()

            def sample() -> None:
                while not done.wait(0.05):
                    peak[0] = max(peak[0], _rss_mb(engine.pid))

            sampler = threading.Thread(target=sample, daemon=True)
            sampler.start()
            start = time.perf_counter()
            subprocess.run([sys.executable, "-m", "tests.bench.flood", "publish", endpoint, str(n),
                            "paced" if paced else "unpaced", str(objects)], env=env(), check=True, timeout=1800)
            elapsed = time.perf_counter() - start
            done.set()
            sampler.join()
            after = _rss_mb(engine.pid)
        finally:
            session.stop_engine(engine)
    return {"before_mb": round(before, 1), "peak_mb": round(max(peak[0], after), 1), "after_mb": round(after, 1),
            "inputs_per_s": round(n / elapsed)}


def bench_flood(n: int, objects: int = 3) -> dict:
    """The figure: the unpaced flood's peak RSS, the paced one's as the baseline; and whether
    the engine came back to within `RETURN_MB` of its start after the flood."""
    unpaced, paced = flood_round(n, False, objects), flood_round(n, True, objects)
    head, tail = _payload_template(objects)
    return {"figure": "flood_engine_rss_mb" if objects == 3 else "flood_large_engine_rss_mb", "inputs": n,
            "objects": objects, "input_bytes": len(head) + len(tail) + 6, "value": unpaced["peak_mb"],
            "unpaced": unpaced, "baseline": f"paced, window {WINDOW}", "baseline_value": paced["peak_mb"],
            "ratio": round(unpaced["peak_mb"] / paced["peak_mb"], 3), "paced": paced,
            # what the flood itself adds, apart from what the engine holds from its start (its language)
            "added_at_peak_mb": round(unpaced["peak_mb"] - unpaced["before_mb"], 1),
            "baseline_added_at_peak_mb": round(paced["peak_mb"] - paced["before_mb"], 1),
            "limit_mb": LIMIT_MB, "return_mb": RETURN_MB,
            "met": unpaced["peak_mb"] < LIMIT_MB and unpaced["after_mb"] - unpaced["before_mb"] <= RETURN_MB}


if __name__ == "__main__":
    if sys.argv[1:2] == ["publish"]:
        sys.exit(publish(sys.argv[2], int(sys.argv[3]), sys.argv[4] == "paced", int(sys.argv[5]) if len(sys.argv) > 5 else 3))
    import json

    print(json.dumps(bench_flood(int(sys.argv[1]) if len(sys.argv) > 1 else 20_000), sort_keys=True))
