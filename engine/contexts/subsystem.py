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
* `percepts` inputs from the RFID reader (source `rfid`, or any percepts naming a known tag):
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
"""

from __future__ import annotations

import math
from typing import Any

import msgspec

from engine.contexts import inference
from engine.contexts.actions import GO_TO, GRIP, PrimitiveCall, Seen, Situation
from engine.contexts.learning import (
    Command, LearningState, begin_demonstration, end_demonstration, initial_learning_state, learn_contexts,
    observe, record_command,
)
from engine.contexts.network import activation_of, load_network
from engine.contexts.rfid import ReaderModel, strength_from_distance
from engine.fold import outbox_decider
from schemas import events, inputs
from schemas.terms import Predicate, try_parse_term

NAME = "contexts"
READER_SOURCE = "rfid"
READER = ReaderModel()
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


def situation(value: Contexts, time_ns: int) -> Situation:
    """What the robot believes now: its position, its gripper, things read within the hold delay."""
    seen = tuple(Seen(s.node, s.x, s.y) for s in value.sightings if time_ns - s.time_ns <= NET.delay_ns)
    return Situation(x=value.robot[0], y=value.robot[1], holding=value.holding, seen=seen)


def _demos_of(learning: LearningState, goal: str) -> int:
    return sum(1 for d in learning.demonstrations if d.goal == goal)


# --- tutor commands --------------------------------------------------------------------------
def _teleop(value: Contexts, seq: int, time_ns: int, call: PrimitiveCall) -> tuple[Contexts, list]:
    out: list = []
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
    return msgspec.structs.replace(value, learning=learning, holding=holding, label=None), out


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


def select_explicit(value: Contexts, seq: int, time_ns: int, request: str, by: str) -> tuple[Contexts, list]:
    """Explicit goal determination: only the named goal's contexts, leading satisfied ones skipped."""
    learning = value.learning
    goal = inference.goal_from_request(learning, request)
    if goal is None:
        known = ", ".join(g.name for g in learning.goals) or "nothing yet"
        return value, [events.Said(cause=seq, text=f"I have not learned to {request}. I know: {known}.", to=by)]
    contexts = next(g.contexts for g in learning.goals if g.name == goal)
    pending = inference.pending_contexts(NET, learning, goal, situation(value, time_ns))
    skipped = tuple(c for c in contexts if c not in pending)
    chosen = Selected(goal=goal, explicit=True, by=by, pending=pending, skipped=skipped, seq=seq)
    out = [events.GoalSelected(cause=seq, goal=goal, explicit=True, by=by, contexts=contexts, pending=pending, skipped=skipped),
           events.Said(cause=seq, text="Ok.", to=by)]
    return msgspec.structs.replace(value, selected=chosen), out


def select_implicit(value: Contexts, seq: int, time_ns: int, nodes: tuple[str, ...], by: str) -> tuple[Contexts, list]:
    """Implicit goal determination after priming: the goal of the most activated context."""
    learning = value.learning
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
    return msgspec.structs.replace(value, selected=chosen), [
        events.GoalSelected(cause=seq, goal=sel.goal, explicit=False, by=by, contexts=contexts, pending=pending,
                            skipped=skipped, scores=scores)]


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


def _command(value: Contexts, seq: int, time_ns: int, command: str, args: tuple[str, ...], by: str) -> tuple[Contexts, list]:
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
        return _teleop(value, seq, time_ns, _go_call(value, args))
    if command in GRIP_WORDS:
        if not args:
            raise Refusal("Grip what?")
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=_node("_".join(args)), close=True))
    if command in RELEASE_WORDS:
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=value.holding, close=False))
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
        return select_implicit(value, seq, time_ns, tuple(sorted({_node(a) for a in args})), by)
    if command in ("pursue", "pursue_goal"):
        return select_explicit(value, seq, time_ns, _words(args), by)
    raise Refusal(f"I do not know the tele-operation command {command!r}.")


# --- folds -----------------------------------------------------------------------------------
def _tutor(value: Contexts, seq: int, time_ns: int, record: inputs.Input, state) -> Contexts:
    body: inputs.TutorCommand = record.body
    try:
        value, out = _command(value, seq, time_ns, body.command.lower(), tuple(body.args), record.source)
    except ValueError as err:  # a Refusal, or a command the learning state cannot take: said, never raised
        out = [events.Said(cause=seq, text=str(err), to=record.source)]
    return msgspec.structs.replace(value, outbox=tuple(out), outbox_seq=seq)


def _percepts(value: Contexts, seq: int, time_ns: int, record: inputs.Input, state) -> Contexts:
    body: inputs.Percepts = record.body
    tagged = sorted((o for o in body.objects if o.id in NET.tags), key=lambda o: o.id)
    if record.source != READER_SOURCE and not tagged:
        return value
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


def _understood(value: Contexts, seq: int, time_ns: int, event: events.CommandUnderstood, state) -> Contexts:
    term = try_parse_term(event.command)
    if not isinstance(term, Predicate) or term.name != "pursueGoal" or term.arity != 1:
        return value  # a command for another subsystem
    value, out = select_explicit(value, seq, time_ns, str(term.args[0]).replace("_", " "), event.speaker)
    return msgspec.structs.replace(value, outbox=tuple(out), outbox_seq=seq)


FOLDS = {inputs.TutorCommand: _tutor, inputs.Percepts: _percepts, events.CommandUnderstood: _understood}
DECIDERS = {inputs.TutorCommand: outbox_decider(NAME), events.CommandUnderstood: outbox_decider(NAME)}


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
            "holding": value.holding,
            "activation": {k: round(v, 4) for k, v in activation_of(NET, value.learning.network).items()},
        },
    }
