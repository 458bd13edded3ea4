"""Whether the robot may say it will do a command ("I will move the cup down, taking 'beaker' to
mean 'cup'.", "I will pick up the knife, the only one I see: ..."): only when, as far as it
believes, the command can start. An action it has not got gets the seed's one refusal ("Sorry, I
don't know how to do that.", then it can be taught), and a move of a thing it will not hold when
the move starts gets the goal manager's ("I cannot move the cup down because I am not holding the
cup."): a promise before either would be taken back in the same reply (docs/language/reply_policy.md)."""

from __future__ import annotations

from engine import world
from engine.language import acts, checks, context, free_hand
from schemas.directions import split_degree
from schemas.terms import Predicate, Term

HOLDING = "holding"


def may_promise(turn, refs, semantics: Term) -> bool:
    """Whether a note that the command will be done may be said before it is."""
    return checks.known_or_asked(turn, semantics) and not _not_in_hand(turn, refs, semantics)


def _not_in_hand(turn, refs, semantics: Term) -> bool:
    """A primitive that needs its object in the robot's hand, on an object the robot will not
    hold when the command starts (what it holds, after the goals that run or wait)."""
    core = acts.core(semantics)
    found = world.primitive(turn.state.world, core.name) if core is not None else None
    if found is None or _along_the_table(core):
        return False
    spec = found[1]
    needs = [str(p.args[1]) for p in spec.preconditions
             if isinstance(p, Predicate) and p.name == HOLDING and p.arity == 2 and str(p.args[0]) == spec.args[0]]
    if not needs or needs[0] not in spec.args:
        return False
    index = spec.args.index(needs[0])
    if index >= len(core.args):
        return False
    entity = context.entity(refs)
    thing = entity(str(core.args[index]))
    held = free_hand.held_when_next_starts(turn.state, turn.settings.robot, turn.out, entity, turn.speaker)
    return thing in turn.state.world.objects and thing not in held


def _along_the_table(core: Predicate) -> bool:
    """A move left, right, forward ... of a thing not in hand is a placement along the table, which
    grasps it first (`free_hand.grasped_first`): it needs nothing in hand."""
    return (core.name == free_hand.MOVE and core.arity >= 3
            and split_degree(str(core.args[2]))[0] in free_hand.ALONG_THE_TABLE)
