"""The simulation on the bus: the robot's primitives and observers, percepts, and the clock.

The simulation is the clock and runs in lockstep with the engine (DESIGN.md, rule 4): each
control period it applies the requests that arrived, steps the world, reports what finished,
what it observed and what it sees, then sends a tick and waits until the engine has
acknowledged it. So the journal's order never depends on the network.
"""

from __future__ import annotations

import math
import threading
from typing import NamedTuple

import msgspec

from adapters.client import AdapterClient
from schemas import codec, events, inputs
from schemas.terms import Predicate, parse_term

ADAPTER = "sim"
MOVE_THRESHOLD_M = 0.04  # an object counts as moved in a direction past 4 cm
REST_M = 0.002  # ... once it moves less than this in a control period

# What each primitive brings about, as the goal manager will check it through our observers.
EFFECTS = {
    "findObject": ("visible(?object)",),
    "graspObject": ("touching(?actor,?object)", "holding(?actor,?object)"),
    "moveObject": ("moved(?actor,?object,?direction)",),
    "releaseObject": ("not(holding(?actor,?object))",),
    "look": (),
    "pointTo": (),
}
OBSERVERS = ("touching(?x,?y)", "holding(?x,?y)", "moved(?actor,?object,?direction)", "visible(?x)")


class Watch(NamedTuple):
    request_id: int
    predicate: Predicate
    negated: bool
    mode: str
    deadline_ns: int
    reference: tuple[float, float, float] | None  # pose an until-mode 'moved' counts from


def _direction_vector(direction: str, facing: float) -> tuple[float, float, float] | None:
    """A unit vector for 'up', 'forward', ... for an agent whose forward is at yaw `facing`."""
    if direction == "up":
        return (0.0, 0.0, 1.0)
    if direction == "down":
        return (0.0, 0.0, -1.0)
    angle = {"forward": 0.0, "left": math.pi / 2, "back": math.pi, "backward": math.pi, "right": -math.pi / 2}.get(direction)
    if angle is None:
        return None
    yaw = facing + angle
    return (math.cos(yaw), math.sin(yaw), 0.0)


class SimAdapter:
    """Wraps an `adapters.sim.world.World`; all bus traffic goes through `client`."""

    def __init__(self, world, client: AdapterClient, steps_per_period: int = 8) -> None:
        self.world = world
        self.client = client
        self.steps_per_period = steps_per_period
        self._lock = threading.Lock()
        self._requests: list[tuple[str, bytes]] = []
        self._running: dict[int, int] = {}  # world handle -> request id
        self._watches: dict[int, Watch] = {}
        self._move_start: dict[str, tuple[float, float, float]] = {}
        self._last_positions: dict[str, tuple[float, float, float]] = {}  # at the end of the last period
        self.facing = self._facings()

    # --- bus -----------------------------------------------------------------------------
    def start(self) -> None:
        for kind in ("action", "observe", "cancel"):
            self.client.on(kind, lambda payload, kind=kind: self._queue(kind, payload))
        self.client.send_and_wait(self.capabilities(), time_ns=self.world.time_ns)

    def _queue(self, kind: str, payload: bytes) -> None:
        with self._lock:
            self._requests.append((kind, payload))

    def capabilities(self) -> inputs.Capabilities:
        caps = self.world.capabilities()
        primitives = tuple(
            inputs.PrimitiveSpec(name=p.name, args=tuple(a if a.startswith("?") else f"?{a}" for a in _arg_names(p.args)),
                                 preconditions=tuple(getattr(p, "preconditions", ()) or ()),
                                 effects=EFFECTS.get(p.name, tuple(getattr(p, "effects", ()) or ())))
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

    # --- one control period --------------------------------------------------------------
    def period(self) -> inputs.Ack:
        """Step, report, tick; then take the requests that came before the tick's ack.

        Requests are taken after the ack, not before the step: everything the engine decided
        up to this tick (on any adapter's input, a teacher's utterance too) was published
        before this ack, on the subscription the ack came by, so it has all arrived."""
        self.world.step(self.steps_per_period)
        now = self.world.time_ns
        reports = self._finished_actions() + self._answered_watches(now)
        self._last_positions = {o.id: tuple(o.pose[:3]) for o in self.world.objects()}
        for body in reports:
            self.client.send(body, time_ns=now)
        self.client.send(self.percepts(), time_ns=now)
        ack = self.client.send_and_wait(inputs.Tick(), time_ns=now)
        self.apply_requests()
        return ack

    def apply_requests(self) -> None:
        """Take the requests that arrived: start actions, register observers (with the poses
        they count from), drop what was cancelled."""
        with self._lock:
            requests, self._requests = self._requests, []
        for kind, payload in requests:
            try:
                event = codec.decode_event(payload)
            except Exception:  # noqa: BLE001 - an effect we cannot read is dropped, the engine times out
                continue
            if event.__struct_config__.tag == "action_requested" and event.adapter == ADAPTER:
                self._start_action(event)
            elif event.__struct_config__.tag == "observation_requested" and event.adapter == ADAPTER:
                self._watch(event)
            elif isinstance(event, events.ObservationCancelled):
                self._watches.pop(event.request_id, None)
            elif isinstance(event, events.ActionCancelled):
                for handle, rid in list(self._running.items()):
                    if rid == event.request_id:
                        self.world.cancel(handle)
                        del self._running[handle]

    def settled(self) -> bool:
        """No observation is about to be answered: every request that arrived is registered and
        none of the waiting observers already holds. A script's next line waits for this, so the
        engine sees the effects of one line before the next one changes the world again."""
        self.apply_requests()
        return all(w.mode == "while" or not self._holds(w) for w in self._watches.values())

    def start_body_action(self, actor: str, primitive: str, args: tuple[str, ...]) -> int:
        """An agent's body acts (a script's '@human ...' line); returns the world's handle."""
        self._note_move(primitive, args)
        return self.world.start(actor, primitive, list(args))

    def _start_action(self, request: events.ActionRequested) -> None:
        self._note_move(request.name, request.args)
        handle = self.world.start(request.actor, request.name, list(request.args))
        self._running[handle] = request.request_id

    def _note_move(self, primitive: str, args: tuple[str, ...]) -> None:
        if primitive == "moveObject" and args:
            position = self._position(args[0])
            if position is not None:
                self._move_start[args[0]] = position

    def _finished_actions(self) -> list[inputs.Body]:
        out: list[inputs.Body] = []
        for handle in sorted(self._running):
            result = self.world.result(handle)
            if result is not None:
                out.append(inputs.ActionResult(request_id=self._running.pop(handle), ok=result.ok, reason=result.reason))
        return out

    # --- observers -----------------------------------------------------------------------
    def _watch(self, request: events.ObservationRequested) -> None:
        term = parse_term(request.predicate)
        negated = isinstance(term, Predicate) and term.name == "not" and term.arity == 1
        inner = term.args[0] if negated else term
        if not isinstance(inner, Predicate):
            self.client.send(inputs.ObservationResult(request_id=request.request_id, holds=False), time_ns=self.world.time_ns)
            return
        reference = None
        if inner.name == "moved" and inner.arity == 3:
            obj = str(inner.args[1])
            reference = self._position(obj) if request.mode == "until" else self._move_start.get(obj)
        self._watches[request.request_id] = Watch(request.request_id, inner, negated, request.mode, request.deadline_ns, reference)

    def _answered_watches(self, now: int) -> list[inputs.Body]:
        out: list[inputs.Body] = []
        for rid in sorted(self._watches):
            w = self._watches[rid]
            holds = self._holds(w)
            answer: bool | None = None
            if w.mode == "now":
                answer = holds
            elif w.mode == "until":
                answer = True if holds else (False if w.deadline_ns and now >= w.deadline_ns else None)
            elif w.mode == "while" and not holds:
                answer = False
            if answer is not None:
                del self._watches[rid]
                out.append(inputs.ObservationResult(request_id=rid, holds=answer))
        return out

    def _holds(self, w: Watch) -> bool:
        args = [str(a) for a in w.predicate.args]
        if w.predicate.name == "moved":
            value = self._moved(args, w.reference)
        else:
            value = bool(self.world.observe(w.predicate.name, args))
        return value != w.negated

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
