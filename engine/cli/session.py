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
from schemas import keys

ENGINE_READY_TIMEOUT_S = 30.0
# how soon a peer tries again to reach an engine that went away (a crash, a restart)
RECONNECT = '{"period_init_ms": 100, "period_max_ms": 1000, "period_increase_factor": 2}'


class SessionOutcome(NamedTuple):
    result: RunResult
    log: Path


def free_endpoint() -> str:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return f"tcp/127.0.0.1:{s.getsockname()[1]}"


def load_world(scene: str, seed: int = 0, physics: bool = True):
    """The SAPIEN world, or with `physics=False` the kinematic tabletop on the same scene. A rubble
    scene (seed 001) is always the SAPIEN rubble world (`adapters.sim.rubble`)."""
    from adapters.rubble_adapter import is_rubble_scene

    if is_rubble_scene(scene):
        from adapters.sim.rubble import RubbleWorld

        return RubbleWorld.from_scene_file(scene, seed=seed)
    if physics:
        from adapters.sim.world import World

        return World.from_scene_file(scene, seed=seed)
    from adapters.tabletop import TabletopWorld

    return TabletopWorld.from_scene_file(scene, seed=seed)


def open_journal(log: Path, settings: Settings, extra: dict[str, str], script: Path | None = None):
    """A new journal segment that explains itself: its metadata names the scene, the seed, the
    lexicon's version and the project's git revision; the scene file and the session script
    travel with it as attachments (see `engine.cli.explain.provenance`). The Foxglove scene is
    written into the same file by a `SceneJournal` around it."""
    from engine.cli import explain
    from replay.foxglove import SceneJournal
    from replay.mcap_journal import McapJournal

    metadata = {**explain.provenance(extra.get("scene", ""), script), **extra}
    journal = McapJournal(log, metadata=app.settings_metadata(settings, metadata))
    for name, media_type, data in explain.attachments(extra.get("scene", ""), script):
        journal.attach(name, media_type, data)
    journal.flush()
    return SceneJournal(journal)


def engine_for_log(settings: Settings, log: Path, resume: bool, knowledge: Path | None, extra: dict[str, str],
                   script: Path | None = None):
    """The engine that writes `log`: continuing it when resuming, seeded from `knowledge`."""
    from replay.reader import JournalNotFound, read_journal

    entries = []
    if resume and log.exists():
        try:
            read = read_journal(log)
        except JournalNotFound:
            read = None
        if read is not None:
            entries = read.entries
            for damage in read.damage:
                print(f"teachbus engine: resuming {damage.path}: {damage.what}", file=sys.stderr)
    journal = open_journal(log, settings, extra, script)
    engine = resume_engine(settings, journal, entries) if entries else app.fresh_engine(settings, journal)
    if knowledge is not None and not entries:
        engine.accept_input(app.knowledge_input(str(knowledge), load_knowledge(knowledge), input_id=1))
        journal.flush()
    engine.outstanding = outstanding_requests(entries) if entries else []
    return engine


def load_knowledge(path: Path) -> tuple[str, ...]:
    """Learned scripts from a file: action scripts in their text form (.asl), or a journal."""
    from engine.goals.scripts import parse_scripts, to_text
    from replay.reader import read_journal

    path = Path(path)
    if path.suffix == ".asl":
        return tuple(to_text(s) for s in parse_scripts(path.read_text()))
    read = read_journal(path)
    return app.learned_scripts(app.fold_entries(app.settings_from_metadata(read.metadata), read.entries))


def _is_boundary(entry) -> bool:
    """An input, or a rejection made at acceptance: where one acceptance's records begin."""
    from schemas import events

    return entry.is_input or (isinstance(entry.record, events.InputRejected) and entry.record.cause == 0)


def resume_engine(settings: Settings, journal, entries: list):
    """An engine continuing `entries`, a journal read back after a crash.

    A killed engine can leave the last input's cascade cut short: the bytes of a batch not
    yet flushed reach the file in pieces, and never with an ack. Deciding is pure, so the
    last input is decided again on the state before it; when the journal holds a prefix of
    what it decides, the rest is written now, and the journal equals what a whole run writes.
    """
    from engine.journal import MemoryJournal

    last = max((i for i, e in enumerate(entries) if _is_boundary(e)), default=None)
    if last is not None and entries[last].is_input:
        probe = app.resumed_engine(settings, MemoryJournal(), entries[:last])
        decided = probe.accept_input(entries[last].record).entries
        tail = entries[last:]
        if len(decided) >= len(tail) and all(a.seq == b.seq and a.data == b.data for a, b in zip(decided, tail)):
            for entry in decided[len(tail):]:
                journal.append(entry)
            journal.flush()
            if len(decided) > len(tail):
                print(f"teachbus engine: completed the cascade of record {entries[last].seq} "
                      f"({len(decided) - len(tail)} records were cut short by the crash)", file=sys.stderr)
            probe.journal = journal
            return probe
        print(f"teachbus engine: the journal's last records (from {entries[last].seq}) differ from a fresh decision; "
              "continuing from them as they are", file=sys.stderr)
    return app.resumed_engine(settings, journal, entries)


def next_input_ids(log: Path) -> dict[str, int]:
    """For adapters started anew on a resumed journal: each source's next unused input id, so
    their first inputs are not taken for duplicates of the old adapters' ones."""
    from replay.reader import JournalNotFound, read_journal

    try:
        entries = read_journal(log).entries
    except (JournalNotFound, OSError):
        return {}
    high: dict[str, int] = {}
    for e in entries:
        if e.is_input:
            high[e.record.source] = max(high.get(e.record.source, 0), e.record.input_id)
    return {source: n + 1 for source, n in high.items()}


def outstanding_requests(entries: list) -> list:
    """Action and observation requests journaled and not answered or cancelled yet, in order.

    A resumed engine publishes these again (an adapter drops a request it already has), since
    the crash may have come between journaling a request and publishing it."""
    from schemas import events, inputs

    actions: dict[int, object] = {}
    observations: dict[int, object] = {}
    for e in entries:
        r = e.record
        if isinstance(r, events.ActionRequested):
            actions[r.request_id] = e
        elif isinstance(r, events.ObservationRequested):
            observations[r.request_id] = e
        elif isinstance(r, events.ActionCancelled):
            actions.pop(r.request_id, None)
        elif isinstance(r, events.ObservationCancelled):
            observations.pop(r.request_id, None)
        elif isinstance(r, inputs.Input) and isinstance(r.body, inputs.ActionResult):
            actions.pop(r.body.request_id, None)
        elif isinstance(r, inputs.Input) and isinstance(r.body, inputs.ObservationResult):
            observations.pop(r.body.request_id, None)
    return sorted(list(actions.values()) + list(observations.values()), key=lambda e: e.seq)


def run_local(scene: str, lines: list[Line], log: Path, settings: Settings, echo: Callable[[str], None] | None = None,
              knowledge: Path | None = None, seed: int = 0, physics: bool = True, script: Path | None = None,
              on_entries: Callable | None = None) -> SessionOutcome:
    """Engine, simulation and script in one thread, on an in-process bus (`script`, the file
    the lines came from, is attached to the journal)."""
    hub = buses.LocalHub()
    engine = engine_for_log(settings, log, False, knowledge, {"scene": scene, "seed": str(seed)}, script)
    shell = EngineShell(engine, buses.LocalBus(hub), on_entries=on_entries)
    shell.start(synchronous=True)
    try:
        result = _drive(buses.LocalBus(hub), settings, scene, lines, echo, seed, physics)
    finally:
        engine.journal.close()
    return SessionOutcome(result, Path(engine.journal.path))


def simulation_adapter(bus, session: str, scene: str, seed: int, physics: bool, engine_wait_s: float,
                       first_ids: dict[str, int] | None = None, handover_adapter: type = SimAdapter, **options):
    """The scene's world on the bus: the rubble world (seed 001, with a seeded RFID reader) or a
    tabletop scene's world (SAPIEN, or kinematic with `physics=False`) in `handover_adapter`."""
    from adapters import rubble_adapter

    first_ids = first_ids or {}
    world = load_world(scene, seed, physics)
    if rubble_adapter.is_rubble_scene(scene):
        from engine.contexts.rfid import seeded_reader

        name = rubble_adapter.ADAPTER
        client = AdapterClient(bus, session, name, first_id=first_ids.get(name, 1), engine_wait_s=engine_wait_s).start()
        return rubble_adapter.RubbleAdapter(world, client, read=seeded_reader(seed))
    client = AdapterClient(bus, session, "sim", first_id=first_ids.get("sim", 1), engine_wait_s=engine_wait_s).start()
    return handover_adapter(world, client, **options)


def _drive(bus, settings: Settings, scene: str, lines: list[Line], echo, seed: int, physics: bool = True,
           engine_wait_s: float = ENGINE_READY_TIMEOUT_S, first_ids: dict[str, int] | None = None) -> RunResult:
    first_ids = first_ids or {}
    sim = simulation_adapter(bus, settings.session, scene, seed, physics, engine_wait_s, first_ids)
    teacher = AdapterClient(bus, settings.session, "teacher", first_id=first_ids.get("teacher", 1),
                            engine_wait_s=engine_wait_s).start()
    runner = SessionRunner(sim, teacher, lines, echo=echo)
    runner.start()
    return runner.run()


def spawn_engine(settings: Settings, log: Path, endpoint: str, scene: str, resume: bool = False,
                 knowledge: Path | None = None, seed: int = 0, config: Path | None = None,
                 connect: bool = False, script: Path | None = None, **popen) -> subprocess.Popen:
    """`teachbus engine` in a subprocess, listening on `endpoint` (or connecting to it)."""
    cmd = [sys.executable, "-m", "engine.cli.main", "engine", "--session", settings.session, "--log", str(log),
           "--connect" if connect else "--listen", endpoint, "--scene", scene, "--seed", str(seed)]
    if config is not None:
        cmd += ["--config", str(config)]
    if resume:
        cmd.append("--resume")
    if knowledge is not None:
        cmd += ["--knowledge", str(knowledge)]
    if script is not None:  # attached to the journal; needs `teachbus engine --script` in main.py
        cmd += ["--script", str(script)]
    if not settings.transparent:
        cmd.append("--non-transparent")
    popen.setdefault("stdin", subprocess.DEVNULL)
    return subprocess.Popen(cmd, **popen)


def wait_for_engine(bus, session: str, timeout_s: float = ENGINE_READY_TIMEOUT_S) -> bool:
    ready = threading.Event()
    bus.watch_liveliness(keys.alive_key(session, "engine"), lambda key, alive: ready.set() if alive else None)
    return ready.wait(timeout_s)


def run_zenoh(scene: str, lines: list[Line], log: Path, settings: Settings, echo: Callable[[str], None] | None = None,
              resume: bool = False, knowledge: Path | None = None, seed: int = 0, endpoint: str | None = None,
              physics: bool = True, engine_wait_s: float = ENGINE_READY_TIMEOUT_S, script: Path | None = None,
              on_event: Callable[[bytes], None] | None = None) -> SessionOutcome:
    """The engine in its own process; the simulation and the script here, over Zenoh.

    If the engine's liveliness token disappears mid-session (a crash), the adapters wait up to
    `engine_wait_s` for a restarted engine (`teachbus engine --resume`) and resend whatever it
    did not acknowledge."""
    endpoint = endpoint or free_endpoint()
    proc = spawn_engine(settings, log, endpoint, scene, resume, knowledge, seed, script=script)
    try:
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,), extra={"connect/retry": RECONNECT})) as bus:
            if not wait_for_engine(bus, settings.session):
                raise RuntimeError(f"the engine did not come up on {endpoint} within {ENGINE_READY_TIMEOUT_S:.0f} s")
            if on_event is not None:
                bus.subscribe(keys.events_key(settings.session), lambda key, payload: on_event(payload))
            result = _drive(bus, settings, scene, lines, echo, seed, physics, engine_wait_s,
                            first_ids=next_input_ids(log) if resume else None)
            stop_engine(proc)  # before the adapters leave, so the journal ends with the session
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
                 extra: dict[str, str], script: Path | None = None, access_file: Path | None = None,
                 import_from: str | None = None) -> int:
    """`teachbus engine`: the engine alone on the bus until SIGTERM or SIGINT.

    Who may send which input is `access_file`'s policy (`engine.access`; also taken from the
    environment variable TEACHBUS_ACCESS), or else the default: teachers speak, simulations
    report, and nothing from the bus may claim to be the engine."""
    from engine import access

    access_file = access_file or (Path(os.environ["TEACHBUS_ACCESS"]) if os.environ.get("TEACHBUS_ACCESS") else None)
    try:
        policy = access.load(access_file).policy() if access_file else access.DEFAULT_POLICY
    except access.AccessError as err:
        print(f"teachbus engine: {err}", file=sys.stderr)
        return 2
    engine = engine_for_log(settings, log, resume, knowledge, extra, script)
    engine.source_policy = policy
    with buses.ZenohBus(config) as bus:
        shell = EngineShell(engine, bus, knowledge=lambda: app.knowledge_answer(engine))
        shell.republish_when_heard(getattr(engine, "outstanding", []))
        for sig in (signal.SIGTERM, signal.SIGINT):
            signal.signal(sig, lambda *_: shell.stop())
        shell.start()
        if import_from:
            import_knowledge(engine, bus, import_from)
        shell.run()
        engine.journal.close()
    return 0


def import_knowledge(engine, bus, session: str, timeout_s: float = 5.0) -> int:
    """Ask another robot's engine (session `session`) for what it learned; returns how many scripts."""
    scripts = app.scripts_from_answers(bus.query(keys.knowledge_key(session), timeout_s))
    mark = engine.state["intake"].sources.get("engine")
    engine.accept_input(app.knowledge_input(f"the robot of session {session}", scripts, (mark.high if mark else 0) + 1))
    engine.journal.flush()
    return len(scripts)


def default_log_dir() -> Path:
    return Path(os.environ.get("TEACHBUS_RUNS", "runs"))


def new_log_dir(scene: str) -> Path:
    """A journal directory not used yet: `<runs>/<scene>-<n>`."""
    base = default_log_dir()
    n = 0
    while (base / f"{scene}-{n}").exists():
        n += 1
    return base / f"{scene}-{n}"
