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
    return app.learned_scripts(app.fold_entries(app.settings_from_metadata(metadata), entries))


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
