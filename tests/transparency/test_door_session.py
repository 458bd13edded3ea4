"""`teachbus run --scene door --script tests/sessions/door.txt`: the door taught by two
demonstrations through the bus inputs, the parser and the dialogue on the kinematic tabletop,
then shown in the transparent dialogue with one clarification; the journal replays exactly.
(The tabletop run takes about a second.)"""

from __future__ import annotations

import pytest

from adapters.session_script import load_script
from engine.tasks.projection import clarification_text
from engine.cli.session import run_local
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import events

SCRIPT = "tests/sessions/door.txt"


@pytest.fixture(scope="module")
def door(tmp_path_factory):
    outcome = run_local("door", load_script(SCRIPT), tmp_path_factory.mktemp("door") / "door.mcap", Settings(),
                        physics=False)
    assert outcome.result.completed, outcome.result.problem
    return outcome, read_journal(outcome.log)


def _records(read, kind: type) -> list:
    return [e.record for e in read.entries if isinstance(e.record, kind)]


def test_the_door_is_demonstrated_twice_and_shown_in_the_dialogue(door):
    outcome, read = door
    transcript = outcome.result.transcript
    assert "robot: Okay, I learned how to build a door from 2 demonstrations." in transcript
    assert "robot: Pick up the red panel." in transcript and "robot: Pick up the red window." in transcript
    assert sum(t.startswith("robot: I believe the objective is for") for t in transcript) == 2  # one per action
    # the blue window is in no objective of the panel's move, and the robot says so rather than restate them
    assert "robot: I was not considering the blue window for this move anyway." in transcript
    assert transcript[-1] == "robot: That is how you build a door."
    assert [m.object for m in _records(read, events.TaskMoveObserved)] == ["panel", "window"] * 2
    assert len(_records(read, events.TaskDemonstrationEnded)) == 2
    assert [clarification_text(c) for c in _records(read, events.TaskGoalClarified)] == ["forget(blue_window)"]
    assert not _records(read, events.InputRejected) and not _records(read, events.GoalFailed)


def test_the_door_session_replays_exactly(door):
    _, read = door
    result = check(read.entries, read.metadata)
    assert result.divergence is None, result.divergence
