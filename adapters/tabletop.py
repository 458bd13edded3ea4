"""A kinematic tabletop with the SAPIEN world's API: no physics, the same scene files.

Grasps hold, moves shift by a fixed distance (forward: into the reach of the agent in front,
`adapters.sim.handover`), releases drop to the table, places put an object on the table or on
another (the robot only where its scene says `places = true`). It answers the same
primitives and observers as `adapters.sim.world.World` in a few microseconds a step, so the
engine's own tests (property tests over whole sessions) run without a physics engine.

Every agent has one hand, as in the SAPIEN world (the robot's gripper, a person's hand): a grasp
while holding something else is refused ("I am already holding the knife"); during a handover
two agents hold the same object.

An action takes `ACTION_STEPS` control steps and changes the world only as it ends, so one
cancelled before then ("Wait!" mid-grasp) leaves the world as it was: a grasp never completed
holds nothing, as the SAPIEN arm that stops holds nothing. The one exception is the robot's
place, which grasps, then carries and lets go: cancelled past its grasp (`PLACE_GRASPED_STEPS`),
it ends holding the object, as the SAPIEN arm stopped on its way holds it. Actions ending at the
same step take effect in the order they started.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from adapters.sim import handover, specs, support
from adapters.sim.scene import SceneSpec, load_scene
from adapters.sim.states import ActionResult, AgentState, Capabilities, ObjectState
from schemas.directions import split_degree

MOVE_M = 0.12
ACTION_STEPS = 3  # an action takes a few control steps, so results arrive a tick later
PLACE_GRASPED_STEPS = 2  # a robot's place has grasped its object this many steps in (then carries it)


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
        self._running: dict[int, tuple[int, str, str, list[str]]] = {}  # handle -> (finish time, actor, primitive, args)
        self._results: dict[int, ActionResult] = {}  # handle -> how its action ended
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
        self._finish_due()

    def _finish_due(self) -> None:
        """Carry out the actions whose time is up, earliest first, then in the order they started."""
        due = sorted((finish, handle) for handle, (finish, *_) in self._running.items() if finish <= self._time)
        for _, handle in due:
            _, actor, primitive, args = self._running.pop(handle)
            self._results[handle] = self._do(actor, primitive, args)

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
        self._running[handle] = (self._time + ACTION_STEPS * self.dt_ns, actor, primitive, list(args))
        return handle

    def result(self, handle: int) -> ActionResult | None:
        if handle in self._running:
            return None
        return self._results.get(handle, ActionResult(False, f"unknown action {handle}"))

    def cancel(self, handle: int) -> None:
        """Stop a running action: it changes nothing, but for a robot's place past its grasp
        (`PLACE_GRASPED_STEPS`), which ends holding the object; a finished one stays as it ended."""
        running = self._running.pop(handle, None)
        if running is None:
            return
        finish, actor, primitive, args = running
        if primitive == "placeObject" and self._time >= finish - (ACTION_STEPS - PLACE_GRASPED_STEPS) * self.dt_ns:
            self._grasped_on_the_way(actor, args)
        self._results[handle] = ActionResult(False, "cancelled")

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
        full = self._hand_full(actor, oid)
        if full is not None:
            return ActionResult(False, full)
        if not self._reachable(actor, oid):  # held by another too: where it is held (a handover holds it out)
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
        direction, scale = split_degree(direction)
        offsets = {"up": (0, 0, 1), "down": (0, 0, -1)}
        angle = {"forward": 0.0, "left": math.pi / 2, "back": math.pi, "backward": math.pi, "right": -math.pi / 2}
        if direction in offsets:
            dx, dy, dz = offsets[direction]
        elif direction in angle:
            dx, dy, dz = math.cos(yaw + angle[direction]), math.sin(yaw + angle[direction]), 0.0
        else:
            return ActionResult(False, f"I do not know the direction {direction}")
        x, y, z = self._positions[oid]
        step = MOVE_M * scale
        end = (x + step * dx, y + step * dy, max(self._rest_z(oid), z + step * dz))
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
        """An agent sets an object down at a place: "x,y", "x,y,z", an xyz_ atom or "pointed"."""
        if self._agents[actor].kind == "robot":
            return self._place_robot(actor, oid, location)
        held = [o for o in sorted(self._objects) if self._holds(actor, o)]
        if held:  # a person's hand carries the object it places, so it must be free
            return ActionResult(False, f"I am already holding the {self._noun(held[0])}")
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

    def _place_robot(self, actor: str, oid: str, location: str) -> ActionResult:
        """The robot grasps oid (unless it holds it), carries it to the place and lets go there,
        on the table or on top of the object there (an object id: on top of that object);
        refused as the SAPIEN world refuses it."""
        centre = self._robot_place_centre(actor, oid, location)
        if isinstance(centre, str):
            return ActionResult(False, centre)
        self._holding.pop(oid, None)
        self._also.pop(oid, None)
        self._positions[oid] = centre
        self._hands[actor] = centre
        return ActionResult(True)

    def _robot_place_centre(self, actor: str, oid: str, location: str) -> tuple[float, float, float] | str:
        """Where the robot's place sets oid down (its centre), or why the robot refuses it."""
        if not self._agents[actor].places:
            return "I ask a person to place objects"
        full = self._hand_full(actor, oid)
        if full is not None:
            return full
        people = [a for a in (self._holding.get(oid), self._also.get(oid)) if a is not None and a != actor]
        if people:
            who = "you are" if self._agents[people[0]].kind == "human" else f"{self._agents[people[0]].name} is"
            return f"I cannot put the {self._noun(oid)} down while {who} holding it"
        centre = self._place_point(actor, oid, location)
        if isinstance(centre, str):
            return centre
        if not self._holds(actor, oid) and not self._reachable(actor, oid):
            return f"the {self._noun(oid)} is out of my reach"
        return centre

    def _grasped_on_the_way(self, actor: str, args: list[str]) -> None:
        """A robot's place cancelled after its grasp ends as the SAPIEN arm stopped while carrying:
        holding the object (where it took it), if the place was one the robot would do."""
        if len(args) != 2 or actor not in self._agents or self._agents[actor].kind != "robot" or args[0] not in self._objects:
            return
        oid, location = args
        if isinstance(self._robot_place_centre(actor, oid, location), str):
            return
        self._holding[oid] = actor
        self._hands[actor] = self._positions[oid]

    def _place_point(self, actor: str, oid: str, location: str) -> tuple[float, float, float] | str:
        """Where the robot sets oid down (its centre), or why it cannot: `aim.place_point`'s rules."""
        noun = self._noun(oid)
        if location == oid:
            return f"I cannot put the {noun} on itself"
        if location == "pointed":
            location = specs.pointed_location({a: v for a, v in self._pointing.items() if a != actor}) or ""
        if location in self._agents:
            return f"I can put the {noun} on the table or on something, not on {self._agents[location].name}"
        if location in self._objects and self._holding.get(location) is not None:
            return f"I cannot put the {noun} on the {self._noun(location)} while it is held"
        point = None
        if location in self._objects:
            point = self._positions[location]
        elif location:
            point = specs.parse_location(location)
        if point is None:
            return f"I do not know where {location or 'that'} is"
        x, y = float(point[0]), float(point[1])
        rest = support.rest_height(self.spec.support_top(x, y), self._resting_boxes(oid), x, y)
        if rest == -math.inf:
            return "there is no table there"
        half = np.array(self._objects[oid].size, dtype=np.float64) / 2
        centre = (x, y, rest + float(half[2]))
        if not support.reaches_place(self._agents[actor], centre):
            return f"the {self._noun(location)} is out of my reach" if location in self._objects else "I cannot reach that place"
        others = [(o, (self._positions[o], self._objects[o].size)) for o in self._resting_ids(oid)]
        blocker = support.upright_blocker(self._objects[oid].size, centre, rest, others,
                                          handover.forward_of(self._agents[actor]))
        if blocker is not None:
            return f"I cannot put the {noun} there without knocking the {self._noun(blocker)}"
        return centre

    def _resting_ids(self, oid: str) -> list[str]:
        """The other objects nobody holds: what oid may be set down on, or knock."""
        return [o for o in sorted(self._objects) if o != oid and self._holding.get(o) is None]

    def _resting_boxes(self, oid: str):
        """The boxes of `_resting_ids`, upright: centre, rotation and half extents."""
        for other in self._resting_ids(oid):
            half = np.array(self._objects[other].size, dtype=np.float64) / 2
            yield np.array(self._positions[other], dtype=np.float64), np.eye(3), half

    def _hand_full(self, actor: str, oid: str) -> str | None:
        """Why the actor cannot take oid: every agent has one hand (the robot's gripper, a
        person's hand), as in the SAPIEN world, which takes oid only while it holds nothing else."""
        other = [o for o in sorted(self._objects) if o != oid and self._holds(actor, o)]
        return f"I am already holding the {self._noun(other[0])}" if other else None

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
        if predicate == "places" and len(args) == 1:
            return args[0] in self._agents and self._agents[args[0]].can_place
        if predicate == "reachable" and len(args) == 2:
            return args[0] in self._agents and args[1] in self._objects and self._reachable(args[0], args[1])
        return False
