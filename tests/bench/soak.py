"""Soak benchmark: an hour of simulated time at the handover table with 30 objects at 30 Hz.

    python -m tests.bench.soak                 # one simulated hour
    python -m tests.bench.soak --seconds 120   # shorter

The engine runs as `teachbus engine` does (its shell taking inputs from a queue in its own
thread, writing an MCAP journal on disk), the tabletop world and the handover script on an
in-process bus in this process; after the script the simulation keeps reporting percepts of
its 30 objects every control period (30 Hz) until `simulated_s`. Reported: wall time,
resident memory at start, after the handover session (whose first utterances import the
parser's libraries) and at the end, its growth in each simulated hour (target: <= 50 MB an
hour, and flat across the second: `make bench` runs two), the journal's size in all and in
each hour, its chunks, and the largest backlog the engine's input queue reached
(`EngineShell.largest_backlog`).
"""

from __future__ import annotations

import argparse
import contextlib
import gc
import json
import sys
import tempfile
import threading
import resource
import time
from pathlib import Path

SCENE = "soak"
SCRIPT = Path(__file__).resolve().parents[1] / "sessions" / "handover.txt"
GROWTH_TARGET_MB = 50.0  # in any simulated hour
FLAT_MB = 5.0  # an hour after the first is flat if it grows by at most this (a tenth of the target)
HOUR_NS = 3600 * 10**9


def _chunk_count(segment: Path) -> int:
    from mcap.reader import make_reader

    with open(segment, "rb") as f:
        return make_reader(f).get_summary().statistics.chunk_count


def _journal_bytes(log: Path) -> int:
    return sum(p.stat().st_size for p in log.glob("segment-*.mcap"))


def _differences(start: float, ends: list[float]) -> list[float]:
    """What grew in each stretch, from `start` and the value at the end of each."""
    return [round(end - before, 1) for before, end in zip([start] + ends, ends)]


def rss_mb() -> float:
    """This process's resident memory, from /proc (Linux)."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


class _Syncs:
    """How many `fdatasync`s the journal made and the wall seconds they took."""

    count = 0
    seconds = 0.0


@contextlib.contextmanager
def _timed_fdatasyncs():
    """Count and time the journal's fdatasyncs: the soak's simulation waits for each period's
    ack, which follows one, so on a shared disk they are most of its wall time (one per period;
    9-10 ms each at load 15, 2026-12-24), and the rest is what the code costs."""
    from replay import mcap_journal

    synced, plain = _Syncs(), mcap_journal._fdatasync

    def timed(fd: int) -> None:
        start = time.perf_counter()
        plain(fd)
        synced.seconds += time.perf_counter() - start
        synced.count += 1

    mcap_journal._fdatasync = timed
    try:
        yield synced
    finally:
        mcap_journal._fdatasync = plain


def _cpu_s() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def soak_figures(simulated_s: float, log_dir: Path | None = None, progress=None) -> dict:
    """Run the soak for `simulated_s` seconds of simulated time; returns the figures."""
    own_dir = None
    if log_dir is None:
        own_dir = tempfile.TemporaryDirectory(prefix="teachbus-soak-")
        log_dir = Path(own_dir.name)
    try:
        with _timed_fdatasyncs() as synced:
            return _soak(simulated_s, Path(log_dir) / "journal", progress, synced)
    finally:
        if own_dir is not None:
            own_dir.cleanup()


def _soak(simulated_s: float, log: Path, progress, synced: _Syncs) -> dict:
    from adapters import bus as buses
    from adapters.client import AdapterClient
    from adapters.runner import SessionRunner
    from adapters.session_script import load_script
    from adapters.sim_adapter import SimAdapter
    from engine.cli import session
    from engine.settings import Settings
    from engine.shell import EngineShell

    settings = Settings()
    session.rehearse_an_utterance(settings)  # as `teachbus engine` does before it is alive: start-up, not the soak
    hub = buses.LocalHub()
    engine = session.engine_for_log(settings, log, False, None, {"scene": SCENE, "seed": "0"})
    shell = EngineShell(engine, buses.LocalBus(hub))
    shell.start()  # inputs wait in the shell's queue, as in `teachbus engine`
    engine_thread = threading.Thread(target=shell.run, name="engine", daemon=True)
    engine_thread.start()

    bus = buses.LocalBus(hub)
    world = session.load_world(SCENE, 0, physics=False)
    sim = SimAdapter(world, AdapterClient(bus, settings.session, "sim").start())
    teacher = AdapterClient(bus, settings.session, "teacher").start()
    runner = SessionRunner(sim, teacher, load_script(SCRIPT))
    gc.collect()
    rss_start = rss_mb()
    started, cpu_start, syncs_start, synced_s_start = time.perf_counter(), _cpu_s(), synced.count, synced.seconds
    runner.start()
    result = runner.run()
    gc.collect()
    rss_after_session = rss_mb()
    end_ns = int(simulated_s * 1e9)
    periods = 0
    next_report = time.perf_counter() + 10
    next_hour_ns, rss_each_hour, journal_each_hour = HOUR_NS, [], []  # at the end of each simulated hour
    while world.time_ns < end_ns:
        sim.period()
        periods += 1
        if world.time_ns >= next_hour_ns:
            gc.collect()
            rss_each_hour.append(rss_mb())
            journal_each_hour.append(_journal_bytes(log))
            next_hour_ns += HOUR_NS
        if progress is not None and time.perf_counter() >= next_report:
            progress(world.time_ns / 1e9, rss_mb())
            next_report += 10
    wall, cpu = time.perf_counter() - started, _cpu_s() - cpu_start
    syncs, synced_s = synced.count - syncs_start, synced.seconds - synced_s_start
    shell.stop()
    engine_thread.join(60)
    engine.journal.close()
    gc.collect()
    rss_end = rss_mb()
    journal_bytes = _journal_bytes(log)
    chunks = sum(_chunk_count(p) for p in log.glob("segment-*.mcap"))
    in_each_hour = _differences(rss_start, rss_each_hour)
    return {
        "simulated_s": round(world.time_ns / 1e9, 3),
        "objects": len(world.objects()),
        "percept_hz": round(1e9 / (world.dt_ns * sim.steps_per_period), 2),
        "session_completed": result.completed,
        "periods_after_session": periods,
        "records": engine.next_seq - 1,
        "wall_s": round(wall, 2),
        "simulated_per_wall": round(world.time_ns / 1e9 / wall, 2) if wall > 0 else None,
        "cpu_s": round(cpu, 2),  # of this process (engine and simulation threads): what the code costs
        "fdatasyncs": syncs,
        "fdatasync_s": round(synced_s, 2),  # the disk's share of the wall time
        "wall_s_less_fdatasync": round(wall - synced_s, 2),
        "rss_start_mb": round(rss_start, 1),
        "rss_after_session_mb": round(rss_after_session, 1),
        "rss_end_mb": round(rss_end, 1),
        "rss_growth_mb": round(rss_end - rss_start, 1),
        "rss_growth_in_each_simulated_hour_mb": in_each_hour,  # the first with the session's imports
        "rss_growth_within_target": all(g <= GROWTH_TARGET_MB for g in in_each_hour or [rss_end - rss_start]),
        "rss_flat_after_the_first_hour": all(g <= FLAT_MB for g in in_each_hour[1:]) if len(in_each_hour) > 1 else None,
        "journal_bytes": journal_bytes,
        "journal_mb_per_simulated_hour": round(journal_bytes / 1e6 * 3600 / max(world.time_ns / 1e9, 1e-9), 1),
        "journal_mb_in_each_simulated_hour": [round(b / 1e6, 2) for b in _differences(0, journal_each_hour)],
        "journal_chunks": chunks,
        "journal_records_per_chunk": round((engine.next_seq - 1) / chunks, 1) if chunks else None,
        "largest_backlog": shell.largest_backlog,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tests.bench.soak", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--seconds", type=float, default=3600.0, help="simulated seconds (default: one hour)")
    p.add_argument("--log", type=Path, help="keep the journal here (default: a temporary directory)")
    args = p.parse_args(argv)
    figures = soak_figures(args.seconds, args.log,
                           progress=lambda t, m: print(f"  {t:8.1f} simulated s, {m:7.1f} MB", file=sys.stderr))
    print(json.dumps(figures, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
