"""The goal manager's deciders: the action database, the goals, the learning stack.

Its deciders run the interpreter and the learning tables on the records that cause change
(goal submissions, action results, observations, ticks, adapters leaving, knowledge, dialogue
commands) and return the events that follow. A decision works on the goals projection
(`engine.goals.projection`) only by emitting events, which the projection's folds fold
(`fold.Emitter`): each transition is written once, there. The execution (the running goal's
frames, the queue, the next request id) is worked out here and journaled whole, once per
decision, as `goal_progressed`.
"""

from __future__ import annotations

import functools
from typing import Callable, get_args

import msgspec

from engine import fold, world
from engine.fold import Subsystem
from engine.goals import conditions, descriptions, interpreter, learning, phrases, placing, projection
from engine.goals.interpreter import Active, Context
from engine.goals.projection import NAME, GoalRecord, Goals  # noqa: F401 - read by the goals' other users as manager.*
from engine.goals.scripts import Step
from engine.settings import Settings
from engine.wording import generate
from engine.wording.said import say
from schemas import events, inputs
from schemas.commands import GoalCommandName
from schemas.execution import Purpose, TaughtStep
from schemas.references import Pending
from schemas.terms import Predicate, Variable, atom

START_LEARNING = "startActionLearning"
END_LEARNING = "endActionLearning"
DROPPED = "not done: a command before it in the same utterance failed"  # the reason a dropped goal ends with


# --- the context the interpreter reads -----------------------------------------------------
def _context(settings: Settings, state, goals: Goals, time_ns: int, new_groundings: dict[str, str]) -> Context:
    w: world.World = state.world
    robot = settings.robot
    refs = state.language.refs  # the discourse memory: what each reference id is bound to and was said as
    known = refs.groundings()
    known.update(goals.groundings)
    described = refs.descriptions()

    def ground(value: str) -> str | None:
        if value in known:
            return known[value]
        if value in new_groundings:
            return new_groundings[value]
        description = described.get(value)
        if description is None:
            if value not in w.objects and descriptions.is_description(value):
                return _resolved(w, value)
            return value  # an agent, an object id, or a constant such as 'up'
        candidates = [oid for oid in sorted(w.objects) if descriptions.fits_words(w.objects[oid], description)]
        if len(candidates) != 1:
            return None
        new_groundings[value] = candidates[0]
        return candidates[0]

    def describe(value: str) -> str:
        if value == robot:
            return "me"
        if placing.spoken(value) is not None:
            return placing.spoken(value)
        if value in w.agents and value != robot:
            return f"the {value}" if value == "human" else value
        entity = known.get(value) or new_groundings.get(value) or value
        if entity in w.objects:
            return generate.object_phrase(w.objects, entity)
        if value in described:
            return generate.noun_phrase(described[value])
        if descriptions.is_description(value):
            return descriptions.phrase(value)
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
        action_timeout_ns=settings.action_timeout_ns,
        observation_timeout_ns=settings.observation_timeout_ns,
        teaching=bool(goals.learning),
        which=lambda value: _candidates(w, known, described, value),
        bodies=lambda: placing.bodies(w.objects, w.agents, robot),
        judge=lambda condition, side: conditions.holds(
            condition, w.objects, lambda: placing.bodies(w.objects, w.agents, robot), side, conditions.held_in(w.facts)),
    )


def _resolved(w: world.World, description: str) -> str | None:
    """A learned step's description constant, in this scene: the one object it fits."""
    candidates = descriptions.matches(w.objects, description)
    return candidates[0] if len(candidates) == 1 else None


def _candidates(w: world.World, known: dict[str, str], described: dict[str, tuple[str, ...]], value: str) -> tuple[str, ...]:
    """The objects an ungrounded value fits when it fits more than one: a description constant
    ('the_block' with two blocks in view) or a reference id whose words fit several."""
    if value in known or value in w.objects:
        return ()
    if value in described:
        found = tuple(oid for oid in sorted(w.objects) if descriptions.fits_words(w.objects[oid], described[value]))
    elif descriptions.is_description(value):
        found = tuple(descriptions.matches(w.objects, value))
    else:
        return ()
    return found if len(found) > 1 else ()


def _kind_words(state, value: str) -> tuple[str, ...]:
    """The words of the value asked about: ('red', 'block') for 'the_red_block' or a reference id."""
    described = state.language.refs.descriptions()
    if value in described:
        return tuple(described[value])
    return tuple(value[len(descriptions.PREFIX):].split("_")) if descriptions.is_description(value) else ()


def _which_question(w: world.World, words: tuple[str, ...], candidates: tuple[str, ...]) -> str:
    """The top-level ambiguity question ('Which block do you mean, the blue one or the red one?'):
    by colour, then type, then side (the robot's)."""
    objects = [w.objects[oid] for oid in candidates]
    colours = {o.colour for o in objects}
    noun = " ".join(word for word in words if word not in colours).replace("_", " ")
    return generate.ambiguity_question(noun or "one", [(o.colour, tuple(o.pose[:3]), o.type) for o in objects])


def _written_constant(state, goals: Goals) -> Callable[[str], str]:
    """How a learned step keeps a constant: a reference id or a world object id as the
    object's description (it means the same in another session), anything else as it is."""
    w: world.World = state.world
    refs = state.language.refs
    known = {**refs.groundings(), **goals.groundings}
    described = refs.descriptions()

    def written(value: str) -> str:
        entity = known.get(value, value)
        if entity in w.objects:
            return descriptions.of_object(w.objects[entity])
        if described.get(value):
            return descriptions.from_words(described[value])
        return value

    return written


# --- transitions (the deciders' work) -------------------------------------------------------
class _Decision:
    """One decision of the goal manager being worked out.

    `goals` is the projection as the events emitted so far leave it (`emit` folds each with the
    projection's fold). `active`, `queued` and `next_request` are the execution being worked
    out: journaled whole at the end, as `goal_progressed`, when they changed. References the
    interpreter grounds on the way (`new_groundings`) are journaled before everything else."""

    def __init__(self, settings: Settings, state, seq: int, time_ns: int) -> None:
        goals: Goals = state.goals
        self.settings = settings
        self.seq = seq
        self._emitter = fold.Emitter.deciding(state, NAME, projection.FOLDS, time_ns)
        self._before = (goals.active, goals.queued, goals.next_request)
        self.active, self.queued, self.next_request = self._before
        self.new_groundings: dict[str, str] = {}

    @property
    def goals(self) -> Goals:
        return self._emitter.value

    def emit(self, event: events.Base) -> None:
        self._emitter.emit(event)

    def events(self) -> list:
        """What was decided: groundings first, then the transitions, then the execution."""
        if (self.active, self.queued, self.next_request) != self._before:
            before = self._before[0]
            goal_id = self.active.goal_id if self.active is not None else (before.goal_id if before else 0)
            self.emit(events.GoalProgressed(cause=self.seq, goal_id=goal_id, active=self.active, queued=self.queued,
                                            next_request=self.next_request))
        grounded = [events.ReferenceGrounded(cause=self.seq, ref=ref, entity=self.new_groundings[ref])
                    for ref in sorted(self.new_groundings, reverse=True)]
        if grounded and any(isinstance(e, events.GoalSubmitted) for e in self._emitter.out):
            # journaled first, the groundings would shift the seq (the goal id) the emitter folded it with
            raise RuntimeError("a goal decision that grounds references submitted a goal")
        return grounded + self._emitter.out


def _apply_step(decision: _Decision, step: interpreter.Step_, state, time_ns: int) -> None:
    """Take an interpreter transition; when the goal ends, learn from it or drop the goals of
    its utterance, and start the next."""
    for ev in step.events:
        decision.emit(ev)
    decision.active, decision.next_request = step.active, step.next_request
    if interpreter.asked_about(step.active):
        _ask_which(decision, state, step.active)
    for ev in step.events:
        if isinstance(ev, events.GoalSucceeded):
            _learn_from(decision, state, ev.goal_id)
        elif isinstance(ev, events.GoalFailed) and ev.code != "cancelled":
            for later in [g for g in decision.queued if projection.same_utterance(decision.goals, g, ev.goal_id)]:
                _drop(decision, later)
    if decision.active is None and decision.queued:
        next_id, decision.queued = decision.queued[0], decision.queued[1:]
        _start(decision, state, time_ns, next_id)


def _drop(decision: _Decision, goal_id: int) -> None:
    """A goal not carried out because one before it in the same utterance failed: it ends
    cancelled, with the reason, and nothing more is said than the failure (`engine.speech`)."""
    decision.emit(events.GoalFailed(cause=decision.seq, goal_id=goal_id, reason=DROPPED, code="cancelled"))
    decision.queued = tuple(g for g in decision.queued if g != goal_id)


def _ask_which(decision: _Decision, state, active: Active) -> None:
    """Ask which object a step means, recorded as the top-level question is: a pending question
    in the discourse memory (`references_resolved`), so the answer is understood the same way
    and comes back as `answerStep(<reference id>)`."""
    w: world.World = state.world
    value = interpreter.asked_about(active)
    words = _kind_words(state, value)
    refs = state.language.refs
    words_known = {**refs.groundings(), **decision.goals.groundings, **decision.new_groundings}
    candidates = _candidates(w, words_known, refs.descriptions(), value)
    question = _which_question(w, words, candidates)
    asked = Predicate("INSTRUCT", (atom(active.by), atom(decision.settings.robot), Predicate(ANSWER_STEP, (Variable("X9"),))))
    pending = Pending(semantics=asked, speaker=active.by, variable="X9", properties=words, candidates=candidates)
    said = descriptions.phrase(value) if descriptions.is_description(value) else " ".join(words)
    decision.emit(events.ReferencesResolved(
        cause=decision.seq, status="ambiguous", question=question,
        reason=f"{len(candidates)} things match '{said}' in a step of {phrases.verb(active.stack[0].name)}",
        memory=msgspec.structs.replace(refs, percepts=(), pending=pending)))
    decision.emit(say(decision.seq, question, active.by))


def _start(decision: _Decision, state, time_ns: int, goal_id: int, purpose: Purpose = "") -> None:
    record = decision.goals.records[str(goal_id)]
    term = record.goal
    if isinstance(term, Predicate) and term.name in (START_LEARNING, END_LEARNING):
        _learning_goal(decision, state, goal_id, term)
        return
    taught = learning.taught(record.purpose)
    if taught is not None and not taught.done:
        _taught_not_done(decision, state, goal_id, record, taught)
        return
    ctx = _context(decision.settings, state, decision.goals, time_ns, decision.new_groundings)
    stopped = decision.goals.stopped
    if purpose == CONTINUE and stopped is not None and stopped.goal == record.goal and stopped.stack:
        step = interpreter.resume(decision.seq, ctx, goal_id, stopped, decision.next_request)
    else:
        step = interpreter.start(decision.seq, ctx, goal_id, record.goal, record.by, decision.next_request)
    _apply_step(decision, step, state, time_ns)


def _taught_not_done(decision: _Decision, state, goal_id: int, record: GoalRecord, purpose: TaughtStep) -> None:
    """'If the cup is on the plate, then pick it up.' taught when the cup is not on the plate: the
    step is learned under its condition without being done (the condition does not hold now);
    quoted words to say are learned without being spoken."""
    term = record.goal
    if not decision.goals.learning or not isinstance(term, Predicate) or not term.args:
        _end_goal(decision, goal_id, failed="I am not learning an action now, so there is nothing to add that step to.")
        return
    if not _known(decision, state, term.name) and term.name not in (*interpreter.OPERATORS, placing.PUT, placing.MOVE):
        _end_goal(decision, goal_id, failed=phrases.unknown_step(term.name))
        return
    actor, args = str(term.args[0]), tuple(str(a) for a in term.args[1:])
    if purpose.kind == learning.SAID:  # 'Say "Dinner is ready."': learned, said back, not spoken now
        _add_step(decision, state, actor, term.name, args)
    else:
        _add_conditional_step(decision, state, purpose, actor, term.name, args, record.by)
    _end_goal(decision, goal_id)


def _agents(state, robot: str) -> frozenset[str]:
    w: world.World = state.world
    return frozenset(w.agents) | {robot}


def _params_of(decision: _Decision, state, name: str) -> tuple[str, ...]:
    script = decision.goals.scripts.get(name)
    if script is not None:
        return script.params
    if name == placing.PUT:
        return placing.PARAMS
    found = world.primitive(state.world, name)
    return tuple(found[1].args) if found is not None else ()


def _learn_from(decision: _Decision, state, goal_id: int) -> None:
    """Table 1, line 16: an action done while learning becomes a step (Tables 2-3)."""
    record = decision.goals.records[str(goal_id)]
    if not decision.goals.learning or record.by == "engine":
        return
    action = record.action
    if action is None:
        return
    purpose = learning.taught(record.purpose)
    actor, *args = action.values()
    if purpose is not None:
        _add_conditional_step(decision, state, purpose, actor, action.name, tuple(args), record.by)
    else:
        _add_step(decision, state, actor, action.name, tuple(args))


def _add_step(decision: _Decision, state, actor: str, name: str, args: tuple[str, ...]) -> None:
    top = decision.goals.learning[-1]
    params = _params_of(decision, state, name)
    new_top, step, rules = learning.generalise(top, actor, name, args, params, _agents(state, decision.settings.robot),
                                               constant=_written_constant(state, decision.goals))
    decision.emit(events.StepLearned(
        cause=decision.seq, name=top.name, definition=step, args=new_top.arg_names, bindings=dict(new_top.names),
        names=new_top.names,
        arguments=tuple(events.NamedArgument(value=v, written=w, rule=r, fresh=f) for v, w, r, f in rules)))


def _add_conditional_step(decision: _Decision, state, purpose: TaughtStep, actor: str, name: str,
                          args: tuple[str, ...], by: str) -> None:
    """A step taught under a condition (a goal to reach, an 'if'): generalised as a step is, then
    put under its condition, written with the same names (engine/goals/learning.py)."""
    top = decision.goals.learning[-1]
    agents, constant = _agents(state, decision.settings.robot), _written_constant(state, decision.goals)
    stepped, step, _ = learning.generalise(top, actor, name, args, _params_of(decision, state, name), agents,
                                           constant=constant)
    condition = purpose.condition
    if purpose.kind == learning.GOAL:
        condition = learning.negation(condition)
    if purpose.kind == learning.WAIT:  # "wait until C": if not C, repeat waiting until C
        new_top, node = learning.waiting_until(stepped, step, condition, agents, constant=constant)
    else:
        new_top, node = learning.under_condition(stepped, step, condition, agents, constant=constant)
    decision.emit(events.ConditionalStepLearned(
        cause=decision.seq, name=top.name, taught_as=learning.GOAL if purpose.kind == learning.GOAL else learning.IF,
        definition=node, names=new_top.names, done=purpose.done, by=by))


def _learning_goal(decision: _Decision, state, goal_id: int, term: Predicate) -> None:
    target = term.args[0] if term.args else None
    if not isinstance(target, Predicate) or not target.args:
        _end_goal(decision, goal_id, failed="I need to know which action you will teach me.")
        return
    values = tuple(str(a) for a in target.args)
    if term.name == START_LEARNING:
        if target.name not in decision.goals.scripts and world.primitive(state.world, target.name) is not None:
            # a script in a primitive's place would call itself: 'lower it' is moving it down
            _end_goal(decision, goal_id, failed=phrases.own_action(target.name))
            return
        if _known(decision, state, target.name):
            record = decision.goals.records[str(goal_id)]
            decision.emit(say(decision.seq, phrases.will_replace(target.name), record.by))
        depth = len(decision.goals.learning)
        decision.emit(events.LearningStarted(cause=decision.seq, name=target.name, args=values, depth=depth))
        _end_goal(decision, goal_id)
        return
    stack = decision.goals.learning
    if not stack or stack[-1].name != target.name:
        doing = f" I am learning how to {phrases.verb(stack[-1].name)}." if stack else ""
        _end_goal(decision, goal_id, failed=f"I was not learning how to {phrases.verb(target.name)}.{doing}")
        return
    learned = stack[-1]
    if not learned.steps:
        _end_goal(decision, goal_id, failed=phrases.no_steps(target.name))
        return
    script = learning.to_script(learned)
    endless = learning.endless_call(script, decision.goals.scripts)
    if endless:  # the lesson stays open: the step that calls it can be taken back
        _end_goal(decision, goal_id, failed=phrases.calls_itself(endless))
        return
    replaced = script.name in decision.goals.scripts
    decision.emit(events.ActionLearned(cause=decision.seq, name=script.name, definition=script, replaced=replaced))
    if decision.goals.learning:
        _add_step(decision, state, learned.inputs[0], learned.name, learned.inputs[1:])
    _end_goal(decision, goal_id)


def _known(decision: _Decision, state, name: str) -> bool:
    return name in decision.goals.scripts or world.primitive(state.world, name) is not None


def _end_goal(decision: _Decision, goal_id: int, failed: str = "") -> None:
    if failed:
        decision.emit(events.GoalFailed(cause=decision.seq, goal_id=goal_id, reason=failed, code="learning"))
    else:
        decision.emit(events.GoalSucceeded(cause=decision.seq, goal_id=goal_id))


# --- deciders -------------------------------------------------------------------------------
def _decide_submitted(settings: Settings, state, seq: int, time_ns: int, event: events.GoalSubmitted) -> list:
    """Start the goal (its record is already folded), or queue it behind the running one."""
    goals: Goals = state.goals
    decision = _Decision(settings, state, seq, time_ns)
    if projection.an_earlier_one_failed(goals, seq):
        _drop(decision, seq)
    elif interpreter.asked_about(goals.active) and not goals.queued and event.by == goals.active.by:
        # asked something else instead of answering which object: the question is dropped with its goal
        ctx = _context(decision.settings, state, goals, time_ns, decision.new_groundings)
        _apply_step(decision, interpreter.dropped(seq, ctx, goals.active, goals.next_request), state, time_ns)
        _start(decision, state, time_ns, seq)
    elif goals.active is not None or goals.queued:
        decision.queued = goals.queued + (seq,)
    else:
        _start(decision, state, time_ns, seq, event.purpose)
    return decision.events()


def _while_active(handler: Callable) -> Callable:
    """A decider that only matters while a goal runs; it gets the goal and a context."""

    def decide(settings: Settings, state, seq: int, time_ns: int, record) -> list:
        goals: Goals = state.goals
        if goals.active is None:
            return []
        decision = _Decision(settings, state, seq, time_ns)
        ctx = _context(decision.settings, state, goals, _now(state, time_ns), decision.new_groundings)
        step = handler(seq, ctx, goals.active, record, goals.next_request)
        if step is None:
            return []
        _apply_step(decision, step, state, time_ns)
        return decision.events()

    return decide


def _now(state, time_ns: int) -> int:
    return max(time_ns, state.intake.clock_ns)


_decide_action_result = _while_active(lambda seq, ctx, active, rec, nxt: interpreter.on_action_result(
    seq, ctx, active, rec.body.request_id, rec.body.ok, rec.body.reason, nxt))
_decide_observation = _while_active(lambda seq, ctx, active, rec, nxt: interpreter.on_observation(
    seq, ctx, active, rec.body.request_id, rec.body.holds, nxt))
_decide_tick = _while_active(lambda seq, ctx, active, rec, nxt: interpreter.on_tick(seq, ctx, active, nxt))
_decide_left = _while_active(lambda seq, ctx, active, rec, nxt: interpreter.on_adapter_left(
    seq, ctx, active, rec.body.adapter, nxt))


def _decide_knowledge(state, seq: int, time_ns: int, record: inputs.Input) -> list:
    """The scripts of a knowledge input (read where they came from: `app.read_scripts`) loaded, and
    each that could not be read rejected with its reason."""
    body: inputs.Knowledge = record.body
    loaded = [events.ActionsLoaded(cause=seq, origin=body.origin, definitions=body.scripts)] if body.scripts else []
    return loaded + [events.InputRejected(cause=seq, source=record.source, key="knowledge",
                                          reason=f"a script from {body.origin} was not learned: {unread.reason}")
                     for unread in body.unread]


# --- a goal cut short by the subsystem that submitted it (seed 001's contexts pre-empt a step) ---
def _decide_cancel_requested(settings: Settings, state, seq: int, time_ns: int, event: events.GoalCancelRequested) -> list:
    """Cancel the goal as "stop" cancels the running one (the adapter stops at its next tick, the
    goal ends as cancelled), or drop it from the queue; a goal that has ended is left be. The
    journal says who cut it short and why (the request's requester and reason), not that the
    teacher stopped it."""
    goals: Goals = state.goals
    record = goals.records.get(str(event.goal_id))
    if record is None or record.status != "active":
        return []
    decision = _Decision(settings, state, seq, time_ns)
    if goals.active is not None and goals.active.goal_id == event.goal_id:
        now = _now(state, time_ns)
        ctx = _context(decision.settings, state, goals, now, decision.new_groundings)
        step = interpreter.cut_short(seq, ctx, goals.active, goals.next_request, event.requester, event.reason)
        _apply_step(decision, step, state, now)
    elif event.goal_id in goals.queued:
        decision.emit(events.GoalFailed(cause=seq, goal_id=event.goal_id, reason=interpreter.cut_short_text(event.reason),
                                        code="cancelled"))
        decision.queued = tuple(g for g in goals.queued if g != event.goal_id)
    return decision.events()


# --- dialogue commands: stop, cancel, start over, undo, continue, again, forget how to ----------
CONTINUE = "continue"  # the purpose of the goal "continue" submits: it goes on from the stopped frames
ANSWER_STEP = "answerStep"  # the teacher's answer to which object a step means (never typed: see `_ask_which`)
COMMANDS = get_args(GoalCommandName)  # ANSWER_STEP among them


def _ours(event: events.CommandUnderstood) -> bool:
    return event.command.name in COMMANDS


def _decide_command(settings: Settings, state, seq: int, time_ns: int, event: events.CommandUnderstood) -> list:
    decision = _Decision(settings, state, seq, time_ns)
    command = event.command
    handler = _COMMAND_HANDLERS[command.name]
    argument = ",".join(str(a) for a in command.args)
    handler(decision, state, _now(state, time_ns), event.speaker, argument)
    return decision.events()


def _say(decision: _Decision, to: str, text: str) -> None:
    decision.emit(say(decision.seq, text, to))


def _stop(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Pre-empt the running goal: cancelled at once (the adapter honours the cancel at its next
    tick), and the goals queued behind it are dropped."""
    active = decision.active
    if active is None and not decision.queued:
        _say(decision, speaker, phrases.nothing_to_stop())
        return
    for goal_id in decision.queued:
        decision.emit(events.GoalFailed(cause=decision.seq, goal_id=goal_id, reason="", code="cancelled"))
    decision.queued = ()
    if active is not None:
        decision.emit(events.GoalStopped(cause=decision.seq, goal_id=active.goal_id, active=active))
        ctx = _context(decision.settings, state, decision.goals, time_ns, decision.new_groundings)
        _apply_step(decision, interpreter.cancel(decision.seq, ctx, active, decision.next_request), state, time_ns)
    else:
        _say(decision, speaker, phrases.stopped(str, "", ()))


def _cancel(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Stop what runs; else abandon the action being taught."""
    if decision.active is not None or decision.queued:
        _stop(decision, state, time_ns, speaker)
        return
    if not decision.goals.learning:
        _say(decision, speaker, phrases.nothing_to_cancel())
        return
    top = decision.goals.learning[-1]
    decision.emit(events.LearningAbandoned(cause=decision.seq, name=top.name, reason="the teacher cancelled it"))
    _say(decision, speaker, phrases.abandoned(top.name, bool(top.steps)))


def _restart(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Abandon the steps taught so far and learn the same action again from its first step."""
    if not decision.goals.learning:
        _say(decision, speaker, phrases.not_learning("start over"))
        return
    top = decision.goals.learning[-1]
    decision.emit(events.LearningAbandoned(cause=decision.seq, name=top.name, reason="the teacher started over"))
    decision.emit(events.LearningStarted(cause=decision.seq, name=top.name, args=top.inputs, depth=top.depth))
    _say(decision, speaker, phrases.starting_over(top.name))


def _undo(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Take back the last step taught (the robot's doing is not undone: it is only not learned)."""
    if not decision.goals.learning:
        _say(decision, speaker, phrases.no_step_to_undo(""))
        return
    top = decision.goals.learning[-1]
    if not top.steps:
        _say(decision, speaker, phrases.no_step_to_undo(top.name))
        return
    new_top = learning.without_last_step(top)
    node = top.steps[-1]
    decision.emit(events.StepRetracted(cause=decision.seq, name=top.name, step=node, names=new_top.names))
    ctx = _context(decision.settings, state, decision.goals, time_ns, decision.new_groundings)
    step = learning.first_step(node)
    shown = Step(actor=step.actor, name=step.name, args=tuple(atom(top.value_of(str(a)) or str(a)) for a in step.args))
    _say(decision, speaker, phrases.step_undone(shown, top.name, ctx.describe))


def _resume(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Continue: the goal last stopped, if nothing was asked since, from the step it stopped in
    (a goal dropped before it started starts again)."""
    last = _last_record(decision.goals, speaker)
    if last is None or last.status != "cancelled" or decision.active is not None:
        _say(decision, speaker, phrases.nothing_to_continue())
        return
    stopped = decision.goals.stopped
    going_on = stopped is not None and stopped.goal_id == last.goal_id
    decision.emit(events.GoalSubmitted(cause=decision.seq, goal=last.goal, by=speaker,
                                       purpose=CONTINUE if going_on else ""))


def _again(decision: _Decision, state, time_ns: int, speaker: str, _arg: str = "") -> None:
    """Do again what the speaker last asked for (not a teaching command)."""
    last = _last_record(decision.goals, speaker)
    if last is None:
        _say(decision, speaker, phrases.nothing_to_repeat())
        return
    decision.emit(events.GoalSubmitted(cause=decision.seq, goal=last.goal, by=speaker))


def _last_record(goals: Goals, speaker: str) -> GoalRecord | None:
    """The speaker's last goal for the robot (not a teaching goal, not another agent's action)."""
    for record in sorted(goals.records.values(), key=lambda r: r.goal_id, reverse=True):
        if record.by != speaker or record.announce == "now":
            continue
        term = record.goal
        if isinstance(term, Predicate) and term.name not in (START_LEARNING, END_LEARNING):
            return record
    return None


def _forget(decision: _Decision, state, time_ns: int, speaker: str, words: str) -> None:
    """Retract a learned action, named by the words after 'forget how to' ('pick_up_things')."""
    name = _named_action(decision.goals, words)
    if name is None:
        _say(decision, speaker, phrases.do_not_know(words.replace("_", " ") if words else "that"))
        return
    script = decision.goals.scripts[name]
    decision.emit(events.ActionForgotten(cause=decision.seq, name=name, script=script))
    _say(decision, speaker, phrases.forgotten(name))


def _named_action(goals: Goals, words: str) -> str | None:
    """The learned action whose verb begins the words: 'pick_up_the_cup' -> pickUp."""
    said = words.split("_")
    best = None
    for name in sorted(goals.scripts):
        verb = phrases.verb(name).split()
        if said[: len(verb)] == verb and (best is None or len(verb) > len(phrases.verb(best).split())):
            best = name
    return best


def _answer_step(decision: _Decision, state, time_ns: int, speaker: str, ref: str) -> None:
    """The answer to `_ask_which`: the reference id of the object meant; the waiting step goes on."""
    active = decision.active
    if not interpreter.asked_about(active) or not ref:
        _say(decision, speaker, generate.nothing_asked())
        return
    ctx = _context(decision.settings, state, decision.goals, time_ns, decision.new_groundings)
    _apply_step(decision, interpreter.answered(decision.seq, ctx, active, ref, decision.next_request), state, time_ns)


_COMMAND_HANDLERS = {"stopActing": _stop, "cancelActing": _cancel, "restartLearning": _restart, "undoStep": _undo,
                     "resumeActing": _resume, "doAgain": _again, "forgetAction": _forget,
                     ANSWER_STEP: _answer_step}


# --- admission ------------------------------------------------------------------------------
def _waiting_requests(goals: Goals) -> tuple[set[int], set[int]]:
    """Request ids the running goal waits on: (actions, observations)."""
    actions: set[int] = set()
    observations: set[int] = set()
    active = goals.active
    if active is None:
        return actions, observations
    if active.wait is not None:
        (actions if active.wait.kind == "action" else observations).add(active.wait.request_id)
    for frame in active.stack:
        observations.update(frame.watches)
    return actions, observations


def _admit_action_result(goals: Goals, record: inputs.Input) -> str | None:
    if record.body.request_id not in _waiting_requests(goals)[0]:
        return f"no action request {record.body.request_id} is waiting for a result (unknown, already answered or cancelled)"
    return None


def _admit_observation(goals: Goals, record: inputs.Input) -> str | None:
    if record.body.request_id not in _waiting_requests(goals)[1]:
        return f"no observation request {record.body.request_id} is waiting for a result (unknown, already answered or cancelled)"
    return None


ADMIT = {inputs.ActionResult: _admit_action_result, inputs.ObservationResult: _admit_observation}


def subsystem(settings: Settings) -> Subsystem:
    """The goal manager: its projection and deciders, which act as `settings.robot` and wait on
    actions and observations as long as `settings` says."""
    with_settings = {
        events.GoalSubmitted: _decide_submitted,
        inputs.ActionResult: _decide_action_result,
        inputs.ObservationResult: _decide_observation,
        inputs.Tick: _decide_tick,
        inputs.AdapterLeft: _decide_left,
        events.CommandUnderstood: _decide_command,
        events.GoalCancelRequested: _decide_cancel_requested,
    }
    deciders = {t: functools.partial(fn, settings) for t, fn in with_settings.items()}
    deciders[inputs.Knowledge] = _decide_knowledge
    return Subsystem(name=NAME, initial=projection.initial, folds=projection.FOLDS, deciders=deciders,
                     decides_when={events.CommandUnderstood: _ours}, commands=COMMANDS, admit=ADMIT,
                     busy=projection.busy, running=projection.running, state_view=projection.state_view)
