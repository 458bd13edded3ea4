"""Issue 6 end to end: teach "clean up" by demonstration, then "Will you show me how to clean up?".

The session script `tests/sessions/cleanup.txt` gives two demonstrations (the teacher's
hand places objects with `@human placeObject`), resets the table, asks the robot to show
the task, puts each object where the robot points (`placeObject ... pointed`) and, in the
transparent dialogue, tells it to forget the yellow block for the keystone's move. The
final table must satisfy the expert goal G1 (table 3) by the grounded relation models,
the learned goal must be at distance 0 from it, and replaying the journal's inputs must
reproduce every event.

The tabletop run takes about a second; the SAPIEN run (physics=True) about 10 s.
"""

from __future__ import annotations

import pytest

from adapters.session_script import load_script
from engine.tasks.projection import clarification_text
from engine import app, world
from engine.cli.session import run_local
from engine.settings import Settings
from common.relation_forms import normalised
from engine.transparency import relations
from studies.transparency.goal_distance import goal_distance
from engine.tasks import view as tasks_view
from engine.tasks import subsystem as tasks
from studies.tasks import spec as task_world
from replay.check import check
from replay.reader import read_journal
from schemas import events
from schemas.tasks import Relation

SCRIPT = "tests/sessions/cleanup.txt"


def _run(tmp_path, physics: bool):
    lines = load_script(SCRIPT)
    outcome = run_local("cleanup", lines, tmp_path / "cleanup.mcap", Settings(), physics=physics)
    assert outcome.result.completed, outcome.result.problem
    read = read_journal(outcome.log)
    return outcome, read


def _changes(entries, kind: type) -> list:
    """The task transitions of one kind (events.TaskMoveObserved, ...) in the journal, in order."""
    return [e.record for e in entries if isinstance(e.record, kind)]


def _assert_session(outcome, read) -> None:
    entries = read.entries
    transcript = outcome.result.transcript
    assert "robot: Pick up the yellow block." in transcript
    assert "robot: Pick up the blue keystone." in transcript
    assert transcript.count("robot: Put it here.") == 2
    assert "robot: Put it here instead." in transcript
    assert transcript[-1] == "robot: That is how you clean up."
    assert any(t.startswith("robot: I believe the objective is for") for t in transcript)
    assert not any("Sorry" in t for t in transcript), transcript
    assert not [e for e in entries if isinstance(e.record, (events.GoalFailed, events.InputRejected))]

    # Two demonstrations of two moves each, segmented on the object that changed most.
    observed = _changes(entries, events.TaskMoveObserved)
    assert [m.object for m in observed] == ["yellow_block", "blue_keystone"] * 2
    assert len(_changes(entries, events.TaskDemonstrationEnded)) == 2
    # The robot pointed with its arm (pointTo goals that succeeded), and looked at objects.
    requested = [e.record for e in entries if isinstance(e.record, events.ActionRequested)]
    assert [r.name for r in requested].count("pointTo") == 3
    assert {r.args[0] for r in requested if r.name == "look"} == {"yellow_block", "blue_keystone"}
    # The clarification is an event; the learned goal before and after it is in the journal.
    clarified = _changes(entries, events.TaskGoalClarified)
    assert len(clarified) == 1 and clarification_text(clarified[0]) == "forget(yellow_block)"
    assert Relation("Top_Of", "blue_keystone", "yellow_block") in clarified[0].before

    # The final scene satisfies every relation of the expert goal, by the grounded models.
    state = app.fold_entries(entries)
    positions = {oid: tuple(o.pose[:3]) for oid, o in state[world.NAME].objects.items()}
    spec = task_world.load_task("cleanup")
    models = relations.load_models()
    for r in spec.expert_goal():
        assert relations.holds(models, r, positions), (r, positions)
    # The learned goal is the expert's (after normalising Next_To's symmetry).
    learned = tasks_view.learned_goal(state[tasks.NAME], "clean_up")
    assert goal_distance(spec.expert_goal(), learned) == 0, learned
    view = tasks_view.state_view(state[tasks.NAME])["tasks"]
    assert view["mode"] == "idle" and len(view["tasks"]["clean_up"]["demonstrations"]) == 2

    result = check(entries, read.metadata)
    assert result.divergence is None, result.divergence
    assert result.inputs > 0


def test_cleanup_session_tabletop(tmp_path, tasks_registered):
    outcome, read = _run(tmp_path, physics=False)
    _assert_session(outcome, read)


def test_cleanup_session_tasks_value_is_the_fold_of_the_journal(tmp_path, tasks_registered, forbid_task_learner,
                                                                 monkeypatch):
    """The live engine's `tasks` value equals the fold of the journal's events by the tasks
    subsystem alone (read back from the MCAP file), and that fold runs no task learner."""
    from engine import fold
    from engine.cli import session

    engines = []
    real = session.engine_for_log

    def keep(*args, **kwargs):
        engines.append(real(*args, **kwargs))
        return engines[-1]

    monkeypatch.setattr(session, "engine_for_log", keep)
    outcome, read = _run(tmp_path, physics=False)
    (engine,) = engines
    live = engine.state[tasks.NAME]
    assert live.learning.tasks and live.learning.mode == "idle"
    updates = _changes(read.entries, events.TaskLearnerUpdated)
    assert updates and updates[-1].learning == live.learning
    forbid_task_learner()
    registry = fold.Registry([tasks.PROJECTION])
    folded = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in read.entries))
    assert folded[tasks.NAME] == live
    assert app.fold_entries(read.entries)[tasks.NAME] == live


def test_cleanup_session_sapien_physics(tmp_path, tasks_registered):
    """The same session in the SAPIEN world (about 10 s): the Panda points, the hand places."""
    pytest.importorskip("sapien")
    outcome, read = _run(tmp_path, physics=True)
    _assert_session(outcome, read)


DOOR = """
human: I want to teach you to build a door
human: I am moving an object
@human placeObject panel 0.0,-0.12
human: Did you see that, Simon?
human: I am moving an object
@human placeObject window 0.0,0.12
human: Did you see that, Simon?
human: That's it Simon, that's how you build a door
@human placeObject panel -0.62,-0.22
@human placeObject window -0.62,0.22
human: Will you show me how to build a door?
human: Okay Simon, I did that.
human: Forget about the blue panel
@human placeObject panel pointed
human: Okay Simon, let's move on.
human: Okay Simon, I did that.
@human placeObject window pointed
human: Okay Simon, let's move on.
"""


def test_door_session_tabletop(tmp_path, tasks_registered):
    """The door task on the 21-tag table: the learned goal holds G2, and so does the final table."""
    from adapters.session_script import parse_script

    outcome = run_local("door", parse_script(DOOR), tmp_path / "door.mcap", Settings(), physics=False)
    assert outcome.result.completed, outcome.result.problem
    assert outcome.result.transcript[-1] == "robot: That is how you build a door."
    read = read_journal(outcome.log)
    state = app.fold_entries(read.entries)
    spec = task_world.load_task("door")
    learned = set(normalised(tasks_view.learned_goal(state[tasks.NAME], "build_a_door")))
    assert normalised(spec.expert_goal()) <= learned  # one demonstration: over-specific
    positions = {oid: tuple(o.pose[:3]) for oid, o in state[world.NAME].objects.items()}
    models = relations.load_models()
    assert all(relations.holds(models, r, positions) for r in spec.expert_goal())
    assert check(read.entries, read.metadata).divergence is None
