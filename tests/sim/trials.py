"""Runs generated handover trials (`adapters.sim.generate`) and judges each by what a user
would see: the object ends in the receiver's hand, or the request is refused at once with the
true reason. Used by tests/sim/test_generated.py (a small seeded sample) and `make bench`,
which runs 200 of them over two processes (`run_seeds`)."""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import shutil
import sys
import tempfile
import time
from collections import Counter
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path
from typing import NamedTuple

from adapters.session_script import parse_script
from adapters.sim.generate import Trial, trial
from engine import app, views
from engine.cli import session
from engine.settings import Settings
from replay.reader import read_journal
from schemas import events

REFUSAL_WITHIN_NS = 10_000_000_000  # a refusal comes well before the 30 s an observation may wait


class Verdict(NamedTuple):
    name: str
    possible: bool
    ok: bool
    why: str  # "" when ok, else the failure's category and detail
    seconds: float = 0.0  # wall time of the trial, where it was measured (`run_seeds`)

    @property
    def category(self) -> str:
        """What went wrong, without the objects: "failed: my gripper closed on nothing."."""
        head, _, detail = self.why.partition(": ")
        last = detail.rsplit(": ", 1)[-1] if ": " in detail else ""
        return f"{head}: {last}" if last else head


def run_trial(t: Trial, workdir: Path, physics: bool) -> Verdict:
    workdir.mkdir(parents=True, exist_ok=True)
    scene = workdir / f"{t.name}.toml"
    scene.write_text(t.scene_toml())
    outcome = session.run_local(str(scene), parse_script(t.script), workdir / t.name, Settings(), physics=physics)
    return judge(t, outcome.result, outcome.log)


def run_seed(seed: int, physics: bool) -> Verdict:
    """One generated trial in a directory of its own, timed; a crash is a failure with its reason."""
    t = trial(seed)
    workdir = Path(tempfile.mkdtemp(prefix=f"teachbus-{t.name}-"))
    start = time.perf_counter()
    try:
        verdict = run_trial(t, workdir, physics)
    except Exception as err:  # noqa: BLE001 - a trial that crashes is a failure with its reason
        verdict = Verdict(t.name, t.possible, False, f"crashed: {type(err).__name__}: {err}")
    finally:
        shutil.rmtree(workdir, ignore_errors=True)
    return verdict._replace(seconds=round(time.perf_counter() - start, 3))


def run_seeds(seeds, physics: bool, workers: int = 2) -> list[Verdict]:
    """Each seed's verdict, the trials shared out over `workers` processes as they free up; sorted
    by trial name, so the result is the same whichever process ran a trial or finished first.
    The trials' journals are thrown away, so the worker processes skip the journal's fsync (the
    durable acks figure measures that cost); one worker runs here, with the fsync as it is."""
    seeds = list(seeds)
    if workers <= 1:
        return sorted((run_seed(s, physics) for s in seeds), key=lambda v: v.name)
    context = multiprocessing.get_context("spawn")  # fresh interpreters: no SAPIEN state shared by forking
    with _project_importable(), ProcessPoolExecutor(workers, mp_context=context, initializer=_without_journal_fsync) as pool:
        verdicts = list(pool.map(run_seed, seeds, [physics] * len(seeds)))
    return sorted(verdicts, key=lambda v: v.name)


@contextlib.contextmanager
def _project_importable():
    """The project's root on sys.path while workers start: a spawned worker takes the parent's
    sys.path, and under pytest (`--import-mode=importlib`) `tests` is imported without it."""
    root = str(Path(__file__).resolve().parents[2])
    added = root not in sys.path
    if added:
        sys.path.insert(0, root)
    try:
        yield
    finally:
        if added and root in sys.path:
            sys.path.remove(root)


def _without_journal_fsync() -> None:
    from replay.mcap_journal import FSYNC_ENV

    os.environ[FSYNC_ENV] = "0"


def judge(t: Trial, result, log: Path) -> Verdict:
    read = read_journal(log)
    state = views.state_json(app.fold_entries(read.entries))
    if not result.completed:
        return Verdict(t.name, t.possible, False, f"stalled: {result.problem}")
    taught = _taught_whole(state)
    if taught is None:
        refused = [r for r in _replies(result) if r != "Ok." and "know how" not in r
                   and not r.startswith("I will learn how to")]  # a lesson begun inside another, said
        return Verdict(t.name, t.possible, False, "teaching failed: " + (refused[0] if refused else "pass not learned"))
    prefix = f"{taught}(self,human," if t.role == "robot_gives" else f"{taught}(human,self,"
    goals = [g for g in state["goals"] if g["goal"].startswith(prefix)]
    if not goals:
        return Verdict(t.name, t.possible, False, "not understood: " + " | ".join(_replies(result)[-2:]))
    goal = goals[-1]
    if t.possible:
        if goal["status"] != "succeeded":
            return Verdict(t.name, True, False, f"failed: {goal.get('reason', '')}")
        if f"holding({t.receiver},{t.asked})" not in state["facts"]:
            return Verdict(t.name, True, False, "not held: the receiver does not hold it at the end")
        return Verdict(t.name, True, True, "")
    if goal["status"] == "succeeded":
        return Verdict(t.name, False, False, "impossible but succeeded")
    said = goal.get("reason", "")  # what the robot says, not what the human's hand reported
    if not any(wording.lower() in said.lower() for wording in t.reason_wordings):
        return Verdict(t.name, False, False, f"wrong reason: {goal.get('reason', '')}")
    if _refusal_time(read.entries) > REFUSAL_WITHIN_NS:
        return Verdict(t.name, False, False, "slow refusal: waited for a grasp that could not come")
    return Verdict(t.name, False, True, "")


def _taught_whole(state) -> str | None:
    """The name of the hand-over learned with the move forward, the human's grasp and the robot's
    release in it (named by the verb it was taught with: "give me" is `give`, issue 27.5), or None."""
    return next((a["name"] for a in state["actions"]
                 if any(s.startswith("graspObject ?var") for s in a["steps"]) and "releaseObject ?actor ?object" in a["steps"]
                 and "moveObject ?actor ?object forward" in a["steps"]), None)


def _replies(result) -> list[str]:
    return [line.split(": ", 1)[1] for line in result.transcript if line.startswith("robot: ")]


def _refusal_time(entries) -> int:
    """From the last goal's submission to its failure, in simulated time."""
    submitted = [e for e in entries if not e.is_input and isinstance(e.record, events.GoalSubmitted)]
    failed = [e for e in entries if not e.is_input and isinstance(e.record, events.GoalFailed)]
    if not submitted or not failed:
        return 0
    return failed[-1].time_ns - submitted[-1].time_ns


def summary(verdicts: list[Verdict]) -> dict:
    """The success rate over possible trials, refusals of impossible ones, failures by reason."""
    possible = [v for v in verdicts if v.possible]
    impossible = [v for v in verdicts if not v.possible]
    failures = Counter(v.category for v in verdicts if not v.ok)
    seconds = sorted(v.seconds for v in verdicts)
    return {
        "trials": len(verdicts),
        "possible": len(possible),
        "success_rate": round(sum(v.ok for v in possible) / len(possible), 4) if possible else None,
        "impossible": len(impossible),
        "refused_with_reason": sum(v.ok for v in impossible),
        "failures_by_reason": dict(sorted(failures.items())),
        "failed_trials": [f"{v.name}: {v.why}" for v in verdicts if not v.ok],
        "seconds_per_trial": round(sum(seconds) / len(seconds), 2) if seconds else None,
        "slowest_trial_s": seconds[-1] if seconds else None,
    }


def main(argv: list[str] | None = None) -> int:
    """`python -m tests.sim.trials --first 1 --count 10 [--physics] [--workers 2]`: one JSON
    verdict a line, in trial order, then the summary."""
    import argparse
    import json

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--first", type=int, default=1)
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--physics", action="store_true")
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args(argv)
    verdicts = run_seeds(range(args.first, args.first + args.count), args.physics, args.workers)
    for verdict in verdicts:
        print(json.dumps(verdict._asdict()), flush=True)
    print(json.dumps(summary(verdicts)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
