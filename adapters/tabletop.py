"""A kinematic tabletop with the SAPIEN world's API: no physics, the same scene files.

Grasps hold, moves shift by a fixed distance (forward: into the reach of the agent in front,
`adapters.sim.handover`), releases drop to the table. It answers the same
primitives and observers as `adapters.sim.world.World` in a few microseconds a step, so the
engine's own tests (property tests over whole sessions) run without a physics engine.
"""

from __future__ import annotations

import math
from pathlib import Path

from adapters.sim import handover, specs
from adapters.sim.scene import SceneSpec, load_scene
from adapters.sim.states import ActionResult, AgentState, Capabilities, ObjectState

MOVE_M = 0.12
ACTION_STEPS = 3  # an action takes a few control steps, so results arrive a tick later


def _yaw(base: tuple[float, ...]) -> float:
    if len(base) == 4:
        return math.radians(base[3])
    if len(base) == 7:
        qw, qx, qy, qz = base[3:]
        return math.atan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return 0.0


class TabletopWorld:
    def __init__(self, spec: SceneSpec, seed: int = 0) -> None:
        self.spec = spec
        self.dt_ns = spec.physics.timestep_ns
        self._time = 0
        self._objects = {o.id: o for o in spec.objects}
        self._positions = {o.id: tuple(o.pose[:3]) for o in spec.objects}
        self._agents = {a.id: a for a in spec.agents}
        self._hands = {a.id: tuple(a.hand or a.base[:3]) for a in spec.agents}
        self._holding: dict[str, str] = {}  # object -> agent holding it (the latest grasp)
        self._also: dict[str, str] = {}  # object -> a second agent holding it during a handover
        self._actions: dict[int, tuple[int, ActionResult]] = {}  # handle -> (finish time, result)
        self._pointing: dict[str, str] = {}  # agent -> location of its last pointTo
        self._next = 1

    @classmethod
    def from_scene_file(cls, path_or_name: str | Path, seed: int = 0) -> "TabletopWorld":
        return cls(load_scene(path_or_name), seed)

    @property
    def time_ns(self) -> int:
        return self._time

    def step(self, n: int = 1) -> None:
        self._time += n * self.dt_ns

    def objects(self) -> list[ObjectState]:
        out = []
        for oid in sorted(self._objects):
            o = self._objects[oid]
            x, y, z = self._positions[oid]
            out.append(ObjectState(oid, o.type, o.colour, tuple(o.size), (round(x, 6), round(y, 6), round(z, 6), 1.0, 0.0, 0.0, 0.0)))
        return out

    def agents(self) -> list[AgentState]:
        return [AgentState(a.id, a.kind, a.name, tuple(self._hands[a.id]) + (1.0, 0.0, 0.0, 0.0)) for _, a in sorted(self._agents.items())]

    def agent_yaw(self, agent: str) -> float:
        return _yaw(tuple(self._agents[agent].base))

    def capabilities(self) -> Capabilities:
        return Capabilities(primitives=specs.PRIMITIVES, observers=specs.OBSERVERS)

    # --- actions ---------------------------------------------------------------------------
    def start(self, actor: str, primitive: str, args: list[str]) -> int:
        handle = self._next
        self._next += 1
        result = self._do(actor, primitive, list(args))
        self._actions[handle] = (self._time + ACTION_STEPS * self.dt_ns, result)
        return handle

    def result(self, handle: int) -> ActionResult | None:
        entry = self._actions.get(handle)
        if entry is None:
            return ActionResult(False, f"unknown action {handle}")
        finish, result = entry
        return result if self._time >= finish else None

    def cancel(self, handle: int) -> None:
        if handle in self._actions and self.result(handle) is None:
            self._actions[handle] = (self._time, ActionResult(False, "cancelled"))

    def _noun(self, oid: str) -> str:
        o = self._objects.get(oid)
        return (o.name or o.type) if o is not None else oid

    def _reachable(self, actor: str, oid: str) -> bool:
        """As the SAPIEN world judges it: within `reach` of the robot's shoulder or a human's eye."""
        return handover.within_reach(self._agents[actor], self._positions[oid])

    def _do(self, actor: str, primitive: str, args: list[str]) -> ActionResult:
        if actor not in self._agents:
            return ActionResult(False, f"there is no agent {actor}")
        handler = getattr(self, f"_{primitive}", None)
        if handler is None or primitive.startswith("_"):
            return ActionResult(False, f"unknown primitive {primitive}")
        if args and primitive not in ("look", "pointTo") and args[0] not in self._objects:
            return ActionResult(False, f"unknown object {args[0]}")
        try:
            return handler(actor, *args)
        except TypeError:
            return ActionResult(False, f"{primitive} was given the wrong arguments")

    def _findObject(self, actor: str, oid: str) -> ActionResult:
        return ActionResult(True)

    def _graspObject(self, actor: str, oid: str) -> ActionResult:
        holder = self._holding.get(oid)
        if holder == actor:
            return ActionResult(True)
        if holder is None and not self._reachable(actor, oid):
            return ActionResult(False, f"the {self._noun(oid)} is out of my reach")
        if holder is not None:
            self._also[oid] = holder
        self._holding[oid] = actor
        self._hands[actor] = self._positions[oid]
        return ActionResult(True)

    def _moveObject(self, actor: str, oid: str, direction: str) -> ActionResult:
        if not self._holds(actor, oid):
            return ActionResult(False, f"I am not holding the {self._noun(oid)}")
        yaw = self.agent_yaw(actor)
        offsets = {"up": (0, 0, 1), "down": (0, 0, -1)}
        angle = {"forward": 0.0, "left": math.pi / 2, "back": math.pi, "backward": math.pi, "right": -math.pi / 2}
        if direction in offsets:
            dx, dy, dz = offsets[direction]
        elif direction in angle:
            dx, dy, dz = math.cos(yaw + angle[direction]), math.sin(yaw + angle[direction]), 0.0
        else:
            return ActionResult(False, f"I do not know the direction {direction}")
        x, y, z = self._positions[oid]
        end = (x + MOVE_M * dx, y + MOVE_M * dy, max(self._rest_z(oid), z + MOVE_M * dz))
        if direction == "forward":  # held out to the agent in front, inside its reach
            end = handover.forward_destination(self.spec, actor, self._noun(oid), (x, y, z), end)
            if isinstance(end, str):
                return ActionResult(False, end)
        self._positions[oid] = tuple(float(v) for v in end)
        self._hands[actor] = self._positions[oid]
        return ActionResult(True)

    def _releaseObject(self, actor: str, oid: str) -> ActionResult:
        if not self._holds(actor, oid):
            return ActionResult(False, f"I am not holding the {self._noun(oid)}")
        if self._holding.get(oid) == actor:
            other = self._also.pop(oid, None)
            if other is None:
                del self._holding[oid]
                x, y, _ = self._positions[oid]
                self._positions[oid] = (x, y, self._rest_z(oid))
            else:
                self._holding[oid] = other
        else:
            self._also.pop(oid, None)
        return ActionResult(True)

    def _look(self, actor: str, direction: str) -> ActionResult:
        return ActionResult(True)

    def _pointTo(self, actor: str, location: str) -> ActionResult:
        self._pointing[actor] = location
        return ActionResult(True)

    def _placeObject(self, actor: str, oid: str, location: str) -> ActionResult:
        """A person sets an object down at a place: "x,y", "x,y,z", an xyz_ atom or "pointed"."""
        if self._agents[actor].kind == "robot":
            return ActionResult(False, "I ask a person to place objects")
        if location == "pointed":
            location = specs.pointed_location({a: v for a, v in self._pointing.items() if a != actor}) or ""
        point = None
        if location in self._positions:
            point = self._positions[location]
        elif location:
            point = specs.parse_location(location)
        if point is None:
            return ActionResult(False, f"I do not know where {location or 'that'} is")
        if self._holding.get(oid) is not None:
            return ActionResult(False, f"the {self._noun(oid)} is held")
        self._positions[oid] = (float(point[0]), float(point[1]), self._rest_z(oid))
        return ActionResult(True)

    def _holds(self, agent: str, oid: str) -> bool:
        return self._holding.get(oid) == agent or self._also.get(oid) == agent

    def _rest_z(self, oid: str) -> float:
        return self._objects[oid].size[2] / 2

    # --- observers -------------------------------------------------------------------------
    def observe(self, predicate: str, args: list[str]) -> bool:
        if predicate in ("holding", "touching") and len(args) == 2:
            a, b = args
            return self._holds(a, b) or self._holds(b, a)
        if predicate == "visible" and len(args) == 1:
            return args[0] in self._objects or args[0] in self._agents
        if predicate == "visible" and len(args) == 2:  # nothing hides anything on this table
            return args[0] in self._agents and (args[1] in self._objects or args[1] in self._agents)
        if predicate == "reachable" and len(args) == 2:
            return args[0] in self._agents and args[1] in self._objects and (
                self._holding.get(args[1]) is not None or self._reachable(args[0], args[1]))
        return False
