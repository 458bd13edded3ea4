"""The rubble scenario of seed 001 in SAPIEN (headless CPU PhysX, collision shapes only).

A mobile robot (a kinematically driven base box with a gripper held out in front; gripping is a
stiff 6-DoF drive made when the gripper closes, as the human hand of `hand.py` does), people
wearing RFID bracelets, tagged rubble that falls and rests as rigid boxes, and two signs. People
who are to hand over rubble bend down for it when the robot comes close and hold it out towards
the robot's gripper; a bystander keeps next to the robot. The handover world (`world.py`) is
untouched; this module is independent of it.

```python
from adapters.sim.rubble import RubbleWorld
w = RubbleWorld.from_scene_file("rubble")
w.go_to_location(*w.bodies()["John"], stop_m=0.8)   # primitive "Go to Location"
w.grip("Stone1")                                     # primitive "Grip" (close)
w.go_to_location(*w.bodies()["Safe Sign"]); w.release(); w.settle()
```

Primitives are the seed's "Go to Location" (x, y, stop distance) and "Grip" (object, close or
open). `act(call)` runs one control tick of any object with the fields `primitive`, `x`, `y`,
`stop_m`, `obj` and `close` (the engine's `PrimitiveCall`), so the engine's experiment can drive
this world without the adapter knowing the engine. Objects are named by their network node
(`name`, e.g. "Safe Sign") or id. Identity percepts: `tag_positions()` gives every tag where it
is; an RFID reader model (`engine.contexts.rfid.read`) turns them into reads, and
`percepts_body(reads)` makes the `percepts` input a sensor adapter sends. Time is simulated and
integer (`time_ns`); the same scene, placement and calls give bit-identical states.

For the bus adapter (`adapters.rubble_adapter`) the primitives are also actions that run while
the world steps: `start(actor, "goToLocation" | "grip" | "release", args) -> handle`,
`result(handle)` (None until it ends, then `ActionOutcome(ok, reason)`), `cancel(handle)`,
`observe("at" | "holding", args)`, and the scene's `start("scene", "reset", [])`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping

import numpy as np

with warnings.catch_warnings():
    warnings.simplefilter("ignore")
    import sapien

from schemas import inputs

from .geometry import to_pose7, yaw_quat
from .scene import SceneError
from .rubble_scene import (  # noqa: F401 - the scene's data file, read without SAPIEN; callers take it here too
    STOP_M, AT_M, GRIP_REACH_M, GO_TIMEOUT_NS, GRIP_TIMEOUT_NS, RELEASE_TIMEOUT_NS, RESET_NS,
    parse_point, ThingSpec, RobotSpec, PeopleSpec, RubblePhysics, RubbleScene, resolve_rubble_path, load_rubble_scene,
    robot_request,
)

GO_TO = "Go to Location"
GRIP = "Grip"
PRIMITIVES = (GO_TO, GRIP)
NO_COLLISION = [0, 0, 0, 0]  # robot and people are driven bodies: they push nothing
REST_LINEAR_M_S = 0.01
REST_ANGULAR_RAD_S = 0.05
GRIP_STIFFNESS, GRIP_DAMPING = 1.0e4, 200.0  # acceleration mode: independent of the object's mass


# --- plain states handed out ------------------------------------------------------------------
@dataclass(frozen=True)
class ThingState:
    """A person, object or sign as it is now: its spec fields and the pose of its body."""

    id: str
    name: str
    kind: str
    type: str
    colour: str
    tag: str
    size: tuple[float, float, float]
    pose: tuple[float, float, float, float, float, float, float]


@dataclass(frozen=True)
class ActionOutcome:
    """How an action started with `RubbleWorld.start` ended; `reason` is a sentence to say."""

    ok: bool
    reason: str = ""


@dataclass
class _Job:
    """An action started with `start`: the primitive, its target and when it gives up."""

    primitive: str
    target: str | None  # thing id (None: a point, or nothing)
    xy: tuple[float, float] | None
    stop_m: float
    deadline_ns: int
    result: ActionOutcome | None = None
    calm_steps: int = 0  # release: steps the dropped thing has lain still


@dataclass
class _Offer:
    person: str
    obj: str
    phase: str = "waiting"  # waiting | bending | holding_out | done
    since_ns: int = 0
    hand_from: tuple[float, float, float] = (0.0, 0.0, 0.0)


def _yaw_step(yaw: float, target: float, max_step: float) -> float:
    d = math.atan2(math.sin(target - yaw), math.cos(target - yaw))
    return yaw + max(-max_step, min(max_step, d))


class RubbleWorld:
    """A headless, deterministic SAPIEN simulation of the rubble scene; time advances only in step()."""

    kind = "SAPIEN 3 (PhysX CPU)"

    def __init__(self, spec: RubbleScene, seed: int = 0, *, placement: Mapping[str, tuple[float, float]] | None = None,
                 offers: Iterable[tuple[str, str]] | None = None, bystander: str | None = None,
                 robot: tuple[float, float] | None = None, start_ns: int = 0) -> None:
        self.spec = spec
        self.seed = seed  # nothing in the physics is random; kept for callers' sensor models
        self._made = {"placement": placement, "offers": offers, "bystander": bystander, "robot": robot}
        self._jobs: dict[int, _Job] = {}  # the actions started through `start`, by handle
        self._next_job = 1
        self._running: int | None = None  # the job the robot is doing
        self._resetting: int | None = None  # the scene's reset, while it takes its time
        ph = spec.physics
        self.dt_ns, self.dt = ph.timestep_ns, ph.timestep_ns / 1e9
        self.control_steps = ph.control_tick_ns // ph.timestep_ns
        self.start_ns = int(start_ns)
        self._steps = 0
        self._things: dict[str, ThingSpec] = {t.id: t for t in spec.things()}
        self._by_name: dict[str, str] = {t.name: t.id for t in spec.things()}
        placed = {self._id(k): v for k, v in (placement or {}).items()}
        unknown = sorted(k for k in placed if k not in self._things)
        if unknown:
            raise SceneError(f"placement names things the scene lacks: {unknown}")

        sapien.physx.set_scene_config(gravity=np.array(ph.gravity, dtype=np.float32), cpu_workers=0)
        sapien.physx.set_body_config(solver_position_iterations=ph.solver_position_iterations,
                                     solver_velocity_iterations=ph.solver_velocity_iterations)
        self.scene = sapien.Scene([sapien.physx.PhysxCpuSystem()])
        self.scene.set_timestep(self.dt)
        self.material = sapien.physx.PhysxMaterial(ph.static_friction, ph.dynamic_friction, ph.restitution)

        g = spec.ground_size
        b = self.scene.create_actor_builder()
        b.add_box_collision(half_size=[g[0] / 2, g[1] / 2, g[2] / 2], material=self.material)
        b.set_initial_pose(sapien.Pose([0.0, 0.0, -g[2] / 2]))
        b.build_static(name="ground")

        self._pose2: dict[str, tuple[float, float, float]] = {}
        for t in spec.things():
            x, y, yaw = t.pose
            if t.id in placed:
                x, y = (float(v) for v in placed[t.id])
            self._pose2[t.id] = (x, y, yaw)

        self.entities: dict[str, sapien.Entity] = {}
        self.bodies_: dict[str, sapien.physx.PhysxRigidDynamicComponent] = {}
        for t in spec.signs:
            x, y, yaw = self._pose2[t.id]
            b = self.scene.create_actor_builder()
            b.add_box_collision(half_size=[s / 2 for s in t.size], material=self.material)
            b.set_initial_pose(sapien.Pose([x, y, t.size[2] / 2], yaw_quat(yaw)))
            self.entities[t.id] = b.build_static(name=t.id)
        for t in spec.objects:
            x, y, yaw = self._pose2[t.id]
            b = self.scene.create_actor_builder()
            b.add_box_collision(half_size=[s / 2 for s in t.size], material=self.material, density=t.density)
            b.set_initial_pose(sapien.Pose([x, y, t.size[2] / 2 + t.drop], yaw_quat(yaw)))
            e = b.build(name=t.id)
            self.entities[t.id] = e
            self.bodies_[t.id] = e.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)

        pb = spec.people_behaviour
        self.hands: dict[str, sapien.Entity] = {}
        self._hand_pos: dict[str, tuple[float, float, float]] = {}
        for t in spec.people:
            x, y, yaw = self._pose2[t.id]
            self.entities[t.id] = self._kinematic(t.id, t.size, sapien.Pose([x, y, t.size[2] / 2], yaw_quat(yaw)))
            hp = self._rest_hand(t.id)
            self._hand_pos[t.id] = hp
            self.hands[t.id] = self._kinematic(f"{t.id}/hand", pb.hand_size, sapien.Pose(list(hp), yaw_quat(yaw)))

        r = spec.robot
        rx, ry, ryaw = r.pose
        if robot is not None:
            rx, ry = float(robot[0]), float(robot[1])
        self.x, self.y, self.yaw = rx, ry, ryaw
        self.base = self._kinematic(f"{r.id}/base", r.base_size, self._base_pose())
        self.gripper = self._kinematic(f"{r.id}/gripper", r.gripper_size, self._gripper_pose())

        self.holding: str | None = None  # id of the object in the gripper
        self.grip_progress = 0.0
        self._grip_drive: sapien.physx.PhysxDriveComponent | None = None
        self._hand_drive: dict[str, sapien.physx.PhysxDriveComponent] = {}
        self._hand_holds: dict[str, str] = {}
        chosen = spec.offers if offers is None else tuple(sorted((self._id(p), self._id(o)) for p, o in offers))
        self._offers = [_Offer(p, o) for p, o in chosen]
        self.bystander = self._id(bystander) if bystander is not None else None
        self._command: tuple[str, dict[str, Any]] | None = None
        self._follow_bystander()

    @classmethod
    def from_scene_file(cls, path_or_name: str | Path = "rubble", seed: int = 0, **kwargs: Any) -> "RubbleWorld":
        """Build the world from a scene data file; a bare name resolves under adapters/sim/scenes/."""
        return cls(load_rubble_scene(path_or_name), seed=seed, **kwargs)

    # --- construction helpers ----------------------------------------------------------------
    def _id(self, key: str) -> str:
        return key if key in self._things else self._by_name.get(key, key)

    def _kinematic(self, name: str, size, pose: sapien.Pose) -> sapien.Entity:
        b = self.scene.create_actor_builder()
        b.add_box_collision(half_size=[s / 2 for s in size], material=self.material)
        b.set_initial_pose(pose)
        e = b.build_kinematic(name=name)
        for shape in e.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent).collision_shapes:
            shape.set_collision_groups(NO_COLLISION)
        return e

    def _rest_hand(self, person: str) -> tuple[float, float, float]:
        x, y, yaw = self._pose2[person]
        hx, hy, hz = self.spec.people_behaviour.hand_rest
        c, s = math.cos(yaw), math.sin(yaw)
        return (x + c * hx - s * hy, y + s * hx + c * hy, hz)

    def _base_pose(self) -> sapien.Pose:
        return sapien.Pose([self.x, self.y, self.spec.robot.base_size[2] / 2], yaw_quat(self.yaw))

    def _gripper_point(self) -> tuple[float, float, float]:
        r = self.spec.robot
        return (self.x + math.cos(self.yaw) * r.gripper_ahead, self.y + math.sin(self.yaw) * r.gripper_ahead, r.gripper_height)

    def _gripper_pose(self) -> sapien.Pose:
        return sapien.Pose(list(self._gripper_point()), yaw_quat(self.yaw))

    # --- time --------------------------------------------------------------------------------
    @property
    def time_ns(self) -> int:
        """Simulated time in integer nanoseconds (from `start_ns`)."""
        return self.start_ns + self._steps * self.dt_ns

    def step(self, n: int = 1) -> None:
        """Advance n physics steps, driving the robot by its current command and the people by theirs
        (and finishing the action started with `start`, when it is done)."""
        for _ in range(max(int(n), 0)):
            self._control()
            self.scene.step()
            self._steps += 1
            if self._running is not None:
                self._progress()
            if self._resetting is not None and self.time_ns >= self._jobs[self._resetting].deadline_ns:
                self._jobs[self._resetting].result, self._resetting = ActionOutcome(True), None

    def tick(self) -> None:
        """One control tick (`control_tick_ns`, 0.2 s in rubble.toml)."""
        self.step(self.control_steps)

    # --- primitives --------------------------------------------------------------------------
    def set_command(self, primitive: str | None, *, x: float | None = None, y: float | None = None, stop_m: float = 0.8,
                    obj: str | None = None, close: bool = True) -> None:
        """Make a primitive the robot's current command (None: stand still)."""
        if primitive is None:
            self._command = None
            return
        if primitive not in PRIMITIVES:
            raise ValueError(f"unknown primitive {primitive!r}; this world offers {PRIMITIVES}")
        if primitive == GO_TO and (x is None or y is None):
            raise ValueError("Go to Location needs x and y")
        self._command = (primitive, {"x": x, "y": y, "stop_m": float(stop_m), "obj": self._id(obj) if obj else None,
                                     "close": bool(close)})

    def act(self, call: Any | None) -> None:
        """One control tick of a primitive call (anything with primitive, x, y, stop_m, obj, close), or none."""
        if call is None:
            self.set_command(None)
        else:
            self.set_command(call.primitive, x=call.x, y=call.y, stop_m=call.stop_m, obj=call.obj, close=call.close)
        self.tick()

    def go_to_location(self, x: float, y: float, stop_m: float = 0.8, max_s: float = 120.0) -> bool:
        """Blocking "Go to Location": drive until within stop_m of (x, y); False if max_s ran out."""
        self.set_command(GO_TO, x=x, y=y, stop_m=stop_m)
        for _ in range(int(max_s * 1e9 / self.dt_ns)):
            if math.hypot(x - self.x, y - self.y) <= stop_m + 1e-6:
                self.set_command(None)
                return True
            self.step()
        self.set_command(None)
        return False

    def grip(self, obj: str, max_s: float = 30.0) -> bool:
        """Blocking "Grip" (close) on an object: True once it is in the gripper."""
        oid = self._id(obj)
        self.set_command(GRIP, obj=oid, close=True)
        for _ in range(int(max_s * 1e9 / self.dt_ns)):
            if self.holding == oid:
                break
            self.step()
        self.set_command(None)
        return self.holding == oid

    def release(self) -> bool:
        """"Grip" (open): let go of what the gripper holds; True if it held something."""
        held = self.holding is not None
        self.set_command(GRIP, obj=self.holding, close=False)
        self.step()
        self.set_command(None)
        return held

    def settle(self, max_s: float = 5.0) -> bool:
        """Stand still until every loose body has rested for 0.1 s (or max_s passes); True if all rest."""
        self.set_command(None)
        calm, need = 0, max(1, int(0.1e9 / self.dt_ns))
        for _ in range(int(max_s * 1e9 / self.dt_ns)):
            self.step()
            calm = calm + 1 if all(self.at_rest(o) for o in sorted(self.bodies_)) else 0
            if calm >= need:
                return True
        return False


    # --- the primitives as actions (what the bus adapter runs) --------------------------------
    def start(self, actor: str, primitive: str, args: Iterable[str]) -> int:
        """Start an action without blocking and return its handle; `result(handle)` is None until
        it ends. Never raises: a bad request ends at once, failed, with the reason.

        The robot's (`actor` = the robot's id): `goToLocation <place>` (a thing by id, name or tag,
        or a point's name, `common.points`: xyz_8.2_m3_0), `grip <object>`, `release [<object>]`. The
        scene's (`actor` "scene" or "world"): `reset`, the scene built afresh as it was first
        built (the same placement and offers), time going on: the next demonstration's fresh scene
        (it ends `RESET_NS` later, so what the reader read in the old scene is forgotten)."""
        handle = self._next_job
        self._next_job += 1
        args = [str(a) for a in args]
        try:
            job = self._begin(str(actor), str(primitive), args)
        except Exception as e:  # noqa: BLE001 - a bug must not take the adapter down; it is reported
            job = _Job(primitive, None, None, 0.0, 0, ActionOutcome(False, f"internal error in {primitive}: {e}"))
        self._jobs[handle] = job
        if job.result is None and job.primitive == "reset":
            self._resetting = handle
        elif job.result is None:
            self._running = handle
        return handle

    def result(self, handle: int) -> ActionOutcome | None:
        job = self._jobs.get(handle)
        if job is None:
            return ActionOutcome(False, f"unknown action {handle}")
        return job.result

    def cancel(self, handle: int) -> None:
        """Stop an action where it is: the robot stands still; its result is a failure "cancelled"."""
        job = self._jobs.get(handle)
        if job is not None and job.result is None:
            self._end(handle, ActionOutcome(False, "cancelled"))

    def observe(self, predicate: str, args: Iterable[str]) -> bool:
        """at(agent, place): within `AT_M` of it; holding(agent, object): the robot's gripper (or a
        person's hand) holds it. Anything else, or a name the scene lacks, is False."""
        args = [str(a) for a in args]
        if predicate == "at" and len(args) == 2:
            where = self._place(args[1])
            if where is None or self._id(args[0]) != self.spec.robot.id:
                return False
            return math.hypot(where[0] - self.x, where[1] - self.y) <= AT_M
        if predicate == "holding" and len(args) == 2:
            agent, obj = self._id(args[0]), self.resolve(args[1])
            if obj is None:
                return False
            if agent == self.spec.robot.id:
                return self.holding == obj
            return self._hand_holds.get(agent) == obj
        return False

    def resolve(self, word: str) -> str | None:
        """The id of the thing a word names: its id, its network name, its tag, or its name
        written in lower case with '_' for spaces ("safe_sign")."""
        if word in self._things:
            return word
        if word in self._by_name:
            return self._by_name[word]
        for t in sorted(self._things.values(), key=lambda t: t.id):
            if word == t.tag or word.lower() == t.name.lower().replace(" ", "_"):
                return t.id
        return None

    def name_of(self, thing: str) -> str:
        return self._things[thing].name if thing in self._things else thing

    def reset(self) -> None:
        """The scene built afresh as it was first built; time goes on, running actions fail."""
        jobs, next_job, now = self._jobs, self._next_job, self.time_ns
        for h in sorted(jobs):
            if jobs[h].result is None:
                jobs[h].result = ActionOutcome(False, "the scene was reset")
        self.__init__(self.spec, self.seed, **self._made, start_ns=now)  # type: ignore[misc]
        self._jobs, self._next_job = jobs, next_job

    def _place(self, word: str) -> tuple[float, float] | None:
        point = parse_point(word)
        if point is not None:
            return point
        thing = self.resolve(word)
        return None if thing is None else self.where(thing)

    def where(self, thing: str) -> tuple[float, float]:
        """The ground position of a thing (by id)."""
        p = self.entities[thing].pose.p
        return (float(p[0]), float(p[1]))

    def distance(self, thing: str) -> float:
        """How far a thing (by id) is from the robot, on the ground."""
        px, py, _ = self.position(thing)
        return math.hypot(px - self.x, py - self.y)

    @property
    def held(self) -> str | None:
        """The id of what the gripper holds."""
        return self.holding

    def grippable(self, thing: str) -> bool:
        """Whether the gripper can take a thing (by id): a loose body, not a person or a sign."""
        return thing in self.bodies_

    def _begin(self, actor: str, primitive: str, args: list[str]) -> _Job:
        def failed(reason: str) -> _Job:
            return _Job(primitive, None, None, 0.0, 0, ActionOutcome(False, reason))

        if actor in ("scene", "world"):
            if primitive != "reset":
                return failed(f"the scene cannot {primitive}; it can reset")
            self.reset()
            return _Job(primitive, None, None, 0.0, self.time_ns + RESET_NS)
        running = self._jobs[self._running].primitive if self._running is not None else None
        plan = robot_request(self, self.spec.robot, running, actor, primitive, args)
        if isinstance(plan, str):
            return failed(plan)
        if plan.primitive == "goToLocation":
            self.set_command(GO_TO, x=plan.xy[0], y=plan.xy[1], stop_m=plan.stop_m)  # type: ignore[index]
        else:
            self.set_command(GRIP, obj=plan.target, close=plan.primitive == "grip")
        return _Job(plan.primitive, plan.target, plan.xy, plan.stop_m, self.time_ns + plan.timeout_ns)

    def _end(self, handle: int, outcome: ActionOutcome) -> None:
        self._jobs[handle].result = outcome
        if self._running == handle:
            self._running = None
            self.set_command(None)

    def _progress(self) -> None:
        """After a physics step: is the running action done, or past its deadline?"""
        handle = self._running
        job = self._jobs[handle]  # type: ignore[index]
        if job.primitive == "goToLocation":
            tx, ty = job.xy  # type: ignore[misc]
            if math.hypot(tx - self.x, ty - self.y) <= job.stop_m + 1e-6:
                self._end(handle, ActionOutcome(True))  # type: ignore[arg-type]
                return
            where = self.name_of(job.target) if job.target else f"the point ({tx:.1f}, {ty:.1f})"
            reason = f"I could not get to {where} in time"
        elif job.primitive == "grip":
            if self.holding == job.target:
                self._end(handle, ActionOutcome(True))  # type: ignore[arg-type]
                return
            reason = f"I could not get hold of {self.name_of(job.target)}"  # type: ignore[arg-type]
        else:  # release: done once what was dropped lies still (or the time is up: it is dropped)
            if self.holding is None:
                self.set_command(None)
                job.calm_steps = job.calm_steps + 1 if self.at_rest(job.target) else 0  # type: ignore[arg-type]
                if job.calm_steps >= max(1, int(0.1e9 / self.dt_ns)):
                    self._end(handle, ActionOutcome(True))  # type: ignore[arg-type]
                    return
            if self.time_ns >= job.deadline_ns:
                self._end(handle, ActionOutcome(self.holding is None, "" if self.holding is None else "my gripper did not open"))  # type: ignore[arg-type]
            return
        if self.time_ns >= job.deadline_ns:
            self._end(handle, ActionOutcome(False, reason))  # type: ignore[arg-type]

    # --- percepts ----------------------------------------------------------------------------
    @property
    def robot_xy(self) -> tuple[float, float]:
        return (self.x, self.y)

    @property
    def holding_name(self) -> str | None:
        """The network name of what the gripper holds."""
        return self._things[self.holding].name if self.holding is not None else None

    def at_rest(self, obj: str) -> bool:
        """A loose body lies still (the gripper or a hand holding it counts as not at rest)."""
        oid = self._id(obj)
        if oid == self.holding or oid in self._hand_holds.values():
            return False
        body = self.bodies_[oid]
        return float(np.linalg.norm(body.linear_velocity)) < REST_LINEAR_M_S and \
            float(np.linalg.norm(body.angular_velocity)) < REST_ANGULAR_RAD_S

    def position(self, obj: str) -> tuple[float, float, float]:
        e = self.entities[self._id(obj)]
        return tuple(float(v) for v in e.pose.p)  # type: ignore[return-value]

    def objects(self) -> list[ThingState]:
        """Every person, piece of rubble and sign with its current pose, sorted by id."""
        out = []
        for oid in sorted(self._things):
            t = self._things[oid]
            out.append(ThingState(t.id, t.name, t.kind, t.type, t.colour, t.tag, t.size, to_pose7(self.entities[oid].pose)))
        return out

    def bodies(self) -> dict[str, tuple[float, float]]:
        """Network name -> ground position of every tagged thing, in name order."""
        return {t.name: (float(self.entities[t.id].pose.p[0]), float(self.entities[t.id].pose.p[1]))
                for t in sorted(self._things.values(), key=lambda t: t.name) if t.tag}

    def tag_positions(self) -> tuple[tuple[str, tuple[float, float]], ...]:
        """(tag, ground position) of every tag, sorted by tag: what an RFID reader can pick up."""
        return tuple(sorted((t.tag, (float(self.entities[t.id].pose.p[0]), float(self.entities[t.id].pose.p[1])))
                            for t in self._things.values() if t.tag))

    def thing_by_tag(self, tag: str) -> ThingSpec | None:
        return next((t for t in self._things.values() if t.tag == tag), None)

    def percepts_body(self, reads: Iterable[Any]):
        """The `percepts` input body of one RFID read-out (reads: objects with `tag` and `distance_m`).

        Each read becomes an object percept whose id is the tag, with the thing's type, colour and
        size and, as its position, the robot's position plus the read distance along the bearing
        to the tag (so the distance estimate, noise included, travels in the pose). The robot's
        base pose is included as an agent percept.
        """
        objs = []
        for r in sorted(reads, key=lambda r: r.tag):
            t = self.thing_by_tag(r.tag)
            if t is None:
                continue
            px, py, pz = self.position(t.id)
            d = math.hypot(px - self.x, py - self.y)
            ux, uy = ((px - self.x) / d, (py - self.y) / d) if d > 1e-9 else (1.0, 0.0)
            est = (self.x + ux * float(r.distance_m), self.y + uy * float(r.distance_m), pz)
            objs.append(inputs.ObjectPercept(id=t.tag, type=t.type, colour=t.colour, size=t.size,
                                             pose=(*(round(v, 6) for v in est), 1.0, 0.0, 0.0, 0.0)))
        r = self.spec.robot
        base = (round(self.x, 6), round(self.y, 6), 0.0, *(round(v, 9) for v in yaw_quat(self.yaw)))
        return inputs.Percepts(objects=tuple(objs), agents=(inputs.AgentPercept(id=r.id, kind="robot", name=r.name, pose=base),))

    def snapshot(self) -> dict[str, Any]:
        """The robot, what it holds and where every tagged thing is (JSON-ready, rounded)."""
        return {
            "robot": [round(self.x, 4), round(self.y, 4)],
            "holding": self.holding_name,
            "bodies": {n: [round(x, 4), round(y, 4)] for n, (x, y) in self.bodies().items()},
            "heights": {self._things[o].name: round(self.position(o)[2], 4) for o in sorted(self.bodies_)},
        }

    # --- the per-step controller -------------------------------------------------------------
    def _control(self) -> None:
        r = self.spec.robot
        cmd = self._command
        heading: float | None = None
        if cmd is not None and cmd[0] == GO_TO:
            tx, ty, stop = cmd[1]["x"], cmd[1]["y"], cmd[1]["stop_m"]
            dx, dy = tx - self.x, ty - self.y
            d = math.hypot(dx, dy)
            if d > stop and d > 1e-9:
                step = min(r.speed_m_s * self.dt, d - stop)
                self.x, self.y = self.x + dx / d * step, self.y + dy / d * step
                heading = math.atan2(dy, dx)
        elif cmd is not None and cmd[0] == GRIP:
            oid = cmd[1]["obj"]
            if cmd[1]["close"] and self.holding is None and oid in self.bodies_:
                px, py, _ = self.position(oid)
                d = math.hypot(px - self.x, py - self.y)
                if d > 1e-6:
                    heading = math.atan2(py - self.y, px - self.x)  # face what is to be gripped
                if d <= r.reach_m + 0.05 and self._held_out(oid):
                    self.grip_progress += self.dt / r.grip_s
                    if self.grip_progress >= 1.0 - 1e-9:
                        self._attach(oid)
            elif not cmd[1]["close"] and self.holding is not None:
                self._detach()
        if heading is not None:
            self.yaw = _yaw_step(self.yaw, heading, r.turn_rad_s * self.dt)
        self.base.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent).set_kinematic_target(self._base_pose())
        self.gripper.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent).set_kinematic_target(self._gripper_pose())
        self._people()
        self._follow_bystander()

    def _held_out(self, oid: str) -> bool:
        """Rubble someone is handing over can be gripped only once they hold it out."""
        for offer in self._offers:
            if offer.obj == oid and offer.phase != "done":
                return offer.phase == "holding_out" and self._hand_holds.get(offer.person) == oid
        return True

    def _attach(self, oid: str) -> None:
        obj = self.entities[oid]
        rel = self.gripper.pose.inv() * obj.pose
        drive = self.scene.create_drive(self.gripper, rel, obj, sapien.Pose())
        for set_axis in (drive.set_drive_property_x, drive.set_drive_property_y, drive.set_drive_property_z):
            set_axis(GRIP_STIFFNESS, GRIP_DAMPING, mode="acceleration")
        drive.set_drive_property_slerp(GRIP_STIFFNESS, GRIP_DAMPING, mode="acceleration")
        self._grip_drive, self.holding, self.grip_progress = drive, oid, 0.0
        for person in sorted(self._hand_holds):
            if self._hand_holds[person] == oid:
                self._let_go(person)
        for offer in self._offers:
            if offer.obj == oid:
                offer.phase = "done"

    def _detach(self) -> None:
        if self._grip_drive is not None and self.holding is not None:
            self.entities[self.holding].remove_component(self._grip_drive)
            self.bodies_[self.holding].wake_up()
        self._grip_drive, self.holding, self.grip_progress = None, None, 0.0

    def _hand_grip(self, person: str, oid: str) -> None:
        hand, obj = self.hands[person], self.entities[oid]
        drive = self.scene.create_drive(hand, hand.pose.inv() * obj.pose, obj, sapien.Pose())
        for set_axis in (drive.set_drive_property_x, drive.set_drive_property_y, drive.set_drive_property_z):
            set_axis(GRIP_STIFFNESS, GRIP_DAMPING, mode="acceleration")
        drive.set_drive_property_slerp(GRIP_STIFFNESS, GRIP_DAMPING, mode="acceleration")
        self._hand_drive[person], self._hand_holds[person] = drive, oid

    def _let_go(self, person: str) -> None:
        oid = self._hand_holds.pop(person, None)
        drive = self._hand_drive.pop(person, None)
        if oid is not None and drive is not None:
            self.entities[oid].remove_component(drive)
            self.bodies_[oid].wake_up()

    def _move_hand(self, person: str, target: tuple[float, float, float], speed: float) -> None:
        p = np.array(self._hand_pos[person])
        t = np.array(target)
        d = float(np.linalg.norm(t - p))
        step = speed * self.dt
        p = t if d <= step else p + (t - p) / d * step
        self._hand_pos[person] = (float(p[0]), float(p[1]), float(p[2]))
        yaw = self._pose2[person][2]
        self.hands[person].find_component_by_type(sapien.physx.PhysxRigidDynamicComponent).set_kinematic_target(
            sapien.Pose(list(self._hand_pos[person]), yaw_quat(yaw)))

    def _people(self) -> None:
        pb = self.spec.people_behaviour
        now = self.time_ns
        busy = set()
        for offer in self._offers:
            person = offer.person
            busy.add(person)
            px, py, _ = self._pose2[person]
            d = math.hypot(px - self.x, py - self.y)
            if offer.phase == "done":
                self._move_hand(person, self._rest_hand(person), pb.offer_speed_m_s)
                continue
            if offer.phase == "waiting":
                if d <= pb.offer_m:
                    offer.phase, offer.since_ns, offer.hand_from = "bending", now, self._hand_pos[person]
                continue
            if offer.phase == "bending":
                ox, oy, oz = self.position(offer.obj)
                top = (ox, oy, oz + self._things[offer.obj].size[2] / 2 + pb.hand_size[2] / 2)
                s = min(1.0, (now - offer.since_ns) / (pb.pickup_s * 1e9))
                a = np.array(offer.hand_from)
                p = a + (np.array(top) - a) * s
                self._hand_pos[person] = (float(p[0]), float(p[1]), float(p[2]))
                self._move_hand(person, self._hand_pos[person], 0.0)
                if s >= 1.0:
                    self._hand_grip(person, offer.obj)
                    offer.phase = "holding_out"
                continue
            # holding out: towards a point in front of the robot, on the person's side, within arm's length
            ux, uy = ((px - self.x) / d, (py - self.y) / d) if d > 1e-9 else (1.0, 0.0)
            gx, gy = self.x + ux * pb.offer_at_m, self.y + uy * pb.offer_at_m
            reach = 0.9
            if math.hypot(gx - px, gy - py) > reach:
                k = reach / math.hypot(gx - px, gy - py)
                gx, gy = px + (gx - px) * k, py + (gy - py) * k
            self._move_hand(person, (gx, gy, pb.hold_height), pb.offer_speed_m_s)
        for person in sorted(self.hands):
            if person not in busy and person != self.bystander:
                self._move_hand(person, self._rest_hand(person), pb.offer_speed_m_s)

    def _follow_bystander(self) -> None:
        if self.bystander is None:
            return
        t = self._things[self.bystander]
        ox, oy = self.spec.people_behaviour.bystander_offset
        yaw = self._pose2[self.bystander][2]
        self._pose2[self.bystander] = (self.x + ox, self.y + oy, yaw)
        pose = sapien.Pose([self.x + ox, self.y + oy, t.size[2] / 2], yaw_quat(yaw))
        body = self.entities[self.bystander].find_component_by_type(sapien.physx.PhysxRigidDynamicComponent)
        if self._steps == 0:
            self.entities[self.bystander].set_pose(pose)
        body.set_kinematic_target(pose)
        hp = self._rest_hand(self.bystander)
        self._hand_pos[self.bystander] = hp
        hand = self.hands[self.bystander]
        if self._steps == 0:
            hand.set_pose(sapien.Pose(list(hp), yaw_quat(yaw)))
        hand.find_component_by_type(sapien.physx.PhysxRigidDynamicComponent).set_kinematic_target(
            sapien.Pose(list(hp), yaw_quat(yaw)))


class RubbleStages:
    """Builds a RubbleWorld per demonstration or reproduction from a scene setup (anything with
    `positions` by network name, `human`, `rubble` and `bystander`), for the engine's experiment."""

    kind = RubbleWorld.kind

    def __init__(self, scene: str | Path = "rubble", seed: int = 0) -> None:
        self.spec = load_rubble_scene(scene)
        self.seed = seed

    def __call__(self, setup: Any, time_ns: int) -> RubbleWorld:
        offers = ((setup.human, setup.rubble),) if getattr(setup, "offers", True) else ()
        robot = getattr(setup, "robot", None)
        return RubbleWorld(self.spec, self.seed, placement=dict(setup.positions), offers=offers,
                           bystander=setup.bystander, robot=None if robot in (None, (0.0, 0.0)) else robot,
                           start_ns=time_ns)


class RubbleTeleop:
    """The rubble world as the adapters of a tele-operated session: an RFID reader that sends one
    `percepts` input per control tick, a tutor whose tele-operation commands are `tutor_command`
    inputs (and are carried out in the world), and people who speak (`utterance` inputs).

    `send(input)` hands an `schemas.inputs.Input` to the engine (e.g. `Engine.accept_input`);
    `read(robot_xy, tag_positions)` is the reader model, returning objects with `tag` and
    `distance_m` (e.g. `engine.contexts.rfid.read` with a seeded generator bound). `world` may
    be replaced between demonstrations (a fresh scene); input ids keep rising per source."""

    def __init__(self, world: RubbleWorld, send: Any, read: Any, *, reader_source: str = "rfid",
                 tutor_source: str = "tutor") -> None:
        self.world, self.send, self.read = world, send, read
        self.reader_source, self.tutor_source = reader_source, tutor_source
        self._ids: dict[str, int] = {}

    def _input(self, source: str, body: Any):
        self._ids[source] = self._ids.get(source, 0) + 1
        return self.send(inputs.Input(source=source, input_id=self._ids[source], body=body, time_ns=self.world.time_ns))

    def sense(self):
        """One RFID read-out, sent as a percepts input."""
        reads = self.read(self.world.robot_xy, self.world.tag_positions())
        return self._input(self.reader_source, self.world.percepts_body(reads))

    def say(self, speaker: str, text: str):
        return self._input(speaker, inputs.Utterance(speaker=speaker, text=text))

    def tutor(self, command: str, *args: str):
        """A tele-operation (or teaching) command, as the script line `@tutor command args`."""
        return self._input(self.tutor_source, inputs.TutorCommand(command=command, args=tuple(args)))

    def _run(self, done: Any, max_s: float) -> bool:
        for _ in range(int(max_s * 1e9 / self.world.spec.physics.control_tick_ns)):
            if done():
                return True
            self.world.tick()
            self.sense()
        return bool(done())

    def go_to(self, name: str, stop_m: float = 0.8, near_m: float = 1.0, max_s: float = 120.0) -> bool:
        """Tutor: `go_to <name>`; the robot drives until within near_m of it, reading tags every tick."""
        self.tutor("go_to", name.replace(" ", "_"))
        x, y = self.world.bodies()[name]
        self.world.set_command(GO_TO, x=x, y=y, stop_m=stop_m)
        ok = self._run(lambda: math.hypot(x - self.world.x, y - self.world.y) <= near_m, max_s)
        self.world.set_command(None)
        return ok

    def grip(self, name: str, max_s: float = 30.0) -> bool:
        """Tutor: `grip <name>`; the gripper closes once the object is in reach (held out)."""
        self.tutor("grip", name.replace(" ", "_"))
        self.world.set_command(GRIP, obj=name, close=True)
        ok = self._run(lambda: self.world.holding_name == name, max_s)
        self.world.set_command(None)
        return ok

    def release(self) -> None:
        """Tutor: `release`; the gripper opens and whatever it held falls."""
        self.tutor("release")
        self.world.release()
        self.world.tick()
        self.sense()
