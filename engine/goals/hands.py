"""The robot has one hand (the SAPIEN gripper and the kinematic tabletop alike): an utterance that
asks it to hold a second thing before letting go of the first ("Grab the knife and the cup.") is
judged up front, before anything moves: what comes before the second hold is done, the second
hold and what follows it are set aside, and one reply says both ("I will grasp the knife; I cannot
hold the cup as well: I have one hand."; engine/language/turn.py `_one_hand`).

Only what the words make certain is judged: a learned action may let go of something, so after
one the hand is not judged again (another agent's action never frees the robot's hand). What the robot already holds is the
world's to refuse ("I am already holding the knife"), since only the world knows it for sure.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import NamedTuple

from schemas.scripts import IfElse, Step
from schemas.terms import Constant, Predicate, Term, atom, substitute

GRASP = "graspObject"
KEEP_HOLD = ("findObject", "look", "pointTo", "moveObject")  # primitives that leave the hand as it is
LET_GO = ("releaseObject", "placeObject", "putObject")  # the object argument is set down


class SecondHold(NamedTuple):
    held: str  # the object an earlier command of the utterance grasps
    wanted: str  # the other object a later command grasps while the first is still held


def second_hold(goals: Sequence[Term], robot: str,
                steps: Callable[[Term], Sequence[tuple[str, tuple[str, ...]]]] | None = None) -> SecondHold | None:
    """The first grasp the goals (in order) ask of `robot` while an earlier one still holds
    another object, or None. `steps(goal)`: the primitive steps (name, args with the actor first)
    a learned action always does ("pick up the blocks": each grasped and kept), so that one
    judged by its steps; without it, or with none, a learned action may let go."""
    found = second_hold_at(goals, robot, steps)
    return found[1] if found is not None else None


def second_hold_at(goals: Sequence[Term], robot: str,
                   steps: Callable[[Term], Sequence[tuple[str, tuple[str, ...]]]] | None = None,
                   entity: Callable[[str], str] = lambda value: value) -> tuple[int, SecondHold] | None:
    """`second_hold`, with the index in `goals` of the goal that grasps the second object.
    `entity(value)`: the object a goal's value stands for (two references to one thing are one)."""
    held = ""
    for i, term in enumerate(goals):
        if not isinstance(term, Predicate) or not term.args or str(term.args[0]) != robot:
            continue
        done = list(steps(term)) if steps is not None and term.name not in KEEP_HOLD + LET_GO + (GRASP,) else []
        for name, args in done or [(term.name, tuple(str(a) for a in term.args))]:
            obj = args[1] if len(args) >= 2 else ""
            if name == GRASP and obj:
                if held and entity(held) != entity(obj):
                    return i, SecondHold(held, obj)
                held = obj
            elif name in LET_GO and entity(obj) == entity(held):
                held = ""
            elif name not in KEEP_HOLD + LET_GO:
                held = ""
    return None


# --- "Can you reach the spoon?" -----------------------------------------------------------------
# Answered by the check that refuses "Grab the spoon.": the primitive's own preconditions, each
# observed by the world (the robot's reach is the world's to judge, not the engine's), then
# said. A goal of the engine's (no "Ok.", not among what the person asked it to do).
CAN = "checkCan"  # checkCan(robot, primitive, object): whether the robot could do it now
TELL_CAN = "tellCan"  # tellCan(robot, yes|no, primitive, object, condition): the answer said
TELL_CAN_ARITY = 4


def can_goal(robot: str, action: Term) -> Predicate | None:
    """The goal that checks an askCan's action of the robot on one object, or None."""
    if not (isinstance(action, Predicate) and action.arity == 2 and str(action.args[0]) == robot):
        return None
    return Predicate(CAN, (Constant(robot), Constant(action.name), action.args[1]))


def can_nodes(actor: str, name: str, obj: str, preconditions: Sequence[Term]) -> tuple:
    """The check as script nodes: each precondition in turn (bound to the actor and the object);
    the first that fails is said, else yes."""
    bindings = {"?actor": atom(actor), "?object": atom(obj)}
    said = (Constant(name), atom(obj))
    nodes: tuple = (Step(atom(actor), TELL_CAN, (Constant("yes"), *said, Constant("true"))),)
    for condition in reversed(tuple(preconditions)):
        bound = substitute(condition, bindings)
        nodes = (IfElse(bound, then=nodes, otherwise=(Step(atom(actor), TELL_CAN, (Constant("no"), *said, bound)),)),)
    return nodes
