"""Running a session: the engine, the simulation and a script (or the keyboard) together.

Over Zenoh (the default) the engine runs in its own process (`teachbus engine`), and the
simulation and the teacher in this one; `local` runs everything in one thread on an
in-process bus, for tests that need no network.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path
from typing import Callable, NamedTuple

from adapters import bus as buses
from adapters.client import AdapterClient
from adapters.runner import RunResult, SessionRunner
from adapters.session_script import Line
from adapters.sim_adapter import SimAdapter
from engine import app
from engine.settings import Settings
from engine.shell import EngineShell

ENGINE_READY_TIMEOUT_S = 30.0


class SessionOutcome(NamedTuple):
    result: RunResult
    log: Path


def free_endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{s.getsockname()[1]}"


def load_world(scene: str, seed: int = 0, physics: bool = True):
    """The SAPIEN world, or with `physics=False` the kinematic tabletop on the same scene."""
    if physics:
        from adapters.sim.world import World

        return World.from_scene_file(scene, seed=seed)
    from adapters.tabletop import TabletopWorld

    return TabletopWorld.from_scene_file(scene, seed=seed)


def open_journal(log: Path, settings: Settings, extra: dict[str, str]):
    from replay.mcap_journal import McapJournal

    return McapJournal(log, metadata=app.settings_metadata(settings, extra))


def engine_for_log(settings: Settings, log: Path, resume: bool, knowledge: Path | None, extra: dict[str, str]):
    """The engine that writes `log`: continuing it when resuming, seeded from `knowledge`."""
    from replay.reader import read_journal

    entries = []
    if resume and log.exists():
        entries = read_journal(log).entries
    journal = open_journal(log, settings, extra)
    engine = app.resumed_engine(settings, journal, entries) if entries else app.fresh_engine(settings, journal)
    if knowledge is not None and not entries:
        read = read_journal(knowledge)
        scripts = app.learned_scripts(app.fold_entries(app.settings_from_metadata(read.metadata), read.entries))
        engine.accept_input(app.knowledge_input(str(knowledge), scripts, input_id=1))
        journal.flush()
    return engine


def run_local(scene: str, lines: list[Line], log: Path, settings: Settings, echo: Callable[[str], None] | None = None,
              knowledge: Path | None = None, seed: int = 0, physics: bool = True) -> SessionOutcome:
    """Engine, simulation and script in one thread, on an in-process bus."""
    hub = buses.LocalHub()
    engine = engine_for_log(settings, log, False, knowledge, {"scene": scene, "seed": str(seed)})
    shell = EngineShell(engine, buses.LocalBus(hub))
    shell.start(synchronous=True)
    try:
        result = _drive(buses.LocalBus(hub), settings, scene, lines, echo, seed, physics)
    finally:
        engine.journal.close()
    return SessionOutcome(result, Path(engine.journal.path))


def _drive(bus, settings: Settings, scene: str, lines: list[Line], echo, seed: int, physics: bool = True) -> RunResult:
    world = load_world(scene, seed, physics)
    sim = SimAdapter(world, AdapterClient(bus, settings.session, "sim").start())
    teacher = AdapterClient(bus, settings.session, "teacher").start()
    runner = SessionRunner(sim, teacher, lines, echo=echo)
    runner.start()
    return runner.run()


def spawn_engine(settings: Settings, log: Path, endpoint: str, scene: str, resume: bool = False,
                 knowledge: Path | None = None, seed: int = 0) -> subprocess.Popen:
    cmd = [sys.executable, "-m", "engine.cli.main", "engine", "--session", settings.session, "--log", str(log),
           "--listen", endpoint, "--scene", scene, "--seed", str(seed)]
    if resume:
        cmd.append("--resume")
    if knowledge is not None:
        cmd += ["--knowledge", str(knowledge)]
    return subprocess.Popen(cmd, stdin=subprocess.DEVNULL)


def wait_for_engine(bus, session: str, timeout_s: float = ENGINE_READY_TIMEOUT_S) -> bool:
    ready = threading.Event()
    bus.watch_liveliness(buses.alive_key(session, "engine"), lambda key, alive: ready.set() if alive else None)
    return ready.wait(timeout_s)


def run_zenoh(scene: str, lines: list[Line], log: Path, settings: Settings, echo: Callable[[str], None] | None = None,
              resume: bool = False, knowledge: Path | None = None, seed: int = 0, endpoint: str | None = None) -> SessionOutcome:
    """The engine in its own process; the simulation and the script here, over Zenoh."""
    endpoint = endpoint or free_endpoint()
    proc = spawn_engine(settings, log, endpoint, scene, resume, knowledge, seed)
    try:
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
            if not wait_for_engine(bus, settings.session):
                raise RuntimeError(f"the engine did not come up on {endpoint} within {ENGINE_READY_TIMEOUT_S:.0f} s")
            result = _drive(bus, settings, scene, lines, echo, seed)
    finally:
        stop_engine(proc)
    return SessionOutcome(result, latest_segment(log))


def stop_engine(proc: subprocess.Popen, timeout_s: float = 20.0) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def latest_segment(log: Path) -> Path:
    from replay.mcap_journal import segment_paths

    paths = segment_paths(log)
    return paths[-1] if paths else log


def serve_engine(settings: Settings, log: Path, config: buses.BusConfig, resume: bool, knowledge: Path | None,
                 extra: dict[str, str]) -> int:
    """`teachbus engine`: the engine alone on the bus until SIGTERM or SIGINT."""
    engine = engine_for_log(settings, log, resume, knowledge, extra)
    with buses.ZenohBus(config) as bus:
        shell = EngineShell(engine, bus, knowledge=lambda: app.knowledge_answer(engine))
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, lambda *_: shell.stop())
        shell.start()
        shell.run()
        engine.journal.close()
    return 0


def default_log_dir() -> Path:
    return Path(os.environ.get("TEACHBUS_RUNS", "runs"))
