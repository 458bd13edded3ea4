"""Runs a session script against the engine, in lockstep with the simulation.

A line is taken only when the engine is quiescent (idle, or waiting on another agent) and
no body action of the script is still under way, so a script gives the same journal every
time. Each wait is bounded in simulated time.
"""

from __future__ import annotations

import threading
from collections import deque
from typing import Callable, NamedTuple

from adapters.client import AdapterClient
from adapters.session_script import Line
from adapters.sim_adapter import SimAdapter
from schemas import codec, inputs

SECOND_NS = 1_000_000_000


class RunResult(NamedTuple):
    transcript: list[str]
    completed: bool
    problem: str = ""


class SessionRunner:
    def __init__(self, sim: SimAdapter, teacher: AdapterClient, lines: list[Line],
                 echo: Callable[[str], None] | None = None, robot_label: str = "robot",
                 line_budget_ns: int = 120 * SECOND_NS, tutors: tuple[str, ...] = ("tutor",)) -> None:
        self.sim = sim
        self.teacher = teacher
        self.pending = deque(lines)
        self.echo = echo
        self.robot_label = robot_label
        self.line_budget_ns = line_budget_ns
        self.tutors = tutors
        self.transcript: list[str] = []
        self._lock = threading.Lock()
        self._body_action: tuple[int, Line] | None = None

    def _say(self, text: str) -> None:
        with self._lock:
            self.transcript.append(text)
        if self.echo is not None:
            self.echo(text)

    def _on_said(self, payload: bytes) -> None:
        try:
            said = codec.decode_event(payload)
        except Exception:  # noqa: BLE001 - a malformed effect is not ours to print
            return
        self._say(f"{self.robot_label}: {said.text}")

    def start(self) -> None:
        self.teacher.on("say", self._on_said)
        self.sim.start()

    def run(self) -> RunResult:
        world = self.sim.world
        since = world.time_ns
        while True:
            ack = self.sim.period()
            self._check_body_action()
            now = world.time_ns
            if ack.quiescent and self._body_action is None:
                if not self.pending:
                    if ack.idle:
                        return RunResult(list(self.transcript), True)
                elif self._take(self.pending.popleft()):
                    since = now
                    continue
            if now - since > self.line_budget_ns:
                waiting = "the end of the session" if not self.pending else f"line {self.pending[0].number}"
                return RunResult(list(self.transcript), False,
                                 f"gave up after {self.line_budget_ns // SECOND_NS} simulated seconds waiting to reach {waiting}")

    def _take(self, line: Line) -> bool:
        self._say(line.transcript())
        now = self.sim.world.time_ns
        if line.kind == "say":
            self.teacher.send_and_wait(inputs.Utterance(speaker=line.agent, text=line.text), time_ns=now)
        elif line.agent in self.tutors:
            self.teacher.send_and_wait(inputs.TutorCommand(command=line.primitive, args=line.args), time_ns=now)
        else:
            self._body_action = (self.sim.start_body_action(line.agent, line.primitive, line.args), line)
        return True

    def _check_body_action(self) -> None:
        if self._body_action is None:
            return
        handle, line = self._body_action
        result = self.sim.world.result(handle)
        if result is None:
            return
        self._body_action = None
        if not result.ok:
            self._say(f"({line.transcript()} failed: {result.reason})")
