"""Move-action segmentation: snapshot at "I am moving an object", diff at "Did you see that".

The object of attention is the object whose pose changed most; the action's objectives
are the relations that changed, i.e. those true after the move that were not true before
(the end state the move brought about), over every pair of objects.
"""

from __future__ import annotations

from engine.transparency import beliefs as beliefs_
from engine.transparency import relations
from schemas.tasks import MoveObserved

MIN_DISPLACEMENT = 0.005  # metres; below this nothing is considered moved (tracker jitter)


def object_of_attention(before: beliefs_.Beliefs, after: beliefs_.Beliefs) -> tuple[str, float]:
    """The id that changed most and by how much; ('', 0.0) when nothing moved."""
    best, best_d = "", 0.0
    for b in after.objects:
        old = before.get(b.id)
        if old is None:
            continue
        d = beliefs_.displacement(old, b)
        if d > best_d:  # objects are sorted by id, so ties keep the smallest id
            best, best_d = b.id, d
    return (best, best_d) if best_d >= MIN_DISPLACEMENT else ("", 0.0)


def moved_objects(before: beliefs_.Beliefs, after: beliefs_.Beliefs) -> tuple[str, ...]:
    """Every id whose pose changed beyond tracker jitter, sorted."""
    out = []
    for b in after.objects:
        old = before.get(b.id)
        if old is not None and beliefs_.displacement(old, b) >= MIN_DISPLACEMENT:
            out.append(b.id)
    return tuple(out)


def changed_relations(
    before: beliefs_.Beliefs, after: beliefs_.Beliefs, models: relations.RelationModels
) -> tuple[relations.Relation, ...]:
    """Relations true after but not before, sorted."""
    was = set(relations.true_relations(models, before.positions()))
    now = relations.true_relations(models, after.positions())
    return tuple(r for r in now if r not in was)


def observe_move(
    before: beliefs_.Beliefs, after: beliefs_.Beliefs, models: relations.RelationModels
) -> MoveObserved:
    """Segment one move: object of attention and objectives from two snapshots."""
    obj, d = object_of_attention(before, after)
    return MoveObserved(
        object=obj,
        objectives=changed_relations(before, after, models),
        displacement=d,
        moved=moved_objects(before, after),
    )
