"""Where to put the object of an action: Nelder-Mead on the joint density of its relations (5.3).

The objective is the joint probability P(R1|pos)·P(R2|pos)·… of the action's relations that
involve the object (others cannot change by moving it), maximised over the object's
position on the table plane, its height kept. The start is the average of the positions
the means of the first two relations imply. When the joint maximum leaves a relation
false, a second Nelder-Mead run from it minimises the total excess over two deviations;
if some relation is still false the set is reported unsatisfiable, with the best
compromise found.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import msgspec
import numpy as np

from engine.transparency import beliefs as beliefs_
from engine.transparency import nelder_mead
from engine.transparency import relations as rel
from engine.transparency.plans import PlanAction
from engine.transparency.relations import Relation

_MARGIN = 0.1  # aim a little inside the two-deviation boundary when repairing


class Placement(msgspec.Struct, frozen=True):
    """The position chosen for an action's object and which of its relations hold there."""

    object: str
    position: tuple[float, float, float]
    satisfied: tuple[Relation, ...]
    unsatisfied: tuple[Relation, ...]
    log_probability: float

    @property
    def satisfiable(self) -> bool:
        return not self.unsatisfied


def _implied_position(r: Relation, obj: str, pos: Mapping, model: rel.RelationModel) -> np.ndarray:
    other = r.b if r.a == obj else r.a
    sign = 1.0 if r.a == obj else -1.0
    p_other = np.asarray(pos[other], float)
    if model.feature == rel.POSITION:
        return p_other + sign * np.asarray(model.mean)
    away = np.asarray(pos[obj], float) - p_other
    norm = np.linalg.norm(away[:2])
    unit = np.array([1.0, 0.0, 0.0]) if norm < 1e-9 else np.array([away[0], away[1], 0.0]) / norm
    return p_other + model.mean[0] * unit


def _terms(action: PlanAction, pos: Mapping) -> list[Relation]:
    obj = action.object
    return [r for r in action.objectives if obj in (r.a, r.b) and r.a != r.b and r.a in pos and r.b in pos]


def start_position(action: PlanAction, beliefs: beliefs_.Beliefs, models: rel.RelationModels) -> np.ndarray:
    """The Nelder-Mead start of 5.3: the average of the positions the first two relations' means imply."""
    return _start(action, beliefs.positions(), models)


def _start(action: PlanAction, pos: Mapping[str, Sequence[float]], models: rel.RelationModels) -> np.ndarray:
    terms = _terms(action, pos)
    if not terms:
        return np.asarray(pos[action.object], float)
    implied = [_implied_position(r, action.object, pos, models.get(r.name)) for r in terms[:2]]
    return np.mean(implied, axis=0)


def placement(action: PlanAction, beliefs: beliefs_.Beliefs, models: rel.RelationModels) -> Placement:
    """Best position for `action.object` given its objectives and the current beliefs."""
    pos = beliefs.positions()
    if action.object not in pos:
        raise KeyError(f"no belief about {action.object!r}")
    return best_position(action.object, action.objectives, pos, models)


def best_position(obj: str, relations: tuple[Relation, ...], pos: Mapping[str, Sequence[float]],
                  models: rel.RelationModels) -> Placement:
    """The Nelder-Mead search of 5.3 for `obj` among `pos` (id -> x, y, z in the relation
    models' frame): the position that maximises the joint density of the relations involving
    `obj`, repaired toward two deviations when one is left false; its height kept. Shared by the
    task learner (`placement`) and the goal manager's placing (`engine.goals.placing`)."""
    terms = _terms(PlanAction(obj, tuple(relations)), pos)
    here = np.asarray(pos[obj], float)
    if not terms:
        return Placement(obj, tuple(map(float, here)), (), (), 0.0)
    z = here[2]
    others = np.asarray([pos[r.b if r.a == obj else r.a] for r in terms], float)
    signs = np.asarray([1.0 if r.a == obj else -1.0 for r in terms])[:, None]
    ms = [models.get(r.name) for r in terms]
    # The models' constants once, not per evaluation, as Python floats: the searches evaluate the
    # objective a few hundred times, and numpy's cost per call on three numbers is most of it.
    # Each term's arithmetic is numpy's, in numpy's order (`_squared`), so the values are its own.
    terms_of = [(float(s), tuple(map(float, o)), m.feature == rel.POSITION, tuple(map(float, m.mean)),
                 tuple(tuple(map(float, row)) for row in np.linalg.inv(np.asarray(m.cov)))
                 if m.feature == rel.POSITION else 1.0 / m.cov[0][0]) for s, o, m in zip(signs[:, 0], others, ms)]
    const = sum(-0.5 * (np.linalg.slogdet(np.asarray(m.cov))[1] + len(m.mean) * math.log(2 * math.pi)) for m in ms)
    z = float(z)

    def squared(xy) -> list[float]:
        """Squared Mahalanobis distance of every term, in the order of `terms`."""
        return [_squared(xy[0], xy[1], z, term) for term in terms_of]

    def rel_positions(xy: np.ndarray) -> list[np.ndarray]:
        p = np.array([xy[0], xy[1], z])
        return [s * (p - o) for s, o in zip(signs[:, 0], others)]

    def neg_log_joint(xy) -> float:
        return -(const - 0.5 * _sum(squared(xy)))

    limit = models.threshold - _MARGIN

    def excess(xy) -> float:
        over = [math.sqrt(d) - limit for d in squared(xy)]
        return _sum([0.0 if e < 0.0 else e * e for e in over])

    start = _start(PlanAction(obj, tuple(terms)), pos, models)[:2]
    opts = {"xatol": 1e-5, "fatol": 1e-9, "maxiter": 2000}
    best = nelder_mead.minimize(neg_log_joint, start, **opts)
    if excess(best) > 0.0:
        repaired = nelder_mead.minimize(lambda xy: excess(xy) + 1e-6 * neg_log_joint(xy), best, **opts)
        if excess(repaired) < excess(best):
            best = repaired

    def held(xy: np.ndarray) -> list[bool]:
        return [float(rel.mahalanobis(m, v)) <= models.threshold for m, v in zip(ms, rel_positions(xy))]

    if not all(held(best)):
        best = _most_held(best, terms, obj, pos, models, excess, held)
    final = np.array([best[0], best[1], z])
    dists = [float(rel.mahalanobis(m, v)) for m, v in zip(ms, rel_positions(best))]
    ok = tuple(sorted(r for r, d in zip(terms, dists) if d <= models.threshold))
    bad = tuple(sorted(r for r, d in zip(terms, dists) if d > models.threshold))
    return Placement(obj, tuple(float(v) for v in final), ok, bad, -neg_log_joint(best))


def _squared(x: float, y: float, z: float, term) -> float:
    """One term's squared Mahalanobis distance at (x, y, z), as numpy computes it: the relative
    position sign·(p − other); a position term's quadratic form summed over i then j from zero
    (einsum's order), a distance term's norm ((a² + b²) + c², linalg.norm's); at least zero."""
    sign, other, is_position, mean, inv = term
    v = (sign * (x - other[0]), sign * (y - other[1]), sign * (z - other[2]))
    if is_position:
        d = (v[0] - mean[0], v[1] - mean[1], v[2] - mean[2])
        q = 0.0
        for i in (0, 1, 2):
            for j in (0, 1, 2):
                q += d[i] * inv[i][j] * d[j]
    else:
        d0 = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) - mean[0]
        q = d0 * d0 * inv
    return 0.0 if q < 0.0 else q


def _sum(values: list[float]) -> float:
    """numpy's sum of a 1-d array: one after another below eight values, pairwise above."""
    if len(values) >= 8:
        return float(np.sum(np.asarray(values, float)))
    total = 0.0
    for v in values:
        total += v
    return total


def _most_held(best: np.ndarray, terms: list[Relation], obj: str, pos: Mapping, models: rel.RelationModels,
               excess, held) -> np.ndarray:
    """No place satisfies every relation: of the joint compromise and the best place for the
    relations with each other object alone (in id order), the one where most relations hold,
    then the least excess. A compromise between far-apart references would otherwise satisfy none."""
    others = sorted({r.b if r.a == obj else r.a for r in terms})
    candidates = [best]
    if len(others) > 1:
        for other in others:
            alone = tuple(r for r in terms if other in (r.a, r.b))
            candidates.append(np.asarray(best_position(obj, alone, pos, models).position[:2], float))
    return max(candidates, key=lambda xy: (sum(held(xy)), -excess(xy)))
