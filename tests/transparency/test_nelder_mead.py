"""The placement search on Python floats is scipy's Nelder-Mead and numpy's objective, to the bit:
a placement decided again on replay, or by a tree that still used scipy, is the same point."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import optimize

from engine.transparency import nelder_mead
from engine.transparency import relations as rel
from engine.transparency.placement import _squared, _sum, best_position
from engine.transparency.relations import Relation
from engine.goals.placing import models

coordinate = st.floats(-1.0, 1.0, allow_nan=False)
OPTIONS = {"xatol": 1e-5, "fatol": 1e-9}


def _objective(kind: int, cx: float, cy: float, a: float, b: float):
    def f(p) -> float:
        x, y = float(p[0]) - cx, float(p[1]) - cy
        if kind == 0:  # a quadratic bowl, tilted
            return a * x * x + b * x * y + y * y
        if kind == 1:  # a ring: a distance relation's shape
            return a * (math.sqrt(x * x + y * y) - 0.1) ** 2
        if kind == 2:  # Rosenbrock's valley: many shrinks and contractions
            return 100 * (y - x * x) ** 2 + (1 - x) ** 2
        if kind == 3:  # flat inside a band: ties between vertices
            return max(0.0, abs(x) - 0.05) ** 2
        return math.nan if x > 0.3 else x * x + y * y  # NaN where scipy sorts it last

    return f


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 4), coordinate, coordinate, st.floats(0.1, 50.0), st.floats(-5.0, 5.0),
       st.one_of(st.just(0.0), coordinate), coordinate, st.sampled_from([2000, 40, 3]))
def test_the_search_is_scipys_to_the_bit(kind, cx, cy, a, b, x0, y0, maxiter):
    f = _objective(kind, cx, cy, a, b)
    with np.errstate(invalid="ignore"):
        theirs = optimize.minimize(f, np.array([x0, y0]), method="Nelder-Mead", options=dict(OPTIONS, maxiter=maxiter)).x
    ours = nelder_mead.minimize(f, (x0, y0), maxiter=maxiter, **OPTIONS)
    assert ours == (float(theirs[0]), float(theirs[1]))


@settings(max_examples=300, deadline=None)
@given(st.tuples(coordinate, coordinate, coordinate), st.tuples(coordinate, coordinate, coordinate),
       st.sampled_from([1.0, -1.0]), st.sampled_from([m.name for m in models().models]))
def test_a_terms_squared_distance_is_numpys(p, other, sign, name):
    model = models().get(name)
    v = sign * (np.asarray(p) - np.asarray(other))
    if model.feature == rel.POSITION:
        inv = np.linalg.inv(np.asarray(model.cov))
        x = v[None, :] - np.asarray(model.mean)[None, :]
        expected = float(np.maximum(np.einsum("ni,nij,nj->n", x, inv[None], x), 0.0)[0])
        term = (sign, other, True, model.mean, tuple(map(tuple, inv.tolist())))
    else:
        d = np.linalg.norm(v[None, :], axis=1) - model.mean[0]
        expected = float(np.maximum(d * d * (1.0 / model.cov[0][0]), 0.0)[0])
        term = (sign, other, False, model.mean, 1.0 / model.cov[0][0])
    assert _squared(*p, term) == expected


@given(st.lists(st.floats(0.0, 1e6), max_size=12))
def test_a_sum_is_numpys(values):
    assert _sum(values) == float(np.sum(np.asarray(values, float)))


def test_a_placement_next_to_something_holds_there():
    pos = {"cup": (0.4, 0.1, 0.8), "plate": (0.5, -0.2, 0.8)}
    found = best_position("cup", (Relation(rel.NEXT_TO, "cup", "plate"),), pos, models())
    assert found.satisfiable and found.position[2] == 0.8
