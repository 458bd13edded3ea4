"""Every corpus through one tree's engine: each utterance's parse + resolve + decide, and the external halves' shares.

    PYTHONPATH=TREE python tests/nlu/external/timing.py [--rounds 2]

prints one JSON object: `corpus` (tests/nlu/corpus.toml, the corpus written for the robot) and
`external` (this directory's data), each utterance's decide time in milliseconds by its key
(group and words; source, group and original words), a cold parse, the best of `rounds` since a
neighbour on a shared machine slows single samples; and for the external utterances whether each
behaved as expected, with its half and family. An utterance whose run raised has no time: it is
reported apart (`raised`, and `decide_ms` null), never timed as 0 ms. With `--unseen`, `unseen`
gives the check draws (unseen/*.toml) as figures only: as expected and cases, by source, no line.

TREE is the checkout whose engine is measured (this one, or the previous commit's): `engine` and
`tests.nlu.corpus` are imported from it, while the harness and the utterances are this file's
neighbours, so both trees are measured on the same words. That is how `make bench` puts the
previous commit beside this one (tests/nlu/external/bench.py).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tests.nlu import corpus

if __package__:
    from tests.nlu.external import harness
else:  # run as a script: the harness beside this file, never an older checkout's copy
    import harness


UNSEEN = Path(__file__).with_name("unseen")


def raised(decide_ms: float, problem: str) -> bool:
    """Whether an utterance's run raised: run_case turns an exception into a problem with no time
    (0.0; a timed accept always takes some), so there is no time to report for it."""
    return bool(problem) and decide_ms == 0.0


def own_time(outcome) -> float | None:
    """A corpus outcome's decide time, None when it raised (an older tree's Outcome may lack `problem`)."""
    return None if raised(outcome.decide_ms, getattr(outcome, "problem", "")) else outcome.decide_ms


def external_time(outcome: harness.Outcome) -> float | None:
    return None if raised(outcome.ran.decide_ms, outcome.ran.problem) else outcome.ran.decide_ms


def best(rounds_ms: list[list[float | None]]) -> list[float | None]:
    """Each utterance's best time over the rounds, None when it raised in any of them."""
    return [None if None in times else min(times) for times in zip(*rounds_ms)]


def measure(rounds: int) -> dict:
    own = corpus.load()
    external = harness.load()
    own_outcomes = [corpus.run_case(c, cold=True) for c in own]
    outcomes = harness.run(external, cold=True)
    own_rounds = [[own_time(o) for o in own_outcomes]]
    external_rounds = [[external_time(o) for o in outcomes]]
    for _ in range(rounds - 1):
        own_rounds.append([own_time(corpus.run_case(c, cold=True)) for c in own])
        external_rounds.append([external_time(o) for o in harness.run(external, cold=True)])
    own_keys = [f"{c.group}|{c.text}" for c in own]
    own_ms = best(own_rounds)
    return {"corpus": {"decide_ms": {key: ms for key, ms in zip(own_keys, own_ms) if ms is not None},
                       "raised": {key: getattr(o, "problem", "") for key, o, ms in zip(own_keys, own_outcomes, own_ms)
                                  if ms is None},
                       "as_expected": corpus.share_as_expected(own_outcomes)},
            "external": {f"{o.case.source}|{o.case.group}|{o.case.original}": {
                "half": o.case.half, "family": o.case.family, "as_expected": o.as_expected, "decide_ms": ms}
                | ({} if ms is not None else {"raised": o.ran.problem})
                for o, ms in zip(outcomes, best(external_rounds))}}


def unseen_figures(directory: Path = UNSEEN) -> dict:
    """The check draws as figures only: `by_source` as [as expected, cases], and `unreadable` data
    files by name. Never a line, a reply or an error's text: a builder who reads a line makes it seen."""
    by_source: dict[str, list[int]] = {}
    unreadable = []
    for path in sorted(directory.glob("*.toml")):
        try:
            cases = harness.load_file(path)
        except Exception:  # noqa: BLE001 - its message may quote a line
            unreadable.append(path.name)
            continue
        for outcome in harness.run(cases):
            counts = by_source.setdefault(outcome.case.source, [0, 0])
            counts[0] += outcome.as_expected
            counts[1] += 1
    return {"by_source": by_source, "unreadable": unreadable}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=2, help="cold parses of each utterance; its best is kept")
    parser.add_argument("--unseen", action="store_true", help="the check draws' figures too (unseen/*.toml)")
    args = parser.parse_args(argv)
    json.dump(measure(args.rounds) | ({"unseen": unseen_figures()} if args.unseen else {}), sys.stdout)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
