"""`teachbus experiment`: the seeds' studies.

    teachbus experiment rubble --demos 4 --seed 0 [--json]
        seed 001: teach "Take the Rubble from Human" by tele-operated demonstrations (kinematic
        2-D world, fast and deterministic), learn its contexts by ANOVA (tables I-VI), prime
        the robot with concrete and carry the selected goal out in the SAPIEN rubble scene
        (adapters/sim/scenes/rubble.toml) until the rubble lies at the safe sign.
    teachbus experiment transparency --task cleanup --teachers 18 --seed 1 [--json]
        seed 002: transparent against non-transparent teaching (engine.transparency.experiment).

A progress bar goes to stderr; with --json, stdout holds only the JSON document.
"""

from __future__ import annotations

import argparse
import json
import sys
from contextlib import contextmanager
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


def transparency(args: argparse.Namespace) -> int:
    try:
        from engine.transparency.experiment import format_table, run_experiment
    except ImportError as err:
        print(f"teachbus: the transparency study (engine.transparency.experiment) is not available: {err}", file=sys.stderr)
        return 2
    with _progress(f"transparency {args.task}: teachers", "teachers") as advance:
        result = run_experiment(args.task, args.teachers, args.seed, progress=advance)
    if args.json:
        print(json.dumps(result, indent=2, allow_nan=False))
    else:
        print(format_table(result))
    return 0
