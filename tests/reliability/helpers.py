"""Shared pieces of the reliability tests: the reference session, journal probes, processes."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
from pathlib import Path

from adapters.session_script import load_script
from engine import app
from engine.cli.session import stop_engine
from engine.journal import Entry
from schemas import events, keys

ROOT = Path(__file__).resolve().parents[2]
HANDOVER = ROOT / "adapters" / "sessions" / "handover.txt"
EVENT_WAIT_S = 30.0


def handover_lines():
    return load_script(HANDOVER)


def learned(entries: list[Entry], metadata: dict[str, str]) -> tuple[str, ...]:
    return app.learned_scripts(app.fold_entries(entries))


def spoken(entries: list[Entry]) -> list[str]:
    """What the robot said, in order."""
    return [e.record.text for e in entries if isinstance(e.record, events.Said)]


def goals(entries: list[Entry]) -> list[str]:
    """How each goal ended, in order (succeeded, or failed with the reason)."""
    return [events.kind_of(e.record) + (f": {getattr(e.record, 'reason', '')}" if isinstance(e.record, events.GoalFailed) else "")
            for e in entries if isinstance(e.record, (events.GoalSucceeded, events.GoalFailed))]


def env() -> dict[str, str]:
    e = dict(os.environ)
    e["PYTHONPATH"] = str(ROOT) + os.pathsep + e.get("PYTHONPATH", "")
    return e


def engine_bus(endpoint: str, identity: str = "script", session: str = "default", **config):
    """A bus to an engine started with the session's keys (the default of `teachbus engine`), as
    `identity` (`engine.session_keys.IDENTITIES`; the script's may read the journal too), waiting
    for the engine to make the keys when it has not yet."""
    from adapters import bus as buses
    from engine.cli.session import secured_adapter_config

    config = secured_adapter_config(buses.BusConfig(connect=(endpoint,), **config), session, identity, EVENT_WAIT_S)
    return buses.ZenohBus(config)


def stop(proc: subprocess.Popen, timeout_s: float = 20.0) -> None:
    stop_engine(proc, timeout_s)  # SIGTERM, then SIGKILL after the bound


class Journaled:
    """Follows `teachbus/<s>/events` on a bus: the highest sequence number seen, and waits."""

    def __init__(self, bus, session: str = "default") -> None:
        self.cond = threading.Condition()
        self.high = 0
        self.records: list[dict] = []
        bus.subscribe(keys.events_key(session), self._on)

    def _on(self, key: str, payload: bytes) -> None:
        try:
            message = json.loads(payload)
        except ValueError:
            return
        with self.cond:
            self.high = max(self.high, message["seq"])
            self.records.append(message)
            self.cond.notify_all()

    def wait_for(self, predicate, timeout_s: float = EVENT_WAIT_S) -> bool:
        with self.cond:
            return self.cond.wait_for(lambda: predicate(self.records), timeout=timeout_s)

    def kinds(self) -> list[str]:
        with self.cond:
            return [m["record"].get("kind", "") if isinstance(m["record"], dict) else "" for m in self.records]


def python() -> str:
    return sys.executable


class Peer:
    """A hostile peer in its own process (`tests/reliability/attacker.py`) running `steps`; its
    `say` lines can be waited for, and closing its stdin ends a `wait_stdin` step."""

    def __init__(self, steps: list, connect: tuple[str, ...] = (), listen: tuple[str, ...] = (),
                 config: Path | None = None) -> None:
        import tempfile

        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:  # steps may be over argv's limit
            json.dump(steps, f)
        self._steps = Path(f.name)
        cmd = [python(), "-m", "tests.reliability.attacker", f"@{f.name}"]
        cmd += [a for e in connect for a in ("--connect", e)] + [a for e in listen for a in ("--listen", e)]
        if config is not None:
            cmd += ["--config", str(config)]
        self.proc = subprocess.Popen(cmd, env=env(), stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)
        self._lines: list[str] = []
        self._cond = threading.Condition()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.proc.stdout:
            with self._cond:
                self._lines.append(line.strip())
                self._cond.notify_all()

    def said(self, text: str, timeout_s: float = EVENT_WAIT_S) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: text in self._lines, timeout=timeout_s)

    def tell(self, line: str) -> None:
        """Write `line` to the peer's stdin (what a `put_stdin` step publishes)."""
        self.proc.stdin.write(line + "\n")
        self.proc.stdin.flush()

    def lines(self) -> list[str]:
        """The `say` lines printed so far."""
        with self._cond:
            return list(self._lines)

    def close(self, timeout_s: float = 20.0) -> str:
        """End the peer; what it wrote on stderr."""
        try:
            self.proc.stdin.close()
        except OSError:
            pass
        try:
            self.proc.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait()
        self._steps.unlink(missing_ok=True)
        return self.proc.stderr.read()

    def __enter__(self) -> "Peer":
        return self

    def __exit__(self, *exc) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
        self.close()


def inputs_from(records: list[dict], source: str) -> list[dict]:
    """The journaled inputs (as published on `events`) from `source`."""
    return [m for m in records if m["topic"].startswith("in/") and m["record"].get("source") == source]


# The head of an access file with the engine and the teacher, as the access-file tests give them.
ENGINE_AND_TEACHER = '''
session = "default"
[engine]
password = "engine-secret"
[[identity]]
name = "teacher"
password = "teacher-secret"
sources = ["teacher"]
kinds = ["utterance", "tutor_command"]
'''

# The simulation's and a read-only observer's identities, as every access-file test gives them.
SIM_AND_OBSERVER = '''[[identity]]
name = "sim"
password = "sim-secret"
sources = ["sim"]
kinds = ["percepts", "action_result", "observation_result", "capabilities", "tick", "body_action", "observed"]
[[identity]]
name = "observer"
password = "observer-secret"
sources = []
read_journal = true
'''
