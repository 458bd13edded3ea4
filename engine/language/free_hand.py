"""A full hand: asked to take something while it holds another thing, the robot puts what it
holds down first and says so ("I will put the knife down first."), as the engine's own goal (never
said by the person, never learned as a step). The same decision in every world: it is taken on
the words and the beliefs, before anything moves.

Chosen over asking: what the person wants is the new thing in hand, and the robot has one hand,
so putting the other down is the only way to do it; the sentence comes before anything moves,
with "stop" at hand. Only a goal started with nothing running is judged (a queued goal runs once
the hand may have changed), and only what the goal's own steps make certain: it grasps with the
robot's hand before it lets go of anything.
"""

from __future__ import annotations

from common.term_syntax import try_parse_term
from engine import world
from engine.goals import placing
from engine.wording import generate
from schemas import events
from schemas.scripts import RepeatUntil, Step
from schemas.terms import Predicate

GRASP = "graspObject"
LET_GO = ("releaseObject", "placeObject", placing.PUT)
MAX_DEPTH = 8  # learned actions inside learned actions looked into


def grasped_first(goal: str, robot: str, scripts: dict) -> str | None:
    """The object the goal makes the robot grasp before it lets go of anything, or None."""
    term = try_parse_term(goal)
    if not isinstance(term, Predicate):
        return None
    return _first_grasp(term.name, tuple(str(a) for a in term.args), robot, scripts, MAX_DEPTH)


def _first_grasp(name: str, args: tuple[str, ...], robot: str, scripts: dict, depth: int) -> str | None:
    if name in (GRASP, placing.PUT):  # putting grasps its object first
        return args[1] if len(args) >= 2 and args[0] == robot else None
    script = scripts.get(name)
    if script is None or depth == 0 or len(script.params) != len(args):
        return None
    binding = dict(zip(script.params, args))
    for step in _always(script.body):
        actor = binding.get(step.actor, step.actor)
        values = tuple(binding.get(a, a) for a in step.args)
        if actor != robot:
            continue
        if step.name in LET_GO:
            return None
        found = _first_grasp(step.name, (actor,) + values, robot, scripts, depth - 1)
        if found is not None:
            return found
    return None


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
    """What `agent` is believed to hold, as `world.held_by` says it, read from the facts' text
    (the facts are canonical term texts: holding(agent,object)) without parsing each one."""
    prefix = f"holding({agent},"
    return tuple(sorted(f[len(prefix):-1] for f in w.facts if f.startswith(prefix) and "," not in f[len(prefix):-1]))


def put_down_first(state, out: list, mark: int, entity, describe, said) -> None:
    """Before the first goal of `out[mark:]` that grasps with the robot's hand while it holds
    something else: the sentence that says so, and the engine's goal to put that down.
    `entity(value)`: the object id a goal's value stands for; `describe(oid)`: its name;
    `said(text)`: the event that says it."""
    goals = state.get("goals")
    if getattr(goals, "active", None) is not None or getattr(goals, "queued", ()):
        return
    robot = state.settings.robot
    scripts = getattr(goals, "scripts", {})
    for i in range(mark, len(out)):
        event = out[i]
        if not isinstance(event, events.GoalSubmitted) or event.by == "engine" or event.announce == "now":
            continue
        wanted = grasped_first(event.goal, robot, scripts)
        if wanted is None:
            continue
        put = [oid for oid in held(state.world, robot) if oid != entity(wanted)]
        if put:
            out[i:i] = [said(generate.put_down_first(" and ".join(describe(oid) for oid in put)))] + [
                events.GoalSubmitted(cause=event.cause, goal=f"releaseObject({robot},{oid})", by="engine",
                                     announce="never") for oid in put]
        return
