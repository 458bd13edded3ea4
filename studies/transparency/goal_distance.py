"""Seed 002's goal distance (section 7.2): |G_E ∪ G_P| − |G_E ∩ G_P| over the relations'
canonical forms (`common.relation_forms`): the study's measure of a learned goal against the
expert's, by the library run and read from a journal alike."""

from __future__ import annotations

from typing import Iterable

from common.relation_forms import normalised
from schemas.tasks import Relation


def goal_distance(expert: Iterable[Relation], learned: Iterable[Relation]) -> int:
    """Hamming-style distance: relations in one goal but not the other, after normalising."""
    e, p = normalised(expert), normalised(learned)
    return len(e | p) - len(e & p)
