"""The rubble world of seed 001 on the bus, kinematic: the study's 2-D world
(`studies.rubble.world`) behind the interface of the SAPIEN rubble world
(`adapters.sim.rubble.RubbleWorld`), so that `adapters.rubble_adapter.RubbleAdapter` puts it on
the bus unchanged: the same capabilities (goToLocation, grip, release; observers at and
holding; the RFID reader), the same identity percepts, the same lockstep (DESIGN.md, rule 4).

    world = KinematicRubbleWorld(Scenery({"John": (6.0, 0.0), ...}, offers=(("John", "Stone1"),)),
                                 named={"victim": Scenery(...)})
    adapter = kinematic_adapter(world, client, read)       # a RubbleAdapter over it

Things are the scene data file's (`adapters/sim/scenes/rubble.toml`: ids, network names, RFID
tags, types, colours), placed where `layout` says (network name -> ground position); a thing the
layout leaves out is not in this world. One control tick (0.2 s) is one step. The actions are the
SAPIEN world's, with its distances and time limits (`adapters.sim.rubble_scene`), carried out by
the kinematic world's rules (`world.tick`): the robot drives at `world.SPEED_M_S`, a person
holding out rubble gives it once the robot is close, a release lets go at once (nothing falls).
The scene's `reset` (`@scene reset`) lays the scene out again as it was, time going on, and
`lay_out <name>` (`@scene lay_out victim`) lays out one of the `named` sceneries instead: the
next demonstration's scene, as a script line, so the session script says it and replays it."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Mapping

from adapters.client import AdapterClient
from adapters.rubble_adapter import RubbleAdapter
from adapters.sim.rubble_scene import AT_M, RESET_NS, RubbleScene, load_rubble_scene, parse_point, robot_request
from schemas import inputs
from studies.rubble import world as kinematic
from studies.rubble.world import GO_TO, GRIP, Call

Layout = Mapping[str, tuple[float, float]]  # network name -> ground position


@dataclass(frozen=True)
class Scenery:
    """Where everything is in one scene: the layout (network name -> ground position; a thing it
    leaves out is not there), who holds out which rubble (person, rubble), a bystander who keeps
    beside the robot, and where the robot starts."""

    layout: Layout
    offers: tuple[tuple[str, str], ...] = ()
    bystander: str | None = None
    robot: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Outcome:
    """How an action ended; `reason` is a sentence to say (as the SAPIEN world's `ActionOutcome`)."""

    ok: bool
    reason: str = ""


@dataclass
class _Job:
    primitive: str
    target: str | None  # network name of the thing (None: a point, or nothing)
    xy: tuple[float, float] | None
    stop_m: float
    deadline_ns: int
    result: Outcome | None = None


class KinematicRubbleWorld:
    """The rubble scene in the kinematic 2-D world, stepped one control tick at a time."""

    kind = "kinematic 2-D"
    control_steps = 1  # LockstepAdapter's steps per period: one tick

    def __init__(self, scenery: Scenery, *, named: Mapping[str, Scenery] | None = None, start_ns: int = 0,
                 scene: str | Path = "rubble") -> None:
        self.spec: RubbleScene = load_rubble_scene(scene)
        self._things = {t.name: t for t in self.spec.things()}
        self.named = dict(named or {})
        for where in [scenery, *self.named.values()]:
            unknown = sorted(set(where.layout) - set(self._things))
            if unknown:
                raise ValueError(f"a layout names things the scene lacks: {unknown}")
        self._jobs: dict[int, _Job] = {}
        self._next_job = 1
        self._running: int | None = None
        self._resetting: int | None = None
        self.scenery, self.scenery_name = scenery, ""
        self.laid_out: list[tuple[str, dict]] = []  # (name, snapshot) of each scene when the next was laid out
        self.world = self._laid_out(scenery, start_ns)

    @classmethod
    def from_scene_file(cls, scene: str | Path = "rubble", **kwargs) -> "KinematicRubbleWorld":
        """The world laid out as the scene data file places its tagged things, with its offers."""
        return cls(scenery_of(load_rubble_scene(scene)), scene=scene, **kwargs)

    def _laid_out(self, scenery: Scenery, time_ns: int) -> kinematic.World:
        return kinematic.make_world(dict(scenery.layout), robot=scenery.robot, offers=scenery.offers,
                                    bystander=scenery.bystander, time_ns=time_ns)

    # --- the clock -------------------------------------------------------------------------
    @property
    def time_ns(self) -> int:
        return self.world.time_ns

    def step(self, n: int = 1) -> None:
        """n control ticks of the running action (standing still when there is none)."""
        for _ in range(max(int(n), 0)):
            job = self._jobs.get(self._running) if self._running is not None else None
            self.world = kinematic.tick(self.world, self._call(job) if job is not None else None)
            if self._running is not None:
                self._progress(self._running)
            if self._resetting is not None and self.time_ns >= self._jobs[self._resetting].deadline_ns:
                self._jobs[self._resetting].result, self._resetting = Outcome(True), None

    # --- actions ---------------------------------------------------------------------------
    def start(self, actor: str, primitive: str, args: Iterable[str]) -> int:
        """Start an action and return its handle (the SAPIEN world's `start`): the robot's
        goToLocation <place>, grip <object>, release [<object>]; the scene's reset. Never raises:
        a bad request ends at once, failed, with the reason."""
        handle, self._next_job = self._next_job, self._next_job + 1
        job = self._begin(str(actor), str(primitive), [str(a) for a in args])
        self._jobs[handle] = job
        if job.result is None:
            if job.primitive == "reset":
                self._resetting = handle
            else:
                self._running = handle
        return handle

    def result(self, handle: int) -> Outcome | None:
        job = self._jobs.get(handle)
        return Outcome(False, f"unknown action {handle}") if job is None else job.result

    def cancel(self, handle: int) -> None:
        """Stop an action where it is; its result is a failure "cancelled"."""
        job = self._jobs.get(handle)
        if job is not None and job.result is None:
            self._end(handle, Outcome(False, "cancelled"))

    def reset(self, name: str | None = None) -> None:
        """The scene laid out afresh, as it was (or as the named scenery says), time going on;
        running actions fail. Laying out another scene keeps the one before in `laid_out`."""
        for handle in sorted(self._jobs):
            if self._jobs[handle].result is None:
                self._jobs[handle].result = Outcome(False, "the scene was reset")
        self._running = None
        if name is not None:
            self.laid_out.append((self.scenery_name, self.snapshot()))
            self.scenery, self.scenery_name = self.named[name], name
        self.world = self._laid_out(self.scenery, self.world.time_ns)

    def _begin(self, actor: str, primitive: str, args: list[str]) -> _Job:
        def failed(reason: str) -> _Job:
            return _Job(primitive, None, None, 0.0, 0, Outcome(False, reason))

        if actor in ("scene", "world"):
            if primitive == "lay_out" and len(args) == 1 and args[0] in self.named:
                self.reset(args[0])
            elif primitive == "lay_out":
                return failed(f"the scene has no layout {' '.join(args) or '(none named)'}; it has "
                              f"{', '.join(sorted(self.named)) or 'none'}")
            elif primitive == "reset":
                self.reset()
            else:
                return failed(f"the scene cannot {primitive}; it can reset or lay_out")
            return _Job("reset", None, None, 0.0, self.time_ns + RESET_NS)
        running = self._jobs[self._running].primitive if self._running is not None else None
        plan = robot_request(self, self.spec.robot, running, actor, primitive, args)
        if isinstance(plan, str):
            return failed(plan)
        return _Job(plan.primitive, plan.target, plan.xy, plan.stop_m, self.time_ns + plan.timeout_ns)

    def _call(self, job: _Job) -> Call:
        if job.primitive == "goToLocation":
            return Call(GO_TO, x=job.xy[0], y=job.xy[1], stop_m=job.stop_m)  # type: ignore[index]
        return Call(GRIP, obj=job.target, close=job.primitive == "grip")

    def _progress(self, handle: int) -> None:
        """After a tick: is the running action done, or past its deadline?"""
        job = self._jobs[handle]
        if job.primitive == "goToLocation":
            tx, ty = job.xy  # type: ignore[misc]
            if math.hypot(tx - self.world.x, ty - self.world.y) <= job.stop_m + 1e-6:
                return self._end(handle, Outcome(True))
            reason = f"I could not get to {job.target or f'the point ({tx:.1f}, {ty:.1f})'} in time"
        elif job.primitive == "grip":
            if self.world.holding == job.target:
                return self._end(handle, Outcome(True))
            reason = f"I could not get hold of {job.target}"
        else:  # release: the gripper opened in this tick
            return self._end(handle, Outcome(self.world.holding is None, "my gripper did not open"))
        if self.time_ns >= job.deadline_ns:
            self._end(handle, Outcome(False, reason))

    def _end(self, handle: int, outcome: Outcome) -> None:
        self._jobs[handle].result = outcome
        if self._running == handle:
            self._running = None

    # --- what the world answers ------------------------------------------------------------
    def resolve(self, word: str) -> str | None:
        """The network name of the thing a word names, if it is in this world: its id, its name, its
        tag, or its name in lower case with '_' for spaces ("safe_sign")."""
        for name in sorted(self.bodies()):
            t = self._things[name]
            if word in (t.id, t.name, t.tag) or word.lower() == t.name.lower().replace(" ", "_"):
                return name
        return None

    def where(self, name: str) -> tuple[float, float]:
        b = self.world.body(name)
        return (b.x, b.y)

    @property
    def held(self) -> str | None:
        """The network name of what the gripper holds."""
        return self.world.holding

    def distance(self, name: str) -> float:
        return self.world.distance(name)

    def grippable(self, name: str) -> bool:
        return self._things[name].kind == "object"  # rubble: not a person or a sign

    def name_of(self, name: str) -> str:
        return name  # things are known by their network names here

    def observe(self, predicate: str, args: Iterable[str]) -> bool:
        """at(robot, place): within AT_M of it; holding(robot, object). Anything else is False."""
        args = [str(a) for a in args]
        if len(args) != 2 or args[0] != self.spec.robot.id:
            return False
        if predicate == "at":
            where = parse_point(args[1]) or (self.where(self.resolve(args[1])) if self.resolve(args[1]) else None)
            return where is not None and math.hypot(where[0] - self.world.x, where[1] - self.world.y) <= AT_M
        if predicate == "holding":
            return self.world.holding is not None and self.world.holding == self.resolve(args[1])
        return False

    @property
    def robot_xy(self) -> tuple[float, float]:
        return (self.world.x, self.world.y)

    @property
    def holding(self) -> str | None:
        """The id of what the gripper holds (the adapter's `holding` facts name ids)."""
        return None if self.world.holding is None else self._things[self.world.holding].id

    @property
    def holding_name(self) -> str | None:
        return self.world.holding

    def bodies(self) -> dict[str, tuple[float, float]]:
        """Network name -> ground position of everything in this world."""
        return {b.name: (b.x, b.y) for b in self.world.bodies}

    def tag_positions(self) -> tuple[tuple[str, tuple[float, float]], ...]:
        """(tag, ground position) of every tagged thing, sorted by tag."""
        return tuple(sorted((self._things[n].tag, xy) for n, xy in self.bodies().items() if self._things[n].tag))

    def percepts_body(self, reads: Iterable) -> inputs.Percepts:
        """One RFID read-out as the SAPIEN world makes it: each read tag an object percept whose
        position is the robot's plus the read distance along the bearing to the tag; the robot's base."""
        by_tag = {self._things[n].tag: self._things[n] for n in self.bodies() if self._things[n].tag}
        x, y = self.robot_xy
        objs = []
        for r in sorted(reads, key=lambda r: r.tag):
            t = by_tag.get(r.tag)
            if t is None:
                continue
            px, py = self.where(t.name)
            d = math.hypot(px - x, py - y)
            ux, uy = ((px - x) / d, (py - y) / d) if d > 1e-9 else (1.0, 0.0)
            est = (x + ux * float(r.distance_m), y + uy * float(r.distance_m), t.size[2] / 2)
            objs.append(inputs.ObjectPercept(id=t.tag, type=t.type, colour=t.colour, size=t.size,
                                             pose=(*(round(v, 6) for v in est), 1.0, 0.0, 0.0, 0.0)))
        r = self.spec.robot
        base = (round(x, 6), round(y, 6), 0.0, 1.0, 0.0, 0.0, 0.0)  # the kinematic robot has no heading
        return inputs.Percepts(objects=tuple(objs), agents=(inputs.AgentPercept(id=r.id, kind="robot", name=r.name, pose=base),))

    def settle(self, max_s: float = 5.0) -> bool:
        return True  # nothing falls in the kinematic world

    def snapshot(self) -> dict:
        """The robot, what it holds and where everything is (JSON-ready, rounded)."""
        return {"robot": [round(self.world.x, 4), round(self.world.y, 4)], "holding": self.world.holding,
                "bodies": {n: [round(x, 4), round(y, 4)] for n, (x, y) in sorted(self.bodies().items())}}


def scenery_of(spec: RubbleScene) -> Scenery:
    """The layout of a rubble scene data file: its tagged things where it places them, its offers,
    the robot where it starts."""
    names = {t.id: t.name for t in spec.things()}
    layout = {t.name: (t.pose[0], t.pose[1]) for t in spec.things() if t.tag}
    return Scenery(layout, offers=tuple(sorted((names[p], names[o]) for p, o in spec.offers)),
                   robot=(spec.robot.pose[0], spec.robot.pose[1]))


def kinematic_adapter(world: KinematicRubbleWorld, client: AdapterClient,
                      read: Callable | None = None) -> RubbleAdapter:
    """The kinematic rubble world on the bus: a `RubbleAdapter` (adapter `sim_rubble`) over it,
    reading tags with `read(robot_xy, tag_positions)` (exact within 4 m when None)."""
    return RubbleAdapter(world, client, read=read, steps_per_period=world.control_steps)
