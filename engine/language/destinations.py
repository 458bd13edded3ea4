"""Where a motion starts or ends, said with a preposition (docs/language/words.md section 2).

A thing taken "from", "off" or "out of" a thing, not a person ("take the block off the plate",
"get the knife from the table"): a grasp of the thing that is on or in it; from the table, a grasp
(every thing the robot sees is on the table). From a person it stays the hand-over it is.

A placement's goal said with "to" ("move the red block to the plate", "carry the knife over to
the tray", "take the cup to me"; docs/language/words.md section 2): English "to" names where a
motion ends, and which relation that is depends on the goal. A thing that can hold the moved one
up - flat, and wider than the moved thing - is where it ends *on* ("to the plate": on it); any
other thing, a person or the robot, is where it ends *beside* ("to the cup", "to me": next to it).
Decided from the things' sizes as the world reports them, once the goal is resolved."""

from __future__ import annotations

from engine.goals import placing
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

GRASP, PASS, TABLE = "graspObject", "pass", "table"
TO = "to"  # the placement relation of "to" (lexicon.toml [placements]), until its goal is known
# "above" a thing: on it where it can hold the moved one up ("put the cup above the box"), else the
# board's top, the side away from the robot: in front of it as the person sees it ("move block 3 above
# block 4": docs/language/blocks.md)
ABOVE = "above"
# each such relation -> (where it ends on a support, anywhere else)
UNTIL_KNOWN = {TO: (placing.ON, placing.NEXT_TO), ABOVE: (placing.ON, placing.IN_FRONT_OF)}
FLAT = 0.5  # a support is at most this high for the smaller side of its footprint


def as_placed(state, semantics: Term, entity) -> Term:
    """The instruction with a placement "to" a thing made "on" it when it can hold the object up,
    "next to" it otherwise ("above" it: on it, else in front of it). `entity`: a reference id -> the object id it is bound to."""
    core, said = _core(semantics)
    if not (isinstance(core, Predicate) and core.name == placing.PUT and core.arity == 4
            and str(core.args[2]) in UNTIL_KNOWN):
        return semantics
    objects = state.world.objects
    moved, goal = objects.get(entity(str(core.args[1]))), objects.get(entity(str(core.args[3])))
    on = moved is not None and goal is not None and holds_up(goal.size, moved.size)
    on_it, beside = UNTIL_KNOWN[str(core.args[2])]
    relation = on_it if on else beside
    core = Predicate(core.name, core.args[:2] + (Constant(relation), core.args[3]))
    return Predicate(semantics.name, semantics.args[:2] + (conj([core, *said]),))


def holds_up(support: tuple[float, ...], thing: tuple[float, ...]) -> bool:
    """Whether a thing of size `support` (x, y, z in metres) can hold one of size `thing` on top:
    it is flat and its footprint is wider than the thing's narrow side."""
    if len(support) < 3 or len(thing) < 3:
        return False
    narrow = min(support[0], support[1])
    return support[2] <= FLAT * narrow and narrow >= min(thing[0], thing[1])


def brought_to(semantics: Term, robot: str = "self") -> Term:
    """'Bring the knife to the plate' (pass(self,Y,X) ∧ plate(Y)): the knife put "to" the plate
    (`as_placed` decides on or next to); brought to a person, it stays a hand-over."""
    core, said = _core(semantics)
    if not (isinstance(core, Predicate) and core.name == PASS and core.arity == 3 and str(core.args[0]) == robot
            and isinstance(core.args[1], Variable)):
        return semantics
    goal, thing = core.args[1], core.args[2]
    if any(isinstance(c, Predicate) and goal in c.args and c.name in _PEOPLE for c in said):
        return semantics
    put = Predicate(placing.PUT, (core.args[0], thing, Constant(TO), goal))
    return Predicate(semantics.name, semantics.args[:2] + (conj([put, *said]),))


def _core(semantics: Term) -> tuple[Term | None, list[Term]]:
    """An instruction's action and what is said of its arguments; (None, []) for anything else."""
    if not isinstance(semantics, Predicate) or semantics.name != "INSTRUCT" or semantics.arity != 3:
        return None, []
    core, *said = conjuncts(semantics.args[2])
    return core, said


def taken_from(semantics: Term, robot: str = "self") -> Term:
    """'Take the red block off the plate' (pass(Y,self,X) ∧ plate(Y)): a grasp of the red block that
    is on the plate; from the table, a grasp alone. A giver that is a person stays a hand-over."""
    core, said = _core(semantics)
    if not (isinstance(core, Predicate) and core.name == PASS and core.arity == 3 and isinstance(core.args[0], Variable)
            and str(core.args[1]) == robot):
        return semantics
    source, thing = core.args[0], core.args[2]
    of_source = [c for c in said if isinstance(c, Predicate) and source in c.args]
    if any(c.name in _PEOPLE for c in of_source):  # "take the cup from the person"
        return semantics
    grasp = Predicate(GRASP, (core.args[1], thing))
    if any(c.name == TABLE for c in of_source):  # "get the knife from the table"
        rest = [c for c in said if c not in of_source]
    else:
        rest = [*said, Predicate("related", (Constant(placing.ON), thing, source))]
    return Predicate(semantics.name, semantics.args[:2] + (conj([grasp, *rest]),))


_PEOPLE = frozenset({"human", "person", "man", "woman", "people", "hand", "hands"})
