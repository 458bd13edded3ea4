"""What the robot says about its goals: "Ok." when done (or, for another agent's action,
once its preconditions hold and the robot waits for it), and the reason when a goal fails.

Another agent's announced action ("I will pass you the cup.") is acknowledged when the robot
starts waiting on it (its first effect or overall observation), not when it is submitted: a
precondition observed false ("the cup is out of your reach") is then the only reply.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import msgspec

from engine.fold import Subsystem
from engine.goals import learning, phrases, projection
from engine.wording import generate, lesson_words
from engine.wording.said import say
from schemas import events
from schemas.directions import split_degree
from schemas.terms import Predicate

if TYPE_CHECKING:
    from engine.state import State

NAME = "speech"
OK = "Ok."
KEPT = 32  # goals remembered in each list: acknowledgements come within a few events


class Acknowledgements(msgspec.Struct, frozen=True):
    awaiting: tuple[int, ...] = ()  # announced goals ("now") not acknowledged yet
    acknowledged_at: tuple[tuple[int, int], ...] = ()  # (goal id, seq of the request it was acknowledged on)


def initial() -> Acknowledgements:
    return Acknowledgements()


def _fold_submitted(value: Acknowledgements, seq: int, time_ns: int, event: events.GoalSubmitted) -> Acknowledgements:
    if event.announce != "now":
        return value
    return msgspec.structs.replace(value, awaiting=(value.awaiting + (seq,))[-KEPT:])


def _fold_observation(value: Acknowledgements, seq: int, time_ns: int, event: events.ObservationRequested) -> Acknowledgements:
    if event.mode == "now" or event.goal_id not in value.awaiting:
        return value
    return Acknowledgements(awaiting=tuple(g for g in value.awaiting if g != event.goal_id),
                            acknowledged_at=(value.acknowledged_at + ((event.goal_id, seq),))[-KEPT:])


def _record(state: State, goal_id: int) -> projection.GoalRecord | None:
    return state.goals.records.get(str(goal_id))


def _waiting_on_another(state: State, seq: int, time_ns: int, event: events.ObservationRequested) -> list:
    record = _record(state, event.goal_id)
    if record is None or (event.goal_id, seq) not in state.speech.acknowledged_at:
        return []
    return [say(seq, OK, record.by)]


# A held object's move left or right is the world's moveObject, in the robot's own frame.
_SIDEWAYS = {"left": "to the left", "right": "to the right"}
_DEGREE_WORDS = {0.5: " a bit", 2.0: " a lot"}


def _moving_held(state: State, seq: int, time_ns: int, event: events.ActionRequested) -> list:
    """'Move it to the left.' of a held object: the robot's left (a placement's is the person's,
    and says so), said when the move is asked of the world for the person's own move."""
    record = _record(state, event.goal_id)
    if event.name != projection.MOVE or len(event.args) != 2 or record is None or not (isinstance(record.goal, Predicate) and record.goal.name == projection.MOVE):
        return []
    direction, scale = split_degree(event.args[1])
    if direction not in _SIDEWAYS:
        return []
    what = generate.object_phrase(state.world.objects, event.args[0])
    return [say(seq, generate.moving_held(what + _DEGREE_WORDS.get(scale, ""), _SIDEWAYS[direction]), record.by)]


def _succeeded(state: State, seq: int, time_ns: int, event: events.GoalSucceeded) -> list:
    record = _record(state, event.goal_id)
    announced_unacknowledged = record is not None and record.announce == "now" and event.goal_id in state.speech.awaiting
    if record is None or (record.announce != "on_success" and not announced_unacknowledged):
        return []
    taught = learning.taught(record.purpose)
    if taught is not None and state.goals.learning and taught.kind == learning.SAID:
        return [say(seq, lesson_words.say_taught(str(taught.condition).replace("_", " "),
                                                 phrases.verb(state.goals.learning[-1].name)), record.by)]
    if taught is not None and state.goals.learning:
        return []  # a step taught under a goal or a condition: said back as it was learned (below)
    return [say(seq, OK, record.by)]


def _conditional_step_learned(state: State, seq: int, time_ns: int, event: events.ConditionalStepLearned) -> list:
    """'The goal is that ...', 'If ...': the step as learned, said back (a goal's words, not its test)."""
    waited = learning.waited_for(event.definition)
    if waited is not None:  # "Wait until the cup is on the plate."
        return [say(seq, lesson_words.wait_taught(waited, phrases.verb(event.name)), event.by)]
    condition = event.definition.condition
    if event.taught_as == learning.GOAL:
        condition = learning.negation(condition)
    step = learning.first_step(event.definition)
    said = lesson_words.step_taught(event.taught_as, event.done, condition, phrases.verb(event.name),
                                    generate.step_words(step.name, step.values()[1:]))
    return [say(seq, said, event.by)]


def _failed(state: State, seq: int, time_ns: int, event: events.GoalFailed) -> list:
    record = _record(state, event.goal_id)
    if record is not None and record.announce == "never" or not event.reason:
        return []
    if event.code == "cancelled" and projection.an_earlier_one_failed(state.goals, event.goal_id):
        return []  # dropped after the failure of a goal before it in the same utterance: that failure was said
    to = record.by if record else ""
    said = [say(seq, generate.ended(event.reason), to)]
    learning = state.goals.learning
    if learning and event.code not in ("unknown_action", "learning", "cancelled"):
        said.append(say(seq, phrases.step_not_added(learning[-1].name), to))
    return said


FOLDS = {
    events.GoalSubmitted: _fold_submitted,
    events.ObservationRequested: _fold_observation,
}
DECIDERS = {
    events.ObservationRequested: _waiting_on_another,
    events.ActionRequested: _moving_held,
    events.GoalSucceeded: _succeeded,
    events.GoalFailed: _failed,
    events.ConditionalStepLearned: _conditional_step_learned,
}
SUBSYSTEM = Subsystem(name=NAME, initial=initial, folds=FOLDS, deciders=DECIDERS)
