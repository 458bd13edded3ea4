"""Seed 001 as an engine subsystem: demonstrations by tele-operation, context learning by ANOVA,
explicit and implicit goal selection.

Records it takes (all folds pure; the events they imply go to the outbox, see `engine.fold`):

* `tutor_command` inputs (session scripts: `@tutor <command> <args>`), words joined by `_`:
    demonstrate <Goal_Name>      begin a demonstration of a goal (a fresh network)
    context <Context_Name>       name the context the next tele-operation command starts (optional)
    go_to <thing> | go_to <x> <y> tele-operate "Go to Location" (also explore_and_reach,
                                 move_to_safe_location)
    grip <thing> | release       tele-operate "Grip" (close / open; also grab, open)
    end                          end the demonstration
    learn                        learn every demonstrated goal's contexts (one-way ANOVA)
    prime <thing> ...            pre-activate nodes and select a goal implicitly
    pursue <Goal_Name>           select a goal explicitly (as the utterance below does)
  A tele-operation command is matched to a predefined action by its primitive and whether the
  gripper holds something; a new action (or a new context name) starts the next context.
* `percepts` inputs from the RFID reader (source `rfid` or `sim_rubble`, or any percepts naming a known tag):
  each is one sensor read-out. Object percepts whose id is a tag of the network are the tags
  read; their position is where the reader places the tag (robot position plus the read
  distance), so the distance estimate, and from it the signal strength, travel in the pose. The
  robot's position comes from its agent percept. Every read-out activates the network and,
  during a demonstration, is one sample of the context being taught.
* `command_understood` events with command `pursueGoal(<goal>)` ("Take the rubble from the
  human"): explicit goal selection. The goal's contexts are checked top-down and leading ones
  whose conditions already hold are skipped. (The language subsystem emits this event only when
  "pursueGoal" is in `engine.language.COMMANDS`.)

Events: demonstration_started, context_demonstrated, demonstration_recorded, contexts_learned,
goal_selected, and said for a refusal or an acknowledgement.

Through the engine (when an adapter offers the primitives `goToLocation`, `grip` and `release`,
as `adapters.rubble_adapter` does): a tele-operation command is also a goal for the goal
manager (`goToLocation(self,john)`, `grip(self,stone1)`, `release(self,stone1)`; by "engine",
announce "never"), so the output unit carries it out; and a selected goal is carried out, its
pending contexts one at a time, each context's action as goal-manager goals (see
`engine.contexts.carrying`), the next when the previous succeeded. The subsystem learns a goal's
id by folding the `goal_submitted` event it put in its outbox (the id is that event's sequence
number) and follows `goal_succeeded` / `goal_failed` for it; `facts_changed` for
`holding(<robot>,X)` keeps its belief about the gripper. Its transitions are recorded as
`subsystem_changed` events (subsystem "contexts": context_started, step_chosen, context_done,
goal_done, goal_abandoned); a failure is said with its reason.
"""

from __future__ import annotations

import math
from typing import Any

import msgspec

from engine import world as world_
from engine.contexts import carrying, inference
from engine.contexts.actions import GO_TO, GRIP, PrimitiveCall, Seen, Situation
from engine.contexts.learning import (
    Command, LearningState, begin_demonstration, end_demonstration, initial_learning_state, learn_contexts,
    observe, record_command,
)
from engine.contexts.network import activation_of, load_network
from engine.contexts.rfid import ReaderModel, strength_from_distance
from engine.fold import outbox_decider
from schemas import events, inputs
from schemas.terms import Constant, Predicate, try_parse_term

NAME = "contexts"
READER_SOURCE = "rfid"
READER_SOURCES = (READER_SOURCE, "sim_rubble")  # read-outs even when no tag was read
READER = ReaderModel()
_READERS = frozenset(READER_SOURCES)
NET = load_network()  # the predefined semantic network: a data file shipped with the package

GO_WORDS = ("go_to", "go_to_location", "goto", "explore_and_reach", "move_to_safe_location", "drive_to")
GRIP_WORDS = ("grip", "grab", "grasp", "close")
RELEASE_WORDS = ("release", "open", "let_go", "drop")


class Sighting(msgspec.Struct, frozen=True):
    """Where a tagged thing was last read, and when."""

    node: str
    x: float
    y: float
    time_ns: int


class Selected(msgspec.Struct, frozen=True):
    """The goal selected last: how, by whom, what is still to run and what was skipped."""

    goal: str
    explicit: bool
    by: str
    pending: tuple[str, ...]
    skipped: tuple[str, ...]
    seq: int


class Contexts(msgspec.Struct, frozen=True):
    """The subsystem's projection."""

    learning: LearningState
    robot: tuple[float, float] = (0.0, 0.0)
    holding: str | None = None
    label: str | None = None  # the tutor's name for the context the next command starts
    sightings: tuple[Sighting, ...] = ()
    tables: str = "[]"  # the last contexts_learned tables (JSON text)
    selected: Selected | None = None
    carrying: carrying.Carrying | None = None  # the selected goal being carried out
    teleop: tuple[tuple[int, str, str], ...] = ()  # (goal id, goal, tutor) of tele-operation goals still running
    awaiting: tuple[str, ...] = ()  # purpose ("carry", "teleop <tutor>") of each goal_submitted in the outbox
    outbox: tuple[events.Event, ...] = ()
    outbox_seq: int = 0


def initial() -> Contexts:
    return Contexts(learning=initial_learning_state(NET))


# --- helpers -------------------------------------------------------------------------------
class Refusal(ValueError):
    """A tutor command that cannot be carried out; its text is said to the tutor."""


def _words(args: tuple[str, ...]) -> str:
    return " ".join(a.replace("_", " ") for a in args).strip()


def _node(word: str) -> str:
    """The network node a tutor's word names (node name with `_` for spaces, or a tag), any case."""
    text = word.replace("_", " ")
    if word in NET.tags:
        return NET.tags[word]
    for name in NET.names:
        if name.lower() == text.lower():
            return name
    raise Refusal(f"I do not know {text!r}.")


def _json_safe(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return "inf" if value > 0 else ("-inf" if value < 0 else "nan")
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def _json_text(value: Any) -> str:
    return msgspec.json.encode(_json_safe(value), order="deterministic").decode()


def situation(value: Contexts, time_ns: int, window_ns: int | None = None) -> Situation:
    """What the robot believes now: its position, its gripper, things read within the hold delay
    (or within `window_ns`)."""
    window = NET.delay_ns if window_ns is None else window_ns
    seen = tuple(Seen(s.node, s.x, s.y) for s in value.sightings if time_ns - s.time_ns <= window)
    return Situation(x=value.robot[0], y=value.robot[1], holding=value.holding, seen=seen)


def _demos_of(learning: LearningState, goal: str) -> int:
    return sum(1 for d in learning.demonstrations if d.goal == goal)


# --- tutor commands --------------------------------------------------------------------------
def _robot(state) -> str:
    return getattr(state.get("settings") if state is not None else None, "robot", "self")


def _offered(state):
    """Whether some adapter offers a primitive (by its bus name)."""
    w = state.get(world_.NAME) if state is not None else None
    return lambda name: w is not None and world_.primitive(w, name) is not None


def _submit(value: Contexts, out: list, seq: int, goal: str, purpose: str) -> Contexts:
    """A goal for the goal manager; its id is learned when its goal_submitted is folded."""
    out.append(events.GoalSubmitted(cause=seq, goal=goal, by="engine", announce="never"))
    return msgspec.structs.replace(value, awaiting=value.awaiting + (purpose,))


def _changed(seq: int, change: str, payload: dict) -> events.SubsystemChanged:
    return events.SubsystemChanged(cause=seq, subsystem=NAME, change=change, payload=_json_text(payload))


def _teleop_goal(value: Contexts, call: PrimitiveCall, robot: str) -> str:
    """The goal-manager goal that carries out a tele-operation command ("" for none)."""
    name = carrying.primitive_of(call.primitive, call.close)
    if name == carrying.GO:
        if call.obj is not None:
            return f"{name}({robot},{carrying.entity(call.obj)})"
        if call.x is not None and call.y is not None:
            return f"{name}({robot},{carrying.point_atom(call.x, call.y)})"
        return ""
    thing = call.obj if call.close else value.holding
    return f"{name}({robot},{carrying.entity(thing)})" if thing else ""


def _teleop(value: Contexts, seq: int, time_ns: int, call: PrimitiveCall, state=None,
            by: str = "tutor") -> tuple[Contexts, list]:
    """A tele-operation command: recorded in the demonstration in progress (a new action starts a
    context) and, when an adapter offers its primitive, carried out as a goal-manager goal."""
    out: list = []
    goal = _teleop_goal(value, call, _robot(state))
    submit = bool(goal) and _offered(state)(goal.partition("(")[0])
    if submit and value.carrying is not None:
        raise Refusal(f"I am carrying out {value.carrying.goal}; tele-operate me when I am done.")
    learning = value.learning
    holding_before = value.holding is not None
    if learning.current is not None:
        before = len(learning.current.segments)
        learning = record_command(learning, Command(call=call, time_ns=time_ns, holding=holding_before, context=value.label))
        segs = learning.current.segments if learning.current is not None else ()
        if len(segs) > before:
            last = segs[-1]
            out.append(events.ContextDemonstrated(cause=seq, goal=learning.current.goal, context=last.context,
                                                  action=last.action, primitive=call.primitive))
    holding = value.holding
    if call.primitive == GRIP:
        holding = call.obj if call.close else None
    value = msgspec.structs.replace(value, learning=learning, holding=holding, label=None)
    if submit:
        value = _submit(value, out, seq, goal, f"teleop {by}")
    return value, out


def _go_call(value: Contexts, args: tuple[str, ...]) -> PrimitiveCall:
    if len(args) == 2:
        try:
            return PrimitiveCall(GO_TO, x=float(args[0]), y=float(args[1]))
        except ValueError:
            pass
    if not args:
        raise Refusal("Go where?")
    node = _node("_".join(args))
    seen = {s.node: s for s in value.sightings}
    s = seen.get(node)
    return PrimitiveCall(GO_TO, x=s.x if s else None, y=s.y if s else None, obj=node)


def _carry_out(value: Contexts, seq: int, time_ns: int, goal: str, pending: tuple[str, ...], by: str,
               state, out: list) -> Contexts:
    """Begin carrying out a selected goal through the goal manager (see `engine.contexts.carrying`)."""
    missing = carrying.missing_primitives(_offered(state))
    if pending and missing:
        out.append(events.Said(cause=seq, text=f"I cannot carry out {goal}: nothing here offers {', '.join(missing)}.", to=by))
        return value
    plan = carrying.begin(NET, value.learning, goal, pending, situation(value, time_ns, carrying.ATTENTION_MEMORY_NS), _robot(state))
    return _follow(value, seq, plan, by, out)


def _follow(value: Contexts, seq: int, plan: carrying.Plan, by: str, out: list) -> Contexts:
    """Record a carrying-out plan's transitions, submit its goal, say what it says."""
    for change, payload in plan.notes:
        out.append(_changed(seq, change, payload))
    value = msgspec.structs.replace(value, carrying=plan.carrying)
    if plan.step:
        value = _submit(value, out, seq, plan.step, "carry")
    if plan.said:
        out.append(events.Said(cause=seq, text=plan.said, to=by))
    return value


def select_explicit(value: Contexts, seq: int, time_ns: int, request: str, by: str, state=None) -> tuple[Contexts, list]:
    """Explicit goal determination: only the named goal's contexts, leading satisfied ones skipped."""
    learning = value.learning
    goal = inference.goal_from_request(learning, request)
    if goal is None:
        known = ", ".join(g.name for g in learning.goals) or "nothing yet"
        return value, [events.Said(cause=seq, text=f"I have not learned to {request}. I know: {known}.", to=by)]
    if value.carrying is not None:
        return value, [events.Said(cause=seq, text=f"I am already carrying out {value.carrying.goal}.", to=by)]
    contexts = next(g.contexts for g in learning.goals if g.name == goal)
    pending = inference.pending_contexts(NET, learning, goal, situation(value, time_ns))
    skipped = tuple(c for c in contexts if c not in pending)
    chosen = Selected(goal=goal, explicit=True, by=by, pending=pending, skipped=skipped, seq=seq)
    out = [events.GoalSelected(cause=seq, goal=goal, explicit=True, by=by, contexts=contexts, pending=pending, skipped=skipped),
           events.Said(cause=seq, text="Ok.", to=by)]
    value = _carry_out(msgspec.structs.replace(value, selected=chosen), seq, time_ns, goal, pending, by, state, out)
    return value, out


def select_implicit(value: Contexts, seq: int, time_ns: int, nodes: tuple[str, ...], by: str, state=None) -> tuple[Contexts, list]:
    """Implicit goal determination after priming: the goal of the most activated context."""
    learning = value.learning
    if value.carrying is not None:
        return value, [events.Said(cause=seq, text=f"I am already carrying out {value.carrying.goal}.", to=by)]
    network = inference.prime(NET, learning.network, nodes, max(time_ns, learning.network.time_ns))
    learning = msgspec.structs.replace(learning, network=network)
    sel = inference.select_goal(NET, learning, network, network.time_ns)
    value = msgspec.structs.replace(value, learning=learning)
    scores = _json_text({g: round(s, 9) for g, s in sel.goal_scores})
    if sel.goal is None:
        return value, [events.GoalSelected(cause=seq, goal="", explicit=False, by=by, scores=scores),
                       events.Said(cause=seq, text="Nothing I have learned comes to mind.", to=by)]
    contexts = next(g.contexts for g in learning.goals if g.name == sel.goal)
    pending = inference.pending_contexts(NET, learning, sel.goal, situation(value, time_ns))
    skipped = tuple(c for c in contexts if c not in pending)
    chosen = Selected(goal=sel.goal, explicit=False, by=by, pending=pending, skipped=skipped, seq=seq)
    out = [events.GoalSelected(cause=seq, goal=sel.goal, explicit=False, by=by, contexts=contexts, pending=pending,
                               skipped=skipped, scores=scores)]
    value = _carry_out(msgspec.structs.replace(value, selected=chosen), seq, time_ns, sel.goal, pending, by, state, out)
    return value, out


def _learn(value: Contexts, seq: int) -> tuple[Contexts, list]:
    if value.learning.current is not None:
        raise Refusal("I am still recording a demonstration; end it first.")
    if not value.learning.demonstrations:
        raise Refusal("I have seen no demonstration yet.")
    try:
        learning, tables = learn_contexts(NET, value.learning)
    except ValueError as err:
        raise Refusal(f"I cannot learn yet: {err}.") from None
    names = tuple(tb["context"] for tb in tables)
    goals = tuple(sorted({tb["goal"] for tb in tables}))
    cut = tuple(f"{tb['context']}: {r['node']}" for tb in tables for r in tb["rows"] if not r["kept"])
    text = _json_text(tables)
    return (msgspec.structs.replace(value, learning=learning, tables=text),
            [events.ContextsLearned(cause=seq, goals=goals, contexts=names, disconnected=cut, tables=text)])


def _command(value: Contexts, seq: int, time_ns: int, command: str, args: tuple[str, ...], by: str,
             state=None) -> tuple[Contexts, list]:
    learning = value.learning
    if command in ("demonstrate", "begin_demonstration", "start_demonstration", "begin"):
        goal = _words(args)
        if not goal:
            raise Refusal("Which goal do you demonstrate?")
        if learning.current is not None:
            raise Refusal(f"I am already recording a demonstration of {learning.current.goal}.")
        learning = begin_demonstration(NET, learning, goal, time_ns)
        return (msgspec.structs.replace(value, learning=learning, label=None),
                [events.DemonstrationStarted(cause=seq, goal=goal, number=_demos_of(learning, goal) + 1, by=by)])
    if command in ("context", "label"):
        name = _words(args)
        if not name:
            raise Refusal("Which context?")
        return msgspec.structs.replace(value, label=name), []
    if command in GO_WORDS:
        return _teleop(value, seq, time_ns, _go_call(value, args), state, by)
    if command in GRIP_WORDS:
        if not args:
            raise Refusal("Grip what?")
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=_node("_".join(args)), close=True), state, by)
    if command in RELEASE_WORDS:
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=value.holding, close=False), state, by)
    if command in ("end", "end_demonstration", "stop_demonstration", "done"):
        demo = learning.current
        if demo is None:
            raise Refusal("I am not recording a demonstration.")
        learning = end_demonstration(learning, time_ns)
        return (msgspec.structs.replace(value, learning=learning, label=None),
                [events.DemonstrationRecorded(cause=seq, goal=demo.goal, number=_demos_of(learning, demo.goal),
                                              contexts=tuple(s.context for s in demo.segments),
                                              samples=tuple(len(s.samples) for s in demo.segments))])
    if command in ("learn", "learn_contexts"):
        return _learn(value, seq)
    if command == "prime":
        if not args:
            raise Refusal("Prime with what?")
        return select_implicit(value, seq, time_ns, tuple(sorted({_node(a) for a in args})), by, state)
    if command in ("pursue", "pursue_goal"):
        return select_explicit(value, seq, time_ns, _words(args), by, state)
    raise Refusal(f"I do not know the tele-operation command {command!r}.")


# --- folds -----------------------------------------------------------------------------------
def _tutor(value: Contexts, seq: int, time_ns: int, record: inputs.Input, state) -> Contexts:
    body: inputs.TutorCommand = record.body
    try:
        value, out = _command(value, seq, time_ns, body.command.lower(), tuple(body.args), record.source, state)
    except ValueError as err:  # a Refusal, or a command the learning state cannot take: said, never raised
        out = [events.Said(cause=seq, text=str(err), to=record.source)]
    return msgspec.structs.replace(value, outbox=tuple(out), outbox_seq=seq)


def _percepts(value: Contexts, seq: int, time_ns: int, record: inputs.Input, state) -> Contexts:
    body: inputs.Percepts = record.body
    if record.source not in READER_SOURCES:
        tags = NET.tags
        for o in body.objects:
            if o.id in tags:
                break
        else:
            return value  # the hot path: percepts that carry no identity tags
    tagged = sorted((o for o in body.objects if o.id in NET.tags), key=lambda o: o.id)
    settings = state.get("settings") if state is not None else None
    robot_id = getattr(settings, "robot", "self")
    robot = value.robot
    mine = [a for a in body.agents if a.id == robot_id] or sorted((a for a in body.agents if a.kind == "robot"), key=lambda a: a.id)
    if mine:
        robot = (float(mine[0].pose[0]), float(mine[0].pose[1]))
    reads: dict[str, float] = {}
    seen = {s.node: s for s in value.sightings}
    for o in tagged:
        node = NET.tags[o.id]
        x, y = float(o.pose[0]), float(o.pose[1])
        strength = strength_from_distance(math.hypot(x - robot[0], y - robot[1]), READER)
        reads[node] = max(reads.get(node, 0.0), strength)
        seen[node] = Sighting(node, x, y, time_ns)
    learning = value.learning
    if time_ns >= learning.network.time_ns:
        learning = observe(NET, learning, dict(sorted(reads.items())), time_ns)
    return msgspec.structs.replace(value, learning=learning, robot=robot, sightings=tuple(seen[k] for k in sorted(seen)))


def _percepts_run(value: Contexts, run, state) -> Contexts:
    """`_percepts` for each percepts of a run; a run with no reader and no tag changes nothing."""
    first = _first_read(run)
    if first is None:
        return value
    for seq, time_ns, record in run[first:]:
        value = _percepts(value, seq, time_ns, record, state)
    return value


def _first_read(run) -> int | None:
    """The index of the first percepts in the run from a reader or with a tagged object."""
    tags = NET.tags
    if _READERS.isdisjoint({r.source for _, _, r in run}) and tags.keys().isdisjoint(
            {o.id for _, _, r in run for o in r.body.objects}):
        return None  # the common run: nothing for the network
    for i, (_, _, record) in enumerate(run):
        if record.source in _READERS or any(o.id in tags for o in record.body.objects):
            return i
    return None


def _understood(value: Contexts, seq: int, time_ns: int, event: events.CommandUnderstood, state) -> Contexts:
    term = try_parse_term(event.command)
    if not isinstance(term, Predicate) or term.name != "pursueGoal" or term.arity != 1:
        return value  # a command for another subsystem
    value, out = select_explicit(value, seq, time_ns, str(term.args[0]).replace("_", " "), event.speaker, state)
    return msgspec.structs.replace(value, outbox=tuple(out), outbox_seq=seq)


def _goal_submitted(value: Contexts, seq: int, time_ns: int, event: events.GoalSubmitted, state) -> Contexts:
    """One of our goals reached the goal manager: its id is this event's sequence number."""
    if not value.awaiting or event.cause != value.outbox_seq or event not in value.outbox:
        return value
    purpose, awaiting = value.awaiting[0], value.awaiting[1:]
    if purpose == "carry" and value.carrying is not None and value.carrying.step == event.goal:
        return msgspec.structs.replace(value, awaiting=awaiting, carrying=msgspec.structs.replace(value.carrying, goal_id=seq))
    if purpose.startswith("teleop "):
        tutor = purpose.partition(" ")[2]
        return msgspec.structs.replace(value, awaiting=awaiting, teleop=value.teleop + ((seq, event.goal, tutor),))
    return msgspec.structs.replace(value, awaiting=awaiting)


def _who(value: Contexts) -> str:
    sel = value.selected
    return sel.by if sel is not None else ""


def _goal_ended(value: Contexts, seq: int, time_ns: int, event, state) -> Contexts:
    """A goal-manager goal ended: a tele-operation's (a failure is said), or the carrying out's next step."""
    ok = isinstance(event, events.GoalSucceeded)
    ongoing = {goal_id: (goal, tutor) for goal_id, goal, tutor in value.teleop}
    if event.goal_id in ongoing:
        goal, tutor = ongoing.pop(event.goal_id)
        value = msgspec.structs.replace(value, teleop=tuple((k, *ongoing[k]) for k in sorted(ongoing)))
        if ok:
            return value
        if goal.startswith(carrying.TAKE + "("):
            value = msgspec.structs.replace(value, holding=None)  # the grip did not close on it
        text = f"I could not do that: {event.reason.strip().rstrip('.')}."
        return msgspec.structs.replace(value, outbox=(events.Said(cause=seq, text=text, to=tutor),), outbox_seq=seq)
    c = value.carrying
    if c is None or c.goal_id != event.goal_id or c.goal_id == 0:
        return value
    if ok:
        plan = carrying.on_succeeded(NET, value.learning, c, situation(value, time_ns, carrying.ATTENTION_MEMORY_NS), _robot(state))
    else:
        plan = carrying.on_failed(c, event.reason)
    out: list = []
    value = _follow(value, seq, plan, _who(value), out)
    return msgspec.structs.replace(value, outbox=tuple(out), outbox_seq=seq)


def _node_of(entity: str) -> str | None:
    """The network node a term constant names (safe_sign -> Safe Sign, a tag -> its node), or None."""
    if entity in NET.tags:
        return NET.tags[entity]
    for name in NET.names:
        if carrying.entity(name) == entity or name == entity:
            return name
    return None


def _held(fact: str, robot: str) -> str | None:
    term = try_parse_term(fact)
    if isinstance(term, Predicate) and term.name == "holding" and term.arity == 2 and str(term.args[0]) == robot \
            and isinstance(term.args[1], Constant):
        return str(term.args[1])
    return None


def _facts(value: Contexts, seq: int, time_ns: int, event: events.FactsChanged, state) -> Contexts:
    """What the simulation observed of the gripper: holding(<robot>, X) added or removed."""
    robot = _robot(state)
    holding = value.holding
    for fact in event.removed:  # things the network does not know (a knife on a table) are not its business
        thing = _held(fact, robot)
        if thing is not None and _node_of(thing) is not None:
            holding = None
    for fact in event.added:
        thing = _held(fact, robot)
        if thing is not None and _node_of(thing) is not None:
            holding = _node_of(thing)
    return value if holding == value.holding else msgspec.structs.replace(value, holding=holding)


def busy(value: Contexts) -> bool:
    """Carrying out a goal (its goal-manager goals follow one another without a gap)."""
    return value.carrying is not None


def running(value: Contexts) -> bool:
    return value.carrying is not None


FOLDS = {
    inputs.TutorCommand: _tutor,
    inputs.Percepts: _percepts,
    events.CommandUnderstood: _understood,
    events.GoalSubmitted: _goal_submitted,
    events.GoalSucceeded: _goal_ended,
    events.GoalFailed: _goal_ended,
    events.FactsChanged: _facts,
}
RUN_FOLDS = {inputs.Percepts: _percepts_run}
DECIDERS = {t: outbox_decider(NAME) for t in (inputs.TutorCommand, events.CommandUnderstood, events.GoalSucceeded,
                                               events.GoalFailed)}


# --- view ------------------------------------------------------------------------------------
def state_view(value: Contexts) -> dict:
    """`teachbus state --json`: learned contexts (with their ANOVA rows) and seed-001 goals."""
    tables = {tb["context"]: tb for tb in msgspec.json.decode(value.tables.encode())}
    contexts = {}
    for c in value.learning.contexts:
        tb = tables.get(c.name, {})
        contexts[c.name] = {
            "goal": tb.get("goal"),
            "action": c.action,
            "attention": c.attention,
            "demonstrations": c.demonstrations,
            "samples": tb.get("samples", []),
            "F_crit": tb.get("F_crit"),
            "kept": {n: w for n, w in c.kept},
            "disconnected": list(c.disconnected),
            "anova": {r["node"]: {k: r[k] for k in ("BG", "WG", "T", "BDF", "WDF", "TDF", "F", "F_crit", "kept", "weight")}
                      for r in tb.get("rows", [])},
        }
    demos: dict[str, int] = {}
    for d in value.learning.demonstrations:
        demos[d.goal] = demos.get(d.goal, 0) + 1
    sel = value.selected
    current = value.learning.current
    return {
        "contexts": contexts,
        "seed001_goals": {
            "learned": {g.name: list(g.contexts) for g in value.learning.goals},
            "demonstrations": dict(sorted(demos.items())),
            "recording": None if current is None else {"goal": current.goal,
                                                       "contexts": [s.context for s in current.segments]},
            "selected": None if sel is None else {"goal": sel.goal, "explicit": sel.explicit, "by": sel.by,
                                                  "pending": list(sel.pending), "skipped": list(sel.skipped)},
            "carrying": None if value.carrying is None else {
                "goal": value.carrying.goal, "remaining": list(value.carrying.remaining), "done": list(value.carrying.done),
                "phase": value.carrying.phase, "step": value.carrying.step, "goal_id": value.carrying.goal_id},
            "holding": value.holding,
            "activation": {k: round(v, 4) for k, v in activation_of(NET, value.learning.network).items()},
        },
    }
