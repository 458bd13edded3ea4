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
from schemas import events, keys
from schemas.scripts import Script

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
    return SceneJournal(journal, fixtures=scene_fixtures(extra.get("scene", "")))


def scene_fixtures(scene: str):
    """The fixtures (the table) of a tabletop scene file, for the journal's Foxglove scene; none
    for a scene of another kind (the rubble field has its own format and no table)."""
    from adapters.sim.scene import SceneError, load_scene
    from replay.foxglove import fixtures_of

    if not scene:
        return ()
    try:
        return fixtures_of(load_scene(scene).fixtures)
    except SceneError:
        return ()


def engine_for_log(settings: Settings, log: Path, resume: bool, knowledge: Path | None, extra: dict[str, str],
                   script: Path | None = None, truncate_damaged: bool = False):
    """The engine that writes `log`: continuing it when resuming, seeded from `knowledge`.
    A journal damaged before its end is refused (`JournalDamaged`) unless `truncate_damaged`."""
    entries, carried = journal_to_resume(log, truncate_damaged) if resume else ([], [])
    journal = open_journal(log, settings, extra, script)
    if carried:  # the intact records of the segment set aside, written again ahead of the new ones
        journal.extend(carried)
        journal.flush()
    engine = resume_engine(settings, journal, entries) if entries else app.fresh_engine(settings, journal)
    if knowledge is not None and not entries:
        scripts = knowledge_or_nothing(knowledge)
        if scripts is not None:
            from engine.cli.knowledge import loaded

            engine.accept_input(app.knowledge_input(str(knowledge), scripts, input_id=1))
            journal.flush()
            print(f"teachbus: knowledge from {knowledge}: {loaded(scripts)}", file=sys.stderr)
    engine.outstanding = outstanding_requests(entries) if entries else []
    return engine


def knowledge_or_nothing(path: Path) -> tuple[Script, ...] | None:
    """`knowledge.load`, or None with one line on stderr when the file cannot be read: a bad
    knowledge file must not keep the engine from starting (nor print a traceback)."""
    from engine.cli import knowledge

    try:
        return knowledge.load(path)
    except Exception as err:  # noqa: BLE001 - missing, binary, garbage, nested too deeply: all the same to the user
        cause = "nested too deeply" if isinstance(err, RecursionError) else (str(err).splitlines() or [type(err).__name__])[0]
        print(f"teachbus engine: the knowledge file {path} was not read ({cause[:200]}); starting without it", file=sys.stderr)
        return None


def journal_to_resume(log: Path, truncate_damaged: bool = False) -> tuple[list, list]:
    """The records a resumed engine continues from, and those of them it must write again.

    A crash's truncation (the last segment stops mid-record) is the normal case: everything
    before it is kept. Damage anywhere else (a failed CRC, records missing or repeated, bad
    metadata, not an MCAP file) is refused with `JournalDamaged`, unless `truncate_damaged`:
    then the records before the first damage are kept, the damaged segment and those after
    it are renamed to `*.damaged` (kept for a look, no longer read), and the intact records
    of the damaged segment are returned to be written again into the new segment."""
    from replay.reader import JournalDamaged, JournalNotFound, describe_damage, read_journal

    try:
        read = read_journal(log)
    except JournalNotFound:
        return [], []
    for damage in read.damage:
        if damage.kind == "truncated":
            print(f"teachbus engine: resuming {describe_damage(damage)}", file=sys.stderr)
    damaged = read.damaged
    if not damaged:
        return read.entries, []
    first = min(damaged, key=lambda d: d.entries_before)  # the earliest in the journal
    if not truncate_damaged:
        more = f" (and {len(damaged) - 1} more)" if len(damaged) > 1 else ""
        raise JournalDamaged(
            f"cannot resume {log}: it does not read to its end: {describe_damage(first)}{more}; "
            f"`teachbus replay {log}` lists the damage; `teachbus run --resume {log} --truncate-damaged` "
            f"(or `teachbus engine --log {log} --resume --truncate-damaged`) continues after record {read.entries[first.entries_before - 1].seq if first.entries_before else 0} "
            "and sets the rest aside")
    if not Path(log).is_dir():
        raise JournalDamaged(f"cannot truncate {log}: only a journal directory can be resumed")
    from replay.mcap_journal import record_acknowledged, set_aside

    kept = read.entries[:first.entries_before]
    starts = [start for path, start in read.segments if path == first.path]
    carried = kept[starts[0]:] if starts else []
    for path, _ in read.segments:
        if path >= first.path:
            set_aside(Path(path))
    last = kept[-1].seq if kept else 0
    record_acknowledged(log, last)  # what was set aside is no longer the journal's
    if read.acknowledged is not None:
        dropped = read.acknowledged - last
        lost = f"; {dropped} acknowledged records are dropped (up to record {read.acknowledged})" if dropped > 0 else ""
    else:  # a journal from before the acked file: how many of them were acknowledged is not known
        dropped = (read.entries[-1].seq if read.entries else 0) - last
        lost = f"; {dropped} records read are dropped" if dropped > 0 else ""
    print(f"teachbus engine: {describe_damage(first)}; continuing after record {last}, with the damaged segments "
          f"set aside as *.damaged{lost}", file=sys.stderr)
    return kept, carried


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
        decided = probe.accept_input(entries[last].record, payload=entries[last].data).entries
        tail = entries[last:]
        # records compared decoded: an input is journaled as the bytes it came in (any JSON
        # formatting), a decision in the canonical encoding
        if len(decided) >= len(tail) and all(a.seq == b.seq and a.record == b.record for a, b in zip(decided, tail)):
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
              on_entries: Callable | None = None, resume: bool = False, truncate_damaged: bool = False,
              stop: threading.Event | None = None) -> SessionOutcome:
    """Engine, simulation and script in one thread, on an in-process bus (`script`, the file
    the lines came from, is attached to the journal; `resume` continues the journal in `log`,
    and with `truncate_damaged` a damaged one after its last good record: `journal_to_resume`).
    Setting `stop` (a Ctrl-C, `engine.cli.interrupt`) ends the session after the control period
    under way, and the journal is closed whole."""
    hub = buses.LocalHub()
    engine = engine_for_log(settings, log, resume, knowledge, {"scene": scene, "seed": str(seed)}, script,
                            truncate_damaged=truncate_damaged)
    first_ids = next_input_ids(log) if resume else None  # after a truncation: of the records kept
    shell = EngineShell(engine, buses.LocalBus(hub), on_entries=on_entries)
    shell.start(synchronous=True)
    try:
        result = _drive(buses.LocalBus(hub), settings, scene, lines, echo, seed, physics, first_ids=first_ids, stop=stop)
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
           engine_wait_s: float = ENGINE_READY_TIMEOUT_S, first_ids: dict[str, int] | None = None,
           stop: threading.Event | None = None) -> RunResult:
    first_ids = first_ids or {}
    sim = simulation_adapter(bus, settings.session, scene, seed, physics, engine_wait_s, first_ids)
    teacher = AdapterClient(bus, settings.session, "teacher", first_id=first_ids.get("teacher", 1),
                            engine_wait_s=engine_wait_s).start()
    runner = SessionRunner(sim, teacher, lines, echo=echo, stop=stop)
    runner.start()
    return runner.run()


def spawn_engine(settings: Settings, log: Path, endpoint: str, scene: str, resume: bool = False,
                 knowledge: Path | None = None, seed: int = 0, config: Path | None = None,
                 connect: bool = False, script: Path | None = None, truncate_damaged: bool = False,
                 open_bus: bool = False, **popen) -> subprocess.Popen:
    """`teachbus engine` in a subprocess, listening on `endpoint` (or connecting to it); with
    `open_bus`, in the trusting mode (`--open`), else with the session's keys (found in the
    runtime directory of `popen`'s environment, made there when missing: `engine.session_keys`)."""
    cmd = [sys.executable, "-m", "engine.cli", "engine", "--session", settings.session, "--log", str(log),
           "--connect" if connect else "--listen", endpoint, "--scene", scene, "--seed", str(seed)]
    if config is not None:
        cmd += ["--config", str(config)]
    if open_bus:
        cmd.append("--open")
    if resume:
        cmd.append("--resume")
        if truncate_damaged:
            cmd.append("--truncate-damaged")
    if knowledge is not None:
        cmd += ["--knowledge", str(knowledge)]
    if script is not None:  # attached to the journal; needs `teachbus engine --script` in main.py
        cmd += ["--script", str(script)]
    if not settings.transparent:
        cmd.append("--non-transparent")
    cmd.append("--child")  # a Ctrl-C is this process's to handle: it stops the engine last
    popen.setdefault("stdin", subprocess.DEVNULL)
    return subprocess.Popen(cmd, **popen)


class EngineDidNotStart(RuntimeError):
    """The engine process ended, or never answered, before the session could begin."""


def wait_for_engine(bus, session: str, timeout_s: float = ENGINE_READY_TIMEOUT_S,
                    proc: subprocess.Popen | None = None, stop: threading.Event | None = None) -> bool:
    """Whether the engine's liveliness token appears within `timeout_s`; with `proc`, the
    engine's process, the wait ends as soon as that process exits, and with `stop` as soon as
    it is set."""
    ready = threading.Event()
    bus.watch_liveliness(keys.alive_key(session, "engine"), lambda key, alive: ready.set() if alive else None)
    waited = 0.0
    while not ready.wait(0.1):
        waited += 0.1
        if (proc is not None and proc.poll() is not None) or (stop is not None and stop.is_set()) or waited >= timeout_s:
            return ready.is_set()
    return True


def run_zenoh(scene: str, lines: list[Line], log: Path, settings: Settings, echo: Callable[[str], None] | None = None,
              resume: bool = False, knowledge: Path | None = None, seed: int = 0, endpoint: str | None = None,
              physics: bool = True, engine_wait_s: float = ENGINE_READY_TIMEOUT_S, script: Path | None = None,
              on_event: Callable[[bytes], None] | None = None, truncate_damaged: bool = False,
              stop: threading.Event | None = None, open_bus: bool = False) -> SessionOutcome:
    """The engine in its own process; the simulation and the script here, over Zenoh.

    The session's keys (`engine.session_keys`) are made in a temporary directory of this
    process tree's own, which the engine is given and which is removed at the end: the engine
    and this process check each other's certificate, and nothing else on the machine gets in.
    With `open_bus` no keys are made (`--open`, the trusting mode).

    If the engine's liveliness token disappears mid-session (a crash), the adapters wait up to
    `engine_wait_s` for a restarted engine (`teachbus engine --resume`) and resend whatever it
    did not acknowledge. The engine leaves a Ctrl-C to this process (`--child`): with `stop`
    set the session ends after the control period under way, then the engine is stopped, so its
    journal ends with the session."""
    import shutil
    import tempfile

    from engine import session_keys

    endpoint = endpoint or free_endpoint()
    runtime = None if open_bus else Path(tempfile.mkdtemp(prefix="teachbus-run-"))  # 0700, this tree's own
    try:
        if runtime is None:
            config, env = buses.BusConfig(connect=(endpoint,), extra={"connect/retry": RECONNECT}), dict(os.environ)
        else:
            own = session_keys.ensure(settings.session, root=runtime)
            endpoint = session_keys.over_tls([endpoint])[0]
            config = buses.BusConfig(connect=(endpoint,), config_file=str(own.config("script")),
                                     extra={"connect/retry": RECONNECT})
            env = {**os.environ, session_keys.RUNTIME_ENV: str(runtime)}
        proc = spawn_engine(settings, log, endpoint, scene, resume, knowledge, seed, script=script,
                            truncate_damaged=truncate_damaged, open_bus=open_bus, env=env)
        try:
            with buses.ZenohBus(config) as bus:
                if not wait_for_engine(bus, settings.session, proc=proc, stop=stop):
                    if stop is not None and stop.is_set():
                        return SessionOutcome(RunResult([], False, "interrupted (Ctrl-C)", interrupted=True), log)
                    if proc.poll() is not None:
                        raise EngineDidNotStart("the engine stopped before the session began (its message is above)")
                    raise EngineDidNotStart(f"the engine did not come up on {endpoint} within {ENGINE_READY_TIMEOUT_S:.0f} s")
                if on_event is not None:
                    bus.subscribe(keys.events_key(settings.session), lambda key, payload: on_event(payload))
                result = _drive(bus, settings, scene, lines, echo, seed, physics, engine_wait_s,
                                first_ids=next_input_ids(log) if resume else None, stop=stop)
                stop_engine(proc)  # before the adapters leave, so the journal ends with the session
        finally:
            stop_engine(proc)
    finally:
        if runtime is not None:
            shutil.rmtree(runtime, ignore_errors=True)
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


OPEN_WARNING = ("teachbus engine: --open: the bus is not authenticated; any process on this machine "
                "(of any user) may send inputs as any source, read out/** and events, hold liveliness tokens "
                "and pose as the engine")


def serve_engine(settings: Settings, log: Path, config: buses.BusConfig, resume: bool, knowledge: Path | None,
                 extra: dict[str, str], script: Path | None = None, access_file: Path | None = None,
                 import_from: str | None = None, truncate_damaged: bool = False, child: bool = False,
                 open_bus: bool = False) -> int:
    """`teachbus engine`: the engine alone on the bus until SIGTERM or SIGINT (exit 130, the
    journal named), or with `child` (started by `teachbus run`) until SIGTERM.

    Who may send which input is `access_file`'s policy (`engine.access`; also taken from the
    environment variable TEACHBUS_ACCESS), or else the default: teachers speak, simulations
    report, and nothing from the bus may claim to be the engine. Without an access file or a
    Zenoh configuration of the user's own, the session's keys (`engine.session_keys`) decide who
    may connect at all, unless `open_bus` (`--open`) keeps the trusting mode, which it says."""
    from engine import access, session_keys

    access_file = access_file or (Path(os.environ["TEACHBUS_ACCESS"]) if os.environ.get("TEACHBUS_ACCESS") else None)
    try:
        policy = access.load(access_file).policy() if access_file else access.DEFAULT_POLICY
        if open_bus:
            print(OPEN_WARNING, file=sys.stderr, flush=True)
        elif access_file is None and config.config_file is None:
            own = session_keys.ensure(settings.session, session_keys.hosts_of(config.listen))
            config = with_session_keys(config, own.config("engine"))
    except (access.AccessError, session_keys.SessionKeysError) as err:
        print(f"teachbus engine: {err}", file=sys.stderr)
        return 2
    engine = engine_for_log(settings, log, resume, knowledge, extra, script, truncate_damaged=truncate_damaged)
    engine.source_policy = policy
    rehearse_an_utterance(settings)
    interrupted = threading.Event()
    with buses.ZenohBus(config) as bus:
        shell = EngineShell(engine, bus, knowledge=lambda: app.knowledge_answer(engine))
        shell.republish_when_heard(getattr(engine, "outstanding", []))
        signal.signal(signal.SIGTERM, lambda *_: shell.stop())
        # started by `teachbus run` (`child`): the Ctrl-C is the parent's, which stops this engine last
        signal.signal(signal.SIGINT, signal.SIG_IGN if child else lambda *_: (interrupted.set(), shell.stop()))
        if import_from:  # before the engine says it is alive: a stop then cannot cut the question short
            with knowledge_bus(bus, config, import_from) as asked:
                import_knowledge(engine, asked, import_from)
        shell.start()
        if not child:
            print(f"teachbus engine: running, journal {log} (Ctrl-C stops it)", file=sys.stderr, flush=True)
        shell.run()
        engine.journal.close()
    if interrupted.is_set():
        print(f"(engine stopped: interrupted (Ctrl-C))\njournal: {log}", flush=True)
        return 130
    return 0


REHEARSED = "Pick up the red block."


def rehearse_an_utterance(settings: Settings) -> None:
    """Decide one utterance on a throwaway engine (its journal in memory, then dropped), so that
    what a first utterance needs (the parser's lexicon, the lemma tables, the deciders' modules:
    seconds on a loaded machine) is built before the engine declares itself alive, not while the
    first person to speak waits for the acknowledgement. Deciding is pure, so nothing of it
    reaches the engine that serves: only the caches of pure functions are warm."""
    from schemas import inputs

    app.fresh_engine(settings).accept_input(
        inputs.Input(source="teacher", input_id=1, body=inputs.Utterance(speaker="human", text=REHEARSED)))


def with_session_keys(config: buses.BusConfig, config_file: Path) -> buses.BusConfig:
    """`config` with a configuration of the session's keys: its endpoints over TLS."""
    from dataclasses import replace

    from engine import session_keys

    return replace(config, listen=session_keys.over_tls(config.listen), connect=session_keys.over_tls(config.connect),
                   config_file=str(config_file))


def knowledge_bus(bus, config: buses.BusConfig, session: str):
    """Where to ask the engine of `session` (another robot) for what it learned: the engine's own
    bus, or, where that session's keys are on this machine, a session of its observer connected
    to the same endpoints (the other engine takes only certificates of its own authority)."""
    from contextlib import nullcontext

    from engine import session_keys

    theirs = session_keys.find(session)
    if theirs is None or not config.connect:
        return nullcontext(bus)
    return buses.ZenohBus(with_session_keys(buses.BusConfig(connect=config.connect), theirs.config("observer")))


def secured_adapter_config(config: buses.BusConfig, session: str, identity: str, wait_s: float,
                           stop: threading.Event | None = None) -> buses.BusConfig:
    """An adapter's `config` with the keys of `session` as `identity` (`engine.session_keys`),
    waiting up to `wait_s` for an engine to make them; `SessionKeysError` when none did."""
    from engine import session_keys

    waited, stopped = 0.0, stop or threading.Event()
    while (own := session_keys.find(session)) is None:
        if waited >= wait_s or stopped.is_set():
            raise session_keys.SessionKeysError(
                f"no keys of session {session!r} in {session_keys.runtime_root()}: start `teachbus engine --session "
                f"{session}` on this machine first (it makes them), give --config, or --open on both sides")
        stopped.wait(0.1)
        waited += 0.1
    return with_session_keys(config, own.config(identity))


KNOWLEDGE_WAIT_S = 5.0  # how long `--import-from` waits for the other robot's answer


def import_knowledge(engine, bus, session: str, timeout_s: float = KNOWLEDGE_WAIT_S,
                     tell: Callable[[str], None] | None = None) -> int:
    """Ask another robot's engine (session `session`) for what it learned; returns how many
    actions were learned from it. What came of it is one line to the person who started the
    engine (`tell`, stderr by default): how many were imported, or why nothing was (no answer in
    `timeout_s`, an answer that holds no action or cannot be read), and each script not learned
    with its reason. Each script is journaled, read or not; the engine goes on either way."""
    tell = tell or (lambda line: print(f"teachbus engine: {line}", file=sys.stderr, flush=True))
    answers = bus.query(keys.knowledge_key(session), timeout_s)
    if not answers:
        tell(f"session {session} did not answer within {timeout_s:g} s (is its engine running, and reachable "
             f"with --connect?); nothing imported, this engine starts without its actions")
        return 0
    try:
        texts = app.scripts_from_answers(answers)
    except RecursionError:
        tell(f"the answer of session {session} is nested too deeply; nothing imported")
        return 0
    if not texts:
        tell(f"session {session} answered, but with no action this engine can read; nothing imported")
        return 0
    origin = f"the robot of session {session}"
    scripts, unread = app.read_scripts(texts)
    mark = engine.state.intake.sources.get("engine")
    outcome = engine.accept_input(app.knowledge_input(origin, scripts, (mark.high if mark else 0) + 1, unread))
    engine.journal.flush()
    records = [entry.record for entry in outcome.entries]
    loaded = [s.name for r in records if isinstance(r, events.ActionsLoaded) for s in r.definitions]
    refused = [r.reason for r in records if isinstance(r, events.InputRejected)]
    tell(f"imported {len(loaded)} of {len(texts)} actions from session {session}" + (f": {', '.join(loaded)}" if loaded else ""))
    for reason in refused:
        tell(reason)
    return len(loaded)


def default_log_dir() -> Path:
    from engine.cli.preflight import default_log_dir as runs

    return runs()


def new_log_dir(scene: str) -> Path:
    """A journal directory not used yet: `<runs>/<scene>-<n>` (`engine.cli.preflight`)."""
    from engine.cli.preflight import new_log_dir as fresh

    return fresh(scene)
