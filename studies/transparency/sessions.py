"""The seed 002 study through the engine: each simulated teacher's session as a journaled session.

For every teacher and condition: an engine (transparent for TT, not for NTT) on an in-process
bus with its journal, the kinematic tabletop world of the task's scene in lockstep, and the
teacher (`studies.teachers.spoken`, the study's teacher model) as an interactive
runner (`adapters.teacher.TeacherRunner`): every utterance is a bus input that the parser and
the dialogue answer, every move of the teacher's hands a body action in the world. The
session's measures are then read back from its journal (`studies.transparency.measures`);
only whether the first execution looked wrong to an NTT teacher (the calibration's figure, a
judgement the teacher keeps to itself) comes from the teacher.

    journals/<task>/teacher-07-TT.mcap    one journal per teacher and condition
    journals/<task>/teacher-07-TT.txt     the teacher's lines, as a session script
"""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from engine.cli.session import ENGINE_READY_TIMEOUT_S, engine_for_log, simulation_adapter
from engine.settings import Settings
from engine.shell import EngineShell
from adapters import bus as buses
from adapters.client import AdapterClient
from adapters.teacher import TeacherRunner
from common.relation_models import RelationModels
from studies.teachers import spoken as study_teacher
from studies.teachers.model import Session, Teacher
from studies.transparency import measures as study_measures
from studies.transparency import scenes
from studies.tasks import spec as task_spec


class SessionFailed(RuntimeError):
    """A study session that did not run to its end (the runner's reason and the journal)."""


def journal_path(out_dir: Path, task: str, teacher: int, condition: str) -> Path:
    return Path(out_dir) / task / f"teacher-{teacher:02d}-{condition}.mcap"


def run_session(out_dir: Path, condition: str, spec: task_spec.TaskSpec, teacher: Teacher,
                rng: np.random.Generator) -> Session:
    """One teacher's session through the engine, journaled; its measures read from the journal."""
    scene = scenes.scene_for(spec, out_dir)
    log = journal_path(out_dir, spec.name, teacher.index, condition)
    conversation = study_teacher.Conversation(study_teacher.teach(spec, teacher, condition, rng))
    study = f"seed 002, {spec.name}, teacher {teacher.index}, {condition}"
    records = journaled_session(log, Settings(transparent=condition == "TT", relations=spec.relations), scene, study,
                                conversation, _script_header(spec, teacher, condition, scene))
    outcome = conversation.outcome
    return study_measures.session_from_records(spec, condition, records, bool(outcome.get("looked_wrong")),
                                               float(outcome.get("wrong_share", 0.0)))


def journaled_session(log: Path, settings: Settings, scene: str, study: str, conversation, header: str) -> list:
    """One session through the engine into the journal `log`: an engine and its shell on an in-process
    bus, the kinematic tabletop of `scene` in lockstep, and `conversation` (its `respond` the teacher's
    next line from what it heard, `outcome` set once it is over) as an interactive runner; the lines
    said go beside the journal as a session script after `header`. The journal's records (inputs and
    events, in order); `SessionFailed` when the session did not run to its end."""
    from replay.reader import read_journal

    log.parent.mkdir(parents=True, exist_ok=True)
    hub = buses.LocalHub()
    engine = engine_for_log(settings, log, False, None, {"scene": scene, "seed": "0", "study": study})
    EngineShell(engine, buses.LocalBus(hub)).start(synchronous=True)
    try:
        bus = buses.LocalBus(hub)
        sim = simulation_adapter(bus, settings.session, scene, 0, False, ENGINE_READY_TIMEOUT_S)
        client = AdapterClient(bus, settings.session, "teacher", engine_wait_s=ENGINE_READY_TIMEOUT_S).start()
        runner = TeacherRunner(sim, client, conversation.respond)
        runner.start()
        result = runner.run()
    finally:
        engine.journal.close()
    log.with_suffix(".txt").write_text(header + runner.script())
    if not result.completed or conversation.outcome is None:
        raise SessionFailed(f"{log}: {result.problem or 'the teacher did not finish'}")
    return [e.record for e in read_journal(engine.journal.path).entries]


def _script_header(spec: task_spec.TaskSpec, teacher: Teacher, condition: str, scene: str) -> str:
    flag = "" if condition == "TT" else " --non-transparent"
    return (f"# Seed 002 study, {spec.name}, simulated teacher {teacher.index}, {condition}: the lines the teacher\n"
            f"# decided as the robot answered (studies.teachers.spoken). As a fixed script:\n"
            f"#   teachbus run --scene {scene} --script THIS_FILE --local --world tabletop{flag}\n"
            + (f"# Learned with the relation alphabet {spec.relations!r} (the engine's setting `relations`,\n"
               f"# which `teachbus run` does not yet take: run so, it learns with models.json).\n"
               if spec.relations else ""))


def through_engine(out_dir: Path) -> Callable[..., Session]:
    """A session runner for `experiment.run_rows` (its `SessionRunner`) that teaches through the
    engine into `out_dir`; the task's relation alphabet goes to the engine as its setting."""
    def session(condition: str, spec: task_spec.TaskSpec, teacher: Teacher, models: RelationModels,
                rng: np.random.Generator) -> Session:
        return run_session(out_dir, condition, spec, teacher, rng)

    return session
