"""The table as where a thing goes (docs/language/lessons.md, section 2): "put it on the table",
"move the cup onto the table", "set the knife back down on the table".

The table is what the things stand on, not a thing the robot sees, so a placement on it is no
placement on an object: the lexicon reads "on the table" after a verb of putting as the place
`putObject(self,X,on,table)`; "onto the table" said with the table as a noun phrase is the same
place (`as_place`); and a verb that needs a place takes "on the table" at the end of its object
as that place, not as a description of the object ("put the knife on the table": the knife is to
end on the table; every thing it sees is on the table), when nothing else was said of where
(`attached`). Once the object is known (`decided`), what putting it on the table means follows
from where it is:

* in the robot's hand: let go of it, as "put it down" (it is over the table);
* resting on another thing (the cup on the plate): put it beside that thing, on the table;
* on the table already: nothing to do, said ("The knife is already on the table."); while a task
  is taught that is said and where it goes asked, as for "put the cup" (the step is not dropped);
* in someone else's hand: nothing done, said.

With a relation said of the thing as well ("put the knife next to the cup on the table"), that
relation is where it goes and "on the table" says where its landmark is (`landmark_first`).

The table as a state ("the goal is that the cup is on the table", "if the knife is on the table,
then ..."; Rosie's lessons): the parser reads "on the table" as "it is there" (`seen`), which a
condition cannot check; a clause that says the table is the state related(on,X,table)
(`as_state`), which engine/goals/conditions.py judges (no one holds X and it is on no other thing),
and a goal of it is reached as putting it on the table is (`reaching`).
"""

from __future__ import annotations

import re
from typing import Callable, NamedTuple

from engine import world as world_model
from engine.goals import conditions, placing
from engine.language import acts
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, pred

TABLE = "table"
PUT, RELEASE = placing.PUT, "releaseObject"
WITHOUT_PLACE = frozenset({PUT, placing.MOVE})  # putObject(self,X), moveObject(self,X): where or which way not said
TABLE_WORDS = frozenset({"table", "tabletop"})
# "... the knife on the table", "... the cup back down onto the tabletop again": the place said last
# (the end of the command: the utterance's end or the next clause)
_NAMES_THE_TABLE = re.compile(r"\b(?:(?:back|down)\s+)?(?:on|onto|upon)\s+(?:the\s+)?(?:table\s+top|tabletop|table)\b", re.I)
_SAID_LAST = re.compile(r"\b(?:(?:back|down)\s+){0,2}(?:on|onto|on\s+to)\s+the\s+(?:table|tabletop|table\s+top)"
                        r"(?:\s+(?:again|please|now|for\s+me))*(?=\s*(?:[.,;:!?]|\band\b|\bthen\b|$))", re.I)


class Decided(NamedTuple):
    semantics: Term | None  # what to do instead (None: nothing to do)
    reply: str = ""  # said when nothing is done
    already: bool = False  # nothing to do because the thing is on the table already


def _instruction(semantics: Term, names: frozenset[str] = frozenset({PUT})) -> tuple[Predicate, list[Term]] | None:
    core = acts.core(semantics)
    if core is None or core.name not in names or str(core.args[0]) != "self":
        return None
    return core, conjuncts(semantics.args[2])[1:]


def _with_core(semantics: Predicate, core: Term, said: list[Term]) -> Term:
    return Predicate(semantics.name, semantics.args[:2] + (conj([core, *said]),))


def as_place(semantics: Term) -> Term:
    """'Move the cup onto the table' (putObject(self,X,on,Y) ∧ table(Y) ∧ definite(Y)): the table
    as the place, putObject(self,X,on,table)."""
    found = _instruction(semantics)
    if found is None or found[0].arity != 4 or not isinstance(found[0].args[3], Variable):
        return semantics
    core, said = found
    y = core.args[3]
    marks = [t for t in said if isinstance(t, Predicate) and t.arity == 1 and t.args[0] == y]
    if not any(t.name in TABLE_WORDS for t in marks) or any(y in _arguments(t) for t in said if t not in marks):
        return semantics
    placed = Predicate(PUT, core.args[:3] + (Constant(TABLE),))
    return _with_core(semantics, placed, [t for t in said if t not in marks])


def landmark_first(semantics: Term) -> Term:
    """'Put the knife next to the cup on the table': read as the knife next to the cup put on the
    table, the relation said of the thing is where it goes (every landmark here is on the table)."""
    found = _instruction(semantics)
    if found is None or not is_on_the_table(semantics):
        return semantics
    core, said = found
    relations = [t for t in said if isinstance(t, Predicate) and t.name == "related" and t.arity == 3
                 and t.args[1] == core.args[1] and str(t.args[0]) in placing.RELATIONS]
    if len(relations) != 1:
        return semantics
    relation, _, landmark = relations[0].args
    placed = Predicate(PUT, (core.args[0], core.args[1], relation, landmark))
    return _with_core(semantics, placed, [t for t in said if t is not relations[0]])


def attached(semantics: Term, text: str) -> Term:
    """'Put the knife on the table.' read as putting the knife (on the table) with no place, 'move
    the cup on the table' as a move with no way: the place said last is where it goes (a verb that
    needs a place takes it)."""
    found = _instruction(semantics, WITHOUT_PLACE)
    if found is None or found[0].arity != 2 or not _SAID_LAST.search(text):
        return semantics
    core, said = found
    return _with_core(semantics, Predicate(PUT, (core.args[0], core.args[1], Constant(placing.ON), Constant(TABLE))), said)


def _arguments(term: Term) -> tuple[Term, ...]:
    return term.args if isinstance(term, Predicate) else ()


def is_on_the_table(semantics: Term) -> bool:
    found = _instruction(semantics)
    return found is not None and found[0].arity == 4 and str(found[0].args[3]) == TABLE


def decided(semantics: Term, entity: Callable[[str], str], world: world_model.World, robot: str, speaker: str,
            describe: Callable[[str], str]) -> Decided:
    """What putting the object on the table means, from where it is (the module's docstring)."""
    core, said = _instruction(semantics)
    thing = core.args[1]
    obj = entity(str(thing))
    if pred("holding", robot, obj) in world.facts:
        return Decided(_with_core(semantics, Predicate(RELEASE, (core.args[0], thing)), said))
    holder = next((a for a in sorted(world.agents) if a != robot and pred("holding", a, obj) in world.facts), None)
    if holder is not None:
        who = "You are" if holder == speaker else f"{describe(holder)[:1].upper()}{describe(holder)[1:]} is"
        return Decided(None, f"{who} holding {describe(str(thing))}; I can put it on the table once I have it.")
    support = _resting_on(obj, world, robot, speaker)
    if support is not None:
        beside = Predicate(PUT, (core.args[0], thing, Constant(placing.NEXT_TO), Constant(support)))
        return Decided(_with_core(semantics, beside, said))
    said_thing = describe(str(thing))
    return Decided(None, f"{said_thing[:1].upper()}{said_thing[1:]} is already on the table.", already=True)


def without_place(semantics: Term) -> Term:
    """'Put the cup on the table' as 'put the cup' (where not said): while a task is taught, a thing
    on the table already is no reason to drop the step; where it goes is asked instead."""
    core, said = _instruction(semantics)
    return _with_core(semantics, Predicate(PUT, core.args[:2]), said)


def _resting_on(obj: str, world: world_model.World, robot: str, side: str) -> str | None:
    """The thing `obj` rests on, if it rests on one (the first in id order)."""
    if obj not in world.objects:
        return None
    bodies = placing.bodies(world.objects, world.agents, robot)
    for other in sorted(world.objects):
        if other != obj and placing.holds(obj, placing.ON, other, bodies, side):
            return other
    return None


def as_state(claim: Term, clause: str) -> Term | None:
    """'the cup is on the table' (the parser's claim seen(X)) as related(on,X,table), 'the cup is not
    on the table' (negated(seen(X))) as its not(...); None when the claim is neither or the clause does
    not say the table ('the cup is here')."""
    if isinstance(claim, Predicate) and claim.name == "negated" and claim.arity == 1:
        state = as_state(claim.args[0], clause)
        return None if state is None else Predicate(conditions.NOT, (state,))
    if not (isinstance(claim, Predicate) and claim.name == "seen" and claim.arity == 1 and _NAMES_THE_TABLE.search(clause)):
        return None
    return Predicate(conditions.RELATED, (Constant(placing.ON), claim.args[0], Constant(conditions.TABLE)))


def said_as_a_state(clause: str) -> str:
    """ "the cup is back on the tabletop" as the lexicon has the state: "the cup is on the table"."""
    return _NAMES_THE_TABLE.sub("on the table", clause)


def is_state(condition: Term) -> bool:
    return (isinstance(condition, Predicate) and condition.name == conditions.RELATED and condition.arity == 3
            and str(condition.args[0]) == placing.ON and str(condition.args[2]) == conditions.TABLE)


def reaching(condition: Term) -> Term:
    """The step that makes 'X is on the table' true: putting X on the table, decided from where X is
    when the step runs (engine/goals/interpreter.py: let go of it, or put it beside what it rests on)."""
    return Predicate(PUT, (Constant("self"), condition.args[1], Constant(placing.ON), Constant(TABLE)))
