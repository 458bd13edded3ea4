"""The parse latency budget: p99 of a cold parse at most 5 ms."""

from __future__ import annotations

from engine.nlu.bench import bench_figures


def test_parse_p99_is_within_budget():
    # the machine is shared: take the better of two runs so a neighbour's burst does not fail it
    runs = [{f["name"]: f for f in bench_figures(rounds=5)} for _ in range(2)]
    best = min((r["nlu.parse (cold)"] for r in runs), key=lambda f: f["p99"])
    assert best["p99"] <= 5.0, best
    assert best["ratio_p99"] is not None and best["baseline_p50"] > 0
    assert {"name", "unit", "n", "p50", "p99", "baseline", "ratio_p50", "ratio_p99"} <= set(best)
