"""The goal manager's interpreter: select an action for a goal, check its conditions, run its
steps with their actors, verify its effects (seed 000, sections 3.1-3.2).

Pure: `start`, `on_action_result`, `on_observation`, `on_tick` and `on_adapter_left` take an
`Active` goal and a `Context` and return the goal's next value (or None when it ended) with
the events that transition implies. A step whose actor is not the robot is not dispatched:
its effects are observed, with a deadline in simulated time.
"""

from __future__ import annotations

from typing import Callable, Mapping, NamedTuple

import msgspec

from engine.goals import conditions, hands, phrases, placing
from engine.goals.scripts import IfElse, RepeatUntil, Script, Step
from schemas import events
from schemas.terms import Predicate, Term, atom, match, pred, substitute
from schemas.execution import Active, Frame, Value, Wait, bound_value, value_term

OTHER_AGENT_EFFECTS = "until"  # another agent's effect: wait until it holds or the deadline
OWN_EFFECTS = "now"  # the robot's own action has finished: its effects hold now or never


class Context(NamedTuple):
    """What the interpreter may read of the rest of the state; all of it plain values."""

    robot: str
    now_ns: int
    scripts: dict[str, Script]
    primitive: Callable[[str], tuple[str, object] | None]  # name -> (adapter, PrimitiveSpec)
    observer: Callable[[str, int], str | None]  # predicate, arity -> adapter
    facts: Mapping[Term, str]  # the believed facts (`world.World.facts`)
    ground: Callable[[str], str | None]  # a value (reference id, agent, constant) -> entity id
    describe: Callable[[str], str]  # a value -> "the knife"
    action_timeout_ns: int
    observation_timeout_ns: int
    own_effect_timeout_ns: int = 5_000_000_000
    teaching: bool = False  # while learning, the seed's robot says "I do not know"
    # the objects a value could mean when it fits more than one (a description constant of a
    # learned step, "the_block" with two blocks in view): the goal asks which, and waits
    which: Callable[[str], tuple[str, ...]] = lambda value: ()
    # placing (engine/goals/placing.py): every object's and agent's position and size, by id
    bodies: Callable[[], "dict[str, placing.Body]"] = lambda: {}
    # a condition the engine checks from its world model (engine/goals/conditions.py): a taught
    # step's "if the cup is on the plate"; (grounded condition, whose side) -> holds, None if not its form
    judge: Callable[[Term, str], bool | None] = lambda condition, side: None


class Step_(NamedTuple):
    """The interpreter's output for one transition."""

    active: Active | None
    events: list
    next_request: int


class _Run:
    """Accumulates events and request ids while one transition is computed."""

    def __init__(self, seq: int, ctx: Context, goal_id: int, next_request: int) -> None:
        self.seq = seq
        self.ctx = ctx
        self.goal_id = goal_id
        self.next_request = next_request
        self.out: list = []

    def emit(self, event_type: type, **fields) -> None:
        self.out.append(event_type(cause=self.seq, **fields))

    def request_id(self) -> int:
        rid = self.next_request
        self.next_request += 1
        return rid


# --- selection ---------------------------------------------------------------------------
# Operators the engine performs itself, with no adapter: say(words), wait(seconds).
OPERATORS = {"say": 1, "wait": 1, hands.TELL_CAN: hands.TELL_CAN_ARITY}
# Conditions the engine computes itself, with no observer: on the values, as grounded.
COMPARISONS = {"equal": lambda a, b: a == b, "different": lambda a, b: a != b}


def _frame_for(ctx: Context, actor: str, name: str, values: tuple[Value, ...]) -> Frame | None:
    """The frame that performs name(actor, *values): a learned script first, else a primitive,
    else one of the engine's own operators. A value that is a condition stays its term."""
    args = values
    placed = placing.frame_for(ctx.robot, ctx.facts, ctx.ground, ctx.primitive(placing.PLACE) is not None, actor, name,
                               tuple(map(str, values)))
    if placed is not None and name not in ctx.scripts:
        return placed
    script = ctx.scripts.get(name)
    if script is not None and len(script.params) == len(args) + 1:
        bindings = dict(zip(script.params, (actor,) + args))
        return Frame(kind="script", name=name, actor=actor, args=args, bindings=bindings, nodes=script.body,
                     pre=script.pre, overall=script.overall, effects=script.effects)
    found = ctx.primitive(name)
    if name == hands.CAN and len(args) == 2 and actor == ctx.robot:
        return _can_frame(ctx, actor, *map(str, args))
    if found is not None:
        adapter, spec = found
        if len(spec.args) == len(args) + 1:
            bindings = dict(zip(spec.args, (actor,) + args))
            return Frame(kind="primitive", name=name, actor=actor, args=args, bindings=bindings,
                         pre=spec.preconditions, effects=spec.effects,
                         adapter=adapter)
    if OPERATORS.get(name) == len(args):
        return Frame(kind="operator", name=name, actor=actor, args=args)
    return None


def _can_frame(ctx: Context, actor: str, name: str, obj: str) -> Frame | None:
    """'Can you reach the spoon?': the primitive's preconditions checked as its own step checks them."""
    found = ctx.primitive(name)
    if found is None:
        return None
    return Frame(kind="block", name=hands.CAN, actor=actor, args=(name, obj),
                 nodes=hands.can_nodes(actor, name, obj, found[1].preconditions), phase="run")


def _select_by_effect(ctx: Context, goal: Predicate) -> Frame | None:
    """For a desired state (not an action): an action one of whose effects gives it."""
    for name in sorted(ctx.scripts):
        script = ctx.scripts[name]
        for effect in script.effects:
            b = match(effect, goal)
            if b is not None and all(p in b for p in script.params):
                values = tuple(bound_value(b[p]) for p in script.params)
                return _frame_for(ctx, str(values[0]), name, values[1:])
    return None


def start(seq: int, ctx: Context, goal_id: int, goal: Term, by: str, next_request: int) -> Step_:
    run = _Run(seq, ctx, goal_id, next_request)
    term = goal
    if not isinstance(term, Predicate) or not term.args:
        run.emit(events.GoalFailed, goal_id=goal_id, reason=f"I cannot act on {goal}.", code="not_an_action")
        return Step_(None, run.out, run.next_request)
    values = tuple(bound_value(a) for a in term.args)
    frame = _frame_for(ctx, str(values[0]), term.name, values[1:]) or _select_by_effect(ctx, term)
    if frame is None:
        run.emit(events.GoalFailed, goal_id=goal_id, reason=phrases.unknown_action(
            term.name, "do not" if ctx.teaching else "don't"), code="unknown_action")
        return Step_(None, run.out, run.next_request)
    run.emit(events.ActionSelected, goal_id=goal_id, frame=0, action=frame.step,
             script=frame.name if frame.kind == "script" else "")
    active = Active(goal_id=goal_id, goal=goal, by=by, stack=(frame,))
    return _ask_if_ambiguous(run, active) or _advance(run, active)


def resume(seq: int, ctx: Context, goal_id: int, stopped: Active, next_request: int) -> Step_:
    """'Continue': the stopped goal's frames go on under a new goal id, from the step it stopped
    in (that step from its conditions again: the world may have changed); the watches of the
    frames below are not restarted."""
    run = _Run(seq, ctx, goal_id, next_request)
    frames = tuple(msgspec.structs.replace(f, watches=()) for f in stopped.stack)
    top = frames[-1]
    if top.kind in ("primitive", "operator"):
        frames = frames[:-1] + (msgspec.structs.replace(top, phase="pre", index=0),)
    bottom = frames[0]
    run.emit(events.ActionSelected, goal_id=goal_id, frame=0, action=bottom.step,
             script=bottom.name if bottom.kind == "script" else "")
    active = Active(goal_id=goal_id, goal=stopped.goal, by=stopped.by, stack=frames)
    return _ask_if_ambiguous(run, active) or _advance(run, active)


# --- asking which object a step means --------------------------------------------------------
def _ask_if_ambiguous(run: _Run, active: Active) -> Step_ | None:
    """When an argument of the top frame fits several objects, the goal waits for the teacher to
    say which (the goal manager asks the question); None when every argument is clear."""
    frame = active.stack[-1]
    for value in frame.names:
        if len(run.ctx.which(value)) > 1:
            wait = Wait(kind="answer", request_id=0, adapter="", deadline_ns=0, asked=value, other_agent=True)
            return Step_(msgspec.structs.replace(active, wait=wait), run.out, run.next_request)
    return None


def asked_about(active: Active | None) -> str:
    """The value the goal waits to be told about, or '' when it waits on no answer."""
    wait = active.wait if active is not None else None
    return wait.asked if wait is not None and wait.kind == "answer" else ""


def answered(seq: int, ctx: Context, active: Active, meant: str, next_request: int) -> Step_:
    """The teacher said which object the step means: the goal goes on with it in place of the
    ambiguous value, in this step and the later ones (a frame's bindings replace constants too);
    for this goal only: the description still means the scene of its moment."""
    value = asked_about(active)

    def told(frame: Frame) -> Frame:
        bindings = {k: meant if v == value else v for k, v in frame.bindings.items()}
        return msgspec.structs.replace(frame, args=tuple(meant if a == value else a for a in frame.args),
                                       bindings={**bindings, value: meant})

    run = _Run(seq, ctx, active.goal_id, next_request)
    active = msgspec.structs.replace(active, stack=tuple(told(f) for f in active.stack), wait=None)
    return _ask_if_ambiguous(run, active) or _advance(run, active)


def dropped(seq: int, ctx: Context, active: Active, next_request: int) -> Step_:
    """The teacher asked for something else instead of answering: the waiting goal ends, quietly."""
    return _fail(_Run(seq, ctx, active.goal_id, next_request), active, "", "cancelled")


# --- the machine -------------------------------------------------------------------------
def _bind(frame: Frame, term: Term) -> Term:
    """A condition with the frame's variables replaced by their values."""
    return substitute(term, {k: value_term(v) for k, v in frame.bindings.items()})


def _bind_value(frame: Frame, term: Term) -> Value:
    """A step's actor or argument with the frame's variables replaced by their values."""
    return bound_value(_bind(frame, term))


def _grounded(ctx: Context, term: Term) -> Term | None:
    """The predicate with every reference replaced by the entity it denotes, or None."""
    def walk(t: Term) -> Term | None:
        if isinstance(t, Predicate):
            args = [walk(a) for a in t.args]
            return None if any(a is None for a in args) else Predicate(t.name, tuple(args))
        entity = ctx.ground(t.name)
        return None if entity is None else atom(entity)

    return walk(term)


def _replace_top(active: Active, frame: Frame) -> Active:
    return msgspec.structs.replace(active, stack=active.stack[:-1] + (frame,))


def _observable(ctx: Context, term: Term) -> str | None:
    if not isinstance(term, Predicate):
        return None
    inner = term.args[0] if term.name == "not" and term.arity == 1 else term
    if not isinstance(inner, Predicate):
        return None
    return ctx.observer(inner.name, inner.arity)


def _recorded(ctx: Context, term: Term) -> bool | None:
    """True/False when the recorded facts settle it, None when they say nothing."""
    if isinstance(term, Predicate) and term.name == "not" and term.arity == 1:
        return False if term.args[0] in ctx.facts else None
    return True if term in ctx.facts else None


# --- the machine: one handler per phase, per frame kind, per operator, per node ----------------
# The top frame's phase finds its handler (`_PHASES`); in the run phase the frame's kind does
# (`_RUN`), then an operator's name (`_OPERATIONS`) or the next node's type (`_NODES`). Each
# returns the goal to go on with (an `Active`), or a `Step_` when the goal waits or has ended.
def _advance(run: _Run, active: Active) -> Step_:
    """Run the goal until it must wait on the world, succeeds, or fails."""
    for _ in range(10_000):  # a script that loops without waiting is stopped, not hung
        if not active.stack:
            run.emit(events.GoalSucceeded, goal_id=active.goal_id)
            return Step_(None, run.out, run.next_request)
        frame = active.stack[-1]
        result = _PHASES[frame.phase](run, active, frame)
        if isinstance(result, Step_):
            return result
        active = result
    return _fail(run, active, "I stopped because the action kept going without end.", "runaway")


def _preconditions(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """The next precondition, checked; when none is left, the overall conditions."""
    if frame.index >= len(frame.pre):
        return _replace_top(active, msgspec.structs.replace(frame, phase="overall", index=0))
    outcome = _check(run, active, frame, frame.pre[frame.index], "pre")
    if isinstance(outcome, Step_):
        return outcome
    if outcome is False:
        ctx = run.ctx
        condition = _bind(frame, frame.pre[frame.index])
        reason = phrases.precondition_failed(ctx.describe, frame.name, _grounded(ctx, condition) or condition, frame.names)
        return _fail(run, active, reason, "precondition")
    return _replace_top(active, msgspec.structs.replace(frame, index=frame.index + 1))


def _effects(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """The next effect, verified; when none is left, the frame is done."""
    if frame.index >= len(frame.effects):
        return _finish_frame(run, active, frame)
    outcome = _verify_effect(run, active, frame, frame.effects[frame.index])
    if isinstance(outcome, Step_):
        return outcome
    return _replace_top(active, msgspec.structs.replace(frame, index=frame.index + 1))


def _running(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    return _RUN[frame.kind](run, active, frame)


def _choose_branch(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """An if-block whose condition was being observed when its goal stopped, gone on from by
    'continue': the condition is checked again (the world may have changed), and picks."""
    outcome = _check(run, active, frame, frame.nodes[0].condition, "if")
    if isinstance(outcome, Step_):
        return outcome
    return _replace_top(active, _branch_taken(frame, outcome))


def _branch_taken(frame: Frame, holds: bool) -> Frame:
    """An if-block waiting on its condition (phase 'branch'), now running the branch it picks."""
    node = frame.nodes[0]
    return msgspec.structs.replace(frame, nodes=node.then if holds else node.otherwise, phase="run")


def _check(run: _Run, active: Active, frame: Frame, condition: Term, role: str):
    """A condition: observed if an observer exists, else from the record, else assumed."""
    ctx = run.ctx
    bound = _bind(frame, condition)
    grounded = _grounded(ctx, bound)
    computed = _compare(grounded or bound)
    if computed is None and grounded is not None:
        computed = ctx.judge(grounded, active.by)
    if computed is not None:
        run.emit(events.ConditionChecked, goal_id=active.goal_id, condition=grounded or bound, role=role,
                 holds=computed, how="computed")
        return computed
    adapter = _observable(ctx, bound) if grounded is not None else None
    if adapter is not None:
        rid = run.request_id()
        run.emit(events.ObservationRequested, request_id=rid, goal_id=active.goal_id, adapter=adapter,
                 predicate=grounded, mode="now", deadline_ns=ctx.now_ns + ctx.own_effect_timeout_ns)
        wait = Wait(kind="observe", request_id=rid, adapter=adapter, deadline_ns=ctx.now_ns + ctx.own_effect_timeout_ns,
                    condition=grounded, on_false=role)
        return Step_(msgspec.structs.replace(active, wait=wait), run.out, run.next_request)
    recorded = _recorded(ctx, grounded or bound)
    holds = recorded is not False
    run.emit(events.ConditionChecked, goal_id=active.goal_id, condition=grounded or bound, role=role, holds=holds,
             how="recorded" if recorded is not None else "assumed")
    return holds


def _compare(term: Term) -> bool | None:
    """The value of a comparison the engine computes itself, or None for any other condition."""
    if isinstance(term, Predicate) and term.name in COMPARISONS and term.arity == 2:
        return COMPARISONS[term.name](str(term.args[0]), str(term.args[1]))
    return None


def _start_watches(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """The overall conditions: each observed while the frame runs (a watch), else checked once."""
    ctx = run.ctx
    watches: list[int] = []
    for condition in frame.overall:
        bound = _bind(frame, condition)
        grounded = _grounded(ctx, bound)
        adapter = _observable(ctx, bound) if grounded is not None else None
        if adapter is None:
            recorded = _recorded(ctx, grounded or bound)
            run.emit(events.ConditionChecked, goal_id=active.goal_id, condition=grounded or bound, role="overall",
                     holds=recorded is not False, how="recorded" if recorded is not None else "assumed")
            if recorded is False:
                return _fail(run, active, phrases.precondition_failed(ctx.describe, frame.name, grounded or bound, frame.names), "overall_violated")
            continue
        rid = run.request_id()
        watches.append(rid)
        run.emit(events.ObservationRequested, request_id=rid, goal_id=active.goal_id, adapter=adapter,
                 predicate=grounded, mode="while", deadline_ns=0)
    return _replace_top(active, msgspec.structs.replace(frame, phase="run", index=0, watches=tuple(watches)))


def _perform(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """A primitive: the robot's is requested of its adapter, with its arguments grounded;
    another agent's is not dispatched, only its effects are verified."""
    ctx = run.ctx
    if frame.actor != ctx.robot:
        return _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0))
    args = []
    for value in frame.names:
        entity = ctx.ground(value)
        if entity is None:
            asking = _ask_if_ambiguous(run, active)
            if asking is not None:
                return asking
            return _fail(run, active, phrases.cannot_find(ctx.describe(value)), "unknown_reference")
        args.append(entity)
    rid = run.request_id()
    run.emit(events.ActionRequested, request_id=rid, goal_id=active.goal_id, adapter=frame.adapter,
             actor=ctx.robot, name=frame.name, args=tuple(args))
    wait = Wait(kind="action", request_id=rid, adapter=frame.adapter, deadline_ns=ctx.now_ns + ctx.action_timeout_ns)
    return Step_(msgspec.structs.replace(active, wait=wait), run.out, run.next_request)


def _body(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """A script's or a block's nodes, one at a time; at the end a repeat block checks its
    condition (and goes round again while it does not hold), then the effects."""
    if frame.pc >= len(frame.nodes):
        if frame.kind == "block" and frame.until:
            outcome = _check(run, active, frame, frame.until, "until")
            if isinstance(outcome, Step_):
                return outcome
            if outcome is False:
                return _replace_top(active, msgspec.structs.replace(frame, pc=0))
        return _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0))
    node = frame.nodes[frame.pc]
    active = _replace_top(active, msgspec.structs.replace(frame, pc=frame.pc + 1))
    return _NODES[type(node)](run, active, frame, node)


def _call(run: _Run, active: Active, frame: Frame, node: Step) -> Active | Step_:
    """A step: the frame that performs it goes on top."""
    ctx = run.ctx
    actor = str(_bind_value(frame, node.actor))
    args = tuple(_bind_value(frame, a) for a in node.args)
    child = _frame_for(ctx, actor, node.name, args)
    if child is None:
        return _fail(run, active, phrases.unknown_step(node.name), "unknown_action")
    active = msgspec.structs.replace(active, stack=active.stack + (child,))
    return _ask_if_ambiguous(run, active) or active


def _if(run: _Run, active: Active, frame: Frame, node: IfElse) -> Active | Step_:
    """An if: its condition picks the branch, run as a block; if it must be observed, the block
    waits (phase 'branch') for the observation's answer to pick. A condition the engine checks
    from its world model (where things are) waits one tick first: the percepts after the step
    before it come after that step's result."""
    if conditions.form(node.condition) in conditions.FORMS:
        block = Frame(kind="block", name="if", actor=frame.actor, args=(), bindings=frame.bindings,
                      nodes=(node,), phase="branch")
        wait = Wait(kind="timer", request_id=0, adapter="", deadline_ns=max(run.ctx.now_ns, 1))
        return Step_(msgspec.structs.replace(active, stack=active.stack + (block,), wait=wait), run.out, run.next_request)
    outcome = _check(run, active, frame, node.condition, "if")
    if isinstance(outcome, Step_):
        waiting = outcome.active
        block = Frame(kind="block", name="if", actor=frame.actor, args=(), bindings=frame.bindings,
                      nodes=(node,), phase="branch")
        return Step_(msgspec.structs.replace(waiting, stack=waiting.stack + (block,)), outcome.events, outcome.next_request)
    branch = node.then if outcome else node.otherwise
    block = Frame(kind="block", name="if", actor=frame.actor, args=(), bindings=frame.bindings, nodes=branch, phase="run")
    return msgspec.structs.replace(active, stack=active.stack + (block,))


def _repeat(run: _Run, active: Active, frame: Frame, node: RepeatUntil) -> Active:
    """A repeat: its body as a block that goes round until the condition holds."""
    block = Frame(kind="block", name="repeat", actor=frame.actor, args=(), bindings=frame.bindings,
                  nodes=node.body, phase="run", until=node.until)
    return msgspec.structs.replace(active, stack=active.stack + (block,))


def _operate(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    return _OPERATIONS[frame.name](run, active, frame)


def _place(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """Put an object somewhere (engine/goals/placing.py): the point is chosen once and recorded
    (`placement_chosen`), then the world is asked for placeObject as this frame's one step."""
    ctx = run.ctx
    obj, relation, reference, scale = placing.request(frame, active.by)
    entities = [ctx.ground(obj), ctx.ground(reference)]
    if entities[0] is None or entities[1] is None:
        value = obj if entities[0] is None else reference
        return _ask_if_ambiguous(run, active) or _fail(run, active, phrases.cannot_find(ctx.describe(value)), "unknown_reference")
    bodies = ctx.bodies()
    if relation == placing.ON and entities[1] == conditions.TABLE:  # a learned "the goal is that X is on the table"
        table = _onto_the_table(run, active, frame, obj, entities[0], bodies)
        if not isinstance(table, str):
            return table
        relation, entities[1] = placing.NEXT_TO, table
    side = active.by if active.by in bodies and active.by != ctx.robot else placing.PERSON
    choice = placing.choose(entities[0], relation, entities[1], bodies, side, scale, describe=ctx.describe)
    if isinstance(choice, str):
        return _fail(run, active, choice, "action_failed")
    run.out.append(placing.chosen_event(run.seq, active.goal_id, entities[0], entities[1], choice))
    said = placing.announcement(ctx.describe, obj, reference, choice, ctx.robot)
    if said:
        run.emit(events.Said, text=said, to=active.by)
    child = _frame_for(ctx, frame.actor, placing.PLACE, (obj, choice.location))
    if child is None:
        return _fail(run, active, "I cannot put things down here.", "unknown_action")
    done = msgspec.structs.replace(frame, phase="effects", index=0)
    return msgspec.structs.replace(active, stack=active.stack[:-1] + (done, child))


def _onto_the_table(run: _Run, active: Active, frame: Frame, obj: str, entity: str, bodies) -> Active | Step_ | str:
    """Putting a thing on the table the things stand on, from where it is when the step runs: let go
    of it when held, nothing when it is there already; resting on another thing, that thing's id
    (the caller puts it beside that thing)."""
    ctx = run.ctx
    if pred("holding", ctx.robot, entity) in ctx.facts:
        child = _frame_for(ctx, frame.actor, "releaseObject", (obj,))
        if child is None:
            return _fail(run, active, "I cannot put things down here.", "unknown_action")
        done = msgspec.structs.replace(frame, phase="effects", index=0)
        return msgspec.structs.replace(active, stack=active.stack[:-1] + (done, child))
    support = next((other for other, body in bodies.items() if other != entity and not body.agent
                    and placing.holds(entity, placing.ON, other, bodies, "")), None)
    if support is None:
        return _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0))
    return support


def _say(run: _Run, active: Active, frame: Frame) -> Active:
    """say: the robot says the words (underscores are spaces)."""
    run.emit(events.Said, text=str(frame.args[0]).replace("_", " "))
    return _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0))


def _tell_can(run: _Run, active: Active, frame: Frame) -> Active:
    """The answer of a checkCan: yes, or the condition that failed, as a refusal says it."""
    verdict, name, obj, condition = frame.args
    said = phrases.can_answer(run.ctx.describe, verdict == "yes", str(name), str(obj), value_term(condition))
    run.emit(events.Said, text=said, to=active.by)
    return _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0))


def _wait(run: _Run, active: Active, frame: Frame) -> Active | Step_:
    """wait: simulated seconds pass (the goal waits on a timer, idle)."""
    try:
        seconds = float(str(frame.args[0]))
    except ValueError:
        return _fail(run, active, f"I cannot wait {frame.args[0]} seconds.", "bad_operator")
    done = msgspec.structs.replace(frame, phase="effects", index=0)
    deadline = run.ctx.now_ns + int(seconds * 1e9)
    wait = Wait(kind="timer", request_id=0, adapter="", deadline_ns=deadline, other_agent=True)
    return Step_(msgspec.structs.replace(_replace_top(active, done), wait=wait), run.out, run.next_request)


_PHASES = {"pre": _preconditions, "overall": _start_watches, "run": _running, "effects": _effects,
           "branch": _choose_branch}
_RUN = {"primitive": _perform, "script": _body, "block": _body, "operator": _operate}
_NODES = {Step: _call, IfElse: _if, RepeatUntil: _repeat}
_OPERATIONS = {"say": _say, "wait": _wait, hands.TELL_CAN: _tell_can, placing.PUT: _place, placing.MOVE: _place}


def _effect_observer(ctx: Context, frame: Frame, effect: Term) -> tuple[Term, Term | None, str | None]:
    """An effect as bound, as grounded (None: a reference is not grounded) and the adapter that
    can observe it (None: nothing can, so it is assumed)."""
    bound = _bind(frame, effect)
    grounded = _grounded(ctx, bound)
    return bound, grounded, _observable(ctx, bound) if grounded is not None else None


def _verify_effect(run: _Run, active: Active, frame: Frame, effect: Term):
    ctx = run.ctx
    bound, grounded, adapter = _effect_observer(ctx, frame, effect)
    other = frame.actor != ctx.robot
    if adapter is not None:
        rid = run.request_id()
        timeout = ctx.observation_timeout_ns if other else ctx.own_effect_timeout_ns
        run.emit(events.ObservationRequested, request_id=rid, goal_id=active.goal_id, adapter=adapter,
                 predicate=grounded, mode=OTHER_AGENT_EFFECTS if other else OWN_EFFECTS, deadline_ns=ctx.now_ns + timeout)
        wait = Wait(kind="observe", request_id=rid, adapter=adapter, deadline_ns=ctx.now_ns + timeout,
                    condition=grounded, other_agent=other, on_false="effect")
        return Step_(msgspec.structs.replace(active, wait=wait), run.out, run.next_request)
    term = grounded or bound
    run.emit(events.ConditionChecked, goal_id=active.goal_id, condition=term, role="effect", holds=True, how="assumed")
    _record_fact(run, term, "assumed")
    return True


def _record_fact(run: _Run, term: Term, how: str) -> None:
    if isinstance(term, Predicate) and term.name == "not" and term.arity == 1:
        run.emit(events.FactsChanged, removed=(term.args[0],), how=how)
    else:
        run.emit(events.FactsChanged, added=(term,), how=how)


def _finish_frame(run: _Run, active: Active, frame: Frame) -> Active:
    for rid in frame.watches:
        run.emit(events.ObservationCancelled, request_id=rid, reason="the action it guarded has ended")
    if frame.kind != "block":
        run.emit(events.StepSucceeded, goal_id=active.goal_id, step=frame.step, observed=_observed(run.ctx, frame))
    return msgspec.structs.replace(active, stack=active.stack[:-1], wait=None)


def _observed(ctx: Context, frame: Frame) -> bool:
    """Whether the world reported a finished step: the robot's own primitive (its adapter's
    result), or another agent's whose every effect an observer saw. Another agent's step that
    nothing can observe (no effects, or none with an observer) is assumed (seed 000, 3.2), and
    so is a script, whose own effects are assumed once its steps are done."""
    if frame.kind != "primitive":
        return False
    if frame.actor == ctx.robot:
        return True
    return bool(frame.effects) and all(_effect_observer(ctx, frame, e)[2] is not None for e in frame.effects)


def _fail(run: _Run, active: Active, reason: str, code: str, why: str = "") -> Step_:
    """End the goal: cancel what it left running (`why`, as the cancels say it), say why."""
    wait = active.wait
    why = why or ("the teacher stopped the goal" if code == "cancelled" else "the goal failed")
    if wait is not None and wait.kind == "observe":
        run.emit(events.ObservationCancelled, request_id=wait.request_id, reason=why)
    if wait is not None and wait.kind == "action":
        run.emit(events.ActionCancelled, request_id=wait.request_id, reason=why)
    for frame in reversed(active.stack):
        for rid in frame.watches:
            run.emit(events.ObservationCancelled, request_id=rid, reason=why)
    if active.stack:
        run.emit(events.StepFailed, goal_id=active.goal_id, step=active.stack[-1].step, reason=reason)
    run.emit(events.GoalFailed, goal_id=active.goal_id, reason=reason, code=code)
    return Step_(None, run.out, run.next_request)


def cancel(seq: int, ctx: Context, active: Active, next_request: int) -> Step_:
    """The teacher stopped the goal: what it left running is cancelled (the adapter stops the
    arm where it is at its next tick), and the goal ends as cancelled, not failed."""
    run = _Run(seq, ctx, active.goal_id, next_request)
    return _fail(run, active, phrases.stopped(ctx.describe, active.stack[-1].name if active.stack else "",
                                              active.stack[-1].names if active.stack else ()), "cancelled")


def cut_short(seq: int, ctx: Context, active: Active, next_request: int, requester: str, reason: str) -> Step_:
    """The subsystem that submitted the goal (`requester`) cut it short, for `reason` (its
    words: "John is within reach"): cancelled as `cancel` does, the journal saying who and why
    rather than that the teacher stopped it."""
    run = _Run(seq, ctx, active.goal_id, next_request)
    return _fail(run, active, cut_short_text(reason), "cancelled", why=cut_short_cancel_reason(requester, reason))


def cut_short_text(reason: str) -> str:
    """How a goal ends that the subsystem which submitted it cut short (Cut short: John is within reach.)."""
    reason = reason.strip().rstrip(".")
    return f"Cut short: {reason}." if reason else "Cut short."


def cut_short_cancel_reason(requester: str, reason: str) -> str:
    """Why an action or an observation of such a goal is cancelled (contexts cut the goal short: ...)."""
    why = reason.strip().rstrip(".")
    who = f"the {requester} subsystem" if requester else "the subsystem that asked for it"
    return f"{who} cut the goal short" + (f": {why}" if why else "")


# --- reacting to the world ---------------------------------------------------------------
def on_action_result(seq: int, ctx: Context, active: Active, request_id: int, ok: bool, reason: str,
                     next_request: int) -> Step_ | None:
    wait = active.wait
    if wait is None or wait.kind != "action" or wait.request_id != request_id:
        return None
    run = _Run(seq, ctx, active.goal_id, next_request)
    active = msgspec.structs.replace(active, wait=None)
    frame = active.stack[-1]
    if not ok:
        return _fail(run, active, phrases.action_failed(ctx.describe, frame.name, frame.names, reason), "action_failed")
    return _advance(run, _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0)))


def on_observation(seq: int, ctx: Context, active: Active, request_id: int, holds: bool,
                   next_request: int) -> Step_ | None:
    run = _Run(seq, ctx, active.goal_id, next_request)
    for frame in active.stack:
        if request_id in frame.watches:
            if holds:
                return None
            return _fail(run, active, phrases.overall_violated(ctx.describe, frame.name, "a condition"), "overall_violated")
    wait = active.wait
    if wait is None or wait.kind != "observe" or wait.request_id != request_id:
        return None
    active = msgspec.structs.replace(active, wait=None)
    frame = active.stack[-1]
    role = "if" if frame.phase == "branch" else wait.on_false
    run.emit(events.ConditionChecked, goal_id=active.goal_id, condition=wait.condition, role=role, holds=holds,
             how="observed")
    return _OBSERVED[role](run, active, frame, wait.condition, holds)


def _observed_branch(run: _Run, active: Active, frame: Frame, condition: Term, holds: bool) -> Step_:
    """An if's condition, observed: its branch runs."""
    return _advance(run, _replace_top(active, _branch_taken(frame, holds)))


def _observed_effect(run: _Run, active: Active, frame: Frame, condition: Term, holds: bool) -> Step_:
    """An effect, observed: recorded as a fact, and the next one; the goal fails if it does not hold."""
    ctx = run.ctx
    if not holds:
        return _fail(run, active, phrases.effect_not_observed(ctx.describe, frame.actor, frame.name, frame.names, ctx.robot), "effect_not_observed")
    _record_fact(run, condition, "observed")
    return _advance(run, _replace_top(active, msgspec.structs.replace(frame, index=frame.index + 1)))


def _observed_precondition(run: _Run, active: Active, frame: Frame, condition: Term, holds: bool) -> Step_:
    """A precondition, observed: the next one; the goal fails if it does not hold."""
    if not holds:
        return _fail(run, active, phrases.precondition_failed(run.ctx.describe, frame.name, condition, frame.names), "precondition")
    return _advance(run, _replace_top(active, msgspec.structs.replace(frame, index=frame.index + 1)))


def _observed_until(run: _Run, active: Active, frame: Frame, condition: Term, holds: bool) -> Step_:
    """A repeat block's condition, observed: the block ends when it holds, else goes round again."""
    if holds:
        return _advance(run, _replace_top(active, msgspec.structs.replace(frame, phase="effects", index=0)))
    return _advance(run, _replace_top(active, msgspec.structs.replace(frame, pc=0)))


_OBSERVED = {"if": _observed_branch, "effect": _observed_effect, "pre": _observed_precondition, "until": _observed_until}


def on_tick(seq: int, ctx: Context, active: Active, next_request: int) -> Step_ | None:
    wait = active.wait
    if wait is None or wait.deadline_ns == 0 or ctx.now_ns < wait.deadline_ns:
        return None
    run = _Run(seq, ctx, active.goal_id, next_request)
    frame = active.stack[-1]
    if wait.kind == "timer":
        return _advance(run, msgspec.structs.replace(active, wait=None))
    if wait.kind == "action":
        return _fail(run, active, phrases.action_timed_out(ctx.describe, frame.name, frame.names), "timeout")
    return _fail(run, active, phrases.effect_not_observed(ctx.describe, frame.actor, frame.name, frame.names, ctx.robot), "timeout")


def on_adapter_left(seq: int, ctx: Context, active: Active, adapter: str, next_request: int) -> Step_ | None:
    uses = (active.wait is not None and active.wait.adapter == adapter) or any(f.adapter == adapter for f in active.stack)
    if not uses:
        return None
    run = _Run(seq, ctx, active.goal_id, next_request)
    frame = active.stack[-1]
    return _fail(run, active, phrases.adapter_gone(ctx.describe, adapter, frame.name, frame.names), "adapter_gone")
