"""Runs generated handover trials (`adapters.sim.generate`) and judges each by what a user
would see: the object ends in the receiver's hand, or the request is refused at once with the
true reason. Used by tests/sim/test_generated.py (a small seeded sample) and `make bench`."""

from __future__ import annotations

from collections import Counter
from pathlib import Path
from typing import NamedTuple

from adapters.session_script import parse_script
from adapters.sim.generate import Trial
from engine import app, views
from engine.cli import session
from engine.settings import Settings
from replay.reader import read_journal
from schemas import events, inputs

REFUSAL_WITHIN_NS = 10_000_000_000  # a refusal comes well before the 30 s an observation may wait


class Verdict(NamedTuple):
    name: str
    possible: bool
    ok: bool
    why: str  # "" when ok, else the failure's category and detail

    @property
    def category(self) -> str:
        return self.why.split(":", 1)[0]


def run_trial(t: Trial, workdir: Path, physics: bool) -> Verdict:
    workdir.mkdir(parents=True, exist_ok=True)
    scene = workdir / f"{t.name}.toml"
    scene.write_text(t.scene_toml())
    outcome = session.run_local(str(scene), parse_script(t.script), workdir / t.name, Settings(), physics=physics)
    return judge(t, outcome.result, outcome.log)


def judge(t: Trial, result, log: Path) -> Verdict:
    read = read_journal(log)
    state = views.state_json(app.fold_entries(app.settings_from_metadata(read.metadata), read.entries))
    if not result.completed:
        return Verdict(t.name, t.possible, False, f"stalled: {result.problem}")
    if not _taught_whole(state):
        refused = [r for r in _replies(result) if r != "Ok." and "know how" not in r]
        return Verdict(t.name, t.possible, False, "teaching failed: " + (refused[0] if refused else "pass not learned"))
    prefix = "pass(self,human," if t.role == "robot_gives" else "pass(human,self,"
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
    said = goal.get("reason", "") + " " + " ".join(_human_failures(read.entries))
    if t.reason not in said:
        return Verdict(t.name, False, False, f"wrong reason: {goal.get('reason', '')}")
    if _refusal_time(read.entries) > REFUSAL_WITHIN_NS:
        return Verdict(t.name, False, False, "slow refusal: waited for a grasp that could not come")
    return Verdict(t.name, False, True, "")


def _taught_whole(state) -> bool:
    """`pass` was learned with the move forward, the human's grasp and the robot's release in it."""
    steps = next((a["steps"] for a in state["actions"] if a["name"] == "pass"), [])
    return (any(s.startswith("graspObject ?var") for s in steps) and "releaseObject ?actor ?object" in steps
            and "moveObject ?actor ?object forward" in steps)


def _replies(result) -> list[str]:
    return [line.split(": ", 1)[1] for line in result.transcript if line.startswith("robot: ")]


def _human_failures(entries) -> list[str]:
    return [e.record.body.reason for e in entries
            if e.is_input and isinstance(e.record.body, inputs.BodyAction) and e.record.body.outcome == "failed"]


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
    return {
        "trials": len(verdicts),
        "possible": len(possible),
        "success_rate": round(sum(v.ok for v in possible) / len(possible), 4) if possible else None,
        "impossible": len(impossible),
        "refused_with_reason": sum(v.ok for v in impossible),
        "failures_by_reason": dict(sorted(failures.items())),
        "failed_trials": [f"{v.name}: {v.why}" for v in verdicts if not v.ok],
    }


def main(argv: list[str] | None = None) -> int:
    """`python -m tests.sim.trials --first 1 --count 10 [--physics]`: one JSON verdict a line."""
    import argparse
    import json
    import tempfile

    from adapters.sim.generate import trial

    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--first", type=int, default=1)
    parser.add_argument("--count", type=int, default=10)
    parser.add_argument("--physics", action="store_true")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(args.first, args.first + args.count):
            t = trial(seed)
            try:
                verdict = run_trial(t, Path(tmp) / str(seed), args.physics)
            except Exception as err:  # noqa: BLE001 - a trial that crashes is a failure with its reason
                verdict = Verdict(t.name, t.possible, False, f"crashed: {type(err).__name__}: {err}")
            print(json.dumps(verdict._asdict()), flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
