"""Seed 001 as an engine subsystem: demonstrations by tele-operation, context learning by ANOVA,
explicit and implicit goal selection.

Deciders (they do the work: spreading activation, ANOVA, goal inference, carrying-out plans)
take these records and return events:

* `tutor_command` inputs (session scripts: `@tutor <command> <args>`), words joined by `_`:
    demonstrate <Goal_Name>      begin a demonstration of a goal (a fresh network): demonstration_started
    context <Context_Name>       name the context the next tele-operation command starts (optional): context_named
    go_to <thing> | go_to <x> <y> tele-operate "Go to Location" (also explore_and_reach,
                                 move_to_safe_location): context_demonstrated (when a new
                                 context began), teleoperated, and the goal_submitted below
    grip <thing> | release       tele-operate "Grip" (close / open; also grab, open): the same
    end                          end the demonstration: demonstration_recorded
    learn                        learn every demonstrated goal's contexts (one-way ANOVA): contexts_learned,
                                 with the learned contexts and goals, so folding it needs no ANOVA.
                                 Each context learns from the demonstrations that showed it (one
                                 cut short adds nothing after its end); a goal shown once, whose
                                 demonstrations disagree, or with a context shown once is not
                                 learned (`not_learned`, and said); a context learned without an
                                 object of attention is said, and its goal never carried out
    prime <thing> ... [strength] pre-activate nodes (as strongly as `strength`, 0-1, default 1) and
                                 select a goal implicitly: goal_selected with the network after
                                 priming, and the carrying out (below)
    pursue <Goal_Name>           select a goal explicitly (as the utterance below does)
  A tele-operation command is matched to a predefined action by its primitive and whether the
  gripper holds something; a new action (or a new context name) starts the next context, except
  that gripping again what was just let go of during a move takes the release back (`teleoperated`
  with `undoes`) and the move goes on. A
  command that cannot be taken is refused with a `said`.
* `percepts` inputs from the RFID reader (source `rfid` or `sim_rubble`): each is one sensor
  read-out, answered by network_activated (the network after spreading activation, the robot's
  position, the sightings). Object percepts whose id is a tag of the network are the tags read;
  their position is where the reader places the tag (robot position plus the read distance), so
  the distance estimate, and from it the signal strength, travel in the pose. The robot's
  position comes from its agent percept. During a demonstration, every activation is also one
  sample of the context being taught (the fold records it). Percepts from other sources are not
  the reader's and change nothing here.
* `command_understood` events with command `pursueGoal(<goal>)` ("Take the rubble from the
  human"): explicit goal selection. The goal's contexts are checked top-down and leading ones
  whose conditions already hold are skipped. Asked while another goal is carried out, its
  context takes over: the running step is cut short (below) and the other goal given up.
* `goal_succeeded` / `goal_failed` of its own goals: the next step of carrying out, or a
  tele-operation's failure said with its reason; a step it cut short ends cancelled and the
  next context is chosen from what holds then.
* `facts_changed` for `holding(<robot>,X)`: holding_believed, when it changes what the robot
  believes its gripper holds.

Through the engine (when an adapter offers the primitives `goToLocation`, `grip` and `release`,
as `adapters.rubble_adapter` does): a tele-operation command is also a goal for the goal
manager (`goToLocation(self,john)`, `grip(self,stone1)`, `release(self,stone1)`; by "engine",
announce "never", requester "contexts", purpose a `Teleoperation` by the tutor), so the output unit carries it
out; and a selected goal is carried out, its pending contexts one at a time, each context's
action as goal-manager goals (see `engine.contexts.carrying`; purpose "carry"), the next when
the previous succeeded. Its transitions are context_started, context_step_chosen, context_done,
carrying_done and carrying_abandoned, each followed by carrying_updated when the goal being
carried out changed; a failure is said with its reason. At every read-out of the reader while
a goal is carried out, the running context's conditions are checked again
(`carrying.check`): a result unlike the last is a context_checked event; a move whose gripper
came out empty is given up at once; when a result that has held for three read-outs shows the
context's effect already holds, its object of attention gone, or one turned up while strolling
(`carrying.preemption`), the step is cut short: context_preempted, then goal_cancel_requested,
which the goal manager honours as it honours "stop" (the adapter stops the robot at its next
tick; the goal ends cancelled), and on that goal_failed the next step or context is chosen.

Folds take only events and record what they say (see `engine.fold`): the `contexts` value
folded from a journal's events alone is the live engine's, and folding runs no ANOVA, no
spreading activation and reads no data file. A goal's id is the sequence number of the
goal_submitted that names this subsystem as its requester.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from typing import Any, get_args

import msgspec

from common.points import point_name
from engine import fold
from engine import world as world_
from engine.contexts import carrying, inference, learning as learning_
from engine.contexts.actions import ACTIONS, GO_TO, GRIP, PrimitiveCall, Seen, Situation
from engine.contexts.learning import Command, LearningState, next_context
from engine.contexts.network import Network, activate, load_network
from engine.contexts.projection import CARRY, FOLDS, NAME, PROJECTION, Contexts
from engine.contexts.rfid import ReaderModel, strength_from_distance
from engine.settings import Settings
from engine.wording.said import say
from schemas import events, inputs
from schemas.commands import ContextCommandName
from schemas.contexts import ContextTable, Disconnected, NotLearned, Sighting
from schemas.execution import Purpose, Teleoperation
from schemas.terms import Constant, Predicate, Term

READER_SOURCE = "rfid"
READER_SOURCES = (READER_SOURCE, "sim_rubble")  # read-outs even when no tag was read
READER = ReaderModel()
_READERS = frozenset(READER_SOURCES)

GO_WORDS = ("go_to", "go_to_location", "goto", "explore_and_reach", "move_to_safe_location", "drive_to")
GRIP_WORDS = ("grip", "grab", "grasp", "close")
RELEASE_WORDS = ("release", "open", "let_go", "drop")

# --- helpers -------------------------------------------------------------------------------
@functools.cache
def semantic_network() -> Network:
    """The predefined semantic network (a data file shipped with the package), compiled when a
    decider first needs it."""
    return load_network()


class Refusal(ValueError):
    """A tutor command that cannot be carried out; its text is said to the tutor."""


def _words(args: tuple[str, ...]) -> str:
    return " ".join(a.replace("_", " ") for a in args).strip()


def _node(word: str) -> str:
    """The network node a tutor's word names (node name with `_` for spaces, or a tag), any case."""
    text = word.replace("_", " ")
    if word in semantic_network().tags:
        return semantic_network().tags[word]
    for name in semantic_network().names:
        if name.lower() == text.lower():
            return name
    raise Refusal(f"I do not know {text!r}.")


def _infinite_as_text(value: Any) -> Any:
    """The learning's tables with an infinite F as "inf", which JSON has no number for."""
    if isinstance(value, float) and math.isinf(value) and value > 0:
        return "inf"
    if isinstance(value, dict):
        return {k: _infinite_as_text(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_infinite_as_text(v) for v in value]
    return value


def _typed_tables(tables: list[dict[str, Any]]) -> tuple[ContextTable, ...]:
    return msgspec.convert(_infinite_as_text(tables), tuple[ContextTable, ...])


def _names_if_new(value: Contexts) -> tuple[str, ...]:
    """The network's node names for an event that carries a network, when the journal has not
    named them so yet (the session's first activation, or a resumed journal of another network)."""
    names = semantic_network().names
    return () if value.learning.names == names else names


def situation(value: Contexts, time_ns: int, window_ns: int | None = None) -> Situation:
    """What the robot believes now: its position, its gripper, things read within the hold delay
    (or within `window_ns`)."""
    window = semantic_network().delay_ns if window_ns is None else window_ns
    seen = tuple(Seen(s.node, s.x, s.y) for s in value.sightings if time_ns - s.time_ns <= window)
    return Situation(x=value.robot[0], y=value.robot[1], holding=value.holding, seen=seen)


def _demos_of(learning: LearningState, goal: str) -> int:
    return sum(1 for d in learning.demonstrations if d.goal == goal)


def _offered(state):
    """Whether some adapter offers a primitive (by its bus name)."""
    w = state.world
    return lambda name: world_.primitive(w, name) is not None


def _submit(seq: int, goal: Term, purpose: Purpose) -> events.GoalSubmitted:
    """A goal for the goal manager; its id is learned when this goal_submitted is folded."""
    return events.GoalSubmitted(cause=seq, goal=goal, by="engine", announce="never", requester=NAME, purpose=purpose)


# --- tutor commands --------------------------------------------------------------------------
def _teleop_goal(value: Contexts, call: PrimitiveCall, robot: str) -> Predicate | None:
    """The goal-manager goal that carries out a tele-operation command (None for none)."""
    name = carrying.primitive_of(call.primitive, call.close)
    if name == carrying.GO:
        if call.obj is not None:
            return carrying.goal_of(name, robot, carrying.entity(call.obj))
        if call.x is not None and call.y is not None:
            return carrying.goal_of(name, robot, point_name(call.x, call.y))
        return None
    thing = call.obj if call.close else value.holding
    return carrying.goal_of(name, robot, carrying.entity(thing)) if thing else None


def _teleop(value: Contexts, seq: int, time_ns: int, call: PrimitiveCall, state, robot: str, by: str = "tutor") -> list:
    """A tele-operation command: recorded in the demonstration in progress (a new action starts a
    context) and, when an adapter offers its primitive, carried out as a goal-manager goal."""
    out: list = []
    goal = _teleop_goal(value, call, robot)
    submit = goal is not None and _offered(state)(goal.name)
    if submit and value.carrying is not None:
        raise Refusal(f"I am carrying out {value.carrying.goal}; tele-operate me when I am done.")
    learning = value.learning
    undoes = _undone_release(value, call)
    if learning.current is not None and not undoes:
        begun = next_context(learning, Command(call=call, time_ns=time_ns, holding=value.holding is not None,
                                               context=value.label))
        if begun is not None:
            context, action = begun
            out.append(events.ContextDemonstrated(cause=seq, goal=learning.current.goal, context=context,
                                                  action=action, primitive=call.primitive))
    holding, released = value.holding, None
    if call.primitive == GRIP:
        holding = call.obj if call.close else None
        released = None if call.close else value.holding
    out.append(events.Teleoperated(cause=seq, primitive=call.primitive, holding=holding, released=released, undoes=undoes))
    if submit:
        out.append(_submit(seq, goal, Teleoperation(by)))
    return out


def _undone_release(value: Contexts, call: PrimitiveCall) -> str:
    """A wrong step the tutor takes back ("" none): gripping again, with no new context named,
    what the last command let go of while a move was being taught. The release and the grip then
    belong to the move in progress instead of beginning a Grab and a second move."""
    demo = value.learning.current
    if (call.primitive != GRIP or not call.close or value.released is None or call.obj != value.released
            or value.label is not None or demo is None or not demo.segments):
        return ""
    return f"release of {call.obj}" if ACTIONS[demo.segments[-1].action].holding else ""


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


def _follow(value: Contexts, seq: int, plan: carrying.Plan, by: str, out: list) -> None:
    """A carrying-out plan's transitions, the goal being carried out if it changed, its goal to
    submit, and what it says."""
    out.extend(msgspec.structs.replace(note, cause=seq) for note in plan.notes)
    if plan.carrying != value.carrying:
        out.append(events.CarryingUpdated(cause=seq, carrying=plan.carrying))
    if plan.step is not None:
        out.append(_submit(seq, plan.step, CARRY))
    if plan.said:
        out.append(say(seq, plan.said, by))


def _carry_out(value: Contexts, seq: int, time_ns: int, goal: str, pending: tuple[str, ...], by: str,
               state, robot: str, out: list) -> None:
    """Begin carrying out a selected goal through the goal manager (see `engine.contexts.carrying`)."""
    missing = carrying.missing_primitives(_offered(state))
    if pending and missing:
        out.append(say(seq, f"I cannot carry out {goal}: nothing here offers {', '.join(missing)}.", by))
        return
    plan = carrying.begin(semantic_network(), value.learning, goal, pending, situation(value, time_ns, carrying.ATTENTION_MEMORY_NS), robot)
    _follow(value, seq, plan, by, out)


def select_explicit(value: Contexts, seq: int, time_ns: int, request: str, by: str, state, robot: str) -> list:
    """Explicit goal determination: only the named goal's contexts, leading satisfied ones skipped."""
    learning = value.learning
    goal = inference.goal_from_request(learning, request)
    if goal is None:
        known = ", ".join(g.name for g in learning.goals) or "nothing yet"
        return [say(seq, f"I have not learned to {request}. I know: {known}.", by)]
    contexts = next(g.contexts for g in learning.goals if g.name == goal)
    pending = inference.pending_contexts(semantic_network(), learning, goal, situation(value, time_ns))
    running = value.carrying
    if running is not None:
        refusal = _switch_refusal(value, goal, pending)
        if refusal:
            return [say(seq, refusal, by)]
    skipped = tuple(c for c in contexts if c not in pending)
    out: list = [events.GoalSelected(cause=seq, goal=goal, explicit=True, by=by, contexts=contexts, pending=pending,
                                     skipped=skipped)]
    if not learning_.unattended(learning, pending):  # else the carrying out says at once why it will not
        out.append(say(seq, "Ok.", by))
    if running is not None:  # another goal's context is to run now: the running step is cut short first
        out.extend(_preempt(seq, running, "other_goal", next_goal=goal))
    else:
        _carry_out(value, seq, time_ns, goal, pending, by, state, robot, out)
    return out


def _switch_refusal(value: Contexts, goal: str, pending: tuple[str, ...]) -> str:
    """Why a goal asked for while another is carried out cannot take over now ("" it can): the
    same goal, a grip or release under way, or a gripper unlike the one its first context needs."""
    c = value.carrying
    if goal == c.goal:
        return f"I am already carrying out {c.goal}."
    refusal = learning_.unattended_refusal(value.learning, pending)
    if refusal:  # it would not run: the running goal is not given up for it
        return f"{refusal}."
    if c.phase not in carrying.PREEMPTIBLE or c.goal_id == 0 or _preempting(value, c.goal_id):
        return f"I am in the middle of {c.remaining[0]} of {c.goal}; ask me again in a moment."
    if pending:
        needs_load = ACTIONS[_context_named_in(value, pending[0]).action].holding
        if needs_load != (value.holding is not None):
            held = f"while I hold {value.holding}" if value.holding else "with nothing in my gripper"
            return f"I am carrying out {c.goal} and cannot begin {goal} {held}."
    return ""


def _context_named_in(value: Contexts, name: str):
    return next(c for c in value.learning.contexts if c.name == name)


def _priming(args: tuple[str, ...]) -> tuple[tuple[str, ...], float]:
    """`prime <thing> ... [strength]`: the things shown and how strongly (0 < strength <= 1, default 1)."""
    strength = 1.0
    if args:
        try:
            strength = float(args[-1])
        except ValueError:
            strength = 1.0
        else:
            args = args[:-1]
            if not 0.0 < strength <= 1.0:
                raise Refusal(f"A priming strength is more than 0 and at most 1, not {strength:g}.")
    if not args:
        raise Refusal("Prime with what?")
    return args, strength


def select_implicit(value: Contexts, seq: int, time_ns: int, nodes: tuple[str, ...], by: str, state, robot: str,
                    strength: float = 1.0) -> list:
    """Implicit goal determination after priming (`strength` of the things shown): the goal of the
    most activated context."""
    learning = value.learning
    if value.carrying is not None:
        return [say(seq, f"I am already carrying out {value.carrying.goal}.", by)]
    network = inference.prime(semantic_network(), learning.network, nodes, max(time_ns, learning.network.time_ns), strength)
    learning = msgspec.structs.replace(learning, network=network)
    sel = inference.select_goal(semantic_network(), learning, network, network.time_ns)
    value = msgspec.structs.replace(value, learning=learning)
    scores = {g: round(s, 9) for g, s in sel.goal_scores}
    names = _names_if_new(value)
    if sel.goal is None:
        return [events.GoalSelected(cause=seq, goal="", explicit=False, by=by, scores=scores, network=network,
                                    names=names),
                say(seq, "Nothing I have learned comes to mind.", by)]
    contexts = next(g.contexts for g in learning.goals if g.name == sel.goal)
    pending = inference.pending_contexts(semantic_network(), learning, sel.goal, situation(value, time_ns))
    skipped = tuple(c for c in contexts if c not in pending)
    out = [events.GoalSelected(cause=seq, goal=sel.goal, explicit=False, by=by, contexts=contexts, pending=pending,
                               skipped=skipped, scores=scores, network=network, names=names)]
    _carry_out(value, seq, time_ns, sel.goal, pending, by, state, robot, out)
    return out


def _learn(value: Contexts, seq: int, by: str = "tutor") -> list:
    """Learn every goal that can be learned; a goal that cannot is named, with why, in the
    contexts_learned event and said (nothing learnable at all: a refusal)."""
    if value.learning.current is not None:
        raise Refusal("I am still recording a demonstration; end it first.")
    if not value.learning.demonstrations:
        raise Refusal("I have seen no demonstration yet.")
    learning, tables, refused, unattended = learning_.learn_goals(semantic_network(), value.learning)
    reasons = "; ".join(reason for _, reason in refused)
    if not tables:
        raise Refusal(f"I cannot learn yet: {reasons}.")
    names = tuple(tb["context"] for tb in tables)
    goals = tuple(sorted({tb["goal"] for tb in tables}))
    cut = tuple(Disconnected(tb["context"], r["node"]) for tb in tables for r in tb["rows"] if not r["kept"])
    by_name = {c.name: c for c in learning.contexts}
    out: list = [events.ContextsLearned(cause=seq, goals=goals, contexts=names, disconnected=cut, tables=_typed_tables(tables),
                                        learned=tuple(by_name[n] for n in names),
                                        sequences=tuple(g for g in learning.goals if g.name in goals),
                                        not_learned=tuple(NotLearned(goal, reason) for goal, reason in refused))]
    if refused:
        out.append(say(seq, f"I learned {', '.join(goals)}, but not {', '.join(g for g, _ in refused)}: "
                            f"{reasons}.", by))
    if unattended:  # learned, but never carried out (carrying.begin says so): show it again
        out.append(say(seq, f"{'; '.join(unattended)}. I will not carry out a goal with such a "
                            "context until it is shown again.", by))
    return out


def _command(value: Contexts, seq: int, time_ns: int, command: str, args: tuple[str, ...], by: str, state,
             robot: str) -> list:
    learning = value.learning
    if command in ("demonstrate", "begin_demonstration", "start_demonstration", "begin"):
        goal = _words(args)
        if not goal:
            raise Refusal("Which goal do you demonstrate?")
        if learning.current is not None:
            raise Refusal(f"I am already recording a demonstration of {learning.current.goal}.")
        started = events.DemonstrationStarted(cause=seq, goal=goal, number=_demos_of(learning, goal) + 1, by=by)
        if value.holding is None:
            return [started]
        # Said, so a tutor whose last demonstration ended with the rubble still in the gripper knows
        # why a drive is taken for a move: the demonstration begins with what the robot holds.
        return [started, say(seq, f"I am holding {value.holding}: the demonstration begins with it "
                                  "in my gripper.", by)]
    if command in ("context", "label"):
        name = _words(args)
        if not name:
            raise Refusal("Which context?")
        return [events.ContextNamed(cause=seq, name=name)]
    if command in GO_WORDS:
        return _teleop(value, seq, time_ns, _go_call(value, args), state, robot, by)
    if command in GRIP_WORDS:
        if not args:
            raise Refusal("Grip what?")
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=_node("_".join(args)), close=True), state, robot, by)
    if command in RELEASE_WORDS:
        return _teleop(value, seq, time_ns, PrimitiveCall(GRIP, obj=value.holding, close=False), state, robot, by)
    if command in ("end", "end_demonstration", "stop_demonstration", "done"):
        demo = learning.current
        if demo is None:
            raise Refusal("I am not recording a demonstration.")
        return [events.DemonstrationRecorded(cause=seq, goal=demo.goal, number=_demos_of(learning, demo.goal) + 1,
                                             contexts=tuple(s.context for s in demo.segments),
                                             samples=tuple(len(s.samples) for s in demo.segments))]
    if command in ("learn", "learn_contexts"):
        return _learn(value, seq, by)
    if command == "prime":
        things, strength = _priming(args)
        return select_implicit(value, seq, time_ns, tuple(sorted({_node(a) for a in things})), by, state, robot, strength)
    if command in ("pursue", "pursue_goal"):
        return select_explicit(value, seq, time_ns, _words(args), by, state, robot)
    raise Refusal(f"I do not know the tele-operation command {command!r}.")


# --- deciders --------------------------------------------------------------------------------
def _decide_tutor(settings: Settings, state, seq: int, time_ns: int, record: inputs.Input) -> list:
    body: inputs.TutorCommand = record.body
    try:
        return _command(state.contexts, seq, time_ns, body.command.lower(), tuple(body.args), record.source, state,
                        settings.robot)
    except ValueError as err:  # a Refusal, or a command the learning state cannot take: said, never raised
        return [say(seq, str(err), record.source)]


def _decide_percepts(settings: Settings, state, seq: int, time_ns: int, record: inputs.Input) -> list:
    """One read-out of the RFID reader: where the robot is, what it read, and the network's activation."""
    value: Contexts = state.contexts
    body: inputs.Percepts = record.body
    tags = semantic_network().tags
    tagged = sorted((o for o in body.objects if o.id in tags), key=lambda o: o.id)
    robot_id = settings.robot
    robot = value.robot
    mine = [a for a in body.agents if a.id == robot_id] or sorted((a for a in body.agents if a.kind == "robot"), key=lambda a: a.id)
    if mine:
        robot = (float(mine[0].pose[0]), float(mine[0].pose[1]))
    reads: dict[str, float] = {}
    seen = {s.node: s for s in value.sightings}
    for o in tagged:
        node = tags[o.id]
        x, y = float(o.pose[0]), float(o.pose[1])
        strength = strength_from_distance(math.hypot(x - robot[0], y - robot[1]), READER)
        reads[node] = max(reads.get(node, 0.0), strength)
        seen[node] = Sighting(node, x, y, time_ns)
    network = value.learning.network
    if time_ns >= network.time_ns:  # always, with the engine's clock; the network never runs backwards
        network = activate(semantic_network(), network, dict(sorted(reads.items())), time_ns)
    sightings = tuple(seen[k] for k in sorted(seen))
    emitter = fold.Emitter.deciding(state, NAME, FOLDS, time_ns)
    emitter.emit(events.NetworkActivated(cause=seq, network=network, robot=robot, sightings=sightings,
                                         names=_names_if_new(value)))
    now = emitter.value
    if now.carrying is not None and now.carrying.remaining:
        return emitter.out + _recheck(now, seq, time_ns, state)
    return emitter.out


def _recheck(value: Contexts, seq: int, time_ns: int, state) -> list:
    """Every read-out while a goal is carried out: the running context's conditions again. A
    result unlike the last is a context_checked; a move whose gripper came out empty is given
    up at once; a step whose context's effect came to hold, or whose object of attention is gone
    or turned up, is cut short (`carrying.preemption`)."""
    c = value.carrying
    now = situation(value, time_ns, carrying.ATTENTION_MEMORY_NS)
    result = carrying.check(semantic_network(), value.learning, c, now)
    changed = value.checked != tuple(result)
    out: list = []
    if changed:
        out.append(events.ContextChecked(cause=seq, goal=c.goal, context=result.context, satisfied=result.satisfied,
                                         gripper_ok=result.gripper_ok, attention=result.attention))
    if c.phase == "carry" and not result.gripper_ok:
        if changed:
            _follow(value, seq, carrying.on_failed(c, "I dropped what I was carrying on the way"), _who(value), out)
        return out
    if changed or time_ns - value.checked_ns < carrying.SETTLE_NS:
        return out  # one read-out is not enough: a near tag's distance is noisy
    because = carrying.preemption(c, result, now)
    if because and not _preempting(value, c.goal_id):
        out.extend(_preempt(seq, c, because, result.attention))
    return out


def _preempting(value: Contexts, goal_id: int) -> bool:
    """Whether the step with this goal id is already being cut short."""
    return value.preempted is not None and value.preempted[0] == goal_id


def _preempt(seq: int, c: carrying.Carrying, because: str, attention: str = "", next_goal: str = "") -> list:
    """Cut the running step short: the transition, and the goal manager asked to cancel its goal."""
    return [events.ContextPreempted(cause=seq, goal=c.goal, context=c.remaining[0], step=c.step, goal_id=c.goal_id,
                                    because=because, attention=attention, next_goal=next_goal),
            events.GoalCancelRequested(cause=seq, goal_id=c.goal_id, requester=NAME,
                                       reason=_cut_short_words(c, because, attention, next_goal))]


def _cut_short_words(c: carrying.Carrying, because: str, attention: str, next_goal: str) -> str:
    """Why the step is cut short, in words, for the goal manager's journal ("John is within reach")."""
    if because == "effect_holds":  # only a drive to a place or a person: its context's reach holds
        return f"{_named(attention)} is within reach" if attention else f"{c.remaining[0]} is done already"
    if because == "attention_found":
        return f"I found {_named(attention)}"
    if because == "attention_gone":
        return f"I no longer perceive {_named(c.attention)}"
    return f"{next_goal} was asked for" if next_goal else because.replace("_", " ")


def _named(node: str) -> str:
    """A network node in a sentence: a person by name (John), anything else as "the safe sign"."""
    if not node:
        return "it"
    return node if "Human" in semantic_network().ancestors(node) else f"the {node.lower()}"


def _from_reader(record: inputs.Input) -> bool:
    return record.source in _READERS


def _pursued(event: events.CommandUnderstood) -> str | None:
    """The goal a `pursueGoal(<goal>)` command asks for, or None (it names no one goal)."""
    command = event.command
    if command.name != "pursueGoal" or command.arity != 1:
        return None
    return str(command.args[0]).replace("_", " ")


def _decide_understood(settings: Settings, state, seq: int, time_ns: int, event: events.CommandUnderstood) -> list:
    request = _pursued(event)
    if request is None:
        return []
    return select_explicit(state.contexts, seq, time_ns, request, event.speaker, state, settings.robot)


def _who(value: Contexts) -> str:
    sel = value.selected
    return sel.by if sel is not None else ""


def _decide_goal_ended(settings: Settings, state, seq: int, time_ns: int, event) -> list:
    """A goal-manager goal ended: a tele-operation's (a failure is said), or the carrying out's next step."""
    value: Contexts = state.contexts
    ok = isinstance(event, events.GoalSucceeded)
    ended = value.teleop_ended
    if ended is not None and ended[0] == event.goal_id:
        if ok:
            return []
        _, goal, tutor = ended
        out: list = []
        if isinstance(goal, Predicate) and goal.name == carrying.TAKE and value.holding is not None:
            out.append(events.HoldingBelieved(cause=seq, holding=None))  # the grip did not close on it
        out.append(say(seq, f"I could not do that: {event.reason.strip().rstrip('.')}.", tutor))
        return out
    c = value.carrying
    if c is None or c.goal_id != event.goal_id or c.goal_id == 0:
        return []
    now = situation(value, time_ns, carrying.ATTENTION_MEMORY_NS)
    if ok:
        plan = carrying.on_succeeded(semantic_network(), value.learning, c, now, settings.robot)
    elif event.code == "cancelled" and _preempting(value, c.goal_id):
        plan = _after_preemption(value, c, now, settings.robot)
    else:
        plan = carrying.on_failed(c, event.reason)
    out = []
    _follow(value, seq, plan, _who(value), out)
    return out


def _after_preemption(value: Contexts, c: carrying.Carrying, now: Situation, robot: str) -> carrying.Plan:
    """The step cut short ended cancelled: the goal asked for instead begins, or the context goes
    on from what holds now (`carrying.on_preempted`)."""
    next_goal = value.preempted[2]
    sel = value.selected
    if next_goal and sel is not None and sel.goal == next_goal:
        return carrying.switched(semantic_network(), value.learning, c, next_goal, sel.pending, now, robot)
    return carrying.on_preempted(semantic_network(), value.learning, c, now, robot)


def _node_of(entity: str) -> str | None:
    """The network node a term constant names (safe_sign -> Safe Sign, a tag -> its node), or None."""
    if entity in semantic_network().tags:
        return semantic_network().tags[entity]
    for name in semantic_network().names:
        if carrying.entity(name) == entity or name == entity:
            return name
    return None


def _held(term, robot: str) -> str | None:
    if isinstance(term, Predicate) and term.name == "holding" and term.arity == 2 and str(term.args[0]) == robot \
            and isinstance(term.args[1], Constant):
        return str(term.args[1])
    return None


def _mentions_holding(event: events.FactsChanged) -> bool:
    return any(isinstance(f, Predicate) and f.name == "holding" for f in (*event.added, *event.removed))


def _decide_facts(settings: Settings, state, seq: int, time_ns: int, event: events.FactsChanged) -> list:
    """What the simulation observed of the gripper: holding(<robot>, X) added or removed."""
    value: Contexts = state.contexts
    robot = settings.robot
    holding = value.holding
    for fact in event.removed:  # things the network does not know (a knife on a table) are not its business
        thing = _held(fact, robot)
        if thing is not None and _node_of(thing) is not None:
            holding = None
    for fact in event.added:
        thing = _held(fact, robot)
        if thing is not None and _node_of(thing) is not None:
            holding = _node_of(thing)
    return [] if holding == value.holding else [events.HoldingBelieved(cause=seq, holding=holding)]


DECIDES_WHEN = {
    inputs.Percepts: _from_reader,
    events.FactsChanged: _mentions_holding,
}


def subsystem(settings: Settings) -> fold.Subsystem:
    """The contexts' projection with its deciders, which act as `settings.robot`."""
    deciders = {
        inputs.TutorCommand: _decide_tutor,
        inputs.Percepts: _decide_percepts,
        events.CommandUnderstood: _decide_understood,
        events.GoalSucceeded: _decide_goal_ended,
        events.GoalFailed: _decide_goal_ended,
        events.FactsChanged: _decide_facts,
    }
    return dataclasses.replace(PROJECTION, deciders={t: functools.partial(fn, settings) for t, fn in deciders.items()},
                               decides_when=DECIDES_WHEN, commands=get_args(ContextCommandName))
