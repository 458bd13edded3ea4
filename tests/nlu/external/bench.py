"""`make bench`'s external figure: both halves' shares as expected, and the p99 of parse + resolve +
decide over every corpus, this tree beside the previous commit in the same run (issue 27.7, 27.8).
The halves are the earlier samples' (`tuning_*`, `reporting_*`); the fresh sample's halves are
reported apart (`fresh_tuning_*`, `fresh_reporting_*`, and the fresh reporting half by family), so
the earlier figures stay comparable with the previous sessions' (harness.SAMPLES). `p99_ms` is over
every corpus, the fresh sample's too; `earlier_p99_ms` leaves the fresh sample out, as the figure of
the sessions before it was. An utterance whose run raised is not timed: `own_raised` and
`external_raised` count them (they count in the shares as not as expected). `unseen_*` are the
check draws' figures (tests/nlu/external/unseen/, as expected of all and by source; never a line).

The previous commit is TEACHBUS_PREVIOUS_TREE when set (a checkout, e.g. a git worktree), else a
temporary `git worktree add --detach` of HEAD~1, removed afterwards. Each tree is measured by
tests/nlu/external/timing.py in a process started in that tree, in turns (previous, this, previous,
this), so the machine's load falls on both alike; the utterances and expectations are this tree's.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Iterator

from tests.nlu.external import harness

HERE = Path(__file__).resolve().parents[3]
TARGET_P99_MS = 5.0
TARGET_REPORTING = 0.90
TARGET_OWN = 0.98


def _p99(samples: list[float]) -> float:
    ordered = sorted(samples)
    return ordered[min(len(ordered) - 1, int(round(0.99 * (len(ordered) - 1))))] if ordered else 0.0


def measure_tree(tree: Path, rounds: int, unseen: bool = False) -> dict:
    """timing.py's JSON for `tree`'s engine, on this tree's harness and utterances (`unseen`: the
    check draws' figures too)."""
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [str(tree), os.environ.get("PYTHONPATH", "")])))
    argv = [sys.executable, str(Path(__file__).with_name("timing.py")), "--rounds", str(rounds)] + (["--unseen"] if unseen else [])
    done = subprocess.run(argv, cwd=tree, env=env, capture_output=True, text=True, timeout=3600)
    if done.returncode != 0:
        raise RuntimeError(f"timing in {tree} failed: {done.stderr.strip().splitlines()[-1:] or done.returncode}")
    return json.loads(done.stdout)


@contextmanager
def previous_tree() -> Iterator[Path]:
    given = os.environ.get("TEACHBUS_PREVIOUS_TREE")
    if given:
        yield Path(given).resolve()
        return
    place = Path(tempfile.mkdtemp(prefix="teachbus-previous-"))
    shutil.rmtree(place)
    subprocess.run(["git", "-C", str(HERE), "worktree", "add", "--detach", str(place), "HEAD~1"],
                   check=True, capture_output=True, text=True)
    stopped = signal.signal(signal.SIGTERM, _exit)  # a bench stopped by its id still removes the worktree
    try:
        yield place
    finally:
        signal.signal(signal.SIGTERM, stopped)
        subprocess.run(["git", "-C", str(HERE), "worktree", "remove", "--force", str(place)], capture_output=True)


def _exit(signum: int, frame) -> None:
    raise SystemExit(128 + signum)


def summary(measured: list[dict], samples: dict[str, str] | None = None) -> dict:
    """One tree's figures from its runs: each utterance's best decide time over the runs (an
    utterance counts when every run measured it, so a data file edited meanwhile shifts nothing).
    `samples`: each source's sample (harness.sample_of_sources of this tree's data when None); a
    source it does not name is of the earlier samples."""
    samples = harness.sample_of_sources(harness.load()) if samples is None else samples
    own = _best_of(m["corpus"]["decide_ms"] for m in measured)
    external_ms = _best_of({key: e["decide_ms"] for key, e in m["external"].items() if e["decide_ms"] is not None}
                           for m in measured)
    in_every_run = set.intersection(*(set(m["external"]) for m in measured))
    external = {key: e for key, e in measured[-1]["external"].items() if key in in_every_run}
    out = {"own_as_expected": round(measured[-1]["corpus"]["as_expected"], 4),
           "own_raised": len(measured[-1]["corpus"].get("raised", {})),
           "external_raised": sum(1 for key, e in external.items() if key not in external_ms),
           "p99_ms": round(_p99(list(own.values()) + list(external_ms.values())), 3),
           "own_p99_ms": round(_p99(list(own.values())), 3), "external_p99_ms": round(_p99(list(external_ms.values())), 3),
           "external_p99_ms_by_source": {source: round(_p99([ms for key, ms in external_ms.items()
                                                             if key.split("|", 1)[0] == source]), 3)
                                         for source in sorted({key.split("|", 1)[0] for key in external_ms})}}
    earlier_ms = [ms for key, ms in external_ms.items() if _sample(samples, key) == harness.SAMPLES[0]]
    out["earlier_p99_ms"] = round(_p99(list(own.values()) + earlier_ms), 3)  # every corpus but the fresh sample
    for sample in harness.SAMPLES:
        prefix = "" if sample == harness.SAMPLES[0] else f"{sample}_"
        for half in harness.HALVES:
            cases = _part(external, samples, sample, half)
            out[f"{prefix}{half}_utterances"] = len(cases)
            out[f"{prefix}{half}_as_expected"] = _share(cases)
    fresh_reporting = _part(external, samples, "fresh", "reporting")
    out["fresh_reporting_by_family"] = {family: [sum(e["as_expected"] for e in of), len(of)]
                                        for family in harness.FAMILIES
                                        if (of := [e for e in fresh_reporting if e["family"] == family])}
    out.update(_unseen([m["unseen"] for m in measured if "unseen" in m]))
    return out


def _unseen(figures: list[dict]) -> dict:
    """The check draws' figures (timing.unseen_figures) of a tree's last run that has them."""
    if not figures:
        return {}
    by_source = figures[-1]["by_source"]
    return {"unseen_as_expected": sum(good for good, _ in by_source.values()),
            "unseen_utterances": sum(n for _, n in by_source.values()), "unseen_by_source": by_source,
            **({"unseen_unreadable": figures[-1]["unreadable"]} if figures[-1]["unreadable"] else {})}


def _part(external: dict[str, dict], samples: dict[str, str], sample: str, half: str) -> list[dict]:
    """The measured utterances (keyed 'source|group|original') of one sample's one half."""
    return [e for key, e in external.items() if _sample(samples, key) == sample and e["half"] == half]


def _sample(samples: dict[str, str], key: str) -> str:
    return samples.get(key.split("|", 1)[0], harness.SAMPLES[0])


def _share(cases: list[dict]) -> float | None:
    return round(sum(e["as_expected"] for e in cases) / len(cases), 4) if cases else None


def ratios(figure: dict) -> dict:
    """This tree's time over the previous commit's, measured in the same run, beside each absolute
    one: `ratio_own_p99_ms` for `new_own_p99_ms` against `previous_own_p99_ms`, and so on (by
    source, a dict of them)."""
    out: dict = {}
    for key, new in figure.items():
        old = figure.get("previous_" + key[4:]) if key.startswith("new_") and "_ms" in key else None
        if isinstance(new, dict) and isinstance(old, dict):
            out["ratio_" + key[4:]] = {k: round(v / old[k], 3) for k, v in new.items() if old.get(k)}
        elif isinstance(new, (int, float)) and isinstance(old, (int, float)) and not isinstance(new, bool) and old:
            out["ratio_" + key[4:]] = round(new / old, 3)
    return out


def _best_of(runs) -> dict[str, float]:
    runs = list(runs)
    keys = set.intersection(*(set(r) for r in runs)) if runs else set()
    return {key: min(r[key] for r in runs) for key in sorted(keys)}


def bench_figure(runs: int = 2, rounds: int = 2) -> dict:
    figure: dict = {"figure": "nlu_external_corpus", "runs_each": runs, "rounds_each": rounds,
                    "target_reporting_as_expected": f">= {TARGET_REPORTING}", "target_own_as_expected": f">= {TARGET_OWN}",
                    "target_p99_ms": f"<= {TARGET_P99_MS}", "baseline": "the previous commit, measured in turns in this run"}
    with previous_tree() as previous:
        trees = {"previous": previous, "new": HERE}
        measured: dict[str, list[dict]] = {"previous": [], "new": []}
        errors = {}
        for run in range(runs):
            for name, tree in trees.items():
                try:
                    measured[name].append(measure_tree(tree, rounds, unseen=run == 0))
                except (RuntimeError, ValueError, subprocess.SubprocessError) as err:
                    errors[name] = str(err)
    samples = harness.sample_of_sources(harness.load())
    for name, runs_of_tree in measured.items():
        if runs_of_tree:
            figure.update({f"{name}_{key}": value for key, value in summary(runs_of_tree, samples).items()})
    if errors:
        figure["errors"] = errors
    new_p99, old_p99 = figure.get("new_p99_ms"), figure.get("previous_p99_ms")
    figure["ratio"] = round(new_p99 / old_p99, 3) if new_p99 and old_p99 else None
    figure.update(ratios(figure))
    figure["met"] = bool(new_p99 is not None and new_p99 <= TARGET_P99_MS
                         and (figure.get("new_reporting_as_expected") or 0) >= TARGET_REPORTING
                         and (figure.get("new_own_as_expected") or 0) >= TARGET_OWN)
    return figure
