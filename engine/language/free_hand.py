"""A full hand: asked to take something while it holds another thing, the robot puts what it
holds down first and says so ("I will put the knife down first."), as the engine's own goal (never
said by the person, never learned as a step). The same decision in every world: it is taken on
the words and the beliefs, before anything moves.

Chosen over asking: what the person wants is the new thing in hand, and the robot has one hand,
so putting the other down is the only way to do it; the sentence comes before anything moves,
with "stop" at hand. A goal said while others run or wait is judged on what the hand will hold
when it starts (what those goals grasp and let go of, as far as their steps always run), and
only what the goal's own steps make certain: it grasps with the robot's hand before it lets go
of anything.
"""

from __future__ import annotations

from engine import world
from engine.goals import placing
from engine.wording import generate
from schemas import events
from schemas.directions import split_degree
from schemas.scripts import RepeatUntil, Step
from schemas.terms import Predicate, Term, pred

GRASP = "graspObject"
MOVE = "moveObject"  # of a held object, the hand's move; of any other, a placement along the table
ALONG_THE_TABLE = ("left", "right", "forward", "backward", "closer", "your_left", "your_right")  # not up or down
LET_GO = ("releaseObject", "placeObject", placing.PUT)
MAX_DEPTH = 8  # learned actions inside learned actions looked into
STOP = "stopActing"  # said before the goal ("no, the knife" while it grasps the cup): what runs does not count


def grasped_first(goal: Term, robot: str, scripts: dict, moves_held=lambda value: True) -> str | None:
    """The object the goal makes the robot grasp before it lets go of anything, or None.
    `moves_held(value)`: whether a move of that object moves what the hand holds (a move of any
    other thing is a placement, which grasps it first: "move the cup to the left")."""
    for name, args in own_steps(goal, robot, scripts):
        if name in (GRASP, placing.PUT):  # putting grasps its object first
            return args[1] if len(args) >= 2 else None
        if name == MOVE and len(args) >= 3 and not moves_held(args[1]) and split_degree(args[2])[0] in ALONG_THE_TABLE:
            return args[1]
        if name in LET_GO:
            return None
    return None


def hand_after(goal: Term, robot: str, scripts: dict, hand: str | None, entity=lambda value: value) -> str | None:
    """What the robot holds once `goal` has run, from what it holds before (`hand`): a grasp
    takes its object, a release or a placement empties the hand, a learned action does its
    steps in turn (as far as they always run); anything else leaves the hand as it was."""
    for name, args in own_steps(goal, robot, scripts):
        if name == GRASP and len(args) >= 2:
            hand = entity(args[1])
        elif name in LET_GO:
            hand = None
    return hand


def own_steps(term: Term, robot: str, scripts: dict) -> list[tuple[str, tuple[str, ...]]]:
    """The primitive steps (name, args with the actor first) the robot itself always does for a
    goal, in order: a learned action's steps, its own learned actions looked into in turn."""
    if not isinstance(term, Predicate):
        return []
    out: list[tuple[str, tuple[str, ...]]] = []
    _steps_of(term.name, tuple(str(a) for a in term.args), robot, scripts, MAX_DEPTH, out)
    return out


def _steps_of(name: str, args: tuple[str, ...], robot: str, scripts: dict, depth: int, out: list) -> None:
    script = scripts.get(name)
    if script is None or depth == 0 or len(script.params) != len(args):
        if args[:1] == (robot,):
            out.append((name, args))
        return
    binding = dict(zip(script.params, args))
    for step in _always(script.body):
        actor, *args = step.values()
        _steps_of(step.name, tuple(binding.get(a, a) for a in (actor, *args)), robot, scripts, depth - 1, out)


def _always(nodes) -> list[Step]:
    """The steps a body always runs, in order (repeat bodies run once at least; an if may not)."""
    out: list[Step] = []
    for node in nodes:
        if isinstance(node, Step):
            out.append(node)
        elif isinstance(node, RepeatUntil):
            out.extend(_always(node.body))
        else:
            break  # what follows an if depends on it
    return out


def held(w: world.World, agent: str) -> tuple[str, ...]:
    """What `agent` is believed to hold, as `world.held_by` says it."""
    return world.held_by(w, agent)


def _held_when_it_starts(state, robot: str, scripts: dict, entity, by: str) -> tuple[str, ...]:
    """What the robot will hold when a goal `by` asks for now starts: what it holds, after the
    goal that runs and those queued behind it have done their part (each whole, as far as its
    steps always run). A goal that waits for `by` to answer which object it means is dropped by
    the new one (the goal manager's rule), so it does nothing to the hand."""
    from engine.goals import interpreter

    goals = state.goals
    now = held(state.world, robot)
    active, queued = goals.active, tuple(goals.queued)
    if active is not None and interpreter.asked_about(active) and not queued and active.by == by:
        active = None
    waiting = ([active.goal_id] if active is not None else []) + list(queued)
    if not waiting:
        return now
    hand = now[0] if len(now) == 1 else None
    for goal_id in waiting:
        record = goals.records.get(str(goal_id))
        if record is not None:
            hand = hand_after(record.goal, robot, scripts, hand, entity)
    return (hand,) if hand in state.world.objects else ()  # a description not yet grounded is no object


def held_when_next_starts(state, robot: str, out: list, entity, by: str) -> tuple[str, ...]:
    """What the robot will hold when the next goal `by` asks for starts: after the goals that run
    and wait, and the goals of `out` (a turn's own, decided before it) have done their part."""
    scripts = state.goals.scripts
    holding = _held_when_it_starts(state, robot, scripts, entity, by)
    hand = holding[0] if len(holding) == 1 else None
    for event in out:
        if isinstance(event, events.GoalSubmitted) and event.announce != "now":
            hand = hand_after(event.goal, robot, scripts, hand, entity)
    return (hand,) if hand else ()


def put_down_first(state, robot: str, out: list, mark: int, entity, describe, said) -> None:
    """Before the first goal of `out[mark:]` that grasps with the robot's hand while it will
    hold something else when that goal starts (held now, or taken by a goal that runs or waits
    before it): the sentence that says so, and the engine's goal to put that down, queued just
    before it. `entity(value)`: the object id a goal's value stands for; `describe(oid)`: its
    name; `said(text)`: the event that says it."""
    scripts = state.goals.scripts
    stopped = any(isinstance(e, events.CommandUnderstood) and e.command.name == STOP for e in out[:mark])
    holding: tuple[str, ...] | None = held(state.world, robot) if stopped else None
    for i in range(mark, len(out)):
        event = out[i]
        if not isinstance(event, events.GoalSubmitted) or event.by == "engine" or event.announce == "now":
            continue
        if holding is None:
            holding = _held_when_it_starts(state, robot, scripts, entity, event.by)
        wanted = grasped_first(event.goal, robot, scripts, lambda value: entity(value) in holding)
        if wanted is None:
            hand = hand_after(event.goal, robot, scripts, holding[0] if len(holding) == 1 else None, entity)
            holding = (hand,) if hand else ()
            continue
        put = [oid for oid in holding if oid != entity(wanted)]
        if put:
            out[i:i] = [said(generate.put_down_first(" and ".join(describe(oid) for oid in put)))] + [
                events.GoalSubmitted(cause=event.cause, goal=pred("releaseObject", robot, oid), by="engine",
                                     announce="never") for oid in put]
        return
