"""Conditions of a taught step that the engine checks itself, from its model of the world: where
things are ("the cup is on the plate": the relation models a placement uses), what they are
("the object is a block", "the block is red": their type and colour), and their negations.

The forms, as a lesson writes them (engine/language/lesson_steps.py), grounded to entity ids:

    related(<relation>,<object>,<reference>)   hasProperty(<object>,<word>)   isA(<object>,<kind>)
    not(<condition>)

The reference `table` in related(on,<object>,table) is the table the things stand on ("the cup is on
the table"): the object rests on it when no one holds it and it is on no other thing.

Holding is not here: the world observes `holding(?x,?y)` itself, so a condition about it is
observed like any other (engine/goals/interpreter.py). `holds` gives None for any other form.
"""

from __future__ import annotations

from typing import Callable, Mapping

from engine.goals import placing
from schemas.terms import Predicate, Term

RELATED, PROPERTY, KIND, NOT = "related", "hasProperty", "isA", "not"
TABLE = "table"  # the table the things stand on, as a reference of `on`
FORMS = frozenset({RELATED, PROPERTY, KIND})


def words_of(obj) -> frozenset[str]:
    """The words that fit an object: its type (and a compound type's words) and its colour."""
    return frozenset({obj.type, *obj.type.split("_"), obj.colour} - {""})


def holds(condition: Term, objects: Mapping, bodies: Callable[[], Mapping[str, placing.Body]],
          side: str, held: frozenset[str] = frozenset()) -> bool | None:
    """Whether a grounded condition holds in the world as the robot models it; None when it is
    not one of this module's forms or names something that is not an object here. Left and
    right are seen from `side` (an agent id); `held`: the objects someone holds."""
    if not isinstance(condition, Predicate):
        return None
    args = [str(a) for a in condition.args]
    if condition.name == NOT and condition.arity == 1:
        inner = holds(condition.args[0], objects, bodies, side, held)
        return None if inner is None else not inner
    if condition.name == RELATED and len(args) == 3 and args[0] == placing.ON and args[2] == TABLE:
        return on_the_table(args[1], bodies(), held)
    if condition.name == RELATED and len(args) == 3 and args[0] in placing.RELATIONS:
        return placing.holds(args[1], args[0], args[2], bodies(), side)
    if condition.name in (PROPERTY, KIND) and len(args) == 2 and args[0] in objects:
        return set(args[1].split("_")) <= words_of(objects[args[0]])
    return None


def on_the_table(obj: str, bodies: Mapping[str, placing.Body], held: frozenset[str]) -> bool | None:
    """Whether `obj` rests on the table: no one holds it and it is on no other thing; None if it is not here."""
    if obj not in bodies or bodies[obj].agent:
        return None
    return obj not in held and not any(placing.holds(obj, placing.ON, other, bodies, "")
                                       for other, body in bodies.items() if other != obj and not body.agent)


def held_in(facts) -> frozenset[str]:
    """The objects some agent holds, from the world's holding(agent, object) facts."""
    return frozenset(str(f.args[1]) for f in facts if isinstance(f, Predicate) and f.name == "holding" and f.arity == 2)


def form(condition: Term) -> str:
    """The condition's form without its negation: 'related', 'hasProperty', 'isA', 'holding', ..."""
    while isinstance(condition, Predicate) and condition.name == NOT and condition.arity == 1:
        condition = condition.args[0]
    return condition.name if isinstance(condition, Predicate) else ""
