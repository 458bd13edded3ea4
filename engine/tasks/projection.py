"""The `tasks` projection (seed 002): the task learner's state, folded from its snapshot event.

Its one fold takes `task_learner_updated` as it is (a snapshot, see `schemas.events.SNAPSHOTS`):
the decider (`engine.tasks.subsystem`) works the learner's next state out once and
journals it there; the typed transition events beside it are for the log. It imports `schemas`
only (tests/core/test_layering.py); its view, which derives each task's plan and goal with the
learner's plan queries, is `engine.tasks.view`."""

from __future__ import annotations

import msgspec

from schemas import events
from schemas.tasks import LearningState

NAME = "tasks"


class Tasks(msgspec.Struct, frozen=True):
    learning: LearningState = LearningState()
    pointed: tuple[float, float, float] | None = None  # where the robot last pointed in this action


def initial() -> Tasks:
    return Tasks()


def _learner_updated(tasks: Tasks, seq: int, time_ns: int, event: events.TaskLearnerUpdated) -> Tasks:
    return Tasks(learning=event.learning, pointed=event.pointed)


FOLDS = {events.TaskLearnerUpdated: _learner_updated}


def relation_texts(relations) -> tuple[str, ...]:
    return tuple(str(r) for r in relations)


def clarification_text(event: events.TaskGoalClarified) -> str:
    """A clarification in its text form: forget(o), also_consider(Rel(a,b)), only_consider(o), or
    retract(...) of the one taken back."""
    return f"retract({event.edit})" if event.retracted else str(event.edit)
