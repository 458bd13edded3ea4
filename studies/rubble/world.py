"""A small deterministic kinematic 2-D world for the rubble scenario (robot with gripper, people, rubble, signs).

It is driven by calls of the seed's two primitives, "Go to Location" and "Grip" (`Call`): any
object with the fields `primitive`, `x`, `y`, `stop_m`, `obj` and `close` will do, so the study's
library run drives it with the engine's own `PrimitiveCall` while the world imports nothing of
the engine (the names are the seed's, the same in `engine.contexts.actions`)."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import NamedTuple

GO_TO = "Go to Location"  # the seed's primitives
GRIP = "Grip"
REACH_M = 0.5  # the gripper closes on what is this close
STOP_M = 0.8  # Go to Location stops this far short of its target unless told otherwise


class Call(NamedTuple):
    """One control step of a primitive: where to go (and how far short to stop), or what to grip
    (close) or let go of (open)."""

    primitive: str
    x: float | None = None
    y: float | None = None
    stop_m: float = STOP_M
    obj: str | None = None
    close: bool = True

TICK_NS = 200_000_000  # one sensor read-out and one control step
SPEED_M_S = 1.5  # a guess, at least what the layout needs to keep the seed's pace (scenes.PERSON_M)
GRIP_S = 2.0  # closing the gripper round an object in reach takes this long
OFFER_M = 1.5  # a person holding out rubble starts offering when the robot is this close
OFFER_SPEED_M_S = 0.15
PICKUP_NS = 1_500_000_000  # a person first bends down for the rubble, then holds it out
BYSTANDER_OFFSET = (-1.2, 1.0)  # where a bystander keeps, relative to the robot


@dataclass(frozen=True)
class Body:
    """A tagged thing or person at a position."""

    name: str
    x: float
    y: float


@dataclass(frozen=True)
class World:
    """The whole scene at one simulated instant; advanced only by `tick`."""

    time_ns: int
    x: float
    y: float
    holding: str | None
    grip_progress: float
    bodies: tuple[Body, ...]  # sorted by name
    offers: tuple[tuple[str, str], ...] = ()  # (person, rubble) the person hands to the robot
    offer_since: tuple[tuple[str, int], ...] = ()  # person -> time the robot came close enough
    bystander: str | None = None  # a person who stays in view of the robot throughout

    def body(self, name: str) -> Body:
        """The body called `name`."""
        for b in self.bodies:
            if b.name == name:
                return b
        raise KeyError(name)

    def distance(self, name: str) -> float:
        """Robot-to-body distance."""
        b = self.body(name)
        return math.hypot(b.x - self.x, b.y - self.y)


def make_world(bodies: dict[str, tuple[float, float]], *, robot: tuple[float, float] = (0.0, 0.0),
               offers: tuple[tuple[str, str], ...] = (), bystander: str | None = None, time_ns: int = 0) -> World:
    """A world with the robot at `robot` and the named bodies at their positions."""
    placed = tuple(Body(n, float(x), float(y)) for n, (x, y) in sorted(bodies.items()))
    world = World(time_ns=time_ns, x=robot[0], y=robot[1], holding=None, grip_progress=0.0, bodies=placed,
                  offers=tuple(sorted(offers)), bystander=bystander)
    return _follow(world)


def _move_body(world: World, name: str, x: float, y: float) -> World:
    return replace(world, bodies=tuple(Body(b.name, x, y) if b.name == name else b for b in world.bodies))


def _step_towards(x: float, y: float, tx: float, ty: float, dist: float, stop: float) -> tuple[float, float]:
    dx, dy = tx - x, ty - y
    d = math.hypot(dx, dy)
    if d <= stop or d == 0.0:
        return x, y
    step = min(dist, d - stop)
    return x + dx / d * step, y + dy / d * step


def _follow(world: World) -> World:
    """Carried objects and the bystander move with the robot."""
    if world.holding is not None:
        world = _move_body(world, world.holding, world.x, world.y)
    if world.bystander is not None:
        world = _move_body(world, world.bystander, world.x + BYSTANDER_OFFSET[0], world.y + BYSTANDER_OFFSET[1])
    return world


def _held_out(world: World, obj: str) -> bool:
    """An object a person is handing over can be gripped only once they have picked it up."""
    since = dict(world.offer_since)
    for person, rubble in world.offers:
        if rubble == obj:
            return person in since and world.time_ns - since[person] >= PICKUP_NS
    return True


def tick(world: World, call: Call | None) -> World:
    """Execute one control step of a primitive (or none) and the scene's own rules; pure."""
    dt = TICK_NS / 1e9
    if call is not None and call.primitive == GO_TO and call.x is not None and call.y is not None:
        x, y = _step_towards(world.x, world.y, call.x, call.y, SPEED_M_S * dt, call.stop_m)
        world = replace(world, x=x, y=y)
    elif call is not None and call.primitive == GRIP:
        if call.close and world.holding is None and call.obj is not None and world.distance(call.obj) <= REACH_M + 0.05 \
                and _held_out(world, call.obj):
            progress = world.grip_progress + dt / GRIP_S
            world = replace(world, holding=call.obj if progress >= 1.0 - 1e-9 else None,
                            grip_progress=0.0 if progress >= 1.0 - 1e-9 else progress)
            if world.holding is not None:
                world = replace(world, offers=tuple(o for o in world.offers if o[1] != world.holding))
        elif not call.close and world.holding is not None:
            held = world.holding
            world = replace(world, holding=None, grip_progress=0.0)
            world = _move_body(world, held, world.x + 0.3, world.y)
    # A person offering rubble holds it out towards the robot's gripper once the robot is close.
    since = dict(world.offer_since)
    for person, rubble in world.offers:
        p, r = world.body(person), world.body(rubble)
        d = math.hypot(p.x - world.x, p.y - world.y)
        if d > OFFER_M or world.holding == rubble:
            since.pop(person, None)
            continue
        since.setdefault(person, world.time_ns)
        if world.time_ns - since[person] >= PICKUP_NS:
            gx, gy = (world.x + (p.x - world.x) / d * 0.4, world.y + (p.y - world.y) / d * 0.4) if d > 0 else (world.x, world.y)
            nx, ny = _step_towards(r.x, r.y, gx, gy, OFFER_SPEED_M_S * dt, 0.0)
            world = _move_body(world, rubble, nx, ny)
    world = replace(world, offer_since=tuple(sorted(since.items())))
    world = _follow(world)
    return replace(world, time_ns=world.time_ns + TICK_NS)


def tag_positions(world: World, tags_of: dict[str, str]) -> tuple[tuple[str, tuple[float, float]], ...]:
    """(tag, position) of every tagged body, for the RFID reader (tags_of: node name -> tag)."""
    return tuple(sorted((tags_of[b.name], (b.x, b.y)) for b in world.bodies if b.name in tags_of))
