"""A hostile peer, as a program of its own: `python -m tests.reliability.attacker STEPS`.

It opens one Zenoh session (`--connect`, `--listen`, `--config`) and runs the steps given as a
JSON list, in order, on that one session (so on one link, in order):

    ["put", key, text]             publish `text` (UTF-8) on `key`
    ["put_b64", key, data]         publish base64 `data` on `key`
    ["put_many", key, template, n] publish `template` with {i} replaced by 1..n
    ["put_stdin", key]             publish the next line read from stdin (the test writes it
                                   when the moment comes)
    ["token", key]                 declare a liveliness token
    ["drop", key]                  undeclare the token declared on `key`
    ["subscribe", key, text]       subscribe to `key` and read whatever comes (to be stopped);
                                   print `text` when the first sample arrives
    ["watch", key, text]           watch liveliness tokens on `key`; print `text` when one is there
    ["serve", key, text]           answer queries on `key` with `text`
    ["wait_matching", key]         wait (10 s at most) until someone subscribes to `key`, so what
                                   follows is not published to no one
    ["say", text]                  print `text` on stdout (a line the test waits for)
    ["wait_stdin"]                 block until stdin closes (the test ends the peer)

Stdout carries only the `say` lines, flushed at once.
"""

from __future__ import annotations

import argparse
import base64
import json
import sys
import threading

from adapters import bus as buses


_TOLD = threading.Lock()


def tell(text: str) -> None:
    """One line on stdout: Zenoh calls back on threads of its own, and two prints at once would
    run their lines together ("heard eventsheard out")."""
    with _TOLD:
        sys.stdout.write(text + "\n")
        sys.stdout.flush()


def wait_matching(bus: buses.ZenohBus, key: str, timeout_s: float = 10.0) -> bool:
    import threading

    matched = threading.Event()
    listener = bus._publisher(key).declare_matching_listener(lambda status: status.matching and matched.set())
    try:
        return bus.has_subscribers(key) or matched.wait(timeout_s)
    finally:
        listener.undeclare()


def first_time(say):
    """A subscriber's callback that calls `say()` on its first sample only."""
    heard: list[bool] = []

    def on_sample(key: str, payload: bytes) -> None:
        if not heard:
            heard.append(True)
            say()

    return on_sample


def run(bus: buses.ZenohBus, steps: list[list]) -> None:
    tokens: dict[str, object] = {}
    for step in steps:
        what, args = step[0], step[1:]
        if what == "put":
            bus.put(args[0], args[1].encode())
        elif what == "put_b64":
            bus.put(args[0], base64.b64decode(args[1]))
        elif what == "put_many":
            key, template, n = args
            for i in range(1, n + 1):
                bus.put(key.replace("{i}", str(i)), template.replace("{i}", str(i)).encode())
        elif what == "put_stdin":
            bus.put(args[0], sys.stdin.readline().rstrip("\n").encode())
        elif what == "token":
            tokens[args[0]] = bus.token(args[0])
        elif what == "drop":
            tokens.pop(args[0]).undeclare()
        elif what == "subscribe":
            bus.subscribe(args[0], first_time(lambda text=args[1]: tell(text)))
        elif what == "watch":
            bus.watch_liveliness(args[0], first_time(lambda text=args[1]: tell(text)))
        elif what == "serve":
            answer = args[1].encode()
            bus.serve(args[0], lambda: answer)
        elif what == "wait_matching":
            if not wait_matching(bus, args[0]):
                raise SystemExit(f"attacker: no one subscribed to {args[0]}")
        elif what == "say":
            tell(args[0])
        elif what == "wait_stdin":
            sys.stdin.read()
        else:
            raise SystemExit(f"attacker: unknown step {what!r}")


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m tests.reliability.attacker")
    p.add_argument("steps", help="a JSON list of steps, or @FILE holding it")
    p.add_argument("--connect", action="append", default=[])
    p.add_argument("--listen", action="append", default=[])
    p.add_argument("--config")
    args = p.parse_args(argv)
    config = buses.BusConfig(listen=tuple(args.listen), connect=tuple(args.connect), config_file=args.config)
    with buses.ZenohBus(config) as bus:
        text = open(args.steps[1:]).read() if args.steps.startswith("@") else args.steps
        run(bus, json.loads(text))
    return 0


if __name__ == "__main__":
    sys.exit(main())
