"""The `tasks` projection (seed 002): the task learner's state, folded from its snapshot event.

Its one fold takes `task_learner_updated` as it is (a snapshot, see `schemas.events.SNAPSHOTS`):
the decider (`engine.tasks.subsystem`) works the learner's next state out once and
journals it there; the typed transition events beside it are for the log. The view derives each
task's plan and goal from the demonstrations the snapshot holds, with the pure plan queries of
`engine.transparency.learning` (numpy only: no relation models, no data file, no scipy)."""

from __future__ import annotations

import msgspec

from engine import fold
from schemas import events
from schemas.tasks import LearningState, Relation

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


# The plan queries are imported where they are used: numpy alone takes a third of a second,
# and a journal with no task (the handover) is read without it.
def learned_goal(tasks: Tasks, name: str = "") -> tuple[Relation, ...]:
    """The learned goal of a task (the current one by default), after its clarifications."""
    from engine.transparency import learning

    return learning.learned_goal(tasks.learning, name)


def state_view(tasks: Tasks) -> dict:
    from engine.transparency import learning, plans

    ls = tasks.learning
    out: dict = {"mode": ls.mode, "current": ls.current, "tasks": {}}
    if ls.execution is not None:
        ex = ls.execution
        out["execution"] = {"task": ex.task, "order": list(ex.order), "index": ex.index, "phase": ex.phase}
    for t in ls.tasks:
        entry = {
            "demonstrations": [{"order": list(d.order), "changed": list(relation_texts(d.changed))}
                               for d in t.demonstrations],
            "clarifications": [{"object": o, "edit": msgspec.to_builtins(e)} for o, e in t.clarifications],
        }
        if t.demonstrations:
            p = learning.plan(ls, t.name)
            entry["goal"] = list(relation_texts(p.goal()))
            entry["plan"] = plans.plan_text(p)
        out["tasks"][t.name] = entry
    return {"tasks": out}


PROJECTION = fold.Subsystem(name=NAME, initial=initial, folds=FOLDS, state_view=state_view)
