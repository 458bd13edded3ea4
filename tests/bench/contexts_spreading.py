"""Micro-benchmarks: ANOVA over many nodes, spreading activation over a large network; with same-run baselines."""

from __future__ import annotations

import statistics
import time
from typing import Any

import numpy as np
import scipy.sparse as sp
from scipy.stats import f_oneway

from engine.contexts.anova import one_way, one_way_matrix
from engine.contexts.network import Network, activate, build_network, initial_state, source_vector, spread


def _best_of(fn, repeats: int) -> float:
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def random_network(nodes: int, links_per_node: int = 3, seed: int = 0, max_energy: int = 3) -> Network:
    """A random layered network (for benchmarks): each node links to a few lower-numbered ones."""
    rng = np.random.default_rng(seed)
    names = [f"n{i:06d}" for i in range(nodes)]
    energy = {n: int(rng.integers(0, max_energy + 1)) for n in names}
    edges = []
    for i in range(1, nodes):
        for j in sorted(set(int(x) for x in rng.integers(0, i, size=min(i, links_per_node)))):
            edges.append((names[i], names[j], float(rng.uniform(0.3, 1.0)), float(rng.uniform(0.0, 0.3)), "is_a"))
    return build_network(energy, edges)


def bench_anova(nodes: int = 100, demos: int = 4, samples: int = 100, repeats: int = 5, seed: int = 0) -> dict[str, Any]:
    """(a) ANOVA per node across demonstrations, ours (per node, as learning runs it) vs scipy's f_oneway."""
    rng = np.random.default_rng(seed)
    groups = [rng.random((samples, nodes)) for _ in range(demos)]
    cols = [[g[:, i] for g in groups] for i in range(nodes)]
    ours = _best_of(lambda: [one_way(str(i), c) for i, c in enumerate(cols)], repeats)
    vector = _best_of(lambda: one_way_matrix(groups), repeats)
    base = _best_of(lambda: [f_oneway(*c) for c in cols], repeats)
    base_vec = _best_of(lambda: f_oneway(*groups, axis=0), repeats)
    return {
        "figure": "anova", "shape": f"{nodes} nodes x {demos} demos x {samples} samples",
        "ours_per_node_s": ours, "baseline_f_oneway_per_node_s": base, "ratio_per_node": ours / base,
        "ours_vectorised_s": vector, "baseline_f_oneway_axis0_s": base_vec, "ratio_vectorised": vector / base_vec,
    }


def bench_spread(nodes: int = 10_000, percepts: int = 200, rounds: int = 15, seed: int = 0) -> dict[str, Any]:
    """(b) spreading activation per percept on a large network vs one plain sparse mat-vec, in
    paired rounds: each round times a pass of both over the same percepts, back to back (the order
    swapped each round), so a neighbour's burst on the shared machine slows both sides of a round.
    The ratio is the median of the rounds' own ratios (a ratio of two best-of timings, taken
    seconds apart, moved between 0.7 and 1.6 with the code unchanged); the times are each side's
    best round."""
    net = random_network(nodes, seed=seed)
    rng = np.random.default_rng(seed + 1)
    sources = [net.names[int(i)] for i in rng.integers(0, nodes, size=percepts)]
    vecs = [source_vector(net, [s]) for s in sources]
    matrix: sp.csr_matrix = net.spread_matrix
    spread_pass, matvec_pass = (lambda: [spread(net, v) for v in vecs]), (lambda: [matrix @ v for v in vecs])
    spread_s, matvec_s = [], []
    for i in range(rounds):
        pair = ((spread_pass, spread_s), (matvec_pass, matvec_s))
        for run, into in pair if i % 2 else pair[::-1]:
            into.append(_best_of(run, 1) / percepts)
    each = [s / m for s, m in zip(spread_s, matvec_s)]
    state = initial_state(net)

    def full() -> None:
        s = state
        for k, name in enumerate(sources):
            s = activate(net, s, [name], (k + 1) * 200_000_000)

    activate_s = _best_of(full, 1) / percepts
    best = min(spread_s)
    return {
        "figure": "spread", "nodes": nodes, "links": int(matrix.nnz), "max_energy": int(net.energy.max()),
        "rounds": rounds, "spread_ms_per_percept": best * 1e3, "baseline_matvec_ms": min(matvec_s) * 1e3,
        "ratio": statistics.median(each), "ratio_quartiles": [round(q, 3) for q in statistics.quantiles(each, n=4)],
        "ratio_of_best": best / min(matvec_s), "target_ms": 1.0, "meets_target": best * 1e3 <= 1.0,
        "activate_ms_per_percept": activate_s * 1e3,
    }


def bench_figures(small: bool = False) -> list[dict[str, Any]]:
    """Both figures, each with its baseline measured in the same run (small=True: quick smoke sizes)."""
    if small:
        return [bench_anova(nodes=10, samples=20, repeats=1), bench_spread(nodes=500, percepts=10, rounds=3)]
    return [bench_anova(), bench_spread()]
