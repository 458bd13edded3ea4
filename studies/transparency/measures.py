"""The study's measures read from a session's journal: what the engine decided, not the library.

From the journal's events: the goal distance of section 7.2 after each demonstration
(`task_demonstration_ended`) and at the end (the last learned goal an event states), the
demonstrations, the recognised clarifications (`task_goal_clarified`) and, per action, the
curve of figure 17 (objectives and distance of the action from `task_action_shown`, then after
each clarification). Attempts are the teacher's goal-edit utterances (journaled inputs),
recognised or not.
"""

from __future__ import annotations

from typing import Iterable

from common.relation_forms import normalised
from schemas import events, inputs
from schemas.tasks import Relation
from studies.teachers.model import Session
from studies.tasks import spec as task_spec
from studies.transparency.goal_distance import goal_distance

EDIT_WORDS = ("forget", "also consider", "only consider")  # how a goal-edit utterance begins
_GOAL_EVENTS = (events.TaskDemonstrationEnded, events.TaskExecutionStarted, events.TaskGoalClarified,
                events.TaskExecutionFinished)


def _action_point(spec: task_spec.TaskSpec, obj: str, objectives: Iterable[Relation]) -> tuple[int, int]:
    """(objectives, distance to the expert's goal for obj): experiment._action_point, from an event."""
    own = tuple(objectives)
    expert = [r for r in spec.expert_goal() if obj in (r.a, r.b)]
    return len(normalised(own)), goal_distance(expert, own)


def _is_edit(record) -> bool:
    if not (isinstance(record, inputs.Input) and isinstance(record.body, inputs.Utterance)):
        return False
    return record.body.text.lower().startswith(EDIT_WORDS)


def session_from_records(spec: task_spec.TaskSpec, condition: str, records: list, looked_wrong: bool = False,
                         wrong_share: float = 0.0) -> Session:
    """The Session of experiment.py, measured on a journal's records (inputs and events, in order)."""
    expert = spec.expert_goal()
    after = [goal_distance(expert, r.goal) for r in records if isinstance(r, events.TaskDemonstrationEnded)]
    goals = [r.goal for r in records if isinstance(r, _GOAL_EVENTS)]
    curves: list[list[tuple[int, int]]] = []
    for r in records:
        if isinstance(r, events.TaskActionShown) and condition == "TT":
            curves.append([_action_point(spec, r.object, r.objectives)])
        elif isinstance(r, events.TaskGoalClarified) and curves:
            curves[-1].append(_action_point(spec, r.object, r.after))
    return Session(
        condition=condition,
        distance=goal_distance(expert, goals[-1]) if goals else len(normalised(expert)),
        demonstrations=len(after),
        after_demonstrations=tuple(after),
        clarifications=sum(isinstance(r, events.TaskGoalClarified) for r in records),
        attempts=sum(_is_edit(r) for r in records) if condition == "TT" else 0,
        looked_wrong=looked_wrong,
        wrong_share=wrong_share,
        curves=tuple(tuple(c) for c in curves),
    )
