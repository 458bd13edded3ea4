"""The state of task learning as a plain value, with pure transitions for the dialogue.

"I want to teach you to <task>" → start_task; "I am moving an object" → begin_move;
"Did you see that, Simon?" → end_move; "That's it Simon, that's how you <task>" →
end_demonstration; "Let me show you again" → show_again; "Will you show me how to
<task>?" → start_execution; "I did that", "let's move on", forget / also consider / only
consider → apply_clarification. Clarifications are kept as a list per task and applied,
in order, on top of the objectives merged from the demonstrations (Algorithm 4.1), so a
later demonstration re-merges and the edits still hold.
"""

from __future__ import annotations

from typing import Mapping

import msgspec
import numpy as np

from engine.transparency import clarify, demonstration, goals, plans, relations
from engine.transparency.beliefs import Beliefs
from engine.transparency.demonstration import MoveObserved
from engine.transparency.relations import Relation
from schemas.tasks import (DEMONSTRATING, EXECUTING, IDLE, MOVING, Demonstration, Execution, GoalEdit, LearningState,
                          Retract, Task)


class TransparencyError(Exception):
    """Base of the errors of task learning."""


class InvalidTransition(TransparencyError):
    """Raised when a command arrives in a mode that cannot take it (the decider rejects it)."""


def task(state: LearningState, name: str = "") -> Task:
    """The task named `name` (the current one by default)."""
    name = name or state.current
    for t in state.tasks:
        if t.name == name:
            return t
    raise InvalidTransition(f"I have not been taught to {name.replace('_', ' ')}")  # no quotes: the refusal strips them


def _put(state: LearningState, t: Task) -> tuple[Task, ...]:
    others = [x for x in state.tasks if x.name != t.name]
    return tuple(sorted(others + [t], key=lambda x: x.name))


def _require(state: LearningState, *modes: str) -> None:
    if state.mode not in modes:
        raise InvalidTransition(f"not possible while {state.mode}")


def start_task(state: LearningState, name: str, beliefs: Beliefs) -> LearningState:
    """'I want to teach you to <name>': a fresh task and its first demonstration."""
    _require(state, IDLE)
    return msgspec.structs.replace(
        state, tasks=_put(state, Task(name=name)), current=name, mode=DEMONSTRATING,
        moves=(), demo_start=beliefs, move_start=None, execution=None,
    )


def show_again(state: LearningState, beliefs: Beliefs) -> LearningState:
    """'Let me show you again': another demonstration of the current task."""
    _require(state, IDLE)
    task(state)
    return msgspec.structs.replace(
        state, mode=DEMONSTRATING, moves=(), demo_start=beliefs, move_start=None, execution=None
    )


def begin_move(state: LearningState, beliefs: Beliefs) -> LearningState:
    """'I am moving an object': snapshot the beliefs."""
    _require(state, DEMONSTRATING)
    return msgspec.structs.replace(state, mode=MOVING, move_start=beliefs)


def end_move(
    state: LearningState, beliefs: Beliefs, models: relations.RelationModels
) -> tuple[LearningState, MoveObserved]:
    """'Did you see that, Simon?': segment the move; a move of nothing is reported, not kept."""
    _require(state, MOVING)
    assert state.move_start is not None
    seen = demonstration.observe_move(state.move_start, beliefs, models)
    moves = state.moves + ((seen,) if seen.object else ())
    return msgspec.structs.replace(state, mode=DEMONSTRATING, moves=moves, move_start=None), seen


def end_demonstration(state: LearningState, beliefs: Beliefs, models: relations.RelationModels) -> LearningState:
    """"That's it Simon, that's how you <task>": store the demonstration."""
    _require(state, DEMONSTRATING)
    assert state.demo_start is not None
    changed = demonstration.changed_relations(state.demo_start, beliefs, models)
    t = task(state)
    t = msgspec.structs.replace(t, demonstrations=t.demonstrations + (Demonstration(state.moves, changed),))
    return msgspec.structs.replace(state, tasks=_put(state, t), mode=IDLE, moves=(), demo_start=None)


def _per_demo(d: Demonstration, obj: str) -> frozenset[Relation]:
    # An object moved twice in one demonstration (against the one-move rule) keeps its last move.
    last = [m for m in d.moves if m.object == obj]
    return frozenset(last[-1].objectives) if last else frozenset()


def action_objectives(t: Task, threshold: float = goals.DEFAULT_THRESHOLD) -> dict[str, tuple[Relation, ...]]:
    """Object → objectives consistent over the demonstrations, after the clarifications; empty ones dropped."""
    objects = sorted({m.object for d in t.demonstrations for m in d.moves} | {o for o, _ in t.clarifications})
    merged = {
        o: goals.consistent_goals([_per_demo(d, o) for d in t.demonstrations], threshold) for o in objects
    }
    for obj, edit in live_clarifications(t):
        merged[obj] = clarify.edit_objectives(merged.get(obj, ()), edit)
    return {o: v for o, v in sorted(merged.items()) if v}


def _live(t: Task) -> list[int]:
    """The numbers (from 1) of the clarifications that still hold: not retracted, not a retraction."""
    retracted = {e.clarification for _, e in t.clarifications if isinstance(e, Retract)}
    return [n for n, (_, e) in enumerate(t.clarifications, 1) if n not in retracted and not isinstance(e, Retract)]


def live_clarifications(t: Task) -> list[tuple[str, GoalEdit]]:
    """The task's clarifications that still hold, in order."""
    return [t.clarifications[n - 1] for n in _live(t)]


def last_clarification(state: LearningState) -> int | None:
    """The number (from 1) of the last clarification of the action being shown that still holds."""
    ex = state.execution
    if state.mode != EXECUTING or ex is None:
        return None
    t = task(state, ex.task)
    found = [n for n in _live(t) if t.clarifications[n - 1][0] == ex.order[ex.index]]
    return found[-1] if found else None


def plan(state: LearningState, name: str = "") -> plans.Plan:
    """The partial-order plan of a task, with its actions' current objectives."""
    t = task(state, name)
    return plans.learn_plan([d.order for d in t.demonstrations], action_objectives(t, state.threshold))


def learned_goal(state: LearningState, name: str = "") -> tuple[Relation, ...]:
    """The task goal: the sum total of the objectives in the plan."""
    return plan(state, name).goal()


def start_execution(state: LearningState, seed: int, name: str = "") -> LearningState:
    """'Will you show me how to <task>?': linearise the plan (seeded) and begin at its first action."""
    _require(state, IDLE)
    t = task(state, name)
    order = plans.linearise(plan(state, t.name), np.random.default_rng(seed))
    return msgspec.structs.replace(
        state, current=t.name, mode=EXECUTING if order else IDLE, execution=Execution(t.name, order)
    )


def current_action(state: LearningState) -> plans.PlanAction | None:
    """The plan action being shown, with its objectives as they stand now."""
    ex = state.execution
    if state.mode != EXECUTING or ex is None or ex.index >= len(ex.order):
        return None
    obj = ex.order[ex.index]
    return plans.PlanAction(obj, action_objectives(task(state, ex.task), state.threshold).get(obj, ()))


def apply_clarification(state: LearningState, c: clarify.Clarification) -> LearningState:
    """Apply one utterance of the execution dialogue."""
    _require(state, EXECUTING)
    ex = state.execution
    assert ex is not None
    if isinstance(c, clarify.DidThat):
        return msgspec.structs.replace(state, execution=msgspec.structs.replace(ex, phase="place"))
    if isinstance(c, clarify.MoveOn):
        nxt = msgspec.structs.replace(ex, index=ex.index + 1, phase="pickup")
        done = nxt.index >= len(nxt.order)
        return msgspec.structs.replace(state, execution=nxt, mode=IDLE if done else EXECUTING)
    t = task(state, ex.task)
    t = msgspec.structs.replace(t, clarifications=t.clarifications + ((ex.order[ex.index], c),))
    return msgspec.structs.replace(state, tasks=_put(state, t))


def explain_current(state: LearningState, seed: int, names: Mapping[str, str] | None = None) -> str:
    """'I believe the objective is for …' with up to five objectives of the current action."""
    action = current_action(state)
    if action is None:
        return clarify.explain_goal(())
    said = clarify.sample_objectives(action.objectives, np.random.default_rng(seed))
    return clarify.explain_goal(said, names)
