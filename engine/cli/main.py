"""`teachbus`: run sessions, and look into their journals.

Examples:
    teachbus run --scene handover --script adapters/sessions/handover.txt
    teachbus replay runs/handover-0 --check
    teachbus log runs/handover-0 --kind said
    teachbus state runs/handover-0 --json
"""

from __future__ import annotations

import argparse
import json
import sys
from importlib import resources
from pathlib import Path

from engine.cli import inspect as inspecting
from engine.settings import Settings

DEMO_SCRIPT = resources.files("adapters") / "sessions" / "handover.txt"  # package data


def _bus_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--listen", action="append", default=[], help="Zenoh endpoint to listen on, e.g. tcp/127.0.0.1:7447")
    p.add_argument("--connect", action="append", default=[], help="Zenoh endpoint of a peer to connect to")
    p.add_argument("--config", help="a Zenoh JSON5 configuration file (authentication, TLS, access control)")
    p.add_argument("--session", default="default", help="the session name in every key: teachbus/<session>/...")


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="teachbus", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    def command(name: str, help_text: str, example: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help_text, description=f"{help_text}\n\nexample:\n  {example}",
                              formatter_class=argparse.RawDescriptionHelpFormatter)

    run = command("run", "run the engine, the simulation and a session script (or the keyboard)",
                  "teachbus run --scene handover --script adapters/sessions/handover.txt --log runs/mine")
    run.add_argument("--scene", default="handover")
    run.add_argument("--script", type=Path, help="session script; without it the keyboard is the human")
    run.add_argument("--log", type=Path, help="journal directory (default: a new one under runs/)")
    run.add_argument("--resume", type=Path, help="continue this journal after a crash")
    run.add_argument("--knowledge", type=Path, help="start with the actions learned in this journal")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--local", action="store_true", help="one process, in-process bus (no Zenoh)")
    run.add_argument("--json", action="store_true", help="print the outcome as JSON")
    run.add_argument("--session", default="default")
    run.add_argument("--world", choices=("sapien", "tabletop"), default="sapien",
                     help="sapien: the physical simulation; tabletop: the kinematic one (fast, no physics)")
    run.add_argument("--non-transparent", action="store_true",
                     help="seed 002's non-transparent mode: no gaze, no dialogue, repeat demonstrations only")
    run.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                     help="stream the session live to Foxglove on ws://127.0.0.1:PORT (default 8765)")

    demo = command("demo", "the knife-handover session of seed 000, in simulation", "teachbus demo")
    demo.add_argument("--log", type=Path)

    eng = command("engine", "the engine alone on the bus", "teachbus engine --log runs/x --listen tcp/127.0.0.1:7447")
    _bus_flags(eng)
    eng.add_argument("--log", type=Path, required=True)
    eng.add_argument("--resume", action="store_true")
    eng.add_argument("--knowledge", type=Path, help="start with the actions in this journal or .asl file")
    eng.add_argument("--import-from", help="start with what the engine of this session (another robot) learned")
    eng.add_argument("--scene", default="")
    eng.add_argument("--seed", type=int, default=0)
    eng.add_argument("--script", type=Path, help="the session script, attached to the journal")
    eng.add_argument("--access", type=Path, help="access file (TOML): who may send which input (engine/access.py)")
    eng.add_argument("--non-transparent", action="store_true", help="seed 002's non-transparent mode")

    from engine.cli import sim as sim_command

    sim_command.parser(command("sim", "the simulation (and a session script) alone, against an engine on the bus",
                               "teachbus sim --scene handover --connect tcp/127.0.0.1:7447 --script adapters/sessions/handover.txt"))

    rep = command("replay", "rebuild the projections from a journal; --check re-decides and compares",
                  "teachbus replay runs/handover-0 --check")
    rep.add_argument("log", type=Path)
    rep.add_argument("--check", action="store_true")
    rep.add_argument("--json", action="store_true")

    log = command("log", "the timeline of a journal", "teachbus log runs/handover-0 --kind said --from 10 --to 90")
    log.add_argument("log", type=Path)
    log.add_argument("--json", action="store_true")
    log.add_argument("--kind", action="append", default=[], help="only these kinds (utterance, said, goal_failed, ...)")
    log.add_argument("--source", action="append", default=[], help="only inputs from these sources")
    log.add_argument("--from", dest="first", type=int, default=None)
    log.add_argument("--to", dest="last", type=int, default=None)

    state = command("state", "the projections at the end of a journal, or at a sequence number",
                    "teachbus state runs/handover-0 --at 120 --json")
    state.add_argument("log", type=Path)
    state.add_argument("--at", type=int, default=None)
    state.add_argument("--json", action="store_true")

    command("schemas", "print the JSON Schema of every input and event", "teachbus schemas > schemas.json")

    acts = command("actions", "the actions learned in a journal, as action scripts (.asl)",
                   "teachbus actions runs/handover-0 --out taught.asl")
    acts.add_argument("log", type=Path)
    acts.add_argument("--out", type=Path, help="write them to this file (read back with --knowledge FILE.asl)")

    exp = command("experiment", "the seeds' studies, in simulation",
                  "teachbus experiment transparency --task cleanup --teachers 18 --seed 1 --json")
    exp_sub = exp.add_subparsers(dest="study", required=True)
    tt = exp_sub.add_parser("transparency", help="seed 002: transparent against non-transparent teaching")
    from engine.cli.experiments import transparency_arguments

    transparency_arguments(tt)
    rb = exp_sub.add_parser("rubble", help="seed 001: learn 'Take the Rubble from Human' from demonstrations")
    rb.add_argument("--demos", type=int, default=4)
    rb.add_argument("--seed", type=int, default=0)
    rb.add_argument("--json", action="store_true")

    ex = command("explain", "why the robot learned what it did", "teachbus explain runs/handover-0 pass")
    ex.add_argument("log", type=Path)
    ex.add_argument("action", nargs="?")
    ex.add_argument("--json", action="store_true")

    pl = command("plot", "pictures of a journal: scene, plan, network, relations",
                 "teachbus plot runs/handover-0 --what scene --out scene.png")
    pl.add_argument("log", type=Path)
    pl.add_argument("--what", choices=("scene", "plan", "network", "relations"), default="scene")
    pl.add_argument("--out", type=Path, required=True)
    pl.add_argument("--at", type=int, default=None)
    return parser


def main(argv: list[str] | None = None) -> int:
    from replay.reader import JournalVersionMismatch

    args = _parser().parse_args(argv)
    try:
        return _dispatch(args)
    except (inspecting.UserError, JournalVersionMismatch) as err:  # a journal of another version: `run --resume`, `engine --resume`, `--knowledge`
        print(f"teachbus: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `teachbus log ... | head` closed the pipe: not an error
        sys.stderr.close()
        return 0


def _dispatch(args: argparse.Namespace) -> int:
    if args.command in ("replay", "log", "state"):
        return getattr(inspecting, args.command)(args)
    if args.command == "sim":
        from engine.cli import sim as sim_command

        return sim_command.run(args)
    if args.command == "experiment":
        from engine.cli import experiments

        return experiments.run(args)
    if args.command == "explain":
        from engine.cli import explain

        return explain.run(args)
    if args.command == "plot":
        from engine.cli import plot

        return plot.run(args)
    if args.command == "actions":
        return inspecting.actions(args)
    if args.command == "schemas":
        from schemas import export

        export.main()
        return 0
    if args.command == "engine":
        from adapters.bus import BusConfig
        from engine.cli import session

        config = BusConfig(listen=tuple(args.listen), connect=tuple(args.connect), config_file=args.config)
        extra = {"scene": args.scene, "seed": str(args.seed)}
        settings = Settings(session=args.session, transparent=not args.non_transparent)
        return session.serve_engine(settings, args.log, config, args.resume, args.knowledge, extra,
                                    script=args.script, access_file=args.access, import_from=args.import_from)
    if args.command == "demo":
        with resources.as_file(DEMO_SCRIPT) as script:
            demo_args = _parser().parse_args(["run", "--scene", "handover", "--script", str(script)]
                                             + (["--log", str(args.log)] if args.log else []))
            return _run_script(demo_args)
    if args.command == "run":
        if args.resume is not None:  # before an engine starts on it, as a subprocess or in this one
            from replay.reader import check_journal_version

            check_journal_version(args.resume)
        if args.script is None:
            from engine.cli import console

            return console.interactive(args)
        return _run_script(args)
    raise inspecting.UserError(f"unknown command {args.command}")


def _run_script(args: argparse.Namespace) -> int:
    from adapters.session_script import ScriptError, load_script
    from engine.cli import session

    try:
        lines = load_script(args.script)
    except (OSError, ScriptError) as err:
        raise inspecting.UserError(str(err)) from None
    log = args.resume or args.log or session.new_log_dir(args.scene)
    settings = Settings(session=args.session, transparent=not args.non_transparent)
    echo = None if args.json else print
    live = None
    if args.foxglove is not None:
        from engine.cli.foxglove_live import FoxgloveLive

        live = FoxgloveLive(port=args.foxglove).start()
        print(f"foxglove: open {live.url} in Foxglove (Open connection, Foxglove WebSocket)", file=sys.stderr)
    physics = args.world == "sapien"
    try:
        if args.local:
            outcome = session.run_local(args.scene, lines, log, settings, echo=echo, knowledge=args.knowledge, seed=args.seed,
                                        physics=physics, script=args.script, on_entries=live.publish if live else None)
        else:
            outcome = session.run_zenoh(args.scene, lines, log, settings, echo=echo, resume=args.resume is not None,
                                        knowledge=args.knowledge, seed=args.seed, physics=physics, script=args.script,
                                        on_event=live.publish_bus_message if live else None)
    finally:
        if live is not None:
            live.stop()
    if args.json:
        print(json.dumps({"transcript": outcome.result.transcript, "completed": outcome.result.completed,
                          "problem": outcome.result.problem, "log": str(log)}))
    else:
        if outcome.result.problem:
            print(f"(session stopped: {outcome.result.problem})")
        print(f"journal: {log}")
    return 0 if outcome.result.completed else 1


if __name__ == "__main__":
    sys.exit(main())
