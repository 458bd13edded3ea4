"""The rubble scene's data file (seed 001) read without SAPIEN: people, rubble and signs with
their network names and RFID tags, the robot, the physics' clock, who hands over what; the
distances and time limits of its actions; and the ground points its goToLocation takes (a point's
name, `common.points`: xyz_8.2_m3_0). The SAPIEN world (`adapters.sim.rubble`) and the study's kinematic world
(`studies.rubble.kinematic_adapter`) both build from it."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from common.points import point_of

from .scene import SCENES_DIR, SceneError

STOP_M = 0.8  # goToLocation stops this far from a thing (a point it reaches)
AT_M = 1.0  # at(robot, place): this close
GRIP_REACH_M = 2.0  # grip refuses what is further away than this
GO_TIMEOUT_NS = 45_000_000_000
GRIP_TIMEOUT_NS = 20_000_000_000
RELEASE_TIMEOUT_NS = 3_000_000_000
RESET_NS = 2_000_000_000  # a reset takes this long: what was read in the old scene is forgotten meanwhile


def parse_point(word: str) -> tuple[float, float] | None:
    """The ground point a point's name (`common.points`) names, or None."""
    point = point_of(word)
    return None if point is None else point[:2]


# --- the scene data file ----------------------------------------------------------------------
@dataclass(frozen=True)
class ThingSpec:
    """A person, a piece of rubble or a sign: id, network node name, tag, box size, ground pose."""

    id: str
    name: str
    kind: str  # person | object | sign
    type: str
    colour: str
    size: tuple[float, float, float]
    pose: tuple[float, float, float]  # x, y, yaw (radians)
    tag: str = ""
    density: float = 1000.0
    drop: float = 0.0


@dataclass(frozen=True)
class RobotSpec:
    """The driven base and its gripper."""

    id: str = "self"
    name: str = "Simon"
    pose: tuple[float, float, float] = (0.0, 0.0, 0.0)
    base_size: tuple[float, float, float] = (0.6, 0.45, 0.4)
    gripper_size: tuple[float, float, float] = (0.08, 0.12, 0.06)
    gripper_ahead: float = 0.4
    gripper_height: float = 0.75
    speed_m_s: float = 0.8
    turn_rad_s: float = 3.0
    reach_m: float = 0.55
    grip_s: float = 2.0


@dataclass(frozen=True)
class PeopleSpec:
    """How people look and behave when they hand over rubble."""

    size: tuple[float, float, float] = (0.35, 0.4, 1.7)
    hand_size: tuple[float, float, float] = (0.08, 0.08, 0.08)
    hand_rest: tuple[float, float, float] = (0.0, -0.3, 0.9)
    offer_m: float = 1.5
    pickup_s: float = 1.5
    hold_height: float = 0.75
    offer_speed_m_s: float = 0.3
    offer_at_m: float = 0.4
    bystander_offset: tuple[float, float] = (-1.2, 1.0)


@dataclass(frozen=True)
class RubblePhysics:
    timestep_ns: int = 5_000_000
    control_tick_ns: int = 200_000_000
    static_friction: float = 1.0
    dynamic_friction: float = 0.8
    restitution: float = 0.0
    solver_position_iterations: int = 8
    solver_velocity_iterations: int = 1
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)


@dataclass(frozen=True)
class RubbleScene:
    """The whole rubble scene as read from its data file."""

    name: str
    description: str
    physics: RubblePhysics
    ground_size: tuple[float, float, float]
    robot: RobotSpec
    people_behaviour: PeopleSpec
    people: tuple[ThingSpec, ...]
    objects: tuple[ThingSpec, ...]
    signs: tuple[ThingSpec, ...]
    offers: tuple[tuple[str, str], ...] = field(default_factory=tuple)  # (person id, object id)

    def things(self) -> tuple[ThingSpec, ...]:
        return self.people + self.objects + self.signs


def _vec(v: Any, n: int, where: str) -> tuple[float, ...]:
    if not isinstance(v, (list, tuple)) or len(v) != n:
        raise SceneError(f"{where}: expected {n} numbers, got {v!r}")
    return tuple(float(x) for x in v)


def _ground_pose(v: Any, where: str) -> tuple[float, float, float]:
    if not isinstance(v, (list, tuple)) or len(v) not in (2, 3):
        raise SceneError(f"{where}: a pose is [x, y] or [x, y, yaw_degrees], got {v!r}")
    yaw = math.radians(float(v[2])) if len(v) == 3 else 0.0
    return (float(v[0]), float(v[1]), yaw)


def _thing(d: dict, kind: str, default_size: tuple[float, float, float], where: str) -> ThingSpec:
    if "id" not in d:
        raise SceneError(f"{where}: an entry of [[{kind}]] lacks 'id'")
    oid = str(d["id"])
    size = _vec(d.get("size", default_size), 3, f"{where}: size of {oid}")
    if min(size) <= 0:
        raise SceneError(f"{where}: size of {oid} must be positive")
    return ThingSpec(
        id=oid, name=str(d.get("name", oid)), kind=kind, type=str(d.get("type", {"person": "human", "sign": "sign"}.get(kind, "rubble"))),
        colour=str(d.get("colour", d.get("color", "grey"))), size=size,  # type: ignore[arg-type]
        pose=_ground_pose(d.get("pose", [0.0, 0.0]), f"{where}: pose of {oid}"), tag=str(d.get("tag", "")),
        density=float(d.get("density", 1000.0)), drop=float(d.get("drop", 0.0)),
    )


def resolve_rubble_path(path_or_name: str | Path) -> Path:
    p = Path(path_or_name)
    if p.suffix == ".toml" or p.exists():
        return p
    return SCENES_DIR / f"{path_or_name}.toml"


def load_rubble_scene(path_or_name: str | Path = "rubble") -> RubbleScene:
    """Read and validate a rubble scene data file (see scenes/rubble.toml)."""
    path = resolve_rubble_path(path_or_name)
    if not path.is_file():
        raise SceneError(f"scene file not found: {path}")
    with path.open("rb") as fh:
        try:
            data = tomllib.load(fh)
        except tomllib.TOMLDecodeError as e:
            raise SceneError(f"{path}: {e}") from e
    where = str(path)
    meta = data.get("scene", {})
    phys = RubblePhysics(**{k: (tuple(v) if isinstance(v, list) else v) for k, v in data.get("physics", {}).items()})
    if phys.timestep_ns <= 0 or phys.control_tick_ns % phys.timestep_ns:
        raise SceneError(f"{where}: control_tick_ns must be a positive multiple of timestep_ns")
    r = dict(data.get("robot", {}))
    robot = RobotSpec(**{k: (tuple(float(x) for x in v) if isinstance(v, list) else v) for k, v in r.items() if k != "pose"},
                      pose=_ground_pose(r.get("pose", [0.0, 0.0]), f"{where}: robot pose"))
    behaviour = data.get("people_behaviour", {})
    entries = data.get("people", [])
    pb = PeopleSpec(**{k: (tuple(float(x) for x in v) if isinstance(v, list) else float(v)) for k, v in behaviour.items()})
    people = tuple(_thing(d, "person", pb.size, where) for d in entries)
    objects = tuple(_thing(d, "object", (0.15, 0.15, 0.1), where) for d in data.get("objects", []))
    signs = tuple(_thing(d, "sign", (0.08, 0.6, 1.4), where) for d in data.get("signs", []))
    ids = [t.id for t in people + objects + signs] + [robot.id]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise SceneError(f"{where}: duplicate ids {dup}")
    names = [t.name for t in people + objects + signs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise SceneError(f"{where}: duplicate names {dup}")
    tags = [t.tag for t in people + objects + signs if t.tag]
    if len(set(tags)) != len(tags):
        raise SceneError(f"{where}: a tag is used twice")
    by_id = {t.id: t for t in people + objects + signs}
    offers = []
    for o in data.get("offers", []):
        person, obj = str(o.get("person", "")), str(o.get("object", ""))
        if by_id.get(person) is None or by_id[person].kind != "person" or by_id.get(obj) is None or by_id[obj].kind != "object":
            raise SceneError(f"{where}: an offer names person {person!r} and object {obj!r}, which the scene lacks")
        offers.append((person, obj))
    return RubbleScene(
        name=str(meta.get("name", path.stem)), description=str(meta.get("description", "")), physics=phys,
        ground_size=_vec(data.get("ground", {}).get("size", [140.0, 140.0, 0.1]), 3, f"{where}: ground size"),  # type: ignore[arg-type]
        robot=robot, people_behaviour=pb, people=people, objects=objects, signs=signs, offers=tuple(sorted(offers)),
    )


# --- a request to the robot -------------------------------------------------------------------
class RubbleBody(Protocol):
    """What the request checks ask of a rubble world (the SAPIEN one and the study's kinematic
    one): things by a word, where they are, what the gripper holds, and their spoken names."""

    @property
    def held(self) -> str | None: ...  # what the gripper holds, by the world's key
    def resolve(self, word: str) -> str | None: ...
    def where(self, thing: str) -> tuple[float, float]: ...
    def distance(self, thing: str) -> float: ...
    def grippable(self, thing: str) -> bool: ...
    def name_of(self, thing: str) -> str: ...


@dataclass(frozen=True)
class Plan:
    """A robot's action that passed the checks: its primitive, the thing it is about (the
    world's key; None for a point), where it goes, how far short it stops, its time limit."""

    primitive: str
    target: str | None
    xy: tuple[float, float] | None
    stop_m: float
    timeout_ns: int


def robot_request(world: RubbleBody, robot: RobotSpec, running: str | None, actor: str, primitive: str,
                  args: list[str]) -> Plan | str:
    """The checks of a request to the robot (goToLocation <place>, grip <object>, release
    [<object>]) that both rubble worlds make: the action to start, or why it cannot (a sentence
    to say). `running` is the primitive the robot is still doing, if any."""
    if actor not in (robot.id, robot.name):
        return f"{actor} takes no commands here"
    if args and args[0] in (robot.id, robot.name):
        args = args[1:]  # the actor repeated as the first argument
    if running is not None:
        return f"I am still doing {running}"
    if primitive == "goToLocation":
        if len(args) != 1:
            return "goToLocation needs a place"
        point = parse_point(args[0])
        thing = None if point is not None else world.resolve(args[0])
        if point is None and thing is None:
            return f"I do not know where {args[0]} is"
        if point is not None:
            return Plan(primitive, None, point, 0.0, GO_TIMEOUT_NS)
        return Plan(primitive, thing, world.where(thing), STOP_M, GO_TIMEOUT_NS)  # type: ignore[arg-type]
    holding = world.held
    if primitive == "grip":
        if len(args) != 1:
            return "grip needs an object"
        thing = world.resolve(args[0])
        if thing is None or not world.grippable(thing):
            return f"I cannot grip {args[0]}"
        if holding is not None:
            return f"I am already holding {world.name_of(holding)}"
        if world.distance(thing) > GRIP_REACH_M:
            return f"{world.name_of(thing)} is out of my reach"
        return Plan(primitive, thing, None, 0.0, GRIP_TIMEOUT_NS)
    if primitive == "release":
        thing = world.resolve(args[0]) if args else holding
        if holding is None:
            return "I am not holding anything"
        if thing != holding:
            return f"I am not holding {world.name_of(args[0] if thing is None else thing)}"
        return Plan(primitive, thing, None, 0.0, RELEASE_TIMEOUT_NS)
    return f"I do not know how to {primitive}"

