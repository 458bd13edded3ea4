"""The rubble study through the engine's inputs (`teachbus experiment rubble --through-engine`,
`studies.rubble.through_engine`) beside the library run of the same scenes
(`studies.rubble.experiment.run_rubble`, the direct tutor, the kinematic world throughout): wall
seconds of each, in turns (the order swapped each round), and what the run through the engine
found. For information: the through-engine run journals ~1,700 inputs and decides each, the
library run calls the learning and inference functions directly."""

from __future__ import annotations

import statistics
import tempfile
import time
from pathlib import Path


def bench_figure(rounds: int = 2, seed: int = 0, demos: int = 4) -> dict:
    from engine.contexts.rfid import seeded_reader
    from studies.rubble import through_engine
    from studies.rubble.experiment import run_rubble

    engine_s, library_s, found = [], [], {}
    for k in range(rounds):
        order = ("engine", "library") if k % 2 == 0 else ("library", "engine")
        for which in order:
            start = time.perf_counter()
            if which == "engine":
                with tempfile.TemporaryDirectory() as tmp:
                    found = through_engine.run(Path(tmp) / "study", demos, seed, read=seeded_reader(seed))
                engine_s.append(time.perf_counter() - start)
            else:
                run_rubble(demos=demos, seed=seed, tutor=through_engine.TUTOR)
                library_s.append(time.perf_counter() - start)
    ours, base = statistics.median(engine_s), statistics.median(library_s)
    return {"figure": "rubble_study_through_engine", "seed": seed, "demos": demos, "rounds": rounds,
            "value": round(ours, 2), "unit": "s", "value_each_round": [round(v, 2) for v in engine_s],
            "baseline": "the library run of the same seed and tutor (no bus, journal or deciders' dispatch)",
            "baseline_value": round(base, 2), "baseline_each_round": [round(v, 2) for v in library_s],
            "ratio": round(ours / base, 2) if base else None, "inputs": found.get("inputs"),
            "rubble_at_safe_sign": found.get("outcome", {}).get("rubble_at_safe_sign"),
            "explicit_skipped": found.get("explicit", {}).get("skipped"), "target": "none: for information"}
