"""`teachbus sim`: the simulation adapter (and optionally a session script) as its own process.

    teachbus sim --scene handover --connect tcp/10.0.0.1:7447 --tabletop
    teachbus sim --scene handover --script adapters/sessions/handover.txt --connect tcp/127.0.0.1:7447

The simulation is the clock, so the script runner lives with it: with `--script` the process
runs the script to its end and exits 0 when the session completed (1 when it stopped early);
without it the simulation steps until SIGTERM (or `--seconds` of simulated time), answering
the engine's requests. The process declares the liveliness tokens `alive/sim` (and
`alive/teacher` with a script); when it dies they vanish and the engine fails a goal that was
using it. Started again, it advertises its capabilities again and numbers its inputs from 1.

`--crash-at-request N` and `--crash-at-observation N` are fault injection for tests: the
process SIGKILLs itself right after starting the N-th action (or observation) the engine
requested of it, so that action or observer is under way when it dies.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path

ENGINE_WAIT_S = 30.0


def parser(p: argparse.ArgumentParser | None = None) -> argparse.ArgumentParser:
    """The `teachbus sim` arguments (also used when run as `python -m engine.cli.sim`)."""
    p = p or argparse.ArgumentParser(prog="teachbus sim", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--scene", default="handover", help="scene name or .toml file")
    p.add_argument("--script", type=Path, help="session script to run (the sim is the clock, so it runs here)")
    p.add_argument("--connect", action="append", default=[], help="Zenoh endpoint of the engine (or a router)")
    p.add_argument("--listen", action="append", default=[], help="Zenoh endpoint to listen on (repeatable)")
    p.add_argument("--config", type=Path, help="a Zenoh JSON5 file: credentials, TLS (see config/ and engine/access.py)")
    p.add_argument("--session", default="default", help="the session name in every bus key: teachbus/<session>/...")
    p.add_argument("--open", dest="open_bus", action="store_true",
                   help="no authentication, for an engine started with --open (default: the session's keys, "
                        "which the engine on this machine made: mutual TLS)")
    p.add_argument("--seed", type=int, default=0, help="the simulation's random seed")
    world = p.add_mutually_exclusive_group()
    world.add_argument("--physics", dest="physics", action="store_true", default=True, help="the SAPIEN world (default)")
    world.add_argument("--tabletop", dest="physics", action="store_false", help="the kinematic tabletop world (default: the SAPIEN world)")
    p.add_argument("--seconds", type=float, default=0.0, help="without a script: stop after this much simulated time (default: 0, no limit)")
    p.add_argument("--engine-wait", type=float, default=ENGINE_WAIT_S, help="seconds to wait for the engine (at start, after a crash)")
    p.add_argument("--crash-at-request", type=int, default=0, help=argparse.SUPPRESS)
    p.add_argument("--crash-at-observation", type=int, default=0, help=argparse.SUPPRESS)
    p.add_argument("--json", action="store_true", help="print the outcome as JSON")
    return p


def run(args: argparse.Namespace) -> int:
    from adapters import bus as buses
    from engine.cli import preflight, scenes
    from engine.cli.session import secured_adapter_config

    preflight.check_session_name(args.session)
    preflight.check_positive_seconds(args.engine_wait, "--engine-wait")
    if args.seconds < 0:
        raise preflight.UserError(f"--seconds {args.seconds:g}: give 0 (no limit) or more seconds of simulated time")
    scenes.check_scene(args.scene)
    preflight.check_bus(args.listen, args.connect, args.config)
    preflight.check_open(args.open_bus, args.config)
    secured = not args.open_bus and args.config is None
    if secured and args.listen:
        raise preflight.UserError("--listen: with the session's keys an adapter listens nowhere (only the engine "
                                  "has a certificate to serve with); give --config, or --open on both sides")
    lines = preflight.check_script(args.script, args.scene) if args.script is not None else None
    config = buses.BusConfig(listen=tuple(args.listen), connect=tuple(args.connect),
                             config_file=str(args.config) if args.config else None,
                             extra={"connect/retry": '{"period_init_ms": 200, "period_max_ms": 1000, "period_increase_factor": 2}'})
    from engine.cli import interrupt

    # SIGTERM ends the simulation as a Ctrl-C does (SIGINT: exit 130), between two control periods
    with interrupt.asked_to_stop((signal.SIGINT, signal.SIGTERM)) as stop:
        if secured:  # the simulation alone, or with the script's teacher on the same session
            config = secured_adapter_config(config, args.session, "sim" if lines is None else "script",
                                            args.engine_wait, stop)
        elif args.open_bus:
            print("teachbus sim: --open: the bus is not authenticated; any local process may pose as the engine",
                  file=sys.stderr, flush=True)
        if stop.is_set():
            return interrupt.EXIT_INTERRUPTED
        return _serve(args, config, lines, stop)


def _serve(args: argparse.Namespace, config, lines, stop) -> int:
    from adapters import bus as buses
    from adapters.client import AdapterClient
    from adapters.runner import SessionRunner, stop_actions
    from engine.cli import interrupt
    from engine.cli.sim_faults import CrashingSimAdapter
    from engine.cli.session import simulation_adapter, wait_for_engine

    with buses.ZenohBus(config) as bus:
        if not wait_for_engine(bus, args.session, args.engine_wait, stop=stop):
            if stop.is_set():
                return interrupt.EXIT_INTERRUPTED
            print(f"teachbus sim: no engine answered on {', '.join(args.connect) or 'the network'} "
                  f"within {args.engine_wait:.0f} s", file=sys.stderr)
            return 3
        sim = simulation_adapter(bus, args.session, args.scene, args.seed, args.physics, args.engine_wait,
                                 handover_adapter=CrashingSimAdapter, crash_at=args.crash_at_request,
                                 crash_at_watch=args.crash_at_observation)
        world = sim.world
        if lines is None:
            sim.start()
            limit_ns = int(args.seconds * 1e9)
            while not stop.is_set() and not (limit_ns and world.time_ns >= limit_ns):
                sim.period()
            stop_actions(world)
            return interrupt.EXIT_INTERRUPTED if stop.signal == signal.SIGINT else 0
        teacher = AdapterClient(bus, args.session, "teacher", engine_wait_s=args.engine_wait).start()
        echo = None if args.json else (lambda text: print(text, flush=True))
        runner = SessionRunner(sim, teacher, lines, echo=echo, stop=stop)
        runner.start()
        result = runner.run()
    if args.json:
        print(json.dumps({"transcript": result.transcript, "completed": result.completed, "problem": result.problem,
                          "interrupted": result.interrupted}))
    elif result.problem:
        print(f"(session stopped: {result.problem})")
    if result.interrupted:
        return interrupt.EXIT_INTERRUPTED
    return 0 if result.completed else 1


def main(argv: list[str] | None = None) -> int:
    from engine.cli import errors

    try:
        return run(parser().parse_args(argv))
    except Exception as err:  # noqa: BLE001 - as `teachbus sim` does (engine.cli.main)
        message = errors.describe(err)
        if message is None:
            raise
        print(f"teachbus sim: {message}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
