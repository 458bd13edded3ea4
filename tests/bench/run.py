"""`make bench`: one JSON line per figure, each with a baseline measured in the same run.

These machines are shared and noisy, so figures are reported as ratios against a baseline
taken here, now, on the same data. `--quick` runs smaller sizes (a smoke test of the bench);
`--only NAME` (repeatable) picks figures; `--soak-seconds S` sets the simulated length of the
soak, whose journal the `teachbus state` figure reads (two simulated hours by default, so
that the second hour's memory shows whether it stays flat; a minute with `--quick`). docs/performance.md says what each figure measures and why.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import NamedTuple

import msgspec

from engine import app, subsystems
from engine.core import input_key
from engine.settings import Settings
from schemas import codec, inputs
from schemas.keys import source_input_key
from tests.bench.flood import LARGE_OBJECTS
from tests.bench.publisher import bench_objects, percept_inputs, percepts

SETTINGS = Settings(session="bench")


def emit(figure: dict) -> None:
    print(json.dumps(figure, sort_keys=True), flush=True)


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


# --- fold ----------------------------------------------------------------------------------
def _best_rate(n: int, run, repeats: int = 5) -> float:
    """Events per second of the fastest of several runs: the others were slowed by neighbours."""
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        run()
        best = min(best, time.perf_counter() - start)
    return n / best


def bench_fold(n: int) -> None:
    registry = subsystems.build(SETTINGS)
    records = [(i + 1, r.time_ns, r) for i, r in enumerate(percept_inputs(n))]
    ours = _best_rate(n, lambda: registry.fold(registry.initial(), records))

    def latest_only() -> None:  # the least a fold of percepts can do: keep the latest per object
        latest: dict[str, object] = {}
        for _, _, r in records:
            for o in r.body.objects:
                latest[o.id] = o

    baseline = _best_rate(n, latest_only)
    emit({"figure": "fold_events_per_s", "events": n, "value": round(ours), "baseline": "dict of latest percepts",
          "baseline_value": round(baseline), "ratio": round(ours / baseline, 3), "target": ">= 1000000 events/s"})
    # as a lockstep simulation sends them: each percepts followed by a tick, so no runs to fold
    stream = []
    for _, time_ns, r in records:
        stream.append(msgspec.structs.replace(r, input_id=len(stream) + 1))
        stream.append(inputs.Input(source="sim", input_id=len(stream) + 1, time_ns=time_ns, body=inputs.Tick()))
    alternating = [(seq, r.time_ns, r) for seq, r in enumerate(stream, start=1)]
    mixed = _best_rate(len(alternating), lambda: registry.fold(registry.initial(), alternating))
    emit({"figure": "fold_percepts_and_ticks_alternating_events_per_s", "events": len(alternating), "value": round(mixed),
          "baseline": "fold of percepts alone (above)", "baseline_value": round(ours), "ratio": round(mixed / ours, 3)})


# --- replay --------------------------------------------------------------------------------
def _write_journal(path: Path, n: int) -> None:
    from replay.mcap_journal import McapJournal

    journal = McapJournal(path, metadata=app.settings_metadata(SETTINGS))
    engine = app.fresh_engine(SETTINGS, journal)
    for i, record in enumerate(percept_inputs(n)):
        engine.accept_input(record)
        if i % 64 == 0:
            journal.flush()
    journal.close()


def bench_replay(n: int, rounds: int = 5) -> None:
    """Read, decode and fold a journal of n percepts, beside mcap's `StreamReader` over the same
    file, in turns (the order swapped each round): the median of each round's own ratio, so a
    neighbour's burst on the shared machine slows one round, not the figure."""
    from replay.reader import iter_raw, read_journal

    def raw_rate(path: Path) -> tuple[float, int]:
        start = time.perf_counter()
        count = sum(1 for _ in iter_raw(path))
        return count / (time.perf_counter() - start), count

    def our_rate(path: Path) -> float:
        start = time.perf_counter()
        read = read_journal(path)
        registry = subsystems.build(SETTINGS)
        registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in read.entries))
        return len(read.entries) / (time.perf_counter() - start)

    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "journal"
        _write_journal(path, n)
        ours, raw, count = [], [], 0
        for i in range(rounds):
            if i % 2:
                ours.append(our_rate(path))
                rate, count = raw_rate(path)
                raw.append(rate)
            else:
                rate, count = raw_rate(path)
                raw.append(rate)
                ours.append(our_rate(path))
    each = [o / r for o, r in zip(ours, raw)]
    emit({"figure": "replay_records_per_s", "records": count, "rounds": rounds, "value": round(statistics.median(ours)),
          "baseline": "mcap StreamReader, same file", "baseline_value": round(statistics.median(raw)),
          "ratio": round(statistics.median(each), 3), "ratio_each_round": [round(r, 3) for r in each],
          "target": ">= 0.70 of raw"})


def _journal_shape(log: Path) -> dict:
    """A journal's size, chunks and messages (mcap's summary of each segment)."""
    from mcap.reader import make_reader

    from replay.mcap_journal import segment_paths

    size = chunks = messages = 0
    for file in segment_paths(log):
        size += file.stat().st_size
        with open(file, "rb") as f:
            summary = make_reader(f).get_summary()
        chunks += summary.statistics.chunk_count
        messages += summary.statistics.message_count
    return {"journal_bytes": size, "chunks": chunks, "messages": messages,
            "messages_per_chunk": round(messages / chunks, 1) if chunks else None}


def bench_journal() -> None:
    """The journal of a SAPIEN handover session (tests/sessions/handover.txt): its size per
    session and per simulated hour, and how many messages a chunk holds."""
    from adapters.session_script import load_script
    from engine.cli.session import run_local
    from replay.reader import read_journal

    with tempfile.TemporaryDirectory() as tmp:
        outcome = run_local("handover", load_script("tests/sessions/handover.txt"), Path(tmp) / "j", SETTINGS,
                            physics=True)
        simulated = read_journal(outcome.log).entries[-1].time_ns / 1e9
        shape = _journal_shape(outcome.log)
    emit({"figure": "journal_of_a_session_mb", "session": "handover (SAPIEN)", "simulated_s": round(simulated, 2),
          "value": round(shape["journal_bytes"] / 1e6, 3),
          "mb_per_simulated_hour": round(shape["journal_bytes"] / 1e6 * 3600 / max(simulated, 1e-9), 1), **shape,
          "completed": outcome.result.completed})


# --- bus ingest and latency ----------------------------------------------------------------
def _wait_linked(a, b) -> None:
    """Until what `b` publishes reaches `a`'s subscribers."""
    ready = threading.Event()
    a.subscribe("bench/ready", lambda k, d: ready.set())
    while not ready.is_set():
        b.put("bench/ready", b"")
        ready.wait(0.05)


def _raw_zenoh_rate(n: int, payload: bytes) -> float:
    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint

    endpoint = free_endpoint()
    done = threading.Event()
    got = [0]

    def on_message(key: str, data: bytes) -> None:
        got[0] += 1
        if got[0] == n:
            done.set()

    with ZenohBus(BusConfig(listen=(endpoint,))) as a, ZenohBus(BusConfig(connect=(endpoint,))) as b:
        a.subscribe("bench/raw", on_message)
        _wait_linked(a, b)
        start = time.perf_counter()
        for _ in range(n):
            b.put("bench/raw", payload)
        done.wait(60)
        return got[0] / (time.perf_counter() - start)


def _drain_and_decode_rate(n: int, payloads: list[bytes]) -> float:
    """The least an engine must do per input: take it from Zenoh's queue and decode it, validated."""
    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint

    endpoint = free_endpoint()
    done = threading.Event()
    with ZenohBus(BusConfig(listen=(endpoint,))) as a, ZenohBus(BusConfig(connect=(endpoint,))) as b:
        fifo = a.subscribe_fifo("bench/in")

        def drain() -> None:
            taken = 0
            while taken < n:
                batch = fifo.take(256)
                for _, payload in batch:
                    codec.decode_input(payload)
                taken += len(batch)
            done.set()

        _wait_linked(a, b)
        threading.Thread(target=drain, daemon=True).start()
        start = time.perf_counter()
        for p in payloads:
            b.put("bench/in", p)
        done.wait(60)
        return n / (time.perf_counter() - start)


def _engine_on_zenoh(tmp: Path, keys=None):
    """An engine on its own Zenoh session; with `keys` (`engine.session_keys.SessionKeys`) over
    mutual TLS with the session's keys, as `teachbus engine` is by default."""
    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint
    from engine.shell import EngineShell
    from replay.mcap_journal import McapJournal

    endpoint = free_endpoint()
    if keys is None:
        bus = ZenohBus(BusConfig(listen=(endpoint,)))
    else:
        endpoint = "tls/" + endpoint.removeprefix("tcp/")
        bus = ZenohBus(BusConfig(listen=(endpoint,), config_file=str(keys.config("engine"))))
    engine = app.fresh_engine(SETTINGS, McapJournal(tmp / "journal", metadata=app.settings_metadata(SETTINGS)))
    shell = EngineShell(engine, bus)
    shell.start()
    thread = threading.Thread(target=shell.run, daemon=True)
    thread.start()
    return endpoint, bus, engine, shell, thread


def _client(endpoint: str, name: str, keys=None):
    from adapters.bus import BusConfig, ZenohBus
    from adapters.client import AdapterClient

    bus = ZenohBus(BusConfig(connect=(endpoint,), config_file=str(keys.config("script")) if keys else None))
    client = AdapterClient(bus, SETTINGS.session, name).start()
    client.send_and_wait(inputs.Tick(), timeout_s=5)  # the link is up and the engine answers
    return bus, client


class IngestRound(NamedTuple):
    rate: float  # inputs per second, from the first put to the last ack
    acknowledged: bool
    accepted: int
    largest_backlog: int
    engine_cpu_us: float  # CPU time of the engine's thread, per input
    publisher_cpu_us: float  # CPU time of the publishing thread (its puts), per input


def _engine_ingest_rate(payloads: list[bytes], keys=None, sourced: bool = False) -> IngestRound:
    """`payloads`: percepts of source "sim" numbered from 2 (1 is the client's first tick); with
    `keys` over mutual TLS; with `keys` or `sourced` on the key that names the source (as
    `AdapterClient` puts, and as the session's access rules want)."""
    n = len(payloads)
    with tempfile.TemporaryDirectory() as tmp:
        endpoint, engine_bus, engine, shell, thread = _engine_on_zenoh(Path(tmp), keys)
        bus, client = _client(endpoint, "sim", keys)
        key = (source_input_key(SETTINGS.session, "percepts", "sim") if keys is not None or sourced
               else input_key(SETTINGS.session, "percepts"))
        client.published(n + 1)
        engine_clock = time.pthread_getcpuclockid(thread.ident)
        engine_cpu, publisher_cpu = time.clock_gettime(engine_clock), time.thread_time()
        start = time.perf_counter()
        for p in payloads:
            bus.put(key, p)
        publisher_cpu = time.thread_time() - publisher_cpu
        ack = client.wait_ack(n + 1, timeout_s=120)
        rate = n / (time.perf_counter() - start)
        engine_cpu = time.clock_gettime(engine_clock) - engine_cpu
        shell.stop()
        thread.join(30)
        mark = engine.state["intake"].sources["sim"]
        accepted = mark.high - 1 - sum(last - first + 1 for first, last in mark.gaps)
        engine_bus.close()  # first: it would hear the client leave, and answer on a closing session
        bus.close()
        engine.journal.close()
    return IngestRound(rate, ack is not None, accepted, shell.largest_backlog, engine_cpu / n * 1e6, publisher_cpu / n * 1e6)


def _paired(ours: list[float], baseline: list[float]) -> dict:
    """Ratios of rounds taken side by side: the median of each round's own ratio (a burst of a
    neighbour slows a round, both sides of it alike), and the ratio of the best of each."""
    each = [o / b for o, b in zip(ours, baseline)]
    quartiles = statistics.quantiles(each, n=4) if len(each) > 1 else each * 3
    return {"ratio": round(statistics.median(each), 3), "ratio_quartiles": [round(q, 3) for q in quartiles],
            "ratio_each_round": [round(r, 3) for r in each],
            "ratio_of_best": round(max(ours) / max(baseline), 3)}


def bench_ingest(n: int, rounds: int) -> None:
    """Rounds of raw, floor and ours, in turns."""
    payloads = percepts(n, first_id=2)
    sample = payloads[0]
    raw, floor, ours = [], [], []
    for _ in range(rounds):
        raw.append(_raw_zenoh_rate(n, sample))
        floor.append(_drain_and_decode_rate(n, payloads))
        ours.append(_engine_ingest_rate(payloads))
    rates = [o.rate for o in ours]
    emit({"figure": "bus_ingest_inputs_per_s", "inputs": n, "rounds": rounds, "value": round(statistics.median(rates)),
          "baseline": "raw zenoh pub/sub, two sessions", "baseline_value": round(statistics.median(raw)),
          **_paired(rates, raw), "target": None,
          "note": "for information: the >= 0.50 of raw target was retired (issue 16); neither ingest figure may fall "
                  "by more than a fifth from the previous code measured in the same run (docs/performance.md)",
          "floor": "Zenoh's queue drained and each input decoded, nothing else", "floor_value": round(statistics.median(floor)),
          "floor_ratio_to_raw": _paired(floor, raw)["ratio"], "ratio_to_floor": _paired(rates, floor)["ratio"],
          # where a round's time goes: the two threads share one GIL, so wall time per input is about their sum
          "engine_thread_cpu_us_per_input": round(statistics.median(o.engine_cpu_us for o in ours), 2),
          "publisher_cpu_us_per_input": round(statistics.median(o.publisher_cpu_us for o in ours), 2),
          "wall_us_per_input": round(1e6 / statistics.median(rates), 2),
          "acknowledged": all(o.acknowledged for o in ours), "accepted": min(o.accepted for o in ours),
          "largest_backlog": max(o.largest_backlog for o in ours)})


def _publisher_rate(mode: str, endpoint: str, n: int) -> float:
    """Run `tests.bench.publisher` in its own process; its inputs per second."""
    done = subprocess.run([sys.executable, "-m", "tests.bench.publisher", mode, endpoint, str(n)],
                          capture_output=True, text=True, timeout=300, cwd=Path(__file__).resolve().parents[2])
    if done.returncode != 0:
        raise RuntimeError(f"the {mode} publisher failed: {done.stderr[-500:]}")
    return float(done.stdout.split()[-1])


def _raw_zenoh_rate_processes(n: int) -> float:
    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint
    from tests.bench import publisher

    endpoint = free_endpoint()
    with ZenohBus(BusConfig(listen=(endpoint,))) as bus:
        got = [0]

        def on_sample(key: str, data: bytes) -> None:
            got[0] += 1
            if got[0] == n:
                bus.put(publisher.DONE_KEY, b"")

        bus.subscribe(publisher.RAW_KEY, on_sample)
        bus.subscribe(publisher.PING_KEY, lambda k, d: bus.put(publisher.PONG_KEY, b""))
        return _publisher_rate("raw", endpoint, n)


def _engine_ingest_rate_processes(n: int) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        endpoint, engine_bus, engine, shell, thread = _engine_on_zenoh(Path(tmp))
        try:
            return _publisher_rate("engine", endpoint, n)
        finally:
            shell.stop()
            thread.join(30)
            engine_bus.close()
            engine.journal.close()


def bench_ingest_processes(n: int, rounds: int = 5) -> None:
    """Bus ingest with the adapter in its own process, as `teachbus run` and `sim` have it."""
    raw, ours = [], []
    for _ in range(rounds):
        raw.append(_raw_zenoh_rate_processes(n))
        ours.append(_engine_ingest_rate_processes(n))
    emit({"figure": "bus_ingest_adapter_in_own_process_inputs_per_s", "inputs": n, "rounds": rounds,
          "value": round(statistics.median(ours)), "baseline": "raw zenoh pub/sub, publisher in its own process",
          "baseline_value": round(statistics.median(raw)), **_paired(ours, raw), "target": None,
          "note": "for information: may not fall by more than a fifth from the previous code measured in the same run"})


def _utterance_latencies(n: int, pause_s: tuple[float, float] | None = None, keys=None) -> list[float]:
    """Milliseconds from an utterance published to its first effect on the bus (the robot's
    action request), sorted; each utterance as soon as the last one's action result was
    acknowledged, or after a random pause in `pause_s`; with `keys` over mutual TLS."""
    import random

    from tests.core.sessions import SIM_CAPABILITIES

    rng = random.Random(16)

    with tempfile.TemporaryDirectory() as tmp:
        endpoint, engine_bus, engine, shell, thread = _engine_on_zenoh(Path(tmp), keys)
        bus, sim = _client(endpoint, "sim", keys)
        teacher_bus, teacher = _client(endpoint, "teacher", keys)
        sim.send_and_wait(SIM_CAPABILITIES, timeout_s=5)
        first = threading.Event()
        requests: list[int] = []
        sim.on("action", lambda payload: (requests.append(codec.decode_event(payload).request_id), first.set()))
        samples = []
        for i in range(n):
            if pause_s is not None:
                time.sleep(rng.uniform(*pause_s))
            first.clear()
            start = time.perf_counter()
            teacher.send(inputs.Utterance(speaker="human", text="Look up."))
            if not first.wait(10):
                break
            samples.append((time.perf_counter() - start) * 1000)
            sim.send_and_wait(inputs.ActionResult(request_id=requests[-1], ok=True), timeout_s=5)
        shell.stop()
        thread.join(30)
        for b in (engine_bus, bus, teacher_bus):  # the engine's first: it would hear the others leave
            b.close()
        engine.journal.close()
    return sorted(samples)


def bench_latency(n: int, pause_s: tuple[float, float] | None = None) -> None:
    """Utterance published -> its first effect on the bus (see `_utterance_latencies`)."""
    samples = _utterance_latencies(n, pause_s)
    p50, p99 = _quantile(samples, 0.5), _quantile(samples, 0.99)
    emit({"figure": "utterance_to_first_effect_ms", "samples": len(samples), "pause_s": pause_s, "p50": _round(p50), "p99": _round(p99),
          "baseline": "raw zenoh round trip", "baseline_p50": round(_quantile(_raw_round_trips_ms(200), 0.5), 3),
          "target": "p50 <= 1 ms, p99 <= 5 ms", "met": _latency_met(p50, p99)})


def _quantile(samples: list[float], q: float) -> float | None:
    """The q-quantile of sorted `samples` (the sample at rank q*n; None if there are none)."""
    return samples[min(len(samples) - 1, int(q * len(samples)))] if samples else None


def _round(x: float | None, digits: int = 3) -> float | None:
    return None if x is None else round(x, digits)


def _latency_met(p50: float | None, p99: float | None) -> bool:
    return p50 is not None and p99 is not None and p50 <= 1.0 and p99 <= 5.0


def bench_latency_streaming(n: int, scene: str = "soak", ticks_only: bool = False) -> None:
    """Utterance published -> its first effect on the bus (the robot's action request) while a
    simulation adapter in its own process (`tests.bench.streamer`) streams the percepts of 30
    objects at 30 Hz, with a tick after each, in lockstep with the engine, and carries out the
    "look" the engine requests. The effect is timed where a subscriber in this process (another
    Zenoh session than the engine's) receives it. Between utterances: until an ack to the
    simulation says the engine is idle again (the look is over), then a random pause of up to a
    period, so the utterances fall at every phase of the stream. Each utterance thus starts from
    sleeping threads, so the baseline is a raw round trip after a like pause, with the stream on
    (round trips one after another, from hot threads, are printed too). Mixed in at random, half
    as many utterances again are said right after the engine's idle ack, with no pause, from hot
    threads (`right_after_idle_*`, for comparison; not part of p50_ms, p99_ms, met)."""
    import random

    from tests.bench.stages import UtteranceStages

    try:
        from schemas.keys import out_key
    except ImportError:  # where the key layout lived before
        from adapters.bus import out_key

    rng = random.Random(16)
    back_to_back = _raw_round_trips_ms(500)  # before the stream, one after another: hot threads
    with tempfile.TemporaryDirectory() as tmp:
        endpoint, engine_bus, engine, shell, thread = _engine_on_zenoh(Path(tmp))
        stages = UtteranceStages(shell, engine_bus, SETTINGS.session)
        streamer = subprocess.Popen([sys.executable, "-m", "tests.bench.streamer", endpoint, scene]
                                    + (["--ticks-only"] if ticks_only else []), stdin=subprocess.PIPE,
                                    stdout=subprocess.PIPE, text=True, cwd=Path(__file__).resolve().parents[2])
        teacher_bus = None
        stream: dict = {}
        samples: list[float] = []
        hot: list[float] = []
        unsettled = 0
        try:
            if streamer.stdout.readline().strip() != "ready":
                raise RuntimeError("the streaming simulation did not start")
            teacher_bus, teacher = _client(endpoint, "teacher")
            first, settled = threading.Event(), threading.Event()
            arrived = [0.0]

            def on_action(key: str, payload: bytes) -> None:
                if not first.is_set():
                    arrived[0] = time.perf_counter()
                    first.set()

            def on_ack(key: str, payload: bytes) -> None:
                if first.is_set() and any(a.source == "sim" and a.idle and a.quiescent for a in codec.decode_acks(payload)):
                    settled.set()

            teacher_bus.subscribe(out_key(SETTINGS.session, "sim", "action"), on_action)
            teacher_bus.subscribe(out_key(SETTINGS.session, "sim", "ack"), on_ack)
            # n after a random pause; mixed in, half as many again right after the engine said it
            # was idle (just after a tick, from hot threads), for comparison
            plan = [True] * n + [False] * (n // 2)
            rng.shuffle(plan)
            loop_start = time.perf_counter()
            for paused in plan:
                if paused:
                    time.sleep(rng.uniform(0, 1 / 30))
                first.clear()
                settled.clear()
                start = time.perf_counter()
                teacher.send(inputs.Utterance(speaker="human", text="Look up."))
                if not first.wait(10):
                    break
                (samples if paused else hot).append((arrived[0] - start) * 1000)
                if not settled.wait(2):
                    unsettled += 1
            gaps = (time.perf_counter() - loop_start) / max(1, len(samples) + len(hot))
            # the baseline: the same round trip while the stream goes on, paced like the utterances
            paced = _raw_round_trips_ms(max(30, n // 2), pause_s=PACE_S)
        finally:
            try:
                out, _ = streamer.communicate("", timeout=30)
                stream = json.loads(out.strip().splitlines()[-1])
            except Exception as err:  # noqa: BLE001 - the figure says what went wrong
                streamer.kill()
                stream = {"error": f"{type(err).__name__}: {err}"}
            shell.stop()
            thread.join(30)
            for b in (engine_bus, teacher_bus):  # the engine's first: it would hear the teacher leave
                if b is not None:
                    b.close()
            engine.journal.close()
    samples.sort()
    hot.sort()
    p50, p99 = _quantile(samples, 0.5), _quantile(samples, 0.99)
    base50, base99 = _quantile(paced, 0.5), _quantile(paced, 0.99)
    emit({"figure": "utterance_to_first_effect_while_streaming_ms", "n": len(samples), "utterances": n,
          "p50_ms": _round(p50), "p99_ms": _round(p99), "max_ms": _round(samples[-1] if samples else None),
          "mean_gap_between_utterances_ms": round(gaps * 1000, 1),
          "right_after_idle_n": len(hot), "right_after_idle_p50_ms": _round(_quantile(hot, 0.5)),
          "right_after_idle_p99_ms": _round(_quantile(hot, 0.99)),
          "stream": (f"a simulation adapter in its own process: {stream.get('objects')} objects at 30 Hz, a tick after each percepts"
                     if not ticks_only else "a simulation adapter in its own process: ticks at 30 Hz, no percepts"),
          "stream_stats": stream, "waits_for_idle_timed_out": unsettled,
          "engine_stages_p50_ms": {stage: _round(_quantile(spans, 0.5)) for stage, spans in stages.spans_ms().items()},
          "engine_stages_p99_ms": {stage: _round(_quantile(spans, 0.99)) for stage, spans in stages.spans_ms().items()},
          "engine_stages": "inside the engine's process, over every utterance (paused or not): reached the process "
                           "(a callback of the bench's own) -> taken by the engine thread -> decided -> journal on "
                           "stable storage (fdatasync) -> action request put",
          "baseline": f"raw zenoh round trip between two sessions of this process while the stream runs, each after "
                      f"a random pause of {PACE_S[0] * 1000:.0f}-{PACE_S[1] * 1000:.0f} ms as the utterances have",
          "baseline_n": len(paced), "baseline_p50_ms": _round(base50), "baseline_p99_ms": _round(base99),
          "baseline_back_to_back_p50_ms": _round(_quantile(back_to_back, 0.5)),
          "baseline_back_to_back_p99_ms": _round(_quantile(back_to_back, 0.99)),
          "ratio_p50": _round(p50 / base50 if p50 and base50 else None, 2),
          "ratio_p99": _round(p99 / base99 if p99 and base99 else None, 2),
          "target": "p50 <= 1 ms, p99 <= 5 ms", "met": _latency_met(p50, p99) and len(samples) == n})


PACE_S = (1 / 30, 3 / 30)  # the baseline's pause before each round trip: about the utterances' gaps


def _raw_round_trips_ms(n: int, pause_s: tuple[float, float] | None = None) -> list[float]:
    """Sorted round trips between two Zenoh sessions of this process, one after another, or with
    a random pause in `pause_s` before each (each then starts from sleeping threads)."""
    import random

    from adapters.bus import BusConfig, ZenohBus
    from engine.cli.session import free_endpoint

    rng = random.Random(16)
    endpoint = free_endpoint()
    with ZenohBus(BusConfig(listen=(endpoint,))) as a, ZenohBus(BusConfig(connect=(endpoint,))) as b:
        a.subscribe("bench/ping", lambda k, d: a.put("bench/pong", d))
        pong = threading.Event()
        b.subscribe("bench/pong", lambda k, d: pong.set())
        while not pong.is_set():
            b.put("bench/ping", b"x")
            pong.wait(0.05)
        samples = []
        for _ in range(n):
            if pause_s is not None:
                time.sleep(rng.uniform(*pause_s))
            pong.clear()
            start = time.perf_counter()
            b.put("bench/ping", b"x")
            pong.wait(5)
            samples.append((time.perf_counter() - start) * 1000)
    samples.sort()
    return samples


# --- memory --------------------------------------------------------------------------------
def bench_memory(n: int) -> None:
    from replay.mcap_journal import McapJournal

    with tempfile.TemporaryDirectory() as tmp:
        journal = McapJournal(Path(tmp) / "journal", metadata=app.settings_metadata(SETTINGS))
        engine = app.fresh_engine(SETTINGS, journal)
        key = input_key(SETTINGS.session, "percepts")
        objs = bench_objects()
        warm = 10_000
        before = 0
        for i in range(n):
            record = inputs.Input(source="sim", input_id=i + 1, time_ns=i * 33_000_000, body=inputs.Percepts(objects=(objs[i % 30],)))
            engine.accept(key, codec.encode(record))
            if i % 256 == 0:
                journal.flush()
            if i == warm:
                before = rss_bytes()
        after = rss_bytes()
        size = journal.path.stat().st_size
        journal.close()
    growth = (after - before) / 1e6
    emit({"figure": "memory_growth_mb", "percepts": n, "objects": 30, "value": round(growth, 1),
          "baseline": f"resident memory after {warm} percepts", "baseline_value_mb": round(before / 1e6, 1),
          "journal_mb": round(size / 1e6, 1), "target": "<= 50 MB"})


def bench_flood_memory(n: int, objects: int = 3) -> None:
    """The engine process's resident memory under an unpaced flood of n percepts of `objects`
    objects (3, or the largest the engine takes), the paced flood (window 1,000) as baseline
    (`tests/bench/flood.py`)."""
    from tests.bench.flood import bench_flood

    emit(bench_flood(n, objects))


# --- the seeds' own figures ----------------------------------------------------------------
def bench_parse() -> None:
    from tests.bench.nlu_parse import bench_figures

    for figure in bench_figures():
        emit(dict(figure, figure=f"nlu_{figure.get('name', figure.get('figure', 'parse'))}"))


def bench_corpus() -> None:
    from tests.nlu.corpus import bench_figure

    emit(bench_figure())


def bench_external(quick: bool) -> None:
    from tests.nlu.external.bench import bench_figure

    emit(bench_figure(runs=1 if quick else 2, rounds=1 if quick else 2))


def bench_contexts(quick: bool) -> None:
    from tests.bench.contexts_spreading import bench_figures

    for figure in bench_figures(small=quick):
        emit(dict(figure, figure=f"contexts_{figure.get('name', figure.get('figure', ''))}"))


def bench_rubble_study(quick: bool) -> None:
    from tests.bench.rubble_study import bench_figure

    emit(bench_figure(rounds=1 if quick else 2, demos=2 if quick else 4))


def bench_simulation(rounds: int = 3) -> None:
    """The handover session in SAPIEN with the engine in the loop (`run_local`: engine, simulation
    and script in one thread), simulated seconds per wall second, beside the simulator alone: the
    same scene carrying out the same handover's primitives with no engine, bus or journal
    (`adapters.sim.speedcheck`), in turns (the order swapped each round), after one untimed
    session (the deciders' libraries imported, the scene's files read). Scene building is not
    stepping: the simulator's own is left out of its time, and the session's wall time has a
    scene build timed just before it taken off. The ratio is the median of the rounds' own
    ratios, so a neighbour's burst on the shared machine slows both sides of a round."""
    from adapters.session_script import load_script
    from adapters.sim.speedcheck import pick_and_handover
    from engine.cli.session import load_world, run_local
    from replay.reader import read_journal

    script = load_script("tests/sessions/handover.txt")
    sessions, alone, builds, simulated = [], [], [], 0.0
    completed = True

    def session(tmp: Path, name: str) -> None:
        nonlocal simulated, completed
        start = time.perf_counter()
        load_world("handover", physics=True)
        build = time.perf_counter() - start
        start = time.perf_counter()
        outcome = run_local("handover", script, tmp / name, SETTINGS, physics=True)
        wall = time.perf_counter() - start - build
        simulated = read_journal(outcome.log).entries[-1].time_ns / 1e9
        completed = completed and outcome.result.completed
        sessions.append(simulated / wall)
        builds.append(build)

    def simulator_alone() -> None:
        world = load_world("handover", physics=True)
        start = time.perf_counter()
        steps = pick_and_handover(world)
        if not all(ok for _, _, ok, _ in steps):
            raise RuntimeError(f"the handover's primitives failed in the simulator alone: {steps}")
        alone.append(world.time_ns / 1e9 / (time.perf_counter() - start))

    with tempfile.TemporaryDirectory() as tmp:
        run_local("handover", script, Path(tmp) / "warm", SETTINGS, physics=True)
        for i in range(rounds):
            for run in ((lambda: session(Path(tmp), f"j{i}")), simulator_alone)[::1 if i % 2 == 0 else -1]:
                run()
    each = [s / a for s, a in zip(sessions, alone)]
    emit({"figure": "simulation_speed_x_real_time", "session": "handover", "simulated_s": round(simulated, 2),
          "rounds": rounds, "value": round(statistics.median(sessions), 2),
          "value_each_round": [round(v, 2) for v in sessions], "scene_build_s_excluded": round(statistics.median(builds), 2),
          "baseline": "the simulator alone: the same scene and handover primitives, no engine, bus or journal "
                      "(adapters.sim.speedcheck), x real time",
          "baseline_value": round(statistics.median(alone), 2), "baseline_each_round": [round(v, 2) for v in alone],
          "ratio": round(statistics.median(each), 3), "ratio_each_round": [round(r, 3) for r in each],
          "completed": completed, "target": ">= 10x real time"})


def bench_handover_trials(n: int, workers: int = 2) -> None:
    """Generated handover trials (adapters/sim/generate.py) in SAPIEN, shared out over `workers`
    processes (`tests.sim.trials.run_seeds`, seeded and sorted: the same figures whichever
    process ran which trial): the success rate of the physically possible ones, the impossible
    ones refused with the true reason, failures by reason, seconds per trial. The baseline: the
    same trials on the kinematic tabletop, in this run. `make bench` runs 200
    (TEACHBUS_TRIALS=n for another count)."""
    from tests.sim.trials import run_seeds, summary

    def run(physics: bool) -> tuple[dict, float]:
        start = time.perf_counter()
        verdicts = run_seeds(range(1, n + 1), physics, workers)
        return summary(verdicts), time.perf_counter() - start

    base, base_wall = run(physics=False)
    ours, wall = run(physics=True)
    emit({"figure": "handover_trials_success_rate", "trials": ours["trials"], "value": ours["success_rate"],
          "baseline": "the same trials on the kinematic tabletop", "baseline_value": base["success_rate"],
          "possible": ours["possible"], "impossible": ours["impossible"], "refused_with_reason": ours["refused_with_reason"],
          "failures_by_reason": ours["failures_by_reason"], "failed_trials": ours["failed_trials"],
          "tabletop_failed_trials": base["failed_trials"], "workers": workers, "wall_s": round(wall, 1),
          "seconds_per_trial": ours["seconds_per_trial"], "slowest_trial_s": ours["slowest_trial_s"],
          "tabletop_seconds_per_trial": base["seconds_per_trial"], "tabletop_wall_s": round(base_wall, 1),
          "target": ">= 0.95 of possible trials, every impossible one refused with the true reason",
          "met": (ours["success_rate"] or 0) >= 0.95 and ours["refused_with_reason"] == ours["impossible"]})


def bench_durability(n_latency: int, n_ingest: int, rounds: int) -> None:
    """The cost of an fsync per batch (acks only after the journal is on stable storage): the
    utterance -> first effect latency and the ingest rate with it, beside the same with the
    journal's fsync off (`TEACHBUS_JOURNAL_FSYNC=0`, the baseline only), in turns."""
    from replay.mcap_journal import FSYNC_ENV

    def ingest_rate(payloads: list[bytes], batch: int = 256) -> float:
        """Percepts through the shell in batches of the most it takes at once (a flood), on an
        in-process bus nobody listens on: the journal's share of the work, fsync included."""
        from adapters.bus import LocalBus, LocalHub
        from engine.shell import EngineShell
        from replay.mcap_journal import McapJournal

        with tempfile.TemporaryDirectory() as tmp:
            engine = app.fresh_engine(SETTINGS, McapJournal(Path(tmp) / "journal", metadata=app.settings_metadata(SETTINGS)))
            shell = EngineShell(engine, LocalBus(LocalHub()))
            key = input_key(SETTINGS.session, "percepts")
            start = time.perf_counter()
            for i in range(0, len(payloads), batch):
                shell.process([(key, p) for p in payloads[i:i + batch]])
            rate = len(payloads) / (time.perf_counter() - start)
            engine.journal.close()
        return rate

    payloads = percepts(n_ingest, first_id=1)
    measured: dict[str, dict[str, list]] = {"on": {"p50": [], "p99": [], "rate": []}, "off": {"p50": [], "p99": [], "rate": []}}
    previous = os.environ.get(FSYNC_ENV)
    try:
        for _ in range(rounds):
            for mode in ("off", "on"):
                os.environ[FSYNC_ENV] = "1" if mode == "on" else "0"
                samples = _utterance_latencies(n_latency)
                measured[mode]["p50"].append(_quantile(samples, 0.5))
                measured[mode]["p99"].append(_quantile(samples, 0.99))
                measured[mode]["rate"].append(ingest_rate(payloads))
    finally:
        if previous is None:
            os.environ.pop(FSYNC_ENV, None)
        else:
            os.environ[FSYNC_ENV] = previous
    on, off = measured["on"], measured["off"]
    p50, p99 = _round(statistics.median(on["p50"])), _round(statistics.median(on["p99"]))
    emit({"figure": "durable_acks", "rounds": rounds, "utterances": n_latency, "percepts": n_ingest,
          "p50_ms": p50, "p99_ms": p99, "ingest_inputs_per_s": round(statistics.median(on["rate"])),
          "ingest": "percepts through EngineShell.process in batches of 256, in-process bus",
          "baseline": "the same with the journal's fsync off (TEACHBUS_JOURNAL_FSYNC=0)",
          "baseline_p50_ms": _round(statistics.median(off["p50"])), "baseline_p99_ms": _round(statistics.median(off["p99"])),
          "baseline_ingest_inputs_per_s": round(statistics.median(off["rate"])),
          "ingest_ratio": _paired(on["rate"], off["rate"])["ratio"],
          "target": "p50 <= 1 ms, p99 <= 5 ms with fsync", "met": _latency_met(p50, p99)})


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--quick", action="store_true", help="small sizes: checks that every figure runs")
    parser.add_argument("--only", action="append", default=[],
                        help="fold, replay, journal, ingest, ingest_processes, latency, latency_streaming, tls, memory, flood, "
                             "flood_large, parse, corpus, external, contexts, rubble_study, sim, handover_trials, soak, state (soak and state "
                             "share one soak run), state_process, cold_start (TEACHBUS_BASELINE_TREE: an older commit's worktree beside it)")
    parser.add_argument("--soak-seconds", type=float, default=None,
                        help="simulated seconds of the soak, whose journal the state figure reads "
                             "(default: 7200, two simulated hours; 60 with --quick)")
    args = parser.parse_args(argv)
    q = args.quick
    soak_s = args.soak_seconds if args.soak_seconds is not None else (60.0 if q else 7200.0)
    benches = {
        "fold": lambda: bench_fold(20_000 if q else 200_000),
        "replay": lambda: bench_replay(5_000 if q else 100_000, rounds=3 if q else 5),
        "journal": bench_journal,
        "ingest": lambda: bench_ingest(2_000 if q else 30_000, rounds=3 if q else 15),
        "ingest_processes": lambda: bench_ingest_processes(2_000 if q else 30_000),
        "latency": lambda: bench_latency(30 if q else 500),
        "durability": lambda: bench_durability(30 if q else 300, 2_000 if q else 20_000, rounds=1 if q else 3),
        "latency_streaming": lambda: bench_latency_streaming(30 if q else 500),
        "tls": lambda: _bench_tls(30 if q else 300, 2_000 if q else 30_000, rounds=3 if q else 7),
        "memory": lambda: bench_memory(20_000 if q else 1_000_000),
        "flood": lambda: bench_flood_memory(20_000 if q else 1_000_000),
        "flood_large": lambda: bench_flood_memory(500 if q else 12_000, objects=LARGE_OBJECTS),
        "parse": bench_parse,
        "corpus": bench_corpus,
        "external": lambda: bench_external(q),
        "contexts": lambda: bench_contexts(q),
        "rubble_study": lambda: bench_rubble_study(q),
        "sim": lambda: bench_simulation(2 if q else 3),
        "handover_trials": lambda: bench_handover_trials(10 if q else int(os.environ.get("TEACHBUS_TRIALS", "200"))),
        "soak": lambda: bench_soak(soak_s, state=not args.only or "state" in args.only, rounds=2 if q else 3),
        "state": lambda: bench_soak(soak_s, state=True, rounds=2 if q else 3),
        "state_process": lambda: bench_state_process(3 if q else 7),
        "cold_start": lambda: bench_cold_start(2 if q else 5),
    }
    chosen = [name for name in benches if not args.only or name in args.only]
    if "soak" in chosen and "state" in chosen:
        chosen.remove("state")  # one soak run makes the journal the state figure reads
    for name in chosen:
        try:
            benches[name]()
        except Exception as err:  # noqa: BLE001 - one broken figure must not hide the others
            emit({"figure": name, "error": f"{type(err).__name__}: {err}"})
    return 0


def bench_cold_start(rounds: int) -> None:
    from tests.bench.cold_start import cold_start_figure

    emit(cold_start_figure(rounds))


def _bench_tls(n_latency: int, n_ingest: int, rounds: int) -> None:
    from tests.bench.tls import bench_tls  # it builds on this module's engine and clients

    bench_tls(n_latency, n_ingest, rounds)


def bench_soak(simulated_s: float, state: bool, rounds: int) -> None:
    """The soak (tests/bench/soak.py); then, on the journal it wrote, the state figure."""
    from tests.bench.soak import soak_figures

    with tempfile.TemporaryDirectory(prefix="teachbus-soak-") as tmp:
        emit(dict(soak_figures(simulated_s, Path(tmp)), figure="soak"))
        if state:
            try:
                bench_state(Path(tmp) / "journal", simulated_s, rounds)
            except Exception as err:  # noqa: BLE001 - as in main
                emit({"figure": "state_of_soak_journal_s", "error": f"{type(err).__name__}: {err}"})


# --- teachbus state ------------------------------------------------------------------------
HANDOVER_JOURNAL = Path(__file__).resolve().parents[1] / "replay" / "previous" / "handover"


def _process_seconds(argv: list[str]) -> float:
    start = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{argv} exited with {done.returncode}: {done.stderr[-500:]}")
    return seconds


def bench_state_process(rounds: int) -> None:
    """`teachbus state` of the handover journal as a whole process (Python's start, the imports,
    reading, folding, printing), beside `python -c pass` in the same run, in turns (the order
    swapped each round) after one untimed pass of each: what a person waits for, and how much
    of it is the interpreter starting at all."""
    teachbus = [str(Path(sys.executable).with_name("teachbus")), "state", str(HANDOVER_JOURNAL)]
    bare = [sys.executable, "-c", "pass"]
    _process_seconds(teachbus)
    _process_seconds(bare)
    ours, base = [], []
    for i in range(rounds):
        pair = ((teachbus, ours), (bare, base)) if i % 2 else ((bare, base), (teachbus, ours))
        for argv, into in pair:
            into.append(_process_seconds(argv))
    value, baseline = statistics.median(ours), statistics.median(base)
    emit({"figure": "state_of_handover_journal_process_s", "rounds": rounds, "value": round(value, 3),
          "value_each_round": [round(o, 3) for o in ours], "measured": "teachbus state tests/replay/previous/handover, "
          "a whole process", "baseline": "python -c pass", "baseline_value": round(baseline, 3),
          "baseline_each_round": [round(b, 3) for b in base], "ratio": round(value / baseline, 3)})


def _time_state(log: Path) -> tuple[float, int, int]:
    """`teachbus state LOG`: the CLI's own entry point, `engine.cli.main.main(["state", LOG])`
    (which parses the arguments and calls `engine.cli.inspect.state`), called in this process so
    that Python's start and importing the engine are not counted; what it prints goes to a
    buffer (and stderr too, so no progress bar is drawn). Returns seconds, its exit code and the
    characters it printed."""
    import contextlib
    import io

    from engine.cli.main import main as teachbus

    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        start = time.perf_counter()
        code = teachbus(["state", str(log)])
        seconds = time.perf_counter() - start
    if code != 0:
        raise RuntimeError(f"teachbus state exited with {code}: {err.getvalue()[-500:]}")
    return seconds, code, len(out.getvalue())


def _time_stream_reader(log: Path) -> tuple[float, int]:
    """Every record of every segment of the journal through mcap's `StreamReader`, nothing else."""
    from mcap.stream_reader import StreamReader

    from replay.mcap_journal import segment_paths

    start = time.perf_counter()
    count = 0
    for file in segment_paths(log):
        with open(file, "rb") as f:
            for _ in StreamReader(f, skip_magic=False).records:
                count += 1
    return time.perf_counter() - start, count


def bench_state(log: Path, simulated_s: float, rounds: int) -> None:
    """`teachbus state` of the soak's journal against reading the same file with `StreamReader`,
    in turns (the order swapped each round), after one untimed pass of each (the file in the page
    cache, the engine's modules imported)."""
    from replay.mcap_journal import segment_paths

    _time_stream_reader(log)
    _time_state(log)
    ours, raw = [], []
    code, printed, records = 0, 0, 0
    for i in range(rounds):
        if i % 2:
            seconds, code, printed = _time_state(log)
            ours.append(seconds)
            seconds, records = _time_stream_reader(log)
            raw.append(seconds)
        else:
            seconds, records = _time_stream_reader(log)
            raw.append(seconds)
            seconds, code, printed = _time_state(log)
            ours.append(seconds)
    each = [o / r for o, r in zip(ours, raw)]
    ratio = statistics.median(each)
    emit({"figure": "state_of_soak_journal_s", "simulated_s": simulated_s,
          "journal_mb": round(sum(f.stat().st_size for f in segment_paths(log)) / 1e6, 1), "mcap_records": records,
          "rounds": rounds, "value": round(statistics.median(ours), 3), "value_each_round": [round(o, 3) for o in ours],
          "measured": "engine.cli.main.main(['state', LOG]) called in this process (the CLI's entry point; "
                      "Python's start and the imports not counted)", "exit_code": code, "printed_chars": printed,
          "baseline": "mcap StreamReader(...).records over the same file", "baseline_value": round(statistics.median(raw), 3),
          "baseline_each_round": [round(r, 3) for r in raw], "ratio": round(ratio, 3),
          "ratio_each_round": [round(r, 3) for r in each], "ratio_of_best": round(min(ours) / min(raw), 3),
          "target": "<= 1.5x StreamReader's time", "met": ratio <= 1.5})


if __name__ == "__main__":
    sys.exit(main())
