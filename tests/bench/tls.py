"""What the session's keys cost (issue 30.2): the latency and ingest figures over mutual TLS
beside the same over plain TCP (`--open`), in turns in the same run, and the time a session
takes to start with them (making the keys, opening two sessions and their handshake) beside
opening the same two without.

Both sides put inputs on the key naming their source (`in/<kind>/<source>`), as `AdapterClient`
does and the session's access rules want, so the two differ only in TLS and access control.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path

from engine import session_keys
from tests.bench import run
from tests.bench.publisher import percepts


def _keys(root: Path) -> session_keys.SessionKeys:
    return session_keys.ensure(run.SETTINGS.session, root=root)


def _make_keys_seconds(root: Path) -> float:
    start = time.perf_counter()
    _keys(root)
    return time.perf_counter() - start


def _start_seconds(keys: session_keys.SessionKeys | None) -> float:
    """Seconds from opening an engine's Zenoh session and an adapter's to their hearing each other
    (with `keys`, over mutual TLS: the handshake and the certificates' checks)."""
    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint

    endpoint = free_endpoint()
    engine, adapter = BusConfig(listen=(endpoint,)), BusConfig(connect=(endpoint,))
    if keys is not None:
        endpoint = session_keys.over_tls([endpoint])[0]
        engine = BusConfig(listen=(endpoint,), config_file=str(keys.config("engine")))
        adapter = BusConfig(connect=(endpoint,), config_file=str(keys.config("script")))
    start = time.perf_counter()
    with ZenohBus(engine) as a, ZenohBus(adapter) as b:
        _heard(a, b)
        return time.perf_counter() - start


def _heard(engine_bus, adapter_bus) -> None:
    """Until a token of the engine reaches the adapter (what `wait_for_engine` waits for)."""
    import threading

    seen = threading.Event()
    key = f"teachbus/{run.SETTINGS.session}/alive/engine"
    adapter_bus.watch_liveliness(key, lambda k, alive: seen.set() if alive else None)
    engine_bus.token(key)
    if not seen.wait(10):
        raise RuntimeError("the two sessions did not hear each other within 10 s")


def bench_tls(n_latency: int, n_ingest: int, rounds: int, starts: int = 20) -> None:
    payloads = percepts(n_ingest, first_id=2)
    latency: dict[str, list[float]] = {"open": [], "tls": []}
    ingest: dict[str, list[float]] = {"open": [], "tls": []}
    start: dict[str, list[float]] = {"open": [], "tls": []}
    with tempfile.TemporaryDirectory() as tmp:
        keys = _keys(Path(tmp) / "runtime")
        run._utterance_latencies(3)  # untimed: the engine's first utterance imports the language libraries
        for i in range(rounds):
            modes = [("open", None), ("tls", keys)]
            for mode, mode_keys in modes if i % 2 == 0 else modes[::-1]:  # in turns, each first every other round
                latency[mode] += run._utterance_latencies(n_latency, keys=mode_keys)
                ingest[mode].append(run._engine_ingest_rate(payloads, keys=mode_keys, sourced=True).rate)
        for i in range(starts):
            start["open"].append(_start_seconds(None))
            start["tls"].append(_start_seconds(keys))
        making = [_make_keys_seconds(Path(tmp) / f"fresh-{i}") for i in range(starts)]
    quantiles = {mode: (run._quantile(sorted(s), 0.5), run._quantile(sorted(s), 0.99)) for mode, s in latency.items()}
    (p50, p99), (base50, base99) = quantiles["tls"], quantiles["open"]
    run.emit({"figure": "utterance_to_first_effect_tls_ms", "samples": len(latency["tls"]), "rounds": rounds,
              "p50": run._round(p50), "p99": run._round(p99), "baseline": "the same over plain TCP (--open)",
              "baseline_p50": run._round(base50), "baseline_p99": run._round(base99),
              "ratio_p50": run._round(p50 / base50 if p50 and base50 else None, 2),
              "ratio_p99": run._round(p99 / base99 if p99 and base99 else None, 2),
              "target": "p50 <= 1 ms, p99 <= 5 ms", "met": run._latency_met(p50, p99)})
    run.emit({"figure": "bus_ingest_tls_inputs_per_s", "inputs": n_ingest, "rounds": rounds,
              "value": round(statistics.median(ingest["tls"])), "baseline": "the same over plain TCP (--open)",
              "baseline_value": round(statistics.median(ingest["open"])), **run._paired(ingest["tls"], ingest["open"]),
              "target": None, "note": "for information: what TLS and access control cost the ingest"})
    run.emit({"figure": "session_start_tls_s", "rounds": starts,
              "what": "an engine's and an adapter's Zenoh sessions opened until the adapter hears the engine's token",
              "value": round(statistics.median(start["tls"]), 4), "mean": round(statistics.fmean(start["tls"]), 4),
              "baseline": "the same two sessions over plain TCP", "baseline_value": round(statistics.median(start["open"]), 4),
              "baseline_mean": round(statistics.fmean(start["open"]), 4),
              "making_keys_s": round(statistics.median(making), 4), "target": None,
              "note": "Zenoh's open returns after the link is up or after its 0.5 s scouting delay, whichever is first, "
                      "so both figures are either a few ms or about 0.5 s"})
