"""The tabletop simulation on the bus: the robot's primitives and observers, percepts, and the clock.

A `LockstepAdapter` (see `adapters.lockstep`) around the SAPIEN world (`adapters.sim.world`)
or the kinematic tabletop (`adapters.tabletop`): both answer the same primitives. What this
adds to the world's own observers is `moved(actor, object, direction)`, in the actor's frame,
counted from where a move began and true once the move is over.
"""

from __future__ import annotations

import math

import msgspec

from adapters.client import AdapterClient
from adapters.lockstep import LockstepAdapter, Watch
from adapters.sim import reports
from schemas import events, inputs
from schemas.directions import split_degree
from schemas.terms import Predicate, pred

ADAPTER = "sim"
MOVE_THRESHOLD_M = 0.04  # an object counts as moved in a direction past 4 cm
REST_M = 0.002  # ... once it moves less than this in a control period

# What each primitive brings about, as the goal manager will check it through our observers.
EFFECTS = {
    "findObject": (pred("visible", "?actor", "?object"),),  # seen by the finder, or in its hand
    "graspObject": (pred("touching", "?actor", "?object"), pred("holding", "?actor", "?object")),
    "moveObject": (pred("moved", "?actor", "?object", "?direction"),),
    "releaseObject": (pred("not", pred("holding", "?actor", "?object")),),
    "look": (),
    "pointTo": (),
}
# `reachable` settles a grasp's precondition by observation (both worlds judge it: the robot's
# grasp planner, a person's arm's length), so a request out of reach is refused with that reason.
OBSERVERS = (pred("touching", "?x", "?y"), pred("holding", "?x", "?y"), pred("moved", "?actor", "?object", "?direction"),
             pred("visible", "?x"), pred("visible", "?x", "?y"), pred("reachable", "?x", "?y"), pred("places", "?x"))


def _direction_vector(direction: str, facing: float) -> tuple[float, float, float] | None:
    """A unit vector for 'up', 'forward', 'left_a_bit', ... for an agent whose forward is at yaw `facing`."""
    direction = split_degree(direction)[0]
    if direction == "up":
        return (0.0, 0.0, 1.0)
    if direction == "down":
        return (0.0, 0.0, -1.0)
    angle = {"forward": 0.0, "left": math.pi / 2, "back": math.pi, "backward": math.pi, "right": -math.pi / 2}.get(direction)
    if angle is None:
        return None
    yaw = facing + angle
    return (math.cos(yaw), math.sin(yaw), 0.0)


class SimAdapter(LockstepAdapter):
    """Wraps an `adapters.sim.world.World` or an `adapters.tabletop.TabletopWorld`."""

    name = ADAPTER

    def __init__(self, world, client: AdapterClient, steps_per_period: int = 8) -> None:
        super().__init__(world, client, steps_per_period)
        self._move_start: dict[str, tuple[float, float, float]] = {}
        self._last_positions: dict[str, tuple[float, float, float]] = {}  # at the end of the last period
        self._body_actions: dict[int, inputs.BodyAction] = {}  # world handle -> the action as it started
        self._reported: tuple[tuple[str, ...], ...] | None = None  # the facts last reported as observed (reports.observed_keys)
        self._failed_grasps: set[tuple[str, str]] = set()  # (agent, object) whose last grasp attempt failed
        self.facing = self._facings()

    def capabilities(self) -> inputs.Capabilities:
        caps = self.world.capabilities()
        primitives = tuple(
            inputs.PrimitiveSpec(name=p.name, args=tuple(a if a.startswith("?") else f"?{a}" for a in _arg_names(p.args)),
                                 preconditions=tuple(getattr(p, "preconditions", ()) or ()),
                                 effects=tuple(EFFECTS.get(p.name, getattr(p, "effects", ()) or ())))
            for p in caps.primitives
        )
        agents = tuple(self._agent_percepts())
        object_types = tuple(sorted({o.type for o in self.world.objects()}))
        colours = tuple(sorted({o.colour for o in self.world.objects()}))
        return inputs.Capabilities(
            adapter=ADAPTER,
            primitives=primitives,
            observers=tuple(inputs.ObserverSpec(predicate=o) for o in OBSERVERS),
            consultants=(inputs.ConsultantSpec(name="object", types=object_types, properties=colours),),
            agents=agents,
        )

    # --- moves ----------------------------------------------------------------------------
    def start_body_action(self, actor: str, primitive: str, args: tuple[str, ...]) -> int:
        """An agent's own action (a script's '@human ...' line), journaled as it starts and ends."""
        self._note_move(primitive, args)
        started = inputs.BodyAction(agent=actor, primitive=primitive, args=tuple(args))
        if primitive == "graspObject" and args:
            self._failed_grasps.discard((actor, args[0]))  # a new attempt
        self.client.send_and_wait(started, time_ns=self.world.time_ns)
        handle = super().start_body_action(actor, primitive, args)
        self._body_actions[handle] = started
        return handle

    def _finished_actions(self) -> list[inputs.Body]:
        out = super()._finished_actions()
        for handle in sorted(self._body_actions):
            result = self.world.result(handle)
            if result is not None:
                started = self._body_actions.pop(handle)
                out.append(msgspec.structs.replace(started, outcome="succeeded" if result.ok else "failed", reason=result.reason))
                if not result.ok and started.primitive == "graspObject" and started.args:
                    self._failed_grasps.add((started.agent, started.args[0]))
        return out

    def _answered_watches(self, now: int) -> list[inputs.Body]:
        """A grasp awaited of another agent whose last attempt at it failed is answered now, not
        at the deadline: the engine says so at once instead of waiting 30 s."""
        out: list[inputs.Body] = []
        for rid in sorted(self._watches):
            w = self._watches[rid]
            args = tuple(str(a) for a in w.predicate.args)
            if w.mode == "until" and not w.negated and w.predicate.name in ("touching", "holding") and args in self._failed_grasps:
                del self._watches[rid]
                out.append(inputs.ObservationResult(request_id=rid, holds=False))
        return out + super()._answered_watches(now)

    def _start_action(self, request: events.ActionRequested) -> None:
        self._note_move(request.name, request.args)
        super()._start_action(request)

    def _note_move(self, primitive: str, args: tuple[str, ...]) -> None:
        if primitive == "moveObject" and args:
            position = self._position(args[0])
            if position is not None:
                self._move_start[args[0]] = position

    def _reference(self, predicate: Predicate, mode: str) -> tuple[float, float, float] | None:
        """A 'moved' asked before the move counts from now; asked after it, from where it began."""
        if predicate.name != "moved" or predicate.arity != 3:
            return None
        obj = str(predicate.args[1])
        return self._position(obj) if mode == "until" else self._move_start.get(obj)

    def _after_reports(self) -> None:
        self._last_positions = {o.id: tuple(o.pose[:3]) for o in self.world.objects()}
        seen = reports.observed_keys(self.world)
        if seen != self._reported:  # beliefs follow the world: say what changed
            self._reported = seen
            self.client.send(inputs.Observed(predicates=reports.REPORTED, things=reports.things(self.world),
                                             facts=reports.as_facts(seen)), time_ns=self.world.time_ns)

    def _holds(self, w: Watch) -> bool:
        if w.predicate.name == "moved":
            return self._moved([str(a) for a in w.predicate.args], w.reference) != w.negated
        return super()._holds(w)

    def _moved(self, args: list[str], reference: tuple[float, float, float] | None) -> bool:
        actor, obj, direction = args
        now = self._position(obj)
        vector = _direction_vector(direction, self.facing.get(actor, 0.0))
        if now is None or reference is None or vector is None:
            return False
        shift = sum((n - r) * v for n, r, v in zip(now, reference, vector))
        before = self._last_positions.get(obj, now)
        at_rest = sum((n - b) ** 2 for n, b in zip(now, before)) < REST_M ** 2
        return shift >= MOVE_THRESHOLD_M and at_rest  # moved, and the move is over

    # --- percepts ------------------------------------------------------------------------
    def _position(self, object_id: str) -> tuple[float, float, float] | None:
        for o in self.world.objects():
            if o.id == object_id:
                return tuple(o.pose[:3])
        return None

    def _facings(self) -> dict[str, float]:
        """Each agent's forward direction (yaw), from the scene: agents face each other."""
        return {a.id: float(self.world.agent_yaw(a.id)) for a in self.world.agents()}

    def _agent_percepts(self) -> list[inputs.AgentPercept]:
        return [inputs.AgentPercept(id=a.id, kind=a.kind, name=a.name, pose=_pose7(a.pose)) for a in self.world.agents()]

    def percepts(self) -> inputs.Percepts:
        objects = tuple(
            inputs.ObjectPercept(id=o.id, type=o.type, colour=o.colour, size=tuple(float(x) for x in o.size), pose=_pose7(o.pose))
            for o in self.world.objects()
        )
        return inputs.Percepts(objects=objects, agents=tuple(self._with_links(a) for a in self._agent_percepts()))

    def _with_links(self, agent: inputs.AgentPercept) -> inputs.AgentPercept:
        """The robot's percept with its links' poses, where the world has an articulated robot
        (the SAPIEN world does; the kinematic tabletop has none)."""
        robot = getattr(self.world, "robot", None)
        if agent.kind != "robot" or robot is None or getattr(self.world, "robot_id", agent.id) != agent.id:
            return agent
        articulation = getattr(robot, "robot", None)
        links = []
        for link in getattr(articulation, "links", ()):
            pose = getattr(link, "entity_pose", None)
            if pose is not None:
                links.append(inputs.LinkPose(name=link.name, pose=_pose7(tuple(pose.p) + tuple(pose.q))))
        links = tuple(links)
        return msgspec.structs.replace(agent, links=links) if links else agent


def _pose7(pose) -> tuple[float, ...]:
    return tuple(round(float(x), 6) for x in pose)


def _arg_names(args) -> list[str]:
    """Primitive arguments as names, whether given as names or as (name, type) pairs."""
    return [a[0] if isinstance(a, (tuple, list)) else str(a) for a in args]
