"""The goals projection: the action database, the goals asked for, the learning stack.

Its value is the fold of the journal's events, and only its folds change it: the goal
manager's deciders (`engine.goals.manager`) work on it by emitting events that these folds
fold (`engine.fold.Emitter`), so each transition is written here, once. The running goal's
execution (its frames, the queue, the next request id) is recorded whole, as a snapshot, by
`goal_progressed`. Below, the placements chosen (`engine.goals.placing` chooses them). Imports
`schemas` and the fold only: reading a journal needs no decider.
"""

from __future__ import annotations

import msgspec

from engine.fold import Subsystem
from schemas import events
from schemas.execution import Active, Purpose
from schemas.scripts import Node, Script, Step, steps_seed_form, to_text
from schemas.terms import Term

NAME = "goals"
ACTOR = "?actor"  # a learned action's actor: the first input, named from the start


class GoalRecord(msgspec.Struct, frozen=True):
    goal_id: int
    goal: Term
    by: str
    status: str = "active"  # active | succeeded | failed | cancelled
    reason: str = ""
    announce: str = "on_success"
    action: Step | None = None  # the action selected for it, once selected
    utterance: int = 0  # the seq of the input it was asked for in ("grab it and then look up": two goals, one input)
    purpose: Purpose = ""  # the requester's tag (`goal_submitted.purpose`): a lesson's goal or if step, its condition


class LearningState(msgspec.Struct, frozen=True):
    """An action being taught (seed 000, Table 1): its steps and the names of their values."""

    name: str
    inputs: tuple[str, ...]  # the goal's argument values, e.g. ("self", "human", "object_0")
    names: tuple[tuple[str, str], ...] = ()  # (argument name, value) in the order they were met
    steps: tuple[Node, ...] = ()  # steps, and steps under a condition ("the goal is that ...", "if ...")
    depth: int = 0

    def name_of(self, value: str) -> str | None:
        return next((n for n, v in self.names if v == value), None)

    def value_of(self, name: str) -> str | None:
        return next((v for n, v in self.names if n == name), None)

    @property
    def arg_names(self) -> tuple[str, ...]:
        return tuple(n for n, _ in self.names)


class Goals(msgspec.Struct, frozen=True):
    scripts: dict[str, Script] = {}
    records: dict[str, GoalRecord] = {}  # by str(goal_id): JSON keys are strings
    active: Active | None = None
    queued: tuple[int, ...] = ()
    learning: tuple[LearningState, ...] = ()
    next_request: int = 1
    groundings: dict[str, str] = {}  # references grounded while acting (`reference_grounded`)
    stopped: Active | None = None  # the goal last stopped, as it was (`goal_stopped`): "continue" goes on from it


def initial() -> Goals:
    return Goals()


def busy(goals: Goals) -> bool:
    """Waiting on nothing but another agent counts as idle (a script line may go on)."""
    if goals.queued:
        return True
    if goals.active is None:
        return False
    wait = goals.active.wait
    return wait is None or not wait.other_agent


def running(goals: Goals) -> bool:
    return goals.active is not None or bool(goals.queued)


def same_utterance(goals: Goals, goal_id: int, other_id: int) -> bool:
    """Whether two goals were asked for in one input by one speaker ("grab it and then look up")."""
    a, b = goals.records.get(str(goal_id)), goals.records.get(str(other_id))
    return a is not None and b is not None and a.utterance != 0 and a.utterance == b.utterance and a.by == b.by


def an_earlier_one_failed(goals: Goals, goal_id: int) -> bool:
    """Whether a goal asked for earlier in the same utterance failed ("grab the spoon and then
    look up": the spoon is out of reach, so the robot does not go on to look up). The goals of
    one utterance are submitted one after another, so only the newest records are looked at."""
    for record in reversed(goals.records.values()):
        if record.goal_id != goal_id and not same_utterance(goals, goal_id, record.goal_id):
            return False
        if record.status == "failed":
            return True
    return False


def open_state(name: str, inputs: tuple[str, ...], depth: int) -> LearningState:
    """Table 1, lines 3-4; the first input is the actor, named ?actor from the start."""
    names = ((ACTOR, inputs[0]),) if inputs else ()
    return LearningState(name=name, inputs=inputs, names=names, depth=depth)


# --- folds: each records what its event says -------------------------------------------------
def _submitted(goals: Goals, seq: int, time_ns: int, event: events.GoalSubmitted) -> Goals:
    """A goal's id is the seq of its `goal_submitted`."""
    records = dict(goals.records)
    records[str(seq)] = GoalRecord(goal_id=seq, goal=event.goal, by=event.by, announce=event.announce,
                                   utterance=event.cause, purpose=event.purpose)
    return msgspec.structs.replace(goals, records=records)


def _progressed(goals: Goals, seq: int, time_ns: int, event: events.GoalProgressed) -> Goals:
    return msgspec.structs.replace(goals, active=event.active, queued=event.queued, next_request=event.next_request)


def _with_record(goals: Goals, goal_id: int, **fields) -> Goals:
    record = goals.records.get(str(goal_id))
    if record is None:
        return goals
    return msgspec.structs.replace(goals, records={**goals.records, str(goal_id): msgspec.structs.replace(record, **fields)})


def _selected(goals: Goals, seq: int, time_ns: int, event: events.ActionSelected) -> Goals:
    return _with_record(goals, event.goal_id, action=event.action)


def _succeeded(goals: Goals, seq: int, time_ns: int, event: events.GoalSucceeded) -> Goals:
    return _with_record(goals, event.goal_id, status="succeeded")


def _failed(goals: Goals, seq: int, time_ns: int, event: events.GoalFailed) -> Goals:
    status = "cancelled" if event.code == "cancelled" else "failed"
    return _with_record(goals, event.goal_id, status=status, reason=event.reason)


def _stopped(goals: Goals, seq: int, time_ns: int, event: events.GoalStopped) -> Goals:
    return msgspec.structs.replace(goals, stopped=event.active)


def _grounded(goals: Goals, seq: int, time_ns: int, event: events.ReferenceGrounded) -> Goals:
    return msgspec.structs.replace(goals, groundings={**goals.groundings, event.ref: event.entity})


def _learning_started(goals: Goals, seq: int, time_ns: int, event: events.LearningStarted) -> Goals:
    return msgspec.structs.replace(goals, learning=goals.learning + (open_state(event.name, event.args, event.depth),))


def _step_learned(goals: Goals, seq: int, time_ns: int, event: events.StepLearned) -> Goals:
    """The learning state as the step leaves it: its names, and the step added."""
    if not goals.learning:
        return goals
    top = msgspec.structs.replace(goals.learning[-1], names=event.names, steps=goals.learning[-1].steps + (event.definition,))
    return msgspec.structs.replace(goals, learning=goals.learning[:-1] + (top,))


def _conditional_step_learned(goals: Goals, seq: int, time_ns: int, event: events.ConditionalStepLearned) -> Goals:
    """A step under its condition, added as a step is (`_step_learned`)."""
    if not goals.learning:
        return goals
    top = msgspec.structs.replace(goals.learning[-1], names=event.names, steps=goals.learning[-1].steps + (event.definition,))
    return msgspec.structs.replace(goals, learning=goals.learning[:-1] + (top,))


def _action_learned(goals: Goals, seq: int, time_ns: int, event: events.ActionLearned) -> Goals:
    return msgspec.structs.replace(goals, scripts={**goals.scripts, event.name: event.definition},
                                   learning=goals.learning[:-1])


def _learning_abandoned(goals: Goals, seq: int, time_ns: int, event: events.LearningAbandoned) -> Goals:
    return msgspec.structs.replace(goals, learning=goals.learning[:-1])


def _step_retracted(goals: Goals, seq: int, time_ns: int, event: events.StepRetracted) -> Goals:
    if not goals.learning or not goals.learning[-1].steps:
        return goals
    top = goals.learning[-1]
    top = msgspec.structs.replace(top, steps=top.steps[:-1], names=event.names)
    return msgspec.structs.replace(goals, learning=goals.learning[:-1] + (top,))


def _action_forgotten(goals: Goals, seq: int, time_ns: int, event: events.ActionForgotten) -> Goals:
    return msgspec.structs.replace(goals, scripts={k: v for k, v in goals.scripts.items() if k != event.name})


def _actions_loaded(goals: Goals, seq: int, time_ns: int, event: events.ActionsLoaded) -> Goals:
    scripts = dict(goals.scripts)
    for script in event.definitions:
        scripts[script.name] = script
    return msgspec.structs.replace(goals, scripts=scripts)


FOLDS = {
    events.GoalSubmitted: _submitted,
    events.GoalProgressed: _progressed,
    events.ActionSelected: _selected,
    events.GoalSucceeded: _succeeded,
    events.GoalFailed: _failed,
    events.ReferenceGrounded: _grounded,
    events.GoalStopped: _stopped,
    events.LearningStarted: _learning_started,
    events.StepLearned: _step_learned,
    events.ActionLearned: _action_learned,
    events.LearningAbandoned: _learning_abandoned,
    events.StepRetracted: _step_retracted,
    events.ConditionalStepLearned: _conditional_step_learned,
    events.ActionForgotten: _action_forgotten,
    events.ActionsLoaded: _actions_loaded,
}


# --- views -------------------------------------------------------------------------------
def actions_view(goals: Goals) -> list[dict]:
    return [
        {"name": s.name, "args": list(s.args), "params": list(s.params), "steps": steps_seed_form(s.body),
         "effects": [str(e) for e in s.effects], "script": to_text(s)}
        for _, s in sorted(goals.scripts.items())
    ]


def goals_view(goals: Goals) -> list[dict]:
    return [
        {"id": r.goal_id, "goal": str(r.goal), "by": r.by, "status": r.status, "reason": r.reason,
         "action": r.action.text() if r.action is not None else ""}
        for r in sorted(goals.records.values(), key=lambda r: r.goal_id)
    ]


def learning_view(goals: Goals) -> list[dict]:
    return [
        {"name": ls.name, "depth": ls.depth, "inputs": list(ls.inputs), "args": list(ls.arg_names),
         "steps": steps_seed_form(ls.steps)}
        for ls in goals.learning
    ]


def state_view(goals: Goals) -> dict:
    return {"actions": actions_view(goals), "goals": goals_view(goals), "learning": learning_view(goals)}


# --- placing: the names of its actions, and every placement chosen (engine.goals.placing chooses) ---
PUT = "putObject"
MOVE = "moveObject"
PLACE = "placeObject"  # the world's primitive: placeObject <object> <a point's name (common.points) | object id>


class Placements(msgspec.Struct, frozen=True):
    chosen: tuple[events.PlacementChosen, ...] = ()


def _fold_chosen(value: Placements, seq: int, time_ns: int, event: events.PlacementChosen) -> Placements:
    return Placements(chosen=(value.chosen + (event,))[-PLACEMENTS_KEPT:])


PLACEMENTS_KEPT = 64  # the newest placements `state` shows; the journal keeps every one


def placements_view(value: Placements) -> dict:
    return {"placements": [{"goal": e.goal_id, "object": e.object, "relation": e.relation, "reference": e.reference,
                            "position": list(e.position), "satisfied": e.satisfied, "side": e.side, "scale": e.scale}
                           for e in value.chosen]}


PLACEMENTS = Subsystem(name="placing", initial=Placements, folds={events.PlacementChosen: _fold_chosen},
                       state_view=placements_view)
