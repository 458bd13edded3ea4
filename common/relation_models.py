"""Seed 002's spatial relation models as values, and whether a relation holds under them.

A relation model is the mean and covariance of one relational feature over positive examples
(Relational_Position(A, B) = p_A - p_B, Relational_Distance(A, B) = |p_A - p_B|_2); a relation holds
when the sample lies within `threshold` deviations of the mean (Mahalanobis distance). The engine's
task learner and placing decide with them (`engine.transparency.relations` trains and loads them) and
the state's relations view reads a journal's recorded models with them: it sits below both, so a view
over recorded models needs no decider's library. numpy only.

Frame: metres on the table plane, x to the teacher's right, y away from the teacher ("top" as seen
by the ceiling camera), z up.
"""

from __future__ import annotations

import math
from typing import Mapping, Sequence

import msgspec
import numpy as np

from schemas.tasks import Relation

LEFT_OF = "Left_Of"
RIGHT_OF = "Right_Of"
TOP_OF = "Top_Of"
BOTTOM_OF = "Bottom_Of"
NEXT_TO = "Next_To"
RELATION_NAMES: tuple[str, ...] = (LEFT_OF, RIGHT_OF, TOP_OF, BOTTOM_OF, NEXT_TO)

POSITION = "Relational_Position"
DISTANCE = "Relational_Distance"
FEATURE_OF: dict[str, str] = {
    LEFT_OF: POSITION,
    RIGHT_OF: POSITION,
    TOP_OF: POSITION,
    BOTTOM_OF: POSITION,
    NEXT_TO: DISTANCE,
}

THRESHOLD = 2.0


class RelationModel(msgspec.Struct, frozen=True):
    """Mean and covariance of one relational feature over positive examples."""

    name: str
    feature: str
    mean: tuple[float, ...]
    cov: tuple[tuple[float, ...], ...]
    n: int = 0


class RelationModels(msgspec.Struct, frozen=True):
    """The relational alphabet: one model per relation name, sorted by name."""

    models: tuple[RelationModel, ...]
    threshold: float = THRESHOLD
    version: int = 1

    def get(self, name: str) -> RelationModel:
        """The model named `name`; KeyError if the alphabet lacks it."""
        for model in self.models:
            if model.name == name:
                return model
        raise KeyError(name)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.models)


def feature_value(feature: str, rel_position: np.ndarray) -> np.ndarray:
    """The feature vector(s) for relational position(s) of shape (..., 3)."""
    rel_position = np.asarray(rel_position, dtype=float)
    if feature == POSITION:
        return rel_position
    if feature == DISTANCE:
        return np.linalg.norm(rel_position, axis=-1, keepdims=True)
    raise ValueError(f"unknown feature {feature!r}")


def mahalanobis(model: RelationModel, rel_position: np.ndarray) -> np.ndarray:
    """Distance from the model mean in units of deviation, for position(s) (..., 3)."""
    x = feature_value(model.feature, rel_position) - np.asarray(model.mean)
    inv = np.linalg.inv(np.asarray(model.cov))
    return np.sqrt(np.maximum(np.einsum("...i,ij,...j->...", x, inv, x), 0.0))


def log_density(model: RelationModel, rel_position: np.ndarray) -> np.ndarray:
    """Gaussian log density of the feature at relational position(s) (..., 3)."""
    cov = np.asarray(model.cov)
    k = cov.shape[0]
    m2 = mahalanobis(model, rel_position) ** 2
    _, logdet = np.linalg.slogdet(cov)
    return -0.5 * (m2 + logdet + k * math.log(2 * math.pi))


def holds(models: RelationModels, relation: Relation, positions: Mapping[str, Sequence[float]]) -> bool:
    """Whether `relation` is true for the given object positions."""
    model = models.get(relation.name)
    rel = np.asarray(positions[relation.a], float) - np.asarray(positions[relation.b], float)
    return bool(mahalanobis(model, rel) <= models.threshold)


def true_relations(models: RelationModels, positions: Mapping[str, Sequence[float]]) -> tuple[Relation, ...]:
    """Every relation of the alphabet that holds between two distinct objects, sorted."""
    ids = sorted(positions)
    if len(ids) < 2:
        return ()
    p = np.asarray([positions[i] for i in ids], dtype=float)
    rel = p[:, None, :] - p[None, :, :]
    off_diagonal = ~np.eye(len(ids), dtype=bool)
    found: list[Relation] = []
    for model in models.models:
        ok = (mahalanobis(model, rel) <= models.threshold) & off_diagonal
        for i, j in zip(*np.nonzero(ok)):
            found.append(Relation(model.name, ids[i], ids[j]))
    return tuple(sorted(found))
