""""Point at every block", "put the blocks on the plate", "find both cups": the command once for
each referent, in order; "put the blocks together" (a collective placement) once for each after
the first, next to the first (the parser's resolution lists them in `each`: the semantics binds the
first), and said before it is done when there are several. A group said as the place of a
placement ("beside the pile of blocks") is one place, not a command per member: the member
nearest the thing put there."""

from __future__ import annotations

import re
from typing import Callable

from engine.goals import phrases, placing
from engine.language import acts
from schemas.terms import Constant, Predicate, Term

# The argument of a command that is a place's reference, not a thing acted on (by position).
_PLACES = {placing.PUT: 3}
EACH_OTHER = "eachOther"  # the place of "put the blocks together", "next to each other" (lexicon)


def for_each(resolution, nearest: Callable[[str, tuple[str, ...]], str] | None = None) -> list[Term]:
    """The resolved command once per referent of each quantified reference (the first as
    resolved), in the order the resolution lists them; a group that is the reference of a
    placement is its member `nearest` the thing placed (the first when `nearest` is None)."""
    commands = [resolution.semantics]
    for variable, referents in sorted(getattr(resolution, "each", {}).items()):
        first = resolution.bindings.get(variable)
        if first is None or Constant(first) not in _arguments(acts.core(resolution.semantics)):
            continue  # "the thing taller than the blocks": the blocks only pick it
        if _placed_together(resolution.semantics, first):  # "put the blocks together": by the first of them
            commands = [_replaced(_replaced(c, first, r), EACH_OTHER, referents[0]) for c in commands for r in referents[1:]]
            continue
        place_of = _placed(resolution.semantics, first)
        if place_of is not None:
            one = nearest(place_of, referents) if nearest is not None else first
            commands = [_replaced(c, first, one) for c in commands]
            continue
        commands = [_replaced(c, first, r) for c in commands for r in referents]
    return commands


def _arguments(term: Term | None) -> tuple[Term, ...]:
    return term.args if isinstance(term, Predicate) else ()


def _placed_together(semantics: Term, reference: str) -> bool:
    """Whether the command puts the group `reference` stands for by one another ("together",
    "next to each other": the place is the group itself)."""
    core = acts.core(semantics)
    at = _PLACES.get(core.name) if core is not None else None
    return (at is not None and len(core.args) > at and core.args[at] == Constant(EACH_OTHER)
            and core.args[1] == Constant(reference))


def _placed(semantics: Term, reference: str) -> str | None:
    """The thing placed, when `reference` is the place's reference of the command's placement."""
    core = acts.core(semantics)
    at = _PLACES.get(core.name) if core is not None else None
    if at is None or len(core.args) <= at or core.args[at] != Constant(reference):
        return None
    return str(core.args[1])


def one_by_one(commands: list[Term], phrase: Callable[[Predicate], str], does: Callable[[str], bool]) -> str | None:
    """What the robot says before doing an instruction for each of several things: 'I will point
    to the blue block, then point to the red block.'; None for one, for a question, or for an
    action the robot does not know (`does`: its name is one it can do)."""
    cores = [c for command in commands if (c := acts.core(command)) is not None]
    return planned(cores, phrase, does) if len(cores) == len(commands) else None


def planned(goals: list[Predicate], phrase: Callable[[Predicate], str], does: Callable[[str], bool]) -> str | None:
    """'I will point to the blue block, then point to the red block.' for several goals the robot
    does; None for fewer than two, or when one is not the robot's to do."""
    if len(goals) < 2 or not all(does(g.name) for g in goals):
        return None
    return f"I will {', then '.join(phrase(g) for g in goals)}."


def verb_phrase(describe: Callable[[str], str], core: Predicate) -> str:
    """'point to the blue block', 'put the cup on the plate', 'look at the red block'."""
    return phrases.verb_phrase(describe, core.name, [str(a) for a in core.args[1:]])


def _replaced(term: Term, old: str, new: str) -> Term:
    if isinstance(term, Constant):
        return Constant(new) if term.name == old else term
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(_replaced(a, old, new) for a in term.args))
    return term


_COUNTED = re.compile(r"^I see (?:only \w+ .+, not \w+|\w+ .+, not \w+|no other .+|nothing else)$")


def miscounted(reason: str) -> str | None:
    """A reference that failed on how many things there are ("the three cups": "I see only two
    cups, not three."; "the rest": "I see nothing else."), as said; None for any other reason."""
    return f"{reason}." if _COUNTED.match(reason) else None
