"""The role swap in people's words: "Take the cup from me", "Here, take it" (said while the
speaker holds it) are the other agent's hand-over, announced, as "I will pass you the cup" is;
the robot then does its own role of the learned action (seed 000's role swap)."""

from __future__ import annotations

from engine import world
from engine.language import acts, aliases, free_hand, known
from schemas.terms import Constant, Predicate, Term, conj, conjuncts

HAND_OVER = "pass"  # the lexicon's action of handing something over ("hand", "give", "bring")
GRASP = "graspObject"
PUT = "putObject"  # a placement (engine/goals/placing.py): "take the cup to me" is one next to the speaker


def announced(state, robot: str, semantics: Term, describe_entity) -> Term:
    """An instruction whose action is another agent's, as that agent's announced action
    (STATEMENT will(...)); "take it" of what another agent holds, as that agent's hand-over
    when the robot has learned one. `describe_entity(value)`: the object id a value stands for."""
    w: world.World = state.world
    semantics = _begun_or_permitted(state, semantics, robot, w)
    core = acts.core(semantics)
    if core is None or semantics.name != "INSTRUCT" or not core.args:
        return semantics
    actor = str(core.args[0])
    if actor != robot and actor in w.agents and core.name not in acts.LEARNING_GOALS:
        return _will(semantics, core)
    to = _to_an_agent(w, core, robot)
    if to is not None and (hand_over := _learned_hand_over(state)) is not None:  # "take the cup to me": hand it over
        return Predicate(semantics.name, semantics.args[:2] + (Predicate(hand_over, (Constant(robot), Constant(to), core.args[1])),))
    hand_over = _learned_hand_over(state) if core.name == GRASP and core.arity == 2 and actor == robot else None
    if hand_over is not None:
        holder = _holder(w, describe_entity(str(core.args[1])))
        if holder is not None and holder != robot:
            return _will(semantics, Predicate(hand_over, (Constant(holder), Constant(robot), core.args[1])))
    return semantics


BEGIN = "beginAction"  # the grammar's "I am V-ing" (the task learner's demonstration, seed 002)
PERMIT = "allowDo"  # the grammar's "you can V" (engine/dialogue/rules.py)


def _begun_or_permitted(state, semantics: Term, robot: str, w: world.World) -> Term:
    """'I am handing you the cup.' (while no task is taught) and 'You can take the cup from me.':
    the other agent's hand-over, announced as "I will hand you the cup" is."""
    if not (isinstance(semantics, Predicate) and semantics.arity == 3 and semantics.name in ("STATEMENT", "INSTRUCT")):
        return semantics
    content, *rest = conjuncts(semantics.args[2])
    wrapper = {"STATEMENT": BEGIN, "INSTRUCT": PERMIT}[semantics.name]
    if not (isinstance(content, Predicate) and content.name == wrapper and content.arity == 1):
        return semantics
    action = content.args[0]
    if not (isinstance(action, Predicate) and action.args and str(action.args[0]) != robot
            and str(action.args[0]) in w.agents and action.name in aliases.group(HAND_OVER)):
        return semantics
    if wrapper == BEGIN and known.teaching_a_task(state):
        return semantics
    hand_over = _learned_hand_over(state) or action.name
    return _will(Predicate("STATEMENT", semantics.args[:2] + (conj([content, *rest]),)),
                 Predicate(hand_over, action.args), rest)


def _to_an_agent(w: world.World, core: Predicate, robot: str) -> str | None:
    """The agent a robot's placement next to an agent brings its object to ("take the cup to
    me", "carry the knife over to Ada"), or None."""
    if core.name != PUT or core.arity != 4 or str(core.args[0]) != robot or str(core.args[2]) != "next_to":
        return None
    to = str(core.args[3])
    return to if to != robot and to in w.agents else None


def _will(semantics: Predicate, action: Predicate, said: list | None = None) -> Predicate:
    will = Predicate("will", (action,))
    return Predicate("STATEMENT", semantics.args[:2] + (conj([will, *said]) if said else will,))


def _holder(w: world.World, oid: str) -> str | None:
    return next((agent for agent in sorted(w.agents) if oid in free_hand.held(w, agent)), None)


def _learned_hand_over(state) -> str | None:
    scripts = state.goals.scripts
    return next((name for name in aliases.group(HAND_OVER) if name in scripts), None)
