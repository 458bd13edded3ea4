"""Fault injection for `teachbus sim --crash-at-request N` / `--crash-at-observation N` (tests):
the simulation process SIGKILLs itself right after starting the N-th requested action (or
observation), so that it dies with that action or observer under way."""

from __future__ import annotations

import os
import signal
import sys

from adapters.sim_adapter import SimAdapter


class CrashingSimAdapter(SimAdapter):
    """Dies (SIGKILL, no clean-up) right after starting the `crash_at`-th requested action."""

    def __init__(self, *args, crash_at: int = 0, crash_at_watch: int = 0, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.crash_at = crash_at
        self.crash_at_watch = crash_at_watch
        self.started = 0
        self.watched = 0

    def _watch(self, request) -> None:
        super()._watch(request)
        self.watched += 1
        if self.crash_at_watch and self.watched >= self.crash_at_watch:
            _crash(f"while observing request {request.request_id} ({request.predicate})")

    def _start_action(self, request) -> None:
        super()._start_action(request)
        self.started += 1
        if self.crash_at and self.started >= self.crash_at:
            _crash(f"during action request {request.request_id} ({request.name} {' '.join(request.args)})")


def _crash(when: str) -> None:
    print(f"teachbus sim: crashing on purpose {when}", file=sys.stderr, flush=True)
    os.kill(os.getpid(), signal.SIGKILL)
