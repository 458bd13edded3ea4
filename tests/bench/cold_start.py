"""The engine's cold start: a new process from Python's start until its engine has decided a first
utterance (what `teachbus engine` does before it declares itself alive: the imports, the lexicon,
lemminflect's tables, the deciders' modules). Timed as whole processes, in turns, with the build
cache (engine/nlu/build_cache.py) warm, with an empty one (the first start after an install or a
change of the lexicon), and `python -c pass`; with TEACHBUS_BASELINE_TREE (a detached worktree of
an older commit, e.g. f09db7e's parent) the same process of that tree's code too."""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

#: Runs in the tree put first on sys.path: only what every commit since f09db7e's parent has.
FIRST_UTTERANCE = """
import sys
sys.path.insert(0, sys.argv[1])
from engine import app
from engine.settings import Settings
from schemas import inputs
app.fresh_engine(Settings(session="bench")).accept_input(
    inputs.Input(source="teacher", input_id=1, body=inputs.Utterance(speaker="human", text="Pick up the red block.")))
"""


def _seconds(argv: list[str], env: dict[str, str]) -> float:
    start = time.perf_counter()
    done = subprocess.run(argv, capture_output=True, text=True, env=env)
    seconds = time.perf_counter() - start
    if done.returncode != 0:
        raise RuntimeError(f"{argv[:3]} exited with {done.returncode}: {done.stderr[-500:]}")
    return seconds


def cold_start_figure(rounds: int) -> dict:
    with tempfile.TemporaryDirectory(prefix="teachbus-cache-") as warm, tempfile.TemporaryDirectory() as scratch:
        env = dict(os.environ, TEACHBUS_CACHE_DIR=warm)
        runs: dict[str, tuple[list[str], object]] = {
            "warm_cache": ([sys.executable, "-c", FIRST_UTTERANCE, str(ROOT)], lambda: env),
            "empty_cache": ([sys.executable, "-c", FIRST_UTTERANCE, str(ROOT)], lambda: _empty_cache_env(scratch)),
            "python_pass": ([sys.executable, "-c", "pass"], lambda: env),
        }
        baseline_tree = os.environ.get("TEACHBUS_BASELINE_TREE")
        if baseline_tree:
            runs["baseline_tree"] = ([sys.executable, "-c", FIRST_UTTERANCE, baseline_tree], lambda: env)
        _seconds(runs["warm_cache"][0], env)  # fills the warm cache, untimed
        times: dict[str, list[float]] = {name: [] for name in runs}
        names = list(runs)
        for i in range(rounds):
            for name in names[i % len(names):] + names[:i % len(names)]:  # the order turned each round
                argv, env_of = runs[name]
                times[name].append(_seconds(argv, env_of()))
    medians = {name: round(statistics.median(t), 3) for name, t in times.items()}
    figure = {"figure": "engine_cold_start_s", "rounds": rounds, "value": medians["warm_cache"],
              "measured": "a process from start to its engine's first utterance decided, build cache warm",
              "baseline": "the same with an empty build cache", "baseline_value": medians["empty_cache"],
              "ratio": round(medians["warm_cache"] / medians["empty_cache"], 3), "medians": medians,
              "each_round": {name: [round(s, 3) for s in t] for name, t in times.items()}}
    if baseline_tree:
        figure["baseline_tree"] = baseline_tree
        figure["ratio_to_baseline_tree"] = round(medians["warm_cache"] / medians["baseline_tree"], 3)
    return figure


def _empty_cache_env(scratch: str) -> dict[str, str]:
    return dict(os.environ, TEACHBUS_CACHE_DIR=tempfile.mkdtemp(dir=scratch))
