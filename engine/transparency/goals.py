"""Consistent goal constraints across corresponding actions or demonstrations (Algorithm 4.1)."""

from __future__ import annotations

from typing import Iterable, Sequence

from engine.transparency.relations import Relation

# count/n must exceed this; just below 1 means "present in every one of n < 100 sets",
# the thesis's "anything that is consistent in every action in every demonstration".
from schemas.tasks import DEFAULT_THRESHOLD  # noqa: E402 - the value lives with the state it defaults


def consistent_goals(goal_sets: Sequence[Iterable[Relation]], threshold: float = DEFAULT_THRESHOLD) -> tuple[Relation, ...]:
    """Relations whose frequency over the n goal sets G_1..G_n exceeds `threshold`, sorted."""
    sets = [frozenset(g) for g in goal_sets]
    n = len(sets)
    if n == 0:
        return ()
    candidates = sorted(set().union(*sets))
    return tuple(r for r in candidates if sum(r in g for g in sets) / n > threshold)
