"""`teachbus`: run sessions, and look into their journals.

Examples:
    teachbus run --scene handover --script adapters/sessions/handover.txt
    teachbus replay runs/handover-0 --check
    teachbus log runs/handover-0 --kind said
    teachbus state runs/handover-0 --json
    teachbus transcript runs/handover-0
    teachbus scenes
"""

from __future__ import annotations

import argparse
import json
import sys
from importlib import resources
from pathlib import Path

# Only the standard library at module level: `teachbus --help` must not pay for numpy, scipy,
# SAPIEN or Zenoh (tests/people/test_help.py). Each command imports what it needs.

DEMO_SCRIPT = resources.files("adapters") / "sessions" / "handover.txt"  # package data


class HelpFormatter(argparse.RawDescriptionHelpFormatter):
    """Descriptions as written; every option's help ends with its default when it has one."""

    def _get_help_string(self, action: argparse.Action) -> str:
        text = action.help or ""
        default = action.default
        nothing = default is None or default is False or default == [] or default == argparse.SUPPRESS
        if nothing or "%(default)" in text or "(default" in text:
            return text
        if action.option_strings or action.nargs in (argparse.OPTIONAL, argparse.ZERO_OR_MORE):
            return f"{text} (default: %(default)s)"
        return text


class Parser(argparse.ArgumentParser):
    """A mistake in the flags is two lines: what is wrong, and where the options are listed
    (argparse's default prints the whole usage first). Subcommands inherit the class."""

    def error(self, message: str):
        self.exit(2, f"{self.prog}: {message}\n{self.prog} --help lists the options\n")


def _bus_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--listen", action="append", default=[], metavar="ENDPOINT",
                   help="Zenoh endpoint to listen on, e.g. tcp/127.0.0.1:7447 (repeatable)")
    p.add_argument("--connect", action="append", default=[], metavar="ENDPOINT",
                   help="Zenoh endpoint of a peer to connect to (repeatable)")
    p.add_argument("--config", type=Path, help="a Zenoh JSON5 configuration file (authentication, TLS, access control)")
    p.add_argument("--session", default="default", help="the session name in every key: teachbus/<session>/...")
    _open_flag(p)


def _open_flag(p: argparse.ArgumentParser) -> None:
    p.add_argument("--open", dest="open_bus", action="store_true",
                   help="no authentication: any local process may send, read and pose as any part (default: the "
                        "session's keys, mutual TLS; see the README's Security)")


def _journal_flags(p: argparse.ArgumentParser) -> None:
    p.add_argument("--new", action="store_true",
                   help="if --log already holds a journal, write to the next free name instead (runs/show-1, ...)")


def _parser() -> argparse.ArgumentParser:
    parser = Parser(prog="teachbus", description=__doc__, formatter_class=HelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    def command(name: str, help_text: str, example: str) -> argparse.ArgumentParser:
        return sub.add_parser(name, help=help_text, description=f"{help_text}\n\nexample:\n  {example}",
                              formatter_class=HelpFormatter)

    run = command("run", "run the engine, the simulation and a session script (or the keyboard)",
                  "teachbus run --scene handover --script adapters/sessions/handover.txt --log runs/mine")
    run.add_argument("--scene", default="handover", help="scene name (see `teachbus scenes`) or a .toml file")
    run.add_argument("--script", type=Path, help="session script; without it the keyboard is the human")
    run.add_argument("--log", type=Path, help="journal directory (default: a new one under runs/, e.g. runs/handover-0)")
    run.add_argument("--resume", type=Path, metavar="LOG", help="continue this journal (after a crash, or to go on teaching)")
    run.add_argument("--truncate-damaged", action="store_true",
                     help="with --resume: continue after the last record before any damage, setting the rest aside")
    _journal_flags(run)
    run.add_argument("--knowledge", type=Path, help="start with the actions learned in this journal or .asl file")
    run.add_argument("--seed", type=int, default=0, help="the simulation's random seed")
    run.add_argument("--local", action="store_true", help="one process, in-process bus (no Zenoh)")
    run.add_argument("--json", action="store_true", help="print the outcome as JSON")
    run.add_argument("--session", default="default", help="the session name in every bus key: teachbus/<session>/...")
    _open_flag(run)
    run.add_argument("--world", choices=("sapien", "tabletop"), default="sapien",
                     help="sapien: the physical simulation; tabletop: the kinematic one (fast, no physics)")
    run.add_argument("--non-transparent", action="store_true",
                     help="seed 002's non-transparent mode: no gaze, no dialogue, repeat demonstrations only")
    run.add_argument("--foxglove", nargs="?", type=int, const=8765, default=None, metavar="PORT",
                     help="stream the session live to Foxglove on ws://127.0.0.1:PORT (PORT default: 8765)")

    demo = command("demo", "the knife-handover session of seed 000, in simulation", "teachbus demo")
    demo.add_argument("--log", type=Path, help="journal directory (default: a new one under runs/)")
    _journal_flags(demo)

    eng = command("engine", "the engine alone on the bus", "teachbus engine --log runs/x --listen tcp/127.0.0.1:7447")
    _bus_flags(eng)
    eng.add_argument("--log", type=Path, required=True, help="journal directory (required)")
    eng.add_argument("--resume", action="store_true", help="continue the journal in --log")
    eng.add_argument("--truncate-damaged", action="store_true",
                     help="with --resume: continue after the last record before any damage, setting the rest aside")
    _journal_flags(eng)
    eng.add_argument("--knowledge", type=Path, help="start with the actions in this journal or .asl file")
    eng.add_argument("--import-from", metavar="SESSION",
                     help="start with what the engine of this session (another robot) learned")
    eng.add_argument("--scene", default="", help="the scene's name, recorded in the journal's metadata")
    eng.add_argument("--seed", type=int, default=0, help="the seed, recorded in the journal's metadata")
    eng.add_argument("--script", type=Path, help="the session script, attached to the journal")
    eng.add_argument("--access", type=Path, help="access file (TOML): who may send which input (engine/access.py)")
    eng.add_argument("--non-transparent", action="store_true", help="seed 002's non-transparent mode")
    eng.add_argument("--child", action="store_true", help=argparse.SUPPRESS)  # started by `run`, which handles Ctrl-C

    from engine.cli import sim as sim_command  # its parser only; the simulation is imported by `run`

    sim_command.parser(command("sim", "the simulation (and a session script) alone, against an engine on the bus",
                               "teachbus sim --scene handover --connect tcp/127.0.0.1:7447 --script adapters/sessions/handover.txt"))

    command("scenes", "the scenes there are, with a line on each", "teachbus scenes")

    rep = command("replay", "rebuild the projections from a journal; --check re-decides and compares",
                  "teachbus replay runs/handover-0 --check")
    rep.add_argument("log", type=Path, help="journal directory or .mcap file")
    rep.add_argument("--check", action="store_true", help="decide every input again and compare with the journal")
    rep.add_argument("--json", action="store_true", help="print the report as JSON")
    rep.add_argument("--progress", action="store_true", help="show the progress bar even when stderr is no terminal")
    rep.add_argument("--repair", action="store_true",
                     help="write each segment's summary (chunk index, statistics, footer) again from its records, "
                          "so that indexed readers such as Foxglove open it; records are never changed")

    log = command("log", "the timeline of a journal", "teachbus log runs/handover-0 --kind said --from 10 --to 90")
    log.add_argument("log", type=Path, help="journal directory or .mcap file")
    log.add_argument("--json", action="store_true", help="one JSON object per record, with the whole record")
    log.add_argument("--kind", action="append", default=[],
                     help="only records of this kind (utterance, said, goal_failed, ...; repeatable; default: all)")
    log.add_argument("--source", action="append", default=[],
                     help="only records from this source (teacher, sim, engine; repeatable; default: all)")
    log.add_argument("--from", dest="first", type=int, default=None, metavar="SEQ",
                     help="only records from this sequence number on (default: the first)")
    log.add_argument("--to", dest="last", type=int, default=None, metavar="SEQ",
                     help="only records up to this sequence number (default: the last)")

    state = command("state", "the projections at the end of a journal, or at a sequence number",
                    "teachbus state runs/handover-0 --at 120 --json")
    state.add_argument("log", type=Path, help="journal directory or .mcap file")
    state.add_argument("--at", type=int, default=None, metavar="SEQ",
                       help="the state just after this sequence number (default: the end)")
    state.add_argument("--json", action="store_true", help="print the state as JSON")
    state.add_argument("--progress", action="store_true", help="show the progress bar even when stderr is no terminal")

    command("schemas", "print the JSON Schema of every input and event", "teachbus schemas > schemas.json")

    acts = command("actions", "the actions learned in a journal, as action scripts (.asl)",
                   "teachbus actions runs/handover-0 --out taught.asl")
    acts.add_argument("log", type=Path, help="journal directory or .mcap file")
    acts.add_argument("--out", type=Path, help="write them to this file (read back with --knowledge FILE.asl)")

    exp = command("experiment", "the seeds' studies, in simulation",
                  "teachbus experiment transparency --task cleanup --teachers 18 --seed 1 --json")
    exp_sub = exp.add_subparsers(dest="study", required=True, metavar="STUDY")
    from engine.cli.experiments import rubble_arguments, transparency_arguments

    transparency_arguments(exp_sub.add_parser("transparency", formatter_class=HelpFormatter,
                                              help="seed 002: transparent against non-transparent teaching"))
    rubble_arguments(exp_sub.add_parser("rubble", formatter_class=HelpFormatter,
                                        help="seed 001: learn 'Take the Rubble from Human' from demonstrations"))

    tr = command("transcript", "the conversation of a journal: what was said, the world's notes, the robot's actions",
                 "teachbus transcript runs/handover-0")
    tr.add_argument("log", type=Path, help="journal directory or .mcap file")
    tr.add_argument("--json", action="store_true", help="the same as data: one object per line, with its seq and time")

    ex = command("explain", "why the robot learned what it did", "teachbus explain runs/handover-0 pass")
    ex.add_argument("log", type=Path, help="journal directory or .mcap file")
    ex.add_argument("action", nargs="?", help="the learned action to explain (default: all of them)")
    ex.add_argument("--json", action="store_true", help="the same as data")

    pl = command("plot", "pictures of a journal: scene, plan, network, relations",
                 "teachbus plot runs/handover-0 --what scene --out scene.png")
    pl.add_argument("log", type=Path, help="journal directory or .mcap file")
    pl.add_argument("--what", choices=("scene", "plan", "network", "relations"), default="scene", help="which picture")
    pl.add_argument("--out", type=Path, required=True, help="the PNG file to write (required)")
    pl.add_argument("--at", default=None, metavar="SEQ[,SEQ...]",
                    help="the scene at this sequence number, or a time strip of several (default: the end)")
    pl.add_argument("--strip", type=int, default=None, metavar="N",
                    help="the scene as a time strip of N moments spread over the session (default: one picture)")
    return parser


def parse(argv: list[str] | None = None) -> argparse.Namespace:
    """The arguments; `explain LOG --json ACTION` is taken like `explain LOG ACTION --json`
    (argparse gives an optional positional up once an option came between)."""
    parser = _parser()
    args, extra = parser.parse_known_args(argv)
    if args.command == "explain" and args.action is None and len(extra) == 1 and not extra[0].startswith("-"):
        args.action, extra = extra[0], []
    if extra:
        parser.error(f"unrecognized arguments: {' '.join(extra)}")
    return args


def main(argv: list[str] | None = None) -> int:
    from engine.cli import errors

    args = parse(argv)
    try:
        return _dispatch(args)
    except KeyboardInterrupt:  # before the session's own Ctrl-C handling began, or a second Ctrl-C
        print("teachbus: interrupted (Ctrl-C)", file=sys.stderr)
        return 130
    except BrokenPipeError:  # `teachbus log ... | head` closed the pipe: not an error
        sys.stderr.close()
        return 0
    except Exception as err:  # noqa: BLE001 - only the kinds `errors` knows; the rest is a bug, with its traceback
        message = errors.describe(err)
        if message is None:
            raise
        print(f"teachbus: {message}", file=sys.stderr)
        return 2


def _dispatch(args: argparse.Namespace) -> int:
    if args.command == "replay" and args.repair:
        from replay import repair

        return repair.run(args.log)
    if args.command in ("replay", "log", "state", "actions"):
        from engine.cli import inspect as inspecting

        return getattr(inspecting, args.command)(args)
    if args.command == "scenes":
        from engine.cli import scenes

        return scenes.print_scenes()
    if args.command == "sim":
        from engine.cli import sim as sim_command

        return sim_command.run(args)
    if args.command == "experiment":
        from engine.cli import experiments

        return experiments.run(args)
    if args.command == "transcript":
        from engine.cli import transcript

        return transcript.run(args)
    if args.command == "explain":
        from engine.cli import explain

        return explain.run(args)
    if args.command == "plot":
        from engine.cli import plot

        return plot.run(args)
    if args.command == "schemas":
        from schemas import export

        export.main()
        return 0
    if args.command == "engine":
        return _engine(args)
    if args.command == "demo":
        with resources.as_file(DEMO_SCRIPT) as script:
            demo_args = parse(["run", "--scene", "handover", "--script", str(script)]
                              + (["--log", str(args.log)] if args.log else []) + (["--new"] if args.new else []))
            return _run(demo_args)
    if args.command == "run":
        return _run(args)
    raise AssertionError(f"unknown command {args.command}")  # argparse refuses it first


def _engine(args: argparse.Namespace) -> int:
    from adapters.bus import BusConfig
    from engine.cli import preflight, session
    from engine.settings import Settings

    preflight.check_session_name(args.session)
    preflight.check_journal_flags(args.resume, args.new, args.knowledge, args.truncate_damaged, args.log)
    if args.import_from is not None:
        preflight.check_session_name(args.import_from, "--import-from")
    preflight.check_bus(args.listen, args.connect, args.config)
    preflight.check_open(args.open_bus, args.config, args.access)
    args.log = preflight.journal_dir(args.log, resume=args.resume, new=args.new)
    if args.resume:
        preflight.check_resume_matches(args.log, args.session, not args.non_transparent)
    elif args.knowledge is not None:
        preflight.check_knowledge(args.knowledge)
    if args.script is not None:
        preflight.check_script(args.script, args.scene or None)
    config = BusConfig(listen=tuple(args.listen), connect=tuple(args.connect),
                       config_file=str(args.config) if args.config else None)
    extra = {"scene": args.scene, "seed": str(args.seed)}
    settings = Settings(session=args.session, transparent=not args.non_transparent)
    fresh = not args.log.exists()
    try:
        return session.serve_engine(settings, args.log, config, args.resume, args.knowledge, extra,
                                    script=args.script, access_file=args.access, import_from=args.import_from,
                                    truncate_damaged=args.truncate_damaged, child=args.child, open_bus=args.open_bus)
    except BaseException:
        if fresh:
            preflight.remove_if_unused(args.log)
        raise


def _run(args: argparse.Namespace) -> int:
    """`run` and `demo`: every option is checked, and the journal directory chosen, before
    anything starts, so a mistake is one line and leaves no directory behind."""
    from engine.cli import preflight, scenes

    preflight.check_session_name(args.session)
    preflight.check_journal_flags(args.resume is not None, args.new, args.knowledge, args.truncate_damaged,
                                  args.resume or args.log)
    if args.foxglove is not None:
        preflight.check_port_number(args.foxglove, "--foxglove")
    scenes.check_scene(args.scene)
    if args.resume is not None:
        if args.log is not None and args.log != args.resume:
            raise preflight.UserError(f"--log {args.log} and --resume {args.resume} name two journals: give one")
        args.log = preflight.journal_dir(args.resume, resume=True, new=False)
        preflight.check_resume_matches(args.log, args.session, not args.non_transparent)
    else:
        args.log = preflight.journal_dir(args.log or preflight.new_log_dir(args.scene), resume=False, new=args.new)
        if args.knowledge is not None:
            preflight.check_knowledge(args.knowledge)
    lines = preflight.check_script(args.script, args.scene) if args.script is not None else None
    if args.foxglove is not None:
        preflight.check_port_free("127.0.0.1", args.foxglove, "--foxglove")
    if lines is None:
        from engine.cli import console

        return console.interactive(args)
    return _run_script(args, lines)


def _run_script(args: argparse.Namespace, lines: list) -> int:
    from engine.cli import interrupt, preflight, session
    from engine.settings import Settings

    log = Path(args.log)
    settings = Settings(session=args.session, transparent=not args.non_transparent)
    echo = None if args.json else print
    live = None
    if args.foxglove is not None:
        from engine.cli.foxglove_live import FoxgloveLive
        from engine.cli.session import scene_fixtures

        live = FoxgloveLive(port=args.foxglove, fixtures=scene_fixtures(args.scene)).start()
        print(f"foxglove: open {live.url} in Foxglove (Open connection, Foxglove WebSocket)", file=sys.stderr)
    physics = args.world == "sapien"
    fresh = not log.exists()
    try:
        with interrupt.asked_to_stop() as stop:
            if args.local:
                outcome = session.run_local(args.scene, lines, log, settings, echo=echo, knowledge=args.knowledge,
                                            seed=args.seed, physics=physics, script=args.script,
                                            on_entries=live.publish if live else None, resume=args.resume is not None,
                                            truncate_damaged=args.truncate_damaged, stop=stop)
            else:
                outcome = session.run_zenoh(args.scene, lines, log, settings, echo=echo, resume=args.resume is not None,
                                            knowledge=args.knowledge, seed=args.seed, physics=physics, script=args.script,
                                            on_event=live.publish_bus_message if live else None,
                                            truncate_damaged=args.truncate_damaged, stop=stop, open_bus=args.open_bus)
    except BaseException:
        if fresh:
            preflight.remove_if_unused(log)
        raise
    finally:
        if live is not None:
            live.stop()
    result = outcome.result
    if result.interrupted and fresh:
        preflight.remove_if_unused(log)  # stopped before any record: no stub is left
    kept = log.exists()
    if args.json:
        print(json.dumps({"transcript": result.transcript, "completed": result.completed, "problem": result.problem,
                          "interrupted": result.interrupted, "log": str(log) if kept else None}))
    else:
        if result.problem:
            print(f"(session stopped: {result.problem})")
        print(f"journal: {log}" if kept else "(no journal: the session stopped before anything was journaled)")
    if result.interrupted:
        return interrupt.EXIT_INTERRUPTED
    return 0 if result.completed else 1


if __name__ == "__main__":
    sys.exit(main())
