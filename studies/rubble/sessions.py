"""A rubble session through the engine in the kinematic world: the engine (its journal, its shell)
on an in-process bus, the kinematic rubble world on the bus in lockstep
(`studies.rubble.kinematic_adapter`), and a session script's lines sent by the teacher's client
(`adapters.runner.SessionRunner`: `@tutor` lines as tutor_command inputs, `human:` lines as
utterances, `@scene` lines as the world's own actions). Everything reaches the engine as bus
inputs, as in `teachbus run --scene rubble`, with the SAPIEN world swapped for the kinematic one."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

from adapters import bus as buses
from adapters.client import AdapterClient
from adapters.rubble_adapter import ADAPTER
from adapters.runner import SessionRunner
from adapters.session_script import Line
from engine.cli.session import ENGINE_READY_TIMEOUT_S, SessionOutcome, engine_for_log
from engine.settings import Settings
from engine.shell import EngineShell
from studies.rubble.kinematic_adapter import KinematicRubbleWorld, kinematic_adapter


def run_session(world: KinematicRubbleWorld, lines: list[Line], log: Path, settings: Settings = Settings(), *,
                read: Callable | None = None, echo: Callable[[str], None] | None = None,
                metadata: dict[str, str] | None = None, script: Path | None = None) -> SessionOutcome:
    """Run `lines` through the engine with `world` as the simulation, journaled in `log`; `read`
    is the RFID reader (`read(robot_xy, tag_positions)`, exact within 4 m when None)."""
    hub = buses.LocalHub()
    extra = {"scene": "rubble", "world": world.kind, **(metadata or {})}
    engine = engine_for_log(settings, log, False, None, extra, script)
    EngineShell(engine, buses.LocalBus(hub)).start(synchronous=True)
    try:
        bus = buses.LocalBus(hub)
        client = AdapterClient(bus, settings.session, ADAPTER, engine_wait_s=ENGINE_READY_TIMEOUT_S).start()
        sim = kinematic_adapter(world, client, read)
        teacher = AdapterClient(bus, settings.session, "teacher", engine_wait_s=ENGINE_READY_TIMEOUT_S).start()
        runner = SessionRunner(sim, teacher, lines, echo=echo)
        runner.start()
        result = runner.run()
    finally:
        engine.journal.close()
    return SessionOutcome(result, Path(engine.journal.path))
