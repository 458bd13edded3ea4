"""A step the contexts subsystem cuts short reads in the journal as what it was: the subsystem cut
the goal short, and why ("I found John", "John is within reach"), never "the teacher stopped the
goal" or "Ok, I stopped ..." (which nobody said). The rubble session of `tests/sessions/rubble.txt`
in the SAPIEN rubble world, as `teachbus run` runs it; its journal replays exactly."""

from __future__ import annotations

from pathlib import Path

import pytest

from adapters.session_script import load_script
from engine.cli import session
from engine.goals import interpreter
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import events
from tests.contexts.rubble_engine import asked_after_learning
from tests.contexts.test_rubble_session import _read_out

SCRIPT = Path(__file__).resolve().parents[1] / "sessions" / "rubble.txt"
STOPPED_BY_THE_TEACHER = ("teacher stopped", "Ok, I stopped")


@pytest.fixture(scope="module")
def journal(tmp_path_factory):
    outcome = session.run_local("rubble", load_script(SCRIPT), tmp_path_factory.mktemp("rubble") / "journal",
                                Settings(), script=SCRIPT)
    assert outcome.result.completed, outcome.result.problem
    return read_journal(outcome.log)


def _texts(records) -> list[str]:
    return [getattr(r, "reason", "") for r in records] + [r.text for r in records if isinstance(r, events.Said)]


def _cut_short(records: list) -> dict[int, list]:
    """The records each goal_cancel_requested caused, by the goal it cut short."""
    asked = {i: r for i, r in enumerate(records) if isinstance(r, events.GoalCancelRequested)}
    return {r.goal_id: [x for x in records[i + 1:] if isinstance(x, (events.ActionCancelled, events.ObservationCancelled,
                                                                     events.StepFailed, events.GoalFailed))
                        and getattr(x, "goal_id", r.goal_id) == r.goal_id][:3]
            for i, r in asked.items()}


def test_a_stroll_cut_short_says_who_cut_it_short_and_why(journal):
    records = [e.record for e in journal.entries]
    cut = _cut_short(records)
    assert len(cut) == 2  # each stroll ends once what it looks for is read
    for goal_id, (cancelled, step, failed) in cut.items():
        asked = next(r for r in records if isinstance(r, events.GoalCancelRequested) and r.goal_id == goal_id)
        assert asked.requester == "contexts" and asked.reason in ("I found John", "I found the safe sign")
        assert cancelled.reason == f"the contexts subsystem cut the goal short: {asked.reason}"
        assert step.reason == failed.reason == f"Cut short: {asked.reason}."
        assert failed.code == "cancelled"
    assert not [t for t in _texts(records) if any(s in t for s in STOPPED_BY_THE_TEACHER)]
    assert not [r for r in records if isinstance(r, events.Said) and r.text.startswith("Cut short")]
    assert check(journal.entries, journal.metadata).divergence is None


def test_a_step_whose_effect_holds_is_cut_short_because_the_person_is_within_reach(journal):
    """John walks up while the robot strolls (as in test_rubble_session): the stroll's goal ends
    'Cut short: John is within reach.'"""
    engine, learned, ids, now = asked_after_learning(journal)
    start = len(engine.journal.entries)
    for k in range(1, 4):
        engine.accept_input(_read_out(ids, now + k * 200_000_000, (0.5, 0.0), {"E200-0001": (1.3, 0.0), "E200-0101": (1.2, 0.2)}))
    records = [e.record for e in engine.journal.entries[start:]]
    [(goal_id, (cancelled, _, failed))] = _cut_short(records).items()
    assert failed.reason == "Cut short: John is within reach." and failed.code == "cancelled"
    assert cancelled.reason == "the contexts subsystem cut the goal short: John is within reach"
    assert not [t for t in _texts(records) if any(s in t for s in STOPPED_BY_THE_TEACHER)]


def test_the_words_of_a_cut_short_goal():
    assert interpreter.cut_short_text("John is within reach") == "Cut short: John is within reach."
    assert interpreter.cut_short_text("") == "Cut short."
    assert interpreter.cut_short_cancel_reason("contexts", "I found John.") == "the contexts subsystem cut the goal short: I found John"
    assert interpreter.cut_short_cancel_reason("", "") == "the subsystem that asked for it cut the goal short"
