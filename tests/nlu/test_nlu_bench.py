"""The parse-latency benchmark reports what `make bench` prints (its budget is checked there, not here)."""

from __future__ import annotations

from tests.bench.nlu_parse import bench_figures


def test_the_parse_benchmark_reports_percentiles_against_its_baseline():
    figures = {f["name"]: f for f in bench_figures(passes=2, rounds=2)}
    parse = figures["nlu.parse (cold)"]
    assert {"name", "unit", "n", "p50", "p99", "baseline", "ratio_p50", "ratio_p99"} <= set(parse)
    assert 0 < parse["p50"] <= parse["p99"] and parse["baseline_p50"] > 0
    # the best of the rounds, each round its own percentiles over its passes, the pooled figure beside them
    assert parse["rounds"] == 2 and parse["p99"] == min(parse["p99_each_round"]) and parse["p50"] == min(parse["p50_each_round"])
    assert parse["p99"] <= parse["p99_all_samples"]
