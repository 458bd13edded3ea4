"""The goal manager as a subsystem: the action database, the goals, the learning stack.

It follows the outbox pattern (see `engine.fold.outbox_decider`): its folds run the
interpreter and the learning tables on the records that cause change (goal submissions,
action results, observations, ticks, adapters leaving) and keep the events that follow.
"""

from __future__ import annotations

from typing import Callable

import msgspec

from engine import intake, language, world
from engine.fold import outbox_decider
from engine.goals import interpreter, learning, phrases
from engine.goals.interpreter import Active, Context
from engine.goals.learning import LearningState
from engine.goals.scripts import Script, parse_script, steps_seed_form, to_text
from schemas import events, inputs
from schemas.terms import Predicate, try_parse_term

NAME = "goals"
START_LEARNING = "startActionLearning"
END_LEARNING = "endActionLearning"


class GoalRecord(msgspec.Struct, frozen=True):
    goal_id: int
    goal: str
    by: str
    status: str = "active"  # active | succeeded | failed
    reason: str = ""
    announce: str = "on_success"
    action: str = ""  # the action selected for it, once selected


class Goals(msgspec.Struct, frozen=True):
    scripts: dict[str, Script] = {}
    records: dict[str, GoalRecord] = {}  # by str(goal_id): JSON keys are strings
    active: Active | None = None
    queued: tuple[int, ...] = ()
    learning: tuple[LearningState, ...] = ()
    next_request: int = 1
    groundings: dict[str, str] = {}  # references this subsystem grounded (reported as events)
    outbox: tuple[events.Event, ...] = ()
    outbox_seq: int = 0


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


# --- the context the interpreter reads -----------------------------------------------------
def _context(state, goals: Goals, time_ns: int, new_groundings: dict[str, str]) -> Context:
    w: world.World = state[world.NAME]
    settings = state.get("settings")
    robot = getattr(settings, "robot", "self")
    words = state[language.NAME]
    known = language.groundings(words)
    known.update(goals.groundings)
    descriptions = language.descriptions(words)

    def ground(value: str) -> str | None:
        if value in known:
            return known[value]
        if value in new_groundings:
            return new_groundings[value]
        description = descriptions.get(value)
        if description is None:
            return value  # an agent, an object id, or a constant such as 'up'
        candidates = [oid for oid in sorted(w.objects) if _fits(w.objects[oid], description)]
        if len(candidates) != 1:
            return None
        new_groundings[value] = candidates[0]
        return candidates[0]

    def describe(value: str) -> str:
        if value == robot:
            return "me"
        if value in w.agents and value != robot:
            return f"the {value}" if value == "human" else value
        entity = known.get(value) or new_groundings.get(value) or value
        if entity in w.objects:
            return f"the {w.objects[entity].type.replace('_', ' ')}"
        if value in descriptions:
            return "the " + " ".join(descriptions[value])
        return value

    return Context(
        robot=robot,
        now_ns=time_ns,
        scripts=goals.scripts,
        primitive=lambda name: world.primitive(w, name),
        observer=lambda name, arity: world.observer(w, name, arity),
        facts=w.facts,
        ground=ground,
        describe=describe,
        action_timeout_ns=getattr(settings, "action_timeout_ns", 60_000_000_000),
        observation_timeout_ns=getattr(settings, "observation_timeout_ns", 30_000_000_000),
        teaching=bool(goals.learning),
    )


def _fits(obj: inputs.ObjectPercept, description: tuple[str, ...]) -> bool:
    words = {obj.type, obj.colour, obj.id}
    return all(d in words or d == obj.type.split("_")[-1] for d in description)


# --- transitions -------------------------------------------------------------------------
class _Change:
    """The next Goals value being built, with the events that go with it."""

    def __init__(self, goals: Goals, seq: int) -> None:
        self.goals = goals
        self.seq = seq
        self.out: list = []
        self.new_groundings: dict[str, str] = {}

    def set(self, **fields) -> None:
        self.goals = msgspec.structs.replace(self.goals, **fields)

    def record(self, goal_id: int, **fields) -> None:
        records = dict(self.goals.records)
        records[str(goal_id)] = msgspec.structs.replace(records[str(goal_id)], **fields)
        self.set(records=records)

    def done(self) -> Goals:
        out = list(self.out)
        groundings = self.goals.groundings
        if self.new_groundings:
            groundings = dict(groundings)
            for ref in sorted(self.new_groundings):
                groundings[ref] = self.new_groundings[ref]
                out.insert(0, events.ReferenceGrounded(cause=self.seq, ref=ref, entity=self.new_groundings[ref]))
        return msgspec.structs.replace(self.goals, outbox=tuple(out), outbox_seq=self.seq, groundings=groundings)


def _apply_step(change: _Change, step: interpreter.Step_, state, time_ns: int) -> None:
    """Take an interpreter transition; when the goal ends, record it and start the next."""
    change.out.extend(step.events)
    change.set(active=step.active, next_request=step.next_request)
    for ev in step.events:
        if isinstance(ev, events.ActionSelected):
            change.record(ev.goal_id, action=ev.action)
    for ev in step.events:
        if isinstance(ev, events.GoalSucceeded):
            change.record(ev.goal_id, status="succeeded")
            _learn_from(change, state, ev.goal_id)
        elif isinstance(ev, events.GoalFailed):
            change.record(ev.goal_id, status="failed", reason=ev.reason)
    if change.goals.active is None and change.goals.queued:
        next_id, rest = change.goals.queued[0], change.goals.queued[1:]
        change.set(queued=rest)
        _start(change, state, time_ns, next_id)


def _start(change: _Change, state, time_ns: int, goal_id: int) -> None:
    record = change.goals.records[str(goal_id)]
    term = try_parse_term(record.goal)
    if isinstance(term, Predicate) and term.name in (START_LEARNING, END_LEARNING):
        _learning_goal(change, state, goal_id, term)
        return
    ctx = _context(state, change.goals, time_ns, change.new_groundings)
    step = interpreter.start(change.seq, ctx, goal_id, record.goal, record.by, change.goals.next_request)
    _apply_step(change, step, state, time_ns)


def _agents(state) -> frozenset[str]:
    w: world.World = state[world.NAME]
    settings = state.get("settings")
    return frozenset(w.agents) | {getattr(settings, "robot", "self")}


def _params_of(change: _Change, state, name: str) -> tuple[str, ...]:
    script = change.goals.scripts.get(name)
    if script is not None:
        return script.params
    found = world.primitive(state[world.NAME], name)
    return tuple(found[1].args) if found is not None else ()


def _learn_from(change: _Change, state, goal_id: int) -> None:
    """Table 1, line 16: an action done while learning becomes a step (Tables 2-3)."""
    record = change.goals.records[str(goal_id)]
    if not change.goals.learning or record.by == "engine":
        return
    actor, _, call = record.action.partition(".")
    action = try_parse_term(call)
    if not isinstance(action, Predicate):
        return
    _add_step(change, state, actor, action.name, tuple(str(a) for a in action.args))


def _add_step(change: _Change, state, actor: str, name: str, args: tuple[str, ...]) -> None:
    top = change.goals.learning[-1]
    params = _params_of(change, state, name)
    new_top, step = learning.generalise(top, actor, name, args, params, _agents(state))
    change.set(learning=change.goals.learning[:-1] + (new_top,))
    change.out.append(events.StepLearned(cause=change.seq, name=top.name, step=step.text(),
                                         args=new_top.arg_names, bindings=dict(new_top.names)))


def _learning_goal(change: _Change, state, goal_id: int, term: Predicate) -> None:
    target = term.args[0] if term.args else None
    if not isinstance(target, Predicate) or not target.args:
        _end_goal(change, goal_id, failed="I need to know which action you will teach me.")
        return
    values = tuple(str(a) for a in target.args)
    if term.name == START_LEARNING:
        depth = len(change.goals.learning)
        change.set(learning=change.goals.learning + (learning.open_state(target.name, values, depth),))
        change.out.append(events.LearningStarted(cause=change.seq, name=target.name, args=values, depth=depth))
        _end_goal(change, goal_id)
        return
    stack = change.goals.learning
    if not stack or stack[-1].name != target.name:
        doing = f" I am learning how to {phrases.verb(stack[-1].name)}." if stack else ""
        _end_goal(change, goal_id, failed=f"I was not learning how to {phrases.verb(target.name)}.{doing}")
        return
    learned = stack[-1]
    script = learning.to_script(learned)
    scripts = dict(change.goals.scripts)
    scripts[script.name] = script
    change.set(scripts=scripts, learning=stack[:-1])
    change.out.append(events.ActionLearned(cause=change.seq, name=script.name, script=to_text(script)))
    if change.goals.learning:
        _add_step(change, state, learned.inputs[0], learned.name, learned.inputs[1:])
    _end_goal(change, goal_id)


def _end_goal(change: _Change, goal_id: int, failed: str = "") -> None:
    if failed:
        change.out.append(events.GoalFailed(cause=change.seq, goal_id=goal_id, reason=failed, code="learning"))
        change.record(goal_id, status="failed", reason=failed)
    else:
        change.out.append(events.GoalSucceeded(cause=change.seq, goal_id=goal_id))
        change.record(goal_id, status="succeeded")


# --- folds -------------------------------------------------------------------------------
def _goal_submitted(goals: Goals, seq: int, time_ns: int, event: events.GoalSubmitted, state) -> Goals:
    change = _Change(goals, seq)
    records = dict(goals.records)
    records[str(seq)] = GoalRecord(goal_id=seq, goal=event.goal, by=event.by, announce=event.announce)
    change.set(records=records)
    if goals.active is not None or goals.queued:
        change.set(queued=goals.queued + (seq,))
    else:
        _start(change, state, time_ns, seq)
    return change.done()


def _with_active(handler: Callable) -> Callable:
    """A fold that only matters while a goal runs; it gets the goal and a context."""

    def fold(goals: Goals, seq: int, time_ns: int, record, state) -> Goals:
        if goals.active is None:
            return goals
        change = _Change(goals, seq)
        ctx = _context(state, goals, _now(state, time_ns), change.new_groundings)
        step = handler(seq, ctx, goals.active, record, goals.next_request)
        if step is None:
            return goals
        _apply_step(change, step, state, time_ns)
        return change.done()

    return fold


def _now(state, time_ns: int) -> int:
    return max(time_ns, state[intake.NAME].clock_ns)


_action_result = _with_active(lambda seq, ctx, active, rec, nxt: interpreter.on_action_result(
    seq, ctx, active, rec.body.request_id, rec.body.ok, rec.body.reason, nxt))
_observation = _with_active(lambda seq, ctx, active, rec, nxt: interpreter.on_observation(
    seq, ctx, active, rec.body.request_id, rec.body.holds, nxt))
_tick = _with_active(lambda seq, ctx, active, rec, nxt: interpreter.on_tick(seq, ctx, active, nxt))
_left = _with_active(lambda seq, ctx, active, rec, nxt: interpreter.on_adapter_left(seq, ctx, active, rec.body.adapter, nxt))


def _knowledge(goals: Goals, seq: int, time_ns: int, record: inputs.Input, state) -> Goals:
    scripts = dict(goals.scripts)
    for text in record.body.scripts:
        try:
            script = parse_script(text)
        except ValueError:
            continue  # the knowledge decider reports it; a bad script is not learned
        scripts[script.name] = script
    return msgspec.structs.replace(goals, scripts=scripts)


def _knowledge_checked(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    out = []
    for text in record.body.scripts:
        try:
            parse_script(text)
        except ValueError as err:
            out.append(events.InputRejected(cause=seq, source=record.source, key="knowledge",
                                            reason=f"a script from {record.body.origin} was not learned: {err}"))
    return out


FOLDS = {
    events.GoalSubmitted: _goal_submitted,
    inputs.ActionResult: _action_result,
    inputs.ObservationResult: _observation,
    inputs.Tick: _tick,
    inputs.AdapterLeft: _left,
    inputs.Knowledge: _knowledge,
}
_decide = outbox_decider(NAME)
DECIDERS = {t: _decide for t in (events.GoalSubmitted, inputs.ActionResult, inputs.ObservationResult,
                                 inputs.Tick, inputs.AdapterLeft)}
DECIDERS[inputs.Knowledge] = _knowledge_checked


# --- views -------------------------------------------------------------------------------
def actions_view(goals: Goals) -> list[dict]:
    return [
        {"name": s.name, "args": list(s.args), "params": list(s.params), "steps": steps_seed_form(s.body),
         "effects": list(s.effects), "script": to_text(s)}
        for _, s in sorted(goals.scripts.items())
    ]


def goals_view(goals: Goals) -> list[dict]:
    return [
        {"id": r.goal_id, "goal": r.goal, "by": r.by, "status": r.status, "reason": r.reason, "action": r.action}
        for r in sorted(goals.records.values(), key=lambda r: r.goal_id)
    ]


def learning_view(goals: Goals) -> list[dict]:
    return [
        {"name": ls.name, "depth": ls.depth, "inputs": list(ls.inputs), "args": list(ls.arg_names),
         "steps": [s.seed_form() for s in ls.steps]}
        for ls in goals.learning
    ]
