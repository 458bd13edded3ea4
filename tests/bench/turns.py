"""Any figure of `make bench` measured in turns with an older commit's tree, so that a figure that
fell can be told from a neighbour's load: on this shared 2-core machine the same code measured
minutes apart moves by up to 2x, so only figures taken side by side compare.

    python -m tests.bench.turns --tree /work/wt/bench-f09db7e [--rounds 3] [--quick] [--soak-seconds S] NAME ...

`--tree` is a checkout of the older commit (`git worktree add --detach DIR SHA`, its own `.venv`
made there by `make .venv/.installed`, else this interpreter; `--one-python`: this interpreter for
both trees, since two venvs' files differ in the page cache and a fresh one's show as more resident
memory: 13 MB more at an engine's start, 2026-12-25). Each round runs
`python -m tests.bench.run --only NAME` once in each tree, each its own process in its own tree,
the older first in odd rounds and last in even ones. It prints every run's JSON line with
`tree` and `round` added, then per figure a `turns` line: each numeric field (nested ones named
`outer.inner`) as the median over the rounds of each tree, and `ratio` (this tree over the older)
of the medians and of each round.
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parents[2]


def python_of(tree: Path, one_python: bool = False) -> str:
    own = tree / ".venv" / "bin" / "python"
    return str(own) if own.exists() and not one_python else sys.executable


def run_once(tree: Path, name: str, quick: bool, soak_s: float | None = None, one_python: bool = False) -> list[dict]:
    """The JSON lines of one `--only NAME` run in `tree` (an error line when it failed)."""
    argv = [python_of(tree, one_python), "-m", "tests.bench.run", "--only", name] + (["--quick"] if quick else [])
    argv += [] if soak_s is None else ["--soak-seconds", str(soak_s)]
    done = subprocess.run(argv, cwd=tree, capture_output=True, text=True, timeout=3600)
    lines = [json.loads(line) for line in done.stdout.splitlines() if line.startswith("{")]
    if done.returncode != 0 or not lines:
        return [{"figure": name, "error": f"exit {done.returncode}: {done.stderr.strip()[-300:]}"}]
    return lines


def numbers(figure: dict, prefix: str = "") -> dict[str, float]:
    """The figure's numeric fields, nested dicts' fields named `outer.inner` (booleans left out)."""
    out: dict[str, float] = {}
    for key, value in figure.items():
        if isinstance(value, dict):
            out.update(numbers(value, f"{prefix}{key}."))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            out[f"{prefix}{key}"] = value
    return out


def summary(figure: str, older: list[dict], newer: list[dict]) -> dict:
    """Per numeric field: the median of each tree's rounds, and this tree's over the older's."""
    old_numbers, new_numbers = [numbers(f) for f in older], [numbers(f) for f in newer]
    fields = sorted(set.intersection(*(set(n) for n in old_numbers + new_numbers))) if older and newer else []
    out: dict = {"figure": figure, "turns": len(older), "fields": {}}
    for field in fields:
        old = [n[field] for n in old_numbers]
        new = [n[field] for n in new_numbers]
        entry = {"older": round(statistics.median(old), 4), "this": round(statistics.median(new), 4)}
        if entry["older"]:
            entry["ratio"] = round(entry["this"] / entry["older"], 3)
            entry["ratio_each_round"] = [round(b / a, 3) if a else None for a, b in zip(old, new)]
        out["fields"][field] = entry
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tree", required=True, type=Path, help="a checkout of the older commit")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="run.py's small sizes")
    parser.add_argument("--one-python", action="store_true", help="this interpreter for both trees, not each one's .venv")
    parser.add_argument("--soak-seconds", type=float, default=None,
                        help="run.py's simulated length of the soak (a shorter one to measure in turns)")
    parser.add_argument("names", nargs="+", help="figures as run.py's --only names them")
    args = parser.parse_args(argv)
    older_tree = args.tree.resolve()
    for name in args.names:
        runs: dict[str, dict[str, list[dict]]] = {"older": {}, "this": {}}
        for round_ in range(1, args.rounds + 1):
            order = [("older", older_tree), ("this", HERE)]
            for side, tree in order if round_ % 2 else order[::-1]:
                for figure in run_once(tree, name, args.quick, args.soak_seconds, args.one_python):
                    print(json.dumps(dict(figure, tree=str(tree), round=round_), sort_keys=True), flush=True)
                    if "error" not in figure:
                        runs[side].setdefault(figure["figure"], []).append(figure)
        for figure in sorted(set(runs["older"]) & set(runs["this"])):
            older, newer = runs["older"][figure], runs["this"][figure]
            turns = min(len(older), len(newer))
            print(json.dumps(summary(figure, older[:turns], newer[:turns]), sort_keys=True), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
