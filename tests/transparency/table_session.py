"""An engine fed by hand on a table of objects: percepts from the table, a teacher's utterances.

The table is any layout (a task file's objects, a scene file's); `run` takes session-script
lines (`human: ...`, `@human placeObject <object> <x,y> | pointed`), so a corpus line reads
the same here as in a `teachbus session` script, without the world adapter's ticks.
"""

from __future__ import annotations

from typing import Callable, Iterable, NamedTuple

from adapters.session_script import parse_script
from engine import fold
from engine.core import Engine
from engine.journal import MemoryJournal
from engine.settings import Settings
from engine.tasks import subsystem as tasks
from schemas import events, inputs


class TableObject(NamedTuple):
    id: str
    type: str
    colour: str
    position: tuple[float, float, float]


def task_objects(spec) -> list[TableObject]:
    """The objects of a task file (`studies.tasks.spec.load_task`) where it puts them."""
    return [TableObject(o.id, o.type, o.colour, tuple(o.position)) for o in spec.objects]


def scene_objects(scene_name: str) -> list[TableObject]:
    """The objects of a scene file (`adapters/sim/scenes/<name>.toml`) where it puts them."""
    from adapters.sim.scene import load_scene

    scene = load_scene(scene_name)
    return [TableObject(o.id, o.type, o.colour, tuple(float(v) for v in o.pose[:3])) for o in scene.objects]


class TableSession:
    """One engine, one table; `say` and `move` return the records the engine decided."""

    def __init__(self, chosen: Callable[[Settings], list], objects: Iterable[TableObject],
                 settings: Settings = Settings()) -> None:
        """`chosen`: the engine's subsystems, given the settings (as `engine.subsystems.default_subsystems`)."""
        self.engine = Engine(fold.Registry(chosen(settings)), MemoryJournal(), settings)
        self.objects = {o.id: o for o in sorted(objects)}
        self.positions = {oid: o.position for oid, o in self.objects.items()}
        self.ids = {"sim": 0, "teacher": 0}
        self.percepts()

    def _send(self, source: str, body) -> list:
        self.ids[source] += 1
        out = self.engine.accept_input(inputs.Input(source=source, input_id=self.ids[source], body=body))
        return [e.record for e in out.entries[1:]]

    def percepts(self) -> list:
        objs = tuple(
            inputs.ObjectPercept(id=o.id, type=o.type, colour=o.colour, size=(0.04, 0.04, 0.04),
                                 pose=tuple(self.positions[o.id]) + (1.0, 0.0, 0.0, 0.0))
            for o in self.objects.values()
        )
        return self._send("sim", inputs.Percepts(objects=objs))

    def move(self, obj: str, x: float, y: float) -> list:
        self.positions[obj] = (x, y, self.positions[obj][2])
        return self.percepts()

    def say(self, text: str) -> list:
        return self._send("teacher", inputs.Utterance(speaker="human", text=text))

    def run(self, script: str) -> list:
        """Session-script lines in order; every record decided on the way."""
        out: list = []
        for line in parse_script(script):
            if line.kind == "say":
                out += self.say(line.text)
            elif line.primitive == "placeObject":
                obj, where = line.args
                x, y = self.value.pointed[:2] if where == "pointed" else (float(v) for v in where.split(","))
                out += self.move(obj, x, y)
            else:
                raise ValueError(f"a table session cannot do {line.transcript()!r}")
        return out

    @property
    def value(self) -> tasks.Tasks:
        return self.engine.state[tasks.NAME]


def said(records) -> list[str]:
    return [r.text for r in records if isinstance(r, events.Said)]


def of_kind(records, kind: type) -> list:
    return [r for r in records if isinstance(r, kind)]
