"""An interactive session runner: a teacher who decides each line from what the robot did.

`TeacherRunner` is a `SessionRunner` whose lines are not a fixed script: whenever the runner
would take the next line (the engine quiescent, no body action under way, nothing about to be
observed), it asks `respond(heard)` for one, where `heard` says what the robot said and where
it pointed since the previous line, and where everything on the table is now. `respond`
returns a script line ("human: ...", "@human placeObject ...") or None to end the session.
The lines go in exactly as a script's do (the teacher's utterances as bus inputs, its hands'
actions as body actions of the world), so the journal is the one a script of the same lines
would write, and replays the same way.
"""

from __future__ import annotations

from typing import Callable, NamedTuple

from adapters.client import AdapterClient
from adapters.runner import LineQueue, SessionRunner
from adapters.session_script import Line, parse_line
from adapters.sim import specs
from adapters.sim_adapter import SimAdapter
from schemas import codec, events

ROBOT = "robot: "


class Heard(NamedTuple):
    """What a teacher at the table noticed since its last line."""

    said: tuple[str, ...]  # the robot's sentences
    pointed: tuple[tuple[float, float, float], ...]  # the points the robot pointed at (pointTo)
    table: dict[str, tuple[float, float, float]]  # every object's position now
    failed: tuple[str, ...] = ()  # the teacher's own actions that failed, with the world's reason


class TeacherRunner(SessionRunner):
    def __init__(self, sim: SimAdapter, teacher: AdapterClient, respond: Callable[[Heard], str | Line | None],
                 **options) -> None:
        super().__init__(sim, teacher, LineQueue(), **options)
        self.respond = respond
        self._read_upto = 0  # transcript lines already handed to `respond`
        self._pointed: list[tuple[float, float, float]] = []
        self._taken = 0  # lines taken so far (their numbers in the transcript)
        self.lines: list[Line] = []  # every line taken, in order: the session as a script

    def start(self) -> None:
        # the robot's gestures come as action requests to the world, on the world's subscription
        self.sim.client.on("action", self._on_action)
        super().start()

    def _on_action(self, payload: bytes) -> None:
        try:
            request = codec.decode_event(payload)
        except Exception:  # noqa: BLE001 - not ours to judge; the world drops it
            return
        if isinstance(request, events.ActionRequested) and request.name == "pointTo" and request.args:
            point = specs.parse_location(str(request.args[-1]))
            if point is not None:
                with self._lock:
                    self._pointed.append(tuple(float(v) for v in point))

    def heard(self) -> Heard:
        """What happened since the last call."""
        with self._lock:
            new, self._read_upto = self.transcript[self._read_upto:], len(self.transcript)
            pointed, self._pointed = tuple(self._pointed), []
        table = {o.id: tuple(float(v) for v in o.pose[:3]) for o in self.sim.world.objects()}
        return Heard(said=tuple(t[len(ROBOT):] for t in new if t.startswith(ROBOT)), pointed=pointed, table=table,
                     failed=tuple(t for t in new if t.startswith("(")))

    def _fetch(self, wait: bool) -> None:
        line = self.respond(self.heard())
        if line is None:
            self._source_open = False
            return
        self._taken += 1
        line = line if isinstance(line, Line) else parse_line(self._taken, line)
        self.lines.append(line)
        self.pending.append(line)

    def script(self) -> str:
        """The lines taken, as a session script."""
        return "".join(line.transcript() + "\n" for line in self.lines)
