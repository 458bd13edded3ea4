"""ANOVA per node (seed 001, equations 1-10) against scipy."""

import math

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.stats import f_oneway

from engine.contexts.anova import critical_f, one_way, one_way_matrix

values = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)
group = st.lists(values, min_size=2, max_size=30)


@settings(max_examples=200, deadline=None)
@given(st.lists(group, min_size=2, max_size=5))
def test_f_equals_scipy_f_oneway(groups):
    row = one_way("x", groups)
    assert math.isclose(row.T, row.BG + row.WG, rel_tol=1e-9, abs_tol=1e-12)
    assert row.BDF == len(groups) - 1
    assert row.WDF == sum(len(g) for g in groups) - len(groups)
    assert row.TDF == row.BDF + row.WDF
    if row.WG > 1e-9:
        expected = f_oneway(*[np.asarray(g) for g in groups]).statistic
        assert math.isclose(row.F, float(expected), rel_tol=1e-7, abs_tol=1e-9)


@settings(max_examples=50, deadline=None)
@given(st.integers(2, 5), st.integers(2, 20), st.integers(1, 8), st.integers(0, 2**31))
def test_vectorised_matches_per_node(demos, samples, nodes, seed):
    rng = np.random.default_rng(seed)
    groups = [rng.random((samples + d, nodes)) for d in range(demos)]
    bg, wg, f = one_way_matrix(groups)
    for i in range(nodes):
        row = one_way(str(i), [g[:, i] for g in groups])
        assert math.isclose(bg[i], row.BG, rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(wg[i], row.WG, rel_tol=1e-9, abs_tol=1e-12)
        assert math.isclose(f[i], row.F, rel_tol=1e-7)


def test_critical_f_matches_the_seed_tables():
    assert critical_f(3, 104) == pytest.approx(2.692, abs=5e-3)  # seed prints 2.688
    assert critical_f(3, 82) == pytest.approx(2.715, abs=1e-3)
    assert critical_f(3, 88) == pytest.approx(2.708, abs=1e-3)


def test_seed_table_one_row_is_consistent():
    # Table I, John: BG 0.403, WG 23.25 with 3 and 104 degrees of freedom gives F ~ 0.60
    assert (0.403 / 3) / (23.25 / 104) == pytest.approx(0.6017, abs=2e-3)


def test_degenerate_groups():
    same = one_way("x", [[0.5, 0.5], [0.5, 0.5]])
    assert same.F == 0.0 and not same.significant
    apart = one_way("x", [[0.2, 0.2], [0.9, 0.9]])
    assert apart.F == math.inf and apart.significant
    with pytest.raises(ValueError):
        one_way("x", [[0.1, 0.2]])
