"""Task transparency as an engine subsystem (seed 002): the teaching dialogue of its table 1.

Commands come from the language subsystem as `command_understood` events (the dialogue
commands in `COMMAND_NAMES`, declared as this subsystem's `commands`): startTaskLearning,
beginAction, endAction, endTaskLearning, repeatDemonstration, performTask, moveOn, forget,
alsoConsider, onlyConsider, undoClarification (takes back the last clarification of the
action being shown, as a `Retract` kept in the list: nothing is deleted). Beliefs are the
world projection's objects (the fold of the `percepts` inputs: id, type, colour, pose), read
when the command is decided, so the journal records exactly what the robot saw then.

The journal's events are the state. The decider on `command_understood` runs the pure
transitions of `engine.transparency.learning` (segmentation, relation models, plans,
placement) once, and returns what follows: one typed event per transition (`task_started`,
`task_move_begun`, `task_move_observed`, `task_demonstration_ended`,
`task_demonstration_repeated`, `task_execution_started`, `task_action_shown`,
`task_placement_chosen`, `task_goal_clarified`, `task_action_done`,
`task_execution_finished`, `task_command_refused`), what the robot says (`said`), what its
body does, as goals for the goal manager (`look(self,<object>)`,
`pointTo(self,<the point's name>)` (`common.points`), by "engine", announce "never", requester "tasks", purpose
"look" or "point"), and last, when the learner's state or where it pointed changed,
`task_learner_updated` with the new state. The projection folds only that event, so reading
a journal runs no learner. Clarifications are kept in order in the task and applied on top of
the demonstrations; none deletes anything. Sampling (the objectives stated, the
linearisation) is seeded with the sequence number of the command, never a clock.

What a person would otherwise miss is said and recorded: a demonstration that contradicts the
earlier ones (Algorithm 4.1 throws out what is no longer consistent: `dropped`, and the moves
left with no objective, `lost_moves`, on `task_demonstration_ended`), a clarification that
changes nothing (said so; its event has `before` equal to `after`), an object that is not on
the table (`task_command_refused`, saying what the robot sees instead).

Frame: positions are taken as they come from the world, which must be the task frame of
`tasks/*.toml` (metres, x to the teacher's right, y away from the teacher); the scenes
`adapters/sim/scenes/cleanup.toml` and `door.toml` are laid out in that frame.

Setting: `transparent` (default True). Non-transparent: no gaze, no belief sentences, no
clarifications (the teacher demonstrates again instead); pointing and speech stay. Setting:
`relations`, the relation alphabet (default "": relations_data/models.json).
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Callable, get_args

from common.points import name_of
from common.relation_forms import normalised
from engine import fold, language, world
from engine.goals import descriptions
from engine.settings import Settings
from engine.tasks.projection import NAME, Tasks
from engine.tasks.view import PROJECTION
from engine.transparency import beliefs as beliefs_
from engine.transparency import clarify, learning, placement, plans, relations
from engine.transparency.learning import TransparencyError
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.commands import TaskCommandName
from schemas.tasks import AlsoConsider, Forget, GoalEdit, LearningState, OnlyConsider, Relation, Retract
from schemas.terms import Predicate, pred

REPOINT_M = 0.01  # a clarification that moves the chosen place further than this points again
PURPOSES = {"look": "look", "pointTo": "point"}  # the purpose tag of each body goal


# --- reading the rest of the state -------------------------------------------------------
def _yaw(q) -> float:
    w, x, y, z = (float(v) for v in q)
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def beliefs_of(state) -> beliefs_.Beliefs:
    """The belief set B from the world projection's objects (sorted by id)."""
    w: world.World = state.world
    percepts = [
        beliefs_.Percept(id=o.id, type=o.type, colour=o.colour, position=tuple(float(v) for v in o.pose[:3]),
                         orientation=_yaw(o.pose[3:7]) if len(o.pose) >= 7 else 0.0)
        for _, o in sorted(w.objects.items())
    ]
    return beliefs_.merge(beliefs_.Beliefs(), percepts)


def ground(state, ref: str) -> str | None:
    """The object id a reference id (object_N) denotes: bound by language, else a unique fit."""
    objects = state.world.objects
    if ref in objects:
        return ref
    words = state.language
    known = language.groundings(words)
    goals = getattr(state, "goals", None)  # None in a registry without the goal manager (the task learner's tests)
    if goals is not None:
        known = {**goals.groundings, **known}
    if ref in known:
        return known[ref]
    description = language.descriptions(words).get(ref)
    if not description:
        return None
    found = descriptions.matches(objects, descriptions.from_words(description))
    return found[0] if len(found) == 1 else None


def phrase(task: str) -> str:
    return task.replace("_", " ")


# --- one command -------------------------------------------------------------------------
def _finite(v: float, digits: int | None = None) -> float:
    """A float an event can carry: JSON has no inf or nan (msgspec writes them as null)."""
    v = float(v)
    if not math.isfinite(v):
        return 0.0
    return round(v, digits) if digits is not None else v


def _point3(p) -> tuple[float, float, float]:
    x, y, z = (_finite(v) for v in p)
    return (x, y, z)


class _Turn:
    """A command being decided: the state before it, and the events that follow from it."""

    def __init__(self, tasks: Tasks, seq: int, event: events.CommandUnderstood, state, args: tuple,
                 settings: Settings) -> None:
        self.tasks = tasks
        self.seq = seq
        self.state = state
        self.speaker = event.speaker
        self.command = event.command
        self.args = args
        self.robot = settings.robot
        self.transparent = settings.transparent
        self.models = relations.alphabet(settings.relations)
        self.out: list = []
        self._beliefs: beliefs_.Beliefs | None = None

    @property
    def beliefs(self) -> beliefs_.Beliefs:
        if self._beliefs is None:
            self._beliefs = beliefs_of(self.state)
        return self._beliefs

    def names(self) -> dict[str, str]:
        return {b.id: b.label for b in self.beliefs.objects}

    def name(self, oid: str) -> str:
        b = self.beliefs.get(oid)
        return b.label if b is not None else clarify.object_name(oid)

    def say(self, text: str) -> None:
        self.out.append(say(self.seq, text, self.speaker))

    def emit(self, event_type: type, **fields) -> None:
        self.out.append(event_type(cause=self.seq, **fields))

    def act(self, name: str, *args: str) -> None:
        self.out.append(events.GoalSubmitted(cause=self.seq, goal=pred(name, self.robot, *args), by="engine", announce="never",
                                             requester=NAME, purpose=PURPOSES.get(name, name)))


def _start(turn: _Turn, ls: LearningState) -> LearningState:
    if not turn.args:
        raise learning.InvalidTransition("I need to know which task you will teach me")
    name = str(turn.args[0])
    new = learning.start_task(ls, name, turn.beliefs)
    turn.emit(events.TaskStarted, task=name, objects=tuple(turn.beliefs.ids))
    turn.say(f"Okay, I will learn how to {phrase(name)}.")
    return new


def _begin(turn: _Turn, ls: LearningState) -> LearningState:
    new = learning.begin_move(ls, turn.beliefs)
    turn.emit(events.TaskMoveBegun, task=ls.current, move=len(ls.moves) + 1)
    turn.say("Okay.")
    return new


def _end(turn: _Turn, ls: LearningState) -> LearningState:
    new, seen = learning.end_move(ls, turn.beliefs, turn.models)
    turn.emit(events.TaskMoveObserved, task=ls.current, object=seen.object, objectives=tuple(seen.objectives),
              displacement=_finite(seen.displacement, 6), moved=tuple(seen.moved))
    if not seen.object:
        turn.say("I did not see anything move.")
        return new
    if turn.transparent:
        turn.act("look", seen.object)
    turn.say("Yes, I saw that.")
    return new


def _end_task(turn: _Turn, ls: LearningState) -> LearningState:
    name = str(turn.args[0]) if turn.args else ls.current
    if name != ls.current:
        raise learning.InvalidTransition(f"I am learning how to {phrase(ls.current)}" if ls.current else "I am not learning a task")
    prior = learning.plan(ls) if learning.task(ls).demonstrations else plans.Plan()
    new = learning.end_demonstration(ls, turn.beliefs, turn.models)
    t, after = learning.task(new), learning.plan(new)
    dropped = tuple(sorted(set(prior.goal()) - set(after.goal())))
    lost = tuple(a.object for a in prior.actions if after.action(a.object) is None)
    turn.emit(events.TaskDemonstrationEnded, task=name, demonstrations=len(t.demonstrations),
              changed=tuple(t.demonstrations[-1].changed), goal=tuple(after.goal()),
              plan=after, dropped=tuple(dropped), lost_moves=lost)
    n = len(t.demonstrations)
    turn.say(f"Okay, I learned how to {phrase(name)} from {n} demonstration{'s' if n != 1 else ''}.")
    if turn.transparent:
        _say_contradicted(turn, dropped, lost)
    return new


def _say_contradicted(turn: _Turn, dropped: tuple[Relation, ...], lost: tuple[str, ...]) -> None:
    """What the demonstration contradicted (Algorithm 4.1 threw it out), said so the teacher knows."""
    for oid in lost:
        turn.say(f"Your demonstrations disagree about where {turn.name(oid)} goes, so I will not move it.")
    kept = [r for r in dropped if r.a not in lost and r.b not in lost]
    said = clarify.distinct(kept)[:clarify.SAID_AT_MOST]
    if said:
        body = clarify.explain_goal(said, turn.names()).replace("I believe the objective is for ", "")
        turn.say(f"That differs from what you showed me before, so I no longer need {body}")


def _again(turn: _Turn, ls: LearningState) -> LearningState:
    new = learning.show_again(ls, turn.beliefs)
    turn.emit(events.TaskDemonstrationRepeated, task=ls.current,
              demonstration=len(learning.task(new).demonstrations) + 1)
    turn.say("Okay, show me again.")
    return new


def _show_pickup(turn: _Turn, ls: LearningState) -> None:
    action = learning.current_action(ls)
    if action is None:
        return
    turn.emit(events.TaskActionShown, task=ls.execution.task, index=ls.execution.index, object=action.object,
              objectives=tuple(action.objectives))
    if turn.transparent:
        turn.act("look", action.object)
    turn.say(f"Pick up {turn.name(action.object)}.")


def _perform(turn: _Turn, ls: LearningState) -> LearningState:
    name = str(turn.args[0]) if turn.args else ls.current
    learning.task(ls, name)
    new = learning.start_execution(ls, turn.seq, name)
    order = new.execution.order if new.execution else ()
    turn.emit(events.TaskExecutionStarted, task=name, order=tuple(order),
              goal=tuple(learning.learned_goal(new, name)))
    if not order:
        turn.say(f"I did not learn anything to do to {phrase(name)}.")
        return new
    _show_pickup(turn, new)
    return new


def _point(turn: _Turn, ls: LearningState, again: bool = False) -> tuple[float, float, float] | None:
    action = learning.current_action(ls)
    if action is None or turn.beliefs.get(action.object) is None:
        return None
    chosen = placement.placement(action, turn.beliefs, turn.models)
    position = tuple(_finite(v, 4) for v in chosen.position)
    if chosen.unsatisfied and turn.transparent:  # the best compromise, said as such (NTT states no relations)
        missed = clarify.explain_goal(clarify.distinct(chosen.unsatisfied)[:clarify.SAID_AT_MOST],
                                      turn.names()).replace("I believe the objective is for ", "")
        turn.say(f"I cannot find a place where everything holds; this is the closest, but not for {missed}")
    if again and turn.tasks.pointed is not None and math.dist(position, turn.tasks.pointed) <= REPOINT_M:
        return turn.tasks.pointed
    turn.emit(events.TaskPlacementChosen, task=ls.execution.task, object=action.object, position=position,
              satisfied=tuple(chosen.satisfied), unsatisfied=tuple(chosen.unsatisfied))
    turn.say("Put it here instead." if again else "Put it here.")
    turn.act("pointTo", name_of(position))
    return position


def _explain(turn: _Turn, ls: LearningState) -> None:
    if turn.transparent:
        turn.say(learning.explain_current(ls, turn.seq, turn.names()))


def _move_on(turn: _Turn, ls: LearningState) -> tuple[LearningState, object]:
    if ls.mode != learning.EXECUTING or ls.execution is None:
        raise learning.InvalidTransition("I am not showing you a task")
    ex = ls.execution
    if ex.phase == "pickup":  # "Okay Simon, I did that."
        new = learning.apply_clarification(ls, clarify.DidThat())
        pointed = _point(turn, new)
        _explain(turn, new)
        return new, pointed
    new = learning.apply_clarification(ls, clarify.MoveOn())  # "Okay Simon, let's move on."
    turn.emit(events.TaskActionDone, task=ex.task, index=ex.index, object=ex.order[ex.index])
    if new.mode == learning.EXECUTING:
        _show_pickup(turn, new)
    else:
        turn.emit(events.TaskExecutionFinished, task=ex.task, goal=tuple(learning.learned_goal(new, ex.task)))
        turn.say(f"That is how you {phrase(ex.task)}.")
    return new, None


def _edit(turn: _Turn, ls: LearningState, name: str) -> GoalEdit:
    if not turn.args:
        raise learning.InvalidTransition("I need to know what to change")
    if name in ("forget", "onlyConsider"):
        oid = _grounded(turn, str(turn.args[0]))
        return Forget(oid) if name == "forget" else OnlyConsider(oid)
    term = turn.args[0]
    if not isinstance(term, Predicate) or term.arity != 2 or term.name not in turn.models.names:
        raise learning.InvalidTransition(f"I do not know the relation {term}")
    a, b = (_grounded(turn, str(x)) for x in term.args)
    if a == b:
        raise learning.InvalidTransition(f"{turn.name(a)} cannot be {clarify.relation_word(term.name)} itself")
    return AlsoConsider(Relation(term.name, a, b))


class UnknownObject(TransparencyError):
    """Raised when a clarification names an object the robot cannot tell on the table."""


def _grounded(turn: _Turn, ref: str) -> str:
    """The object a clarification names, or an UnknownObject saying what the robot sees instead."""
    oid = ground(turn.state, ref)
    if oid is not None:
        return oid
    words = language.descriptions(turn.state.language).get(ref, ())
    if not words:
        raise UnknownObject("I do not know which object you mean")
    value = descriptions.from_words(words)
    objects = turn.state.world.objects
    kind = descriptions.matches(objects, descriptions.PREFIX + value.rsplit("_", 1)[-1])
    if len(descriptions.matches(objects, value)) > 1:
        raise UnknownObject(f"I can see more than one {descriptions.phrase(value)[4:]}; which one do you mean")
    similar = sorted({(objects[o].colour, objects[o].type) for o in kind})  # each kind named once
    raise UnknownObject(generate.not_seen(words, similar).rstrip("."))


def _in_dialogue(turn: _Turn, ls: LearningState) -> None:
    if not turn.transparent:
        raise learning.InvalidTransition("I can only learn from your demonstrations; show me again")
    if ls.mode != learning.EXECUTING or ls.execution is None:
        raise learning.InvalidTransition("I am not showing you a task")


def _clarified(turn: _Turn, ls: LearningState, edit: GoalEdit, said: GoalEdit, retracted: bool = False):
    """Apply one goal edit to the action being shown: its event (`said`: the edit, or the one a
    retraction takes back), what the robot says, where it points."""
    before = learning.current_action(ls)
    new = learning.apply_clarification(ls, edit)
    after = learning.current_action(new)
    turn.emit(events.TaskGoalClarified, task=new.execution.task, object=before.object, edit=said, retracted=retracted,
              clarification=len(learning.task(new, new.execution.task).clarifications),
              before=tuple(before.objectives), after=tuple(after.objectives),
              goal=tuple(learning.learned_goal(new, new.execution.task)))
    if normalised(before.objectives) == normalised(after.objectives):
        turn.say(_unchanged(turn, edit))  # a restated sample would look like a change
    else:
        _explain(turn, new)
    pointed = turn.tasks.pointed
    if new.execution.phase == "place":
        pointed = _point(turn, new, again=True)
    return new, pointed


def _clarify_with(name: str) -> Callable:
    def handle(turn: _Turn, ls: LearningState):
        _in_dialogue(turn, ls)
        edit = _edit(turn, ls, name)
        return _clarified(turn, ls, edit, edit)

    return handle


def _retract(turn: _Turn, ls: LearningState):
    """Take back the last clarification of the action being shown ("no, not that one")."""
    _in_dialogue(turn, ls)
    number = learning.last_clarification(ls)
    if number is None:
        raise learning.InvalidTransition("you have not told me anything about this move to take back")
    _, taken = learning.task(ls, ls.execution.task).clarifications[number - 1]
    return _clarified(turn, ls, Retract(number), taken, retracted=True)


def _unchanged(turn: _Turn, edit: GoalEdit) -> str:
    """What the robot says when a clarification leaves the objectives as they were."""
    if isinstance(edit, Forget):
        return f"I was not considering {turn.name(edit.object)} for this move anyway."
    if isinstance(edit, OnlyConsider):
        return f"Every objective of this move already involves {turn.name(edit.object)}."
    if isinstance(edit, Retract):
        return "Taking that back changes nothing for this move."
    return f"I already consider {clarify.relation_phrase(edit.relation, turn.name).replace(' to be ', ' ', 1)}."


_PLAIN = {
    "startTaskLearning": _start,
    "beginAction": _begin,
    "endAction": _end,
    "endTaskLearning": _end_task,
    "repeatDemonstration": _again,
    "performTask": _perform,
}
_WITH_POINT = {
    "moveOn": _move_on,
    "forget": _clarify_with("forget"),
    "alsoConsider": _clarify_with("alsoConsider"),
    "onlyConsider": _clarify_with("onlyConsider"),
    "undoClarification": _retract,
}


COMMAND_NAMES = get_args(TaskCommandName)  # routed here by the registry, each to its handler above


# --- decider -----------------------------------------------------------------------------
def _command(settings: Settings, state, seq: int, time_ns: int, event: events.CommandUnderstood) -> list:
    """Decide a dialogue command: the transition's events, speech, body goals, and the learner after it."""
    name, args = event.command.name, event.command.args
    tasks: Tasks = state.tasks
    turn = _Turn(tasks, seq, event, state, args, settings)
    ls = tasks.learning
    pointed = tasks.pointed
    try:
        if name in _PLAIN:
            ls = _PLAIN[name](turn, ls)
            if name == "performTask":
                pointed = None
        else:
            ls, pointed = _WITH_POINT[name](turn, ls)
    except Exception as err:  # noqa: BLE001 - a refusal says why, the engine goes on
        reason = str(err).strip("'\"") or type(err).__name__
        if not isinstance(err, TransparencyError):
            reason = f"{type(err).__name__}: {reason}"
        turn.out = []
        turn.emit(events.TaskCommandRefused, command=event.command, reason=reason, mode=tasks.learning.mode)
        turn.say(f"Sorry, {reason}." if isinstance(err, UnknownObject) else f"Sorry, I cannot do that now: {reason}.")
        return turn.out
    if pointed is not None:
        pointed = _point3(pointed)
    if ls != tasks.learning or pointed != tasks.pointed:
        turn.out.append(events.TaskLearnerUpdated(cause=seq, learning=ls, pointed=pointed))
    return turn.out


def subsystem(settings: Settings) -> fold.Subsystem:
    """The task learner's projection with its decider, which acts as `settings.robot`, shows what it
    learned when `settings.transparent`, and learns with the relation alphabet `settings.relations`."""
    return dataclasses.replace(PROJECTION, deciders={events.CommandUnderstood: functools.partial(_command, settings)},
                               commands=COMMAND_NAMES)
