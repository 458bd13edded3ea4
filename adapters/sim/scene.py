"""Scene data files (TOML): tables, agents, objects and fiducials, validated into plain specs."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from adapters.sim.states import Pose7

SCENES_DIR = Path(__file__).resolve().parent / "scenes"


class SceneError(ValueError):
    """A scene file is missing, malformed or inconsistent."""


@dataclass(frozen=True)
class BoxSpec:
    """A box-shaped thing (object or fixture): full dims in metres and a pose."""

    id: str
    type: str
    colour: str
    size: tuple[float, float, float]
    pose: Pose7
    density: float = 500.0
    name: str = ""  # spoken noun, e.g. "knife" or "red block"


@dataclass(frozen=True)
class AgentSpec:
    """An agent: robot (body "panda") or human (body "hand"), its base, eye and reach."""

    id: str
    kind: str
    name: str
    body: str
    base: Pose7
    eye: tuple[float, float, float]
    reach: float
    hand: tuple[float, float, float] | None = None  # initial hand position (human)
    home: tuple[float, ...] | None = None  # initial arm joint positions (robot)
    # A robot puts objects down at a place itself (placeObject) only where its scene says
    # `places = true`; elsewhere it points and asks a person (seed 002). People always place.
    places: bool = False

    @property
    def can_place(self) -> bool:
        """Whether this agent sets objects down at a place (placeObject) in its scene."""
        return self.kind == "human" or self.places


@dataclass(frozen=True)
class FiducialSpec:
    """A fixed fiducial marker with an id and a pose."""

    id: str
    pose: Pose7


@dataclass(frozen=True)
class PhysicsSpec:
    """Fixed time step and contact material of the whole scene."""

    timestep_ns: int = 4_000_000
    gravity: tuple[float, float, float] = (0.0, 0.0, -9.81)
    static_friction: float = 1.0
    dynamic_friction: float = 0.9
    restitution: float = 0.0
    solver_position_iterations: int = 8  # the robot articulation gets twice as many
    solver_velocity_iterations: int = 1


@dataclass(frozen=True)
class SceneSpec:
    """A whole scene as read from its data file."""

    name: str
    description: str
    physics: PhysicsSpec
    fixtures: tuple[BoxSpec, ...]
    agents: tuple[AgentSpec, ...]
    objects: tuple[BoxSpec, ...]
    fiducials: tuple[FiducialSpec, ...] = field(default_factory=tuple)

    def support_top(self, x: float, y: float) -> float:
        """Height of the highest fixture top under (x, y); -inf if none."""
        best = -math.inf
        for f in self.fixtures:
            cx, cy, cz = f.pose[:3]
            if abs(x - cx) <= f.size[0] / 2 and abs(y - cy) <= f.size[1] / 2:
                best = max(best, cz + f.size[2] / 2)
        return best


def resolve_scene_path(path_or_name: str | Path) -> Path:
    """A bare name such as "handover" resolves to scenes/handover.toml; anything else is a path."""
    p = Path(path_or_name)
    if p.suffix == ".toml" or p.exists():
        return p
    return SCENES_DIR / f"{path_or_name}.toml"


def load_scene(path_or_name: str | Path) -> SceneSpec:
    """Read and validate a scene data file."""
    path = resolve_scene_path(path_or_name)
    if not path.is_file():
        raise SceneError(f"scene file not found: {path}")
    with path.open("rb") as f:
        try:
            data = tomllib.load(f)
        except tomllib.TOMLDecodeError as e:
            raise SceneError(f"{path}: {e}") from e
    return parse_scene(data, str(path))


def parse_scene(data: dict, where: str = "<scene>") -> SceneSpec:
    """Validate a decoded TOML document into a SceneSpec."""
    meta = data.get("scene", {})
    try:
        phys = PhysicsSpec(**data.get("physics", {}))
    except TypeError as e:  # a key this kind of scene does not know
        raise SceneError(f"{where}: [physics]: {e}") from e
    if phys.timestep_ns <= 0:
        raise SceneError(f"{where}: physics.timestep_ns must be positive")
    fixtures = tuple(_box(d, where, "fixtures") for d in data.get("fixtures", []))
    objects = tuple(_box(d, where, "objects") for d in data.get("objects", []))
    objects = _with_spoken_names(objects)
    agents = tuple(_agent(d, where) for d in data.get("agents", []))
    fiducials = tuple(
        FiducialSpec(id=_req(d, "id", where, "fiducials"), pose=_pose(d.get("pose"), where))
        for d in data.get("fiducials", [])
    )
    ids = [x.id for x in (*fixtures, *objects, *agents, *fiducials)]
    bad = sorted(i for i in ids if not i or "/" in i)
    if bad:
        raise SceneError(f"{where}: ids must be non-empty and free of '/', got {bad}")
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise SceneError(f"{where}: duplicate ids {dup}")
    robots = [a for a in agents if a.kind == "robot"]
    if len(robots) > 1:
        raise SceneError(f"{where}: at most one robot agent is supported")
    return SceneSpec(
        name=str(meta.get("name", Path(where).stem)),
        description=str(meta.get("description", "")),
        physics=phys,
        fixtures=fixtures,
        agents=agents,
        objects=objects,
        fiducials=fiducials,
    )


def _req(d: dict, key: str, where: str, table: str):
    if key not in d:
        raise SceneError(f"{where}: an entry of [[{table}]] lacks '{key}'")
    return d[key]


def _pose(v, where: str) -> Pose7:
    """Accept [x,y,z], [x,y,z,yaw_degrees] or [x,y,z,qw,qx,qy,qz]."""
    if v is None:
        return (0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0)
    v = [float(x) for x in v]
    if len(v) == 3:
        return (*v, 1.0, 0.0, 0.0, 0.0)
    if len(v) == 4:
        h = math.radians(v[3]) / 2
        return (v[0], v[1], v[2], math.cos(h), 0.0, 0.0, math.sin(h))
    if len(v) == 7:
        n = math.sqrt(sum(x * x for x in v[3:]))
        if n == 0:
            raise SceneError(f"{where}: zero quaternion in pose {v}")
        return (v[0], v[1], v[2], *(x / n for x in v[3:]))
    raise SceneError(f"{where}: a pose has 3, 4 (yaw in degrees) or 7 numbers, got {v}")


def _vec3(v, where: str, what: str) -> tuple[float, float, float]:
    if v is None or len(v) != 3:
        raise SceneError(f"{where}: {what} must have 3 numbers")
    return (float(v[0]), float(v[1]), float(v[2]))


def _box(d: dict, where: str, table: str) -> BoxSpec:
    size = _vec3(_req(d, "size", where, table), where, f"size of {d.get('id')}")
    if min(size) <= 0:
        raise SceneError(f"{where}: size of {d.get('id')} must be positive")
    return BoxSpec(
        id=str(_req(d, "id", where, table)),
        type=str(d.get("type", "object")),
        colour=str(d.get("colour", d.get("color", ""))),
        size=size,
        pose=_pose(d.get("pose"), where),
        density=float(d.get("density", 500.0)),
        name=str(d.get("name", "")),
    )


def _with_spoken_names(objects: tuple[BoxSpec, ...]) -> tuple[BoxSpec, ...]:
    """Name an object by its type, or by colour and type when its type is shared."""
    out = []
    for o in objects:
        if o.name:
            out.append(o)
            continue
        shared = sum(1 for x in objects if x.type == o.type) > 1
        name = f"{o.colour} {o.type}".strip() if shared else o.type
        out.append(BoxSpec(o.id, o.type, o.colour, o.size, o.pose, o.density, name))
    return tuple(out)


def _agent(d: dict, where: str) -> AgentSpec:
    kind = str(_req(d, "kind", where, "agents"))
    if kind not in ("robot", "human"):
        raise SceneError(f"{where}: agent kind must be robot or human, got {kind!r}")
    body = str(d.get("body", "panda" if kind == "robot" else "hand"))
    if (kind, body) not in (("robot", "panda"), ("human", "hand")):
        raise SceneError(f"{where}: unsupported body {body!r} for a {kind}")
    base = _pose(d.get("base"), where)
    hand = d.get("hand")
    home = d.get("home")
    places = d.get("places", False)
    if not isinstance(places, bool):
        raise SceneError(f"{where}: places of agent {d.get('id')} must be true or false, got {places!r}")
    return AgentSpec(
        id=str(_req(d, "id", where, "agents")),
        kind=kind,
        name=str(d.get("name", d["id"])),
        body=body,
        base=base,
        eye=_vec3(d.get("eye", [base[0], base[1], base[2] + 0.6]), where, "eye"),
        reach=float(d.get("reach", 0.85 if kind == "robot" else 0.75)),
        hand=_vec3(hand, where, "hand") if hand is not None else None,
        home=tuple(float(x) for x in home) if home is not None else None,
        places=places,
    )
