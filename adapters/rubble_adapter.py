"""The rubble world of seed 001 on the bus: the robot's primitives and observers, its RFID
reader, and the clock.

Like `adapters.sim_adapter` the simulation is the clock and runs in lockstep with the engine
(DESIGN.md, rule 4): each control period (`control_tick_ns` of the scene, 0.2 s) it steps the
world, reports the actions that finished and the observations it can answer, sends one RFID
read-out as a `percepts` input, sends a tick and waits for its ack, and only then takes the
requests that arrived. So the journal's order never depends on the network.

What it offers (capabilities of adapter `sim_rubble`):

    goToLocation(?actor,?place)   "Go to Location": drive to a thing (stopping 0.8 m short) or
                                  to a point xy_<x>_<y>          effect at(?actor,?place)
    grip(?actor,?object)          "Grip" closing on rubble held out to the robot
                                                                effect holding(?actor,?object)
    release(?actor,?object)       "Grip" opening; done when what fell lies still
                                                                effect not(holding(?actor,?object))
    observers at(?x,?y), holding(?x,?y)

What the gripper holds is also reported, when it changes, as an `observed` input (predicate
`holding` over the robot and the objects), so a scene reset or a dropped stone reaches the
engine's beliefs without anyone asking.

Things are named by id, network name, tag or the name in lower case with '_' ("safe_sign").
Percepts are identity percepts: each tag the reader picks up becomes an object whose id is the
tag, placed at the robot's position plus the read distance along the bearing to the tag (see
`RubbleWorld.percepts_body`), with the robot's base as an agent percept. The reader is handed in
(`read(robot_xy, tag_positions) -> reads with tag and distance_m`, e.g. a seeded
`engine.contexts.rfid` model: the CLI composes them); without one every tag within 4 m is read
exactly.

A session script's `@scene reset` line (a body action of the scene) builds the scene afresh as
it was first built, with time going on: a fresh scene for the next demonstration.
"""

from __future__ import annotations

import math
import tomllib
from pathlib import Path
from typing import Any, Callable, NamedTuple

from adapters.client import AdapterClient
from adapters.lockstep import LockstepAdapter
from schemas import inputs
from schemas.terms import Predicate, pred

ADAPTER = "sim_rubble"
READ_RANGE_M = 4.0

PRIMITIVES = (
    inputs.PrimitiveSpec(name="goToLocation", args=("?actor", "?place"), effects=(pred("at", "?actor", "?place"),)),
    inputs.PrimitiveSpec(name="grip", args=("?actor", "?object"), effects=(pred("holding", "?actor", "?object"),)),
    inputs.PrimitiveSpec(name="release", args=("?actor", "?object"),
                         effects=(pred("not", pred("holding", "?actor", "?object")),)),
)
OBSERVERS = (pred("at", "?x", "?y"), pred("holding", "?x", "?y"))


class _Read(NamedTuple):
    tag: str
    distance_m: float


def exact_reader(range_m: float = READ_RANGE_M) -> Callable[[tuple[float, float], Any], tuple[_Read, ...]]:
    """A reader without noise: every tag within `range_m`, at its true distance."""

    def read(robot_xy, tags) -> tuple[_Read, ...]:
        out = []
        for tag, (x, y) in sorted(tags):
            d = math.hypot(x - robot_xy[0], y - robot_xy[1])
            if d <= range_m:
                out.append(_Read(tag, d))
        return tuple(out)

    return read


def is_rubble_scene(scene: str | Path) -> bool:
    """Whether a scene (a name under adapters/sim/scenes/ or a path) is a rubble world's scene
    (`[scene] kind = "rubble"`, or people and a robot), read without loading SAPIEN."""
    if not str(scene):
        return False
    path = Path(scene)
    if not (path.suffix == ".toml" or path.exists()):
        path = Path(__file__).resolve().parent / "sim" / "scenes" / f"{scene}.toml"
    try:
        data = tomllib.loads(path.read_text())
    except (OSError, tomllib.TOMLDecodeError, UnicodeDecodeError):
        return False
    meta = data.get("scene", {})
    return (isinstance(meta, dict) and meta.get("kind") == "rubble") or ("people" in data and "robot" in data)


class RubbleAdapter(LockstepAdapter):
    """Wraps an `adapters.sim.rubble.RubbleWorld`."""

    name = ADAPTER

    def __init__(self, world, client: AdapterClient, read: Callable | None = None,
                 steps_per_period: int | None = None) -> None:
        super().__init__(world, client, steps_per_period or world.control_steps)
        self.read = read or exact_reader()
        self._reported: tuple[Predicate, ...] = ()  # the holding facts last sent (the gripper starts empty)

    def capabilities(self) -> inputs.Capabilities:
        r = self.world.spec.robot
        robot = inputs.AgentPercept(id=r.id, kind="robot", name=r.name, pose=self._robot_pose())
        tagged = [t for t in self.world.spec.things() if t.tag]
        reader = inputs.ConsultantSpec(name="rfid", types=tuple(sorted({t.type for t in tagged})),
                                       properties=tuple(sorted({t.colour for t in tagged})))
        return inputs.Capabilities(
            adapter=ADAPTER,
            primitives=PRIMITIVES,
            observers=tuple(inputs.ObserverSpec(predicate=o) for o in OBSERVERS),
            consultants=(reader,),
            agents=(robot,),
        )

    # --- percepts ------------------------------------------------------------------------
    def _robot_pose(self) -> tuple[float, ...]:
        return self.world.percepts_body(()).agents[0].pose

    def _after_reports(self) -> None:
        """What the gripper holds, as an `observed` input when it changes (a scene reset, a grip
        that slipped, a release): the engine's beliefs follow the world, not the last command."""
        facts = self._holding_facts()
        if facts != self._reported:
            self._reported = facts
            things = (self.world.spec.robot.id,) + tuple(sorted(t.id for t in self.world.spec.objects))
            self.client.send(inputs.Observed(predicates=("holding",), things=things, facts=facts),
                             time_ns=self.world.time_ns)

    def _holding_facts(self) -> tuple[Predicate, ...]:
        held = self.world.holding
        return () if held is None else (pred("holding", self.world.spec.robot.id, held),)

    def percepts(self) -> inputs.Percepts:
        """One RFID read-out, with the robot's base pose."""
        return self.world.percepts_body(self.read(self.world.robot_xy, self.world.tag_positions()))
