"""One-way ANOVA of a node's activation across demonstrations (seed 001, equations 1-10)."""

from __future__ import annotations

import math
from typing import Sequence

import numpy as np
from scipy.stats import f as f_dist

from schemas.contexts import NodeRow


def critical_f(bdf: int, wdf: int, alpha: float = 0.05) -> float:
    """Tabulated F at significance `alpha` for the given degrees of freedom."""
    return float(f_dist.ppf(1.0 - alpha, bdf, wdf))


def f_ratio(bg: float, wg: float, bdf: int, wdf: int) -> float:
    """Equation 10, with the degenerate cases made explicit (no within-group spread)."""
    if wg <= 1e-15 * max(1.0, bg):
        return 0.0 if bg <= 1e-15 else math.inf
    return (bg / bdf) / (wg / wdf)


def one_way(node: str, groups: Sequence[Sequence[float]], alpha: float = 0.05) -> NodeRow:
    """ANOVA of one node: groups[i] are its activation samples in demonstration i; the row of the
    seed's tables I/III/V, kept when F is not significant, its weight (equations 11-12) left 0.

    The seed's equations 4 and 6 print GT where the sum of squared activations belongs; T and
    WG here are the textbook sums (T = sum A^2 - GT^2/N, WG = sum over groups of eq. 2), which
    is what makes T = BG + WG as in its tables. Deviations are summed about the means for accuracy.
    """
    if len(groups) < 2:
        raise ValueError("ANOVA needs at least two demonstrations")
    arrays = [np.asarray(g, dtype=float) for g in groups]
    if any(a.size == 0 for a in arrays):
        raise ValueError("every demonstration needs at least one sample")
    n = np.asarray([a.size for a in arrays], dtype=float)
    r = len(arrays)
    total_n = int(n.sum())
    grand_mean = sum(float(a.sum()) for a in arrays) / total_n
    means = [float(a.mean()) for a in arrays]  # mu_Ax per demonstration
    bg = float(sum(ni * (m - grand_mean) ** 2 for ni, m in zip(n, means)))  # eq. 5
    wg = float(sum(float(np.dot(a - m, a - m)) for a, m in zip(arrays, means)))  # eq. 1, 2, 6
    t = bg + wg  # eq. 4
    bdf = r - 1  # eq. 7
    wdf = total_n - r  # eq. 8: r * (N / r - 1)
    if wdf <= 0:
        raise ValueError("ANOVA needs more samples than demonstrations")
    f_value = f_ratio(bg, wg, bdf, wdf)
    crit = critical_f(bdf, wdf, alpha)
    significant = f_value > crit
    return NodeRow(node=node, BG=bg, WG=wg, T=t, BDF=bdf, WDF=wdf, TDF=bdf + wdf, F=f_value, F_crit=crit,
                   significant=significant, kept=not significant, weight=0.0)


def one_way_matrix(groups: Sequence[np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vectorised ANOVA over many nodes: groups[i] has shape (samples_i, nodes); returns BG, WG, F."""
    arrays = [np.asarray(g, dtype=float) for g in groups]
    n = np.asarray([a.shape[0] for a in arrays], dtype=float)
    total_n = n.sum()
    grand = sum(a.sum(axis=0) for a in arrays) / total_n
    means = [a.mean(axis=0) for a in arrays]
    bg = sum(ni * (m - grand) ** 2 for ni, m in zip(n, means))
    wg = sum(((a - m) ** 2).sum(axis=0) for a, m in zip(arrays, means))
    bdf, wdf = len(arrays) - 1, int(total_n) - len(arrays)
    with np.errstate(divide="ignore", invalid="ignore"):
        f_value = np.where(wg > 0, (bg / bdf) / (wg / wdf), np.where(bg > 0, np.inf, 0.0))
    return bg, wg, f_value
