"""`teachbus experiment`: the seeds' studies.

    teachbus experiment rubble --demos 4 --seed 0 [--json]
        seed 001: teach "Take the Rubble from Human" by tele-operated demonstrations (kinematic
        2-D world, fast and deterministic), learn its contexts by ANOVA (tables I-VI), prime
        the robot with concrete and carry the selected goal out in the SAPIEN rubble scene
        (adapters/sim/scenes/rubble.toml) until the rubble lies at the safe sign.
    teachbus experiment transparency --task cleanup|door|both --teachers 18 --seed 1
            [--design seed|paired] [--rows] [--plot FIG17.png] [--json]
        seed 002: transparent against non-transparent teaching (engine.transparency.experiment):
        tables 4 and 5 beside the seed's, figure 17's curve, accuracy per demonstration.
    teachbus experiment transparency --calibrate [--teachers 36] [--seed 1000] [--out docs/calibration.txt]
        fit the teacher model's free parameters (engine/transparency/teachers.toml) to the
        seed's clarification counts and re-demonstrations; prints the grid and the choice.

A progress bar goes to stderr; with --json, stdout holds only the JSON document.
"""

from __future__ import annotations

import argparse
import importlib
import json
import sys
from contextlib import contextmanager
from pathlib import Path
from typing import Callable, Iterator


class _NoBar:
    def update(self, done: int, total: int) -> None:
        pass


@contextmanager
def _progress(label: str, unit: str) -> Iterator[Callable[[int, int], None]]:
    """A rich progress bar on stderr (silently absent when stderr is no terminal or rich is missing)."""
    try:
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn
    except ImportError:  # pragma: no cover - rich is a dependency
        yield _NoBar().update
        return
    console = Console(file=sys.stderr)
    with Progress(TextColumn("[bold]{task.description}"), BarColumn(), MofNCompleteColumn(), TextColumn(unit),
                  TimeElapsedColumn(), console=console, transient=True, disable=not console.is_terminal) as bar:
        task = bar.add_task(label, total=None)

        def update(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        yield update


def run(args: argparse.Namespace) -> int:
    """Dispatch on `args.study`."""
    if args.study == "rubble":
        return rubble(args)
    if args.study == "transparency":
        return transparency(args)
    print(f"teachbus: unknown study {args.study!r} (rubble, transparency)", file=sys.stderr)
    return 2


def rubble_result(demos: int, seed: int, advance: Callable[[int, int], None] | None = None) -> dict:
    """The rubble study: kinematic demonstrations, SAPIEN reproduction."""
    from adapters.sim.rubble import RubbleStages
    from engine.contexts.experiment import run_rubble

    return run_rubble(demos=demos, seed=seed, reproduction_stage=RubbleStages("rubble", seed), advance=advance)


def rubble(args: argparse.Namespace) -> int:
    from engine.contexts.experiment import format_tables

    if args.demos < 2:
        print(f"teachbus: context learning needs at least two demonstrations (got --demos {args.demos})", file=sys.stderr)
        return 2
    with _progress("rubble: demonstrations, then the reproduction", "steps") as advance:
        result = rubble_result(args.demos, args.seed, advance)
    if args.json:
        print(json.dumps(result, indent=2, allow_nan=False))
    else:
        sim = result["simulation"]
        print(f"seed 001, 'Take the Rubble from Human': {args.demos} demonstrations, seed {args.seed}")
        print(f"learning phase: {sim['learning']} world; reproduction: {sim['reproduction']} (scene 'rubble')")
        print()
        print(format_tables(result))
    outcome = result["outcome"]
    return 0 if outcome.get("rubble_at_safe_sign") else 1


def transparency_arguments(p: argparse.ArgumentParser) -> None:
    """The options of `teachbus experiment transparency`."""
    p.add_argument("--task", choices=("cleanup", "door", "both"), default="cleanup")
    p.add_argument("--teachers", type=int, default=None, help="18 for the study, 36 for --calibrate")
    p.add_argument("--seed", type=int, default=None, help="0 for the study, 1000 for --calibrate")
    p.add_argument("--design", choices=("seed", "paired"), default="seed",
                   help="seed: groups of 8 and 10, one condition per task (default); paired: both conditions")
    p.add_argument("--rows", action="store_true", help="also one row per teacher")
    p.add_argument("--plot", type=Path, help="write figure 17 and the accuracy curves to this PNG")
    p.add_argument("--calibrate", action="store_true", help="fit the free parameters of teachers.toml")
    p.add_argument("--out", type=Path, help="with --calibrate: also write the table to this file")
    p.add_argument("--json", action="store_true")


def transparency(args: argparse.Namespace) -> int:
    try:
        experiment = importlib.import_module("engine.transparency.experiment")
    except ImportError as err:
        print(f"teachbus: the transparency study (engine.transparency.experiment) is not available: {err}", file=sys.stderr)
        return 2
    if getattr(args, "calibrate", False):
        return _calibrate(experiment, args)
    teachers = 18 if args.teachers is None else args.teachers
    seed = 0 if args.seed is None else args.seed
    tasks = ("cleanup", "door") if args.task == "both" else (args.task,)
    design = getattr(args, "design", "seed")
    options = {} if design == "seed" else {"design": design}  # the seed's design is the default
    results = []
    for task in tasks:
        with _progress(f"transparency {task}: teachers", "teachers") as advance:
            results.append(experiment.run_experiment(task, teachers, seed, progress=advance, **options))
    if args.json:
        print(json.dumps(results[0] if len(results) == 1 else results, indent=2, allow_nan=False))
    else:
        rows = {"per_teacher": True} if getattr(args, "rows", False) else {}
        print("\n\n".join(experiment.format_table(r, **rows) for r in results))
    if getattr(args, "plot", None):
        print(f"figure 17 and the accuracy curves: {experiment.plot(results, args.plot)}", file=sys.stderr)
    return 0


def _calibrate(experiment, args: argparse.Namespace) -> int:
    teachers = 36 if args.teachers is None else args.teachers
    seed = 1000 if args.seed is None else args.seed
    with _progress("calibrating the teacher model", "runs") as advance:
        result = experiment.calibrate(teachers, seed, progress=advance)
    if args.json:
        print(json.dumps({k: v for k, v in result.items() if k not in ("best_tt", "best_ntt")}, indent=2, allow_nan=False))
    else:
        print(experiment.format_calibration(result))
    if args.out:
        args.out.write_text(experiment.format_calibration(result) + "\n")
    return 0
