"""`teachbus experiment`: the seeds' studies.

    teachbus experiment rubble --demos 4 --seed 0 [--protocol seed|varied] [--tutor explore|direct|paced] [--json]
        seed 001: teach "Take the Rubble from Human" by tele-operated demonstrations (kinematic
        2-D world, fast and deterministic; by default the seed's protocol, the same person and
        objects every time, the tutor exploring until the person is in range), and the competing
        goals "Inspect Red Sign" and "Report the Victim"; learn the contexts by ANOVA (tables I-VI
        beside the seed's), prime the robot with concrete and carry the selected goal out in the
        SAPIEN rubble scene (adapters/sim/scenes/rubble.toml) until the rubble lies at the safe
        sign; then ask for the goal explicitly beside a person (Find Human skipped).
    teachbus experiment rubble --through-engine [--journals DIR] [--demos 4] [--seed 0] [--protocol seed|varied]
        the same study through the engine's inputs (studies.rubble.through_engine): the protocol as
        one session script (DIR/session.txt) that the tutor's and the person's client send over an
        in-process bus, the kinematic rubble world as the bus adapter, one journal (DIR/journal),
        the tables and outcomes read from it; the tutor drives straight to each target (direct).
    teachbus experiment transparency --task cleanup|door|both --teachers 18 --seed 1
            [--design seed|paired] [--rows] [--plot FIG17.png] [--json]
        seed 002: transparent against non-transparent teaching (studies.transparency.experiment):
        tables 4 and 5 beside the seed's, figure 17's curve, accuracy per demonstration.
    teachbus experiment transparency --task cleanup|door|both --through-engine [--journals DIR] ...
        the same study with every session taught through the engine (studies.transparency.sessions):
        the teacher's utterances and moves as inputs, the parser, the dialogue, the tabletop
        world, one journal per teacher and condition under DIR (default runs/transparency-<n>),
        the measures read from the journals; the floor's perfect demonstrations too
        (studies.transparency.floor: DIR/<task>/perfect-NN.mcap).
    teachbus experiment transparency --calibrate [--teachers 18] [--seed 1000] [--out docs/calibration.txt]
        fit the teacher model's free parameters (studies/teachers/teachers.toml) to the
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


def rubble_result(demos: int, seed: int, advance: Callable[[int, int], None] | None = None, *,
                  protocol: str = "seed", tutor: str = "explore", network: str = "ours") -> dict:
    """The rubble study: kinematic demonstrations, SAPIEN reproduction (the explicit run kinematic)."""
    from adapters.sim.rubble import RubbleStages
    from studies.rubble.experiment import run_rubble

    return run_rubble(demos=demos, seed=seed, protocol=protocol, tutor=tutor, network=network,
                      reproduction_stage=RubbleStages("rubble", seed), advance=advance)


def rubble(args: argparse.Namespace) -> int:
    from studies.rubble.experiment import format_tables

    if args.demos < 2:
        print(f"teachbus: context learning needs at least two demonstrations (got --demos {args.demos})", file=sys.stderr)
        return 2
    if getattr(args, "through_engine", False):
        return _rubble_through_engine(args)
    if getattr(args, "journals", None) is not None:
        print("teachbus: --journals is where --through-engine puts the session's journal; give both", file=sys.stderr)
        return 2
    with _progress("rubble: demonstrations, then the reproduction", "steps") as advance:
        result = rubble_result(args.demos, args.seed, advance, protocol=getattr(args, "protocol", "seed"),
                               tutor=getattr(args, "tutor", None) or "explore", network=getattr(args, "network", "ours"))
    if args.json:
        print(json.dumps(result, indent=2, allow_nan=False))
    else:
        sim = result["simulation"]
        print(f"seed 001, 'Take the Rubble from Human': {args.demos} demonstrations, seed {args.seed}, "
              f"protocol {result['protocol']}, tutor {result['tutor']}, network {result['network']}")
        print(f"learning phase: {sim['learning']} world; reproduction: {sim['reproduction']} (scene 'rubble')")
        print()
        print(format_tables(result))
    outcome = result["outcome"]
    return 0 if outcome.get("rubble_at_safe_sign") else 1


def _rubble_through_engine(args: argparse.Namespace) -> int:
    """`teachbus experiment rubble --through-engine`: the study as a client of the engine's bus."""
    from engine.cli.preflight import new_log_dir
    from engine.contexts.rfid import seeded_reader
    from studies.rubble import through_engine
    from studies.rubble.tables import seed_tables

    if getattr(args, "tutor", None) not in (None, through_engine.TUTOR) or getattr(args, "network", "ours") != "ours":
        print("teachbus: through the engine the tutor drives straight to each target (--tutor direct) and the engine's "
              "own network is used: the exploring and paced tutors decide at every read-out, and --network seed is "
              "the library run's; leave out --through-engine for them", file=sys.stderr)
        return 2
    out_dir = args.journals or new_log_dir("rubble")
    try:
        result = through_engine.run(out_dir, args.demos, args.seed, getattr(args, "protocol", "seed"),
                                    read=seeded_reader(args.seed))
    except (RuntimeError, ValueError) as err:
        print(f"teachbus: {err}", file=sys.stderr)
        return 1
    if args.json:
        print(json.dumps(result, indent=2, allow_nan=False))
    else:
        print(f"seed 001, 'Take the Rubble from Human' through the engine: {args.demos} demonstrations, seed {args.seed}, "
              f"protocol {result['protocol']}, tutor {result['tutor']}, network {result['network']}; "
              f"{result['simulation']} world on the bus")
        print()
        print(through_engine.format_result(result, seed_tables()))
    return 0 if result["outcome"].get("rubble_at_safe_sign") else 1


def positive_int(text: str) -> int:
    """An argparse type: a whole number of at least 1 (`--teachers 0` would average nothing)."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{value} is too few: give at least 1")
    return value


def at_least_two(text: str) -> int:
    value = positive_int(text)
    if value < 2:
        raise argparse.ArgumentTypeError("context learning needs at least two demonstrations")
    return value


def rubble_arguments(p: argparse.ArgumentParser) -> None:
    """The options of `teachbus experiment rubble`."""
    p.add_argument("--demos", type=at_least_two, default=4, help="how many tele-operated demonstrations (at least 2)")
    p.add_argument("--seed", type=int, default=0, help="the random seed of the demonstrations and the world")
    p.add_argument("--protocol", choices=("seed", "varied"), default="seed",
                   help="seed: the same person and objects in every demonstration; varied: a new scene each time")
    p.add_argument("--tutor", choices=("explore", "direct", "paced"), default=None,
                   help="explore (the default): the tutor explores until the target is in the reader's range; direct: "
                        "straight to it (the one tutor --through-engine has); paced: straight to it at the pace that takes "
                        "the seed's read-outs per context (about 24)")
    p.add_argument("--network", choices=("ours", "seed"), default="ours",
                   help="ours: the engine's semantic network; seed: exactly the nodes of the seed's tables I-VI")
    p.add_argument("--through-engine", action="store_true",
                   help="run the study through the engine's inputs: one session script sent over an in-process bus, the "
                        "kinematic rubble world as its adapter, one journal; the results read from the journal")
    p.add_argument("--journals", type=Path, metavar="DIR",
                   help="with --through-engine: where the journal and the script go (default: a new runs/rubble-<n>)")
    p.add_argument("--json", action="store_true", help="print the result as JSON (stdout holds only the JSON)")


def transparency_arguments(p: argparse.ArgumentParser) -> None:
    """The options of `teachbus experiment transparency`."""
    p.add_argument("--task", default="cleanup", metavar="NAME|FILE.toml",
                   help="which learning task: cleanup, door, both (at the --scale), another task of "
                        "studies/tasks or a task file")
    p.add_argument("--teachers", type=positive_int, default=None,
                   help="how many simulated teachers (default: 18)")
    p.add_argument("--seed", type=int, default=None, help="the random seed (default: 0 for the study; for --calibrate the first of its ten seeds, 1000)")
    p.add_argument("--design", choices=("seed", "paired"), default="seed",
                   help="seed: groups of 8 and 10, one condition per task; paired: both conditions")
    p.add_argument("--rows", action="store_true", help="also one row per teacher")
    p.add_argument("--plot", type=Path, help="write figure 17 and the accuracy curves to this PNG")
    p.add_argument("--calibrate", action="store_true", help="fit the free parameters of teachers.toml")
    p.add_argument("--sensitivity", action="store_true",
                   help="how the outcome (clarifications, distances, p < .05 over 10 seeds) moves with notice and give_up")
    p.add_argument("--scale", choices=("seed", "today"), default="seed",
                   help="with --task cleanup, door or both, --calibrate or --sensitivity: the tasks at the seed's "
                        "scale (cleanup_seed, door_seed: the seed's relation alphabet, the default), or today's "
                        "(cleanup, door: the engine's own scenes and models.json)")
    p.add_argument("--out", type=Path, help="with --calibrate: also write the table to this file")
    p.add_argument("--through-engine", action="store_true",
                   help="teach every session through the engine (bus inputs, parser, dialogue, tabletop world), "
                        "journaled; the measures are read from the journals (a task without a scene of its own gets one made from its objects)")
    p.add_argument("--journals", type=Path, metavar="DIR",
                   help="with --through-engine: where the journals go (default: a new runs/transparency-<n>)")
    p.add_argument("--json", action="store_true", help="print the result as JSON (stdout holds only the JSON)")


def transparency(args: argparse.Namespace) -> int:
    try:
        experiment = importlib.import_module("studies.transparency.experiment")
    except ImportError as err:
        print(f"teachbus: the transparency study (studies.transparency.experiment) is not available: {err}", file=sys.stderr)
        return 2
    if getattr(args, "sensitivity", False):
        return _sensitivity(experiment, args)
    if getattr(args, "calibrate", False):
        if getattr(args, "through_engine", False):
            print("teachbus: --calibrate runs the library's sessions (thousands of them); leave out --through-engine",
                  file=sys.stderr)
            return 2
        return _calibrate(experiment, args)
    teachers = 18 if args.teachers is None else args.teachers
    seed = 0 if args.seed is None else args.seed
    scale = experiment.SCALES[getattr(args, "scale", "seed")]
    tasks = (scale["cleanup"], scale["door"]) if args.task == "both" else (scale.get(args.task, args.task),)
    from studies.tasks import spec as task_spec

    try:
        names = {task: task_spec.load_task(task).name for task in tasks}
    except ValueError as err:
        print(f"teachbus: {err}", file=sys.stderr)
        return 2
    design = getattr(args, "design", "seed")
    options = {} if design == "seed" else {"design": design}  # the seed's design is the default
    if getattr(args, "journals", None) is not None and not getattr(args, "through_engine", False):
        print("teachbus: --journals is where --through-engine puts the sessions' journals; give both", file=sys.stderr)
        return 2
    if getattr(args, "through_engine", False):
        engine_run = _through_engine(tasks, args)
        if engine_run is None:
            return 2
        options["session"], options["perfect"], journals = engine_run
    results = []
    for task in tasks:
        with _progress(f"transparency {task}: teachers", "teachers") as advance:
            results.append(experiment.run_experiment(task, teachers, seed, progress=advance, **options))
        if "session" in options:  # where the journals of its sessions are
            results[-1]["journals"] = str(Path(journals) / names[task])
    if args.json:
        print(json.dumps(results[0] if len(results) == 1 else results, indent=2, allow_nan=False))
    else:
        rows = {"per_teacher": True} if getattr(args, "rows", False) else {}
        print("\n\n".join(experiment.format_table(r, **rows) for r in results))
    if getattr(args, "plot", None):
        print(f"figure 17 and the accuracy curves: {experiment.plot(results, args.plot)}", file=sys.stderr)
    return 0


def _through_engine(tasks: tuple[str, ...], args: argparse.Namespace):
    """The runners of the sessions and of the floor's perfect demonstrations that teach through the
    engine, and where their journals go, or None (said why) for a task it cannot."""
    from engine.cli.preflight import new_log_dir
    from studies.tasks import spec as task_spec
    from studies.transparency import experiment, floor
    from studies.transparency import sessions as study_sessions

    try:
        for task in tasks:
            experiment.check_teachable(task_spec.load_task(task))
    except ValueError as err:
        print(f"teachbus: {err}", file=sys.stderr)
        return None
    out_dir = args.journals or new_log_dir("transparency")
    return study_sessions.through_engine(out_dir), floor.through_engine(out_dir), out_dir


def _sensitivity(experiment, args: argparse.Namespace) -> int:
    teachers = 18 if args.teachers is None else args.teachers
    with _progress("the outcome over notice and give_up", "studies") as advance:
        rows = experiment.sensitivity(teachers=teachers, scale=getattr(args, "scale", "seed"), progress=advance)
    print(json.dumps(rows, indent=2) if args.json else experiment.format_sensitivity(rows))
    return 0


def _calibrate(experiment, args: argparse.Namespace) -> int:
    teachers = 18 if args.teachers is None else args.teachers
    first = experiment.CALIBRATION_SEEDS.start if args.seed is None else args.seed
    seeds = range(first, first + len(experiment.CALIBRATION_SEEDS))
    with _progress("calibrating the teacher model", "runs") as advance:
        result = experiment.calibrate(teachers, seeds, progress=advance, scale=getattr(args, "scale", "seed"))
    if args.json:
        print(json.dumps({k: v for k, v in result.items() if k not in ("best_tt", "best_ntt")}, indent=2, allow_nan=False))
    else:
        print(experiment.format_calibration(result))
    if args.out:
        args.out.write_text(experiment.format_calibration(result) + "\n")
    return 0
