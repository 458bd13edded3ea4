""""Point at every block", "put the blocks on the plate", "find both cups": the command once for
each referent, in order; "put the blocks together" (a collective placement) once for each after
the first, next to the first (the parser's resolution lists them in `each`: the semantics binds the
first), and said before it is done when there are several. A group said as the place of a
placement ("beside the pile of blocks") is one place, not a command per member: the member
nearest the thing put there."""

from __future__ import annotations

import re
from typing import Callable

from engine.dialogue import together
from engine.goals import phrases, placing
from engine.language import acts
from engine.nlu import quantities
from schemas.terms import Constant, Predicate, Term

# The argument of a command that is a place's reference, not a thing acted on (by position).
_PLACES = {placing.PUT: 3}
EACH_OTHER = quantities.EACH_OTHER  # the place of "put the blocks together", "stack them" (lexicon)


def for_each(resolution, nearest: Callable[[str, tuple[str, ...]], str] | None = None) -> list[Term]:
    """The resolved command once per referent of each quantified reference (the first as
    resolved), in the order the resolution lists them; a group that is the reference of a
    placement is its member `nearest` the thing placed (the first when `nearest` is None)."""
    commands = [resolution.semantics]
    for variable, referents in sorted(getattr(resolution, "each", {}).items()):
        first = resolution.bindings.get(variable)
        if first is None or Constant(first) not in _about(resolution.semantics):
            continue  # "grab the thing taller than the blocks": the blocks only pick it
        if _placed_together(resolution.semantics, first):  # "put the blocks together": by the first of them
            commands = [_replaced(_replaced(c, first, r), EACH_OTHER, _by(resolution.semantics, referents, i))
                        for c in commands for i, r in enumerate(referents) if i]
            continue
        place_of = _placed(resolution.semantics, first)
        if place_of is not None:
            one = nearest(place_of, referents) if nearest is not None else first
            commands = [_replaced(c, first, one) for c in commands]
            continue
        commands = [_replaced(c, first, r) for c in commands for r in referents]
    return commands


YES_NO = "askIf"


def asked_together(commands: list[Term]) -> list[Term]:
    """'Are the blocks red?', 'is every block on the table?': a yes/no question asked of each of several things is
    one question (answered once: "No: the blue block is blue; the red block is red."); any other commands as they
    are."""
    if len(commands) < 2 or not all(isinstance(c, Predicate) and c.name == "QUESTION" and c.arity == 3
                                    and isinstance(c.args[2], Predicate) and c.args[2].name == YES_NO
                                    for c in commands):
        return commands
    first = commands[0]
    return [Predicate(first.name, first.args[:2] + (Predicate(together.ASKED, tuple(c.args[2] for c in commands)),))]


def _by(semantics: Term, referents: tuple[str, ...], i: int) -> str:
    """What the `i`th of a group placed together goes by: the first ("put the blocks together"),
    or, for a stack, the one before it ("stack the blocks": each on the last one put)."""
    return referents[i - 1] if acts.core(semantics).args[2] == Constant(placing.ON) else referents[0]


def _about(semantics: Term) -> frozenset[Term]:
    """What an act is about: an instruction's action's arguments ("point at the blocks"); every
    thing a question or a statement names ("where are the blocks?", "the blocks are red": each
    block is asked or told about, as a command is done for each)."""
    if acts.instructed(semantics) is not None:
        core = acts.core(semantics)
        return frozenset(core.args) if core is not None else frozenset()
    return frozenset(_constants(semantics.args[2])) if isinstance(semantics, Predicate) and semantics.arity == 3 else frozenset()


def _constants(term: Term):
    if isinstance(term, Constant):
        yield term
    elif isinstance(term, Predicate):
        for a in term.args:
            yield from _constants(a)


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
# "I see nothing above the red block", "I see no block on the plate": what its words say was
# understood, and nothing in sight is so ("like that": what was said of it is not said back).
_NONE_TOGETHER = re.compile(r"^I see no [\w ]+ together$")  # "the blocks touching each other": none of them is
_NOTHING_SO = re.compile(r"^I see (?:nothing|no [\w ]+?) (?!like that$)(?:[a-z]+ )*(?:of|to|on|above|below|under|behind|"
                         r"near|between|beside|over|underneath|beneath) .+$")


def seen_otherwise(reason: str) -> str | None:
    """A reference that failed on what there is: how many ("the three cups": "I see only two cups,
    not three."; "the rest": "I see nothing else.") or nothing so placed ("remove above red blocks":
    "I see nothing above the red block."), said as what the robot sees; None for any other reason."""
    return f"{reason}." if _COUNTED.match(reason) or _NOTHING_SO.match(reason) or _NONE_TOGETHER.match(reason) else None
