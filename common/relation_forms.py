"""Seed 002's spatial relations in their three forms, below the engine and the studies alike:
written ('Left_Of(panel, tag_17)', as task files and the seed's tables give them), canonical
(Right_Of(a, b) is Left_Of(b, a), Bottom_Of(a, b) is Top_Of(b, a), Next_To's referents sorted:
one form for relations that say the same) and said (the words the robot says a relation with,
"to the left of"). The task learner, the robot's wording, and the study's teachers and its goal
distance (`studies.transparency.goal_distance`) all take them here."""

from __future__ import annotations

from typing import Iterable

from common.relation_models import BOTTOM_OF, LEFT_OF, NEXT_TO, RIGHT_OF, TOP_OF
from schemas.tasks import Relation

# the words the robot says each relation with ("the cup to be to the left of the plate")
RELATION_PHRASES = {
    NEXT_TO: "next to",
    LEFT_OF: "to the left of",
    RIGHT_OF: "to the right of",
    TOP_OF: "on top of",
    BOTTOM_OF: "below",
}

_CONVERSE = {RIGHT_OF: LEFT_OF, BOTTOM_OF: TOP_OF}


def parse_relation(text: str) -> Relation:
    """Parse 'Left_Of(panel, tag_17)' into a Relation."""
    name, _, rest = text.strip().partition("(")
    if not rest.endswith(")"):
        raise ValueError(f"not a relation: {text!r}")
    args = [a.strip() for a in rest[:-1].split(",")]
    if len(args) != 2 or not all(args):
        raise ValueError(f"a relation has two referents: {text!r}")
    return Relation(name.strip(), args[0], args[1])


def normalise(r: Relation) -> Relation:
    """Canonical form: Right_Of(A,B)→Left_Of(B,A), Bottom_Of(A,B)→Top_Of(B,A), Next_To sorted."""
    if r.name in _CONVERSE:
        return Relation(_CONVERSE[r.name], r.b, r.a)
    if r.name == NEXT_TO and r.b < r.a:
        return Relation(r.name, r.b, r.a)
    return r


def normalised(goal: Iterable[Relation]) -> frozenset[Relation]:
    """The set of canonical forms of a goal."""
    return frozenset(normalise(r) for r in goal)
