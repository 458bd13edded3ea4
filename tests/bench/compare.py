"""The two ingest figures of two trees of the project, in turns, in one run:

    git worktree add ../teachbus-previous HEAD~1      # or whichever commit is "previous"
    .venv/bin/python -m tests.bench.compare ../teachbus-previous [--runs 3] [--quick]

Each run is `python -m tests.bench.run --only ingest --only ingest_processes` with this
process's Python, started in the previous tree, then in this one (`python -m` puts the
directory it starts in first on the path, so each imports its own engine). It prints one JSON
line per figure: the median of each tree's runs and new/previous, of the inputs per second and
of the ratio to raw pub/sub (each run measures its own baseline). The second may not be below
0.8: neither figure may fall by more than a fifth (docs/performance.md).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[2]
FIGURES = ("bus_ingest_inputs_per_s", "bus_ingest_adapter_in_own_process_inputs_per_s")
ALLOWED_FALL = 0.2


def _run(tree: Path, quick: bool) -> dict[str, dict]:
    args = [sys.executable, "-m", "tests.bench.run", "--only", "ingest", "--only", "ingest_processes"]
    done = subprocess.run(args + (["--quick"] if quick else []), cwd=tree, capture_output=True, text=True, timeout=1800)
    out = {}
    for line in done.stdout.splitlines():
        try:
            figure = json.loads(line)
        except ValueError:
            continue
        if figure.get("figure") in FIGURES:
            out[figure["figure"]] = figure
    return out


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tests.bench.compare", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("previous", type=Path, help="a checkout of the previous code (a git worktree)")
    p.add_argument("--runs", type=int, default=3, help="runs of each tree, in turns (default 3)")
    p.add_argument("--quick", action="store_true", help="the bench's small sizes")
    args = p.parse_args(argv)
    trees = {"previous": args.previous.resolve(), "new": HERE}
    runs: dict[str, list[dict[str, dict]]] = {"previous": [], "new": []}
    for _ in range(args.runs):
        for name, tree in trees.items():
            runs[name].append(_run(tree, args.quick))
    for figure in FIGURES:
        row: dict = {"figure": f"compare_{figure}", "runs": args.runs, "previous_tree": str(trees["previous"])}
        for key in ("value", "ratio"):
            medians = {}
            for name in trees:
                values = [r[figure][key] for r in runs[name] if figure in r and key in r[figure]]
                medians[name] = statistics.median(values) if values else None
                row[f"{name}_{key}_each_run"] = values
            row[f"previous_{key}"], row[f"new_{key}"] = medians["previous"], medians["new"]
            ok = medians["previous"] and medians["new"] is not None
            row[f"new_over_previous_{key}"] = round(medians["new"] / medians["previous"], 3) if ok else None
        kept = row["new_over_previous_ratio"]  # each run's ratio to its own raw baseline: the machine's mood cancels
        row["target"] = f"new/previous of the ratio to raw >= {1 - ALLOWED_FALL}"
        row["met"] = kept is not None and kept >= 1 - ALLOWED_FALL
        print(json.dumps(row, sort_keys=True), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
