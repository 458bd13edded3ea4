"""What the robot says about its goals: "Ok." when done (or, for another agent's action,
when it understood), and the reason when a goal fails."""

from __future__ import annotations

from engine.fold import Subsystem
from engine.goals import manager, phrases
from schemas import events

NAME = "speech"
OK = "Ok."


def initial() -> None:
    return None


def _record(state, goal_id: int) -> manager.GoalRecord | None:
    return state[manager.NAME].records.get(str(goal_id))


def _submitted(state, seq: int, time_ns: int, event: events.GoalSubmitted) -> list:
    return [events.Said(cause=seq, text=OK, to=event.by)] if event.announce == "now" else []


def _succeeded(state, seq: int, time_ns: int, event: events.GoalSucceeded) -> list:
    record = _record(state, event.goal_id)
    if record is None or record.announce != "on_success":
        return []
    return [events.Said(cause=seq, text=OK, to=record.by)]


def _failed(state, seq: int, time_ns: int, event: events.GoalFailed) -> list:
    record = _record(state, event.goal_id)
    if record is not None and record.announce == "never" or not event.reason:
        return []
    to = record.by if record else ""
    said = [events.Said(cause=seq, text=event.reason, to=to)]
    learning = state[manager.NAME].learning
    if learning and event.code not in ("unknown_action", "learning", "cancelled"):
        said.append(events.Said(cause=seq, text=f"I did not add that step to {phrases.verb(learning[-1].name)}.", to=to))
    return said


DECIDERS = {
    events.GoalSubmitted: _submitted,
    events.GoalSucceeded: _succeeded,
    events.GoalFailed: _failed,
}
SUBSYSTEM = Subsystem(name=NAME, initial=initial, deciders=DECIDERS)
