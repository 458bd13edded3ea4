"""Goal distance of section 7.2: |G_E ∪ G_P| − |G_E ∩ G_P| over normalised relations."""

from __future__ import annotations

from typing import Iterable

from engine.transparency import relations as rel
from engine.transparency.relations import Relation

_CONVERSE = {rel.RIGHT_OF: rel.LEFT_OF, rel.BOTTOM_OF: rel.TOP_OF}


def normalise(r: Relation) -> Relation:
    """Canonical form: Right_Of(A,B)→Left_Of(B,A), Bottom_Of(A,B)→Top_Of(B,A), Next_To sorted."""
    if r.name in _CONVERSE:
        return Relation(_CONVERSE[r.name], r.b, r.a)
    if r.name == rel.NEXT_TO and r.b < r.a:
        return Relation(r.name, r.b, r.a)
    return r


def normalised(goal: Iterable[Relation]) -> frozenset[Relation]:
    """The set of canonical forms of a goal."""
    return frozenset(normalise(r) for r in goal)


def goal_distance(expert: Iterable[Relation], learned: Iterable[Relation]) -> int:
    """Hamming-style distance: relations in one goal but not the other, after normalising."""
    e, p = normalised(expert), normalised(learned)
    return len(e | p) - len(e & p)
