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
import threading
import tomllib
from pathlib import Path
from typing import Any, Callable, NamedTuple

from adapters.client import AdapterClient
from schemas import codec, events, inputs
from schemas.terms import Predicate, try_parse_term

ADAPTER = "sim_rubble"
READ_RANGE_M = 4.0

PRIMITIVES = (
    inputs.PrimitiveSpec(name="goToLocation", args=("?actor", "?place"), effects=("at(?actor,?place)",)),
    inputs.PrimitiveSpec(name="grip", args=("?actor", "?object"), effects=("holding(?actor,?object)",)),
    inputs.PrimitiveSpec(name="release", args=("?actor", "?object"), effects=("not(holding(?actor,?object))",)),
)
OBSERVERS = ("at(?x,?y)", "holding(?x,?y)")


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


class Watch(NamedTuple):
    request_id: int
    predicate: Predicate
    negated: bool
    mode: str  # now | until | while
    deadline_ns: int


class RubbleAdapter:
    """Wraps an `adapters.sim.rubble.RubbleWorld`; all bus traffic goes through `client`."""

    def __init__(self, world, client: AdapterClient, read: Callable | None = None,
                 steps_per_period: int | None = None) -> None:
        self.world = world
        self.client = client
        self.read = read or exact_reader()
        self.steps_per_period = steps_per_period or world.control_steps
        self._lock = threading.Lock()
        self._requests: list[bytes] = []
        self._running: dict[int, int] = {}  # world handle -> request id
        self._watches: dict[int, Watch] = {}

    # --- bus -----------------------------------------------------------------------------
    def start(self) -> None:
        for kind in ("action", "observe", "cancel"):
            self.client.on(kind, self._queue)
        self.client.send_and_wait(self.capabilities(), time_ns=self.world.time_ns)

    def _queue(self, payload: bytes) -> None:
        with self._lock:
            self._requests.append(payload)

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

    # --- one control period --------------------------------------------------------------
    def period(self) -> inputs.Ack:
        """Step, report, read the tags, tick; then take the requests that came before the tick's ack."""
        self.world.step(self.steps_per_period)
        now = self.world.time_ns
        for body in self._finished_actions() + self._answered_watches(now):
            self.client.send(body, time_ns=now)
        self.client.send(self.percepts(), time_ns=now)
        ack = self.client.send_and_wait(inputs.Tick(), time_ns=now)
        self.apply_requests()
        return ack

    def apply_requests(self) -> None:
        """Take the requests that arrived, in order: start actions, register observers, drop what
        was cancelled."""
        with self._lock:
            requests, self._requests = self._requests, []
        for payload in requests:
            try:
                event = codec.decode_event(payload)
            except Exception:  # noqa: BLE001 - an effect we cannot read is dropped, the engine times out
                continue
            if isinstance(event, events.ActionRequested) and event.adapter == ADAPTER:
                if event.request_id not in self._running.values():
                    handle = self.world.start(event.actor, event.name, list(event.args))
                    self._running[handle] = event.request_id
            elif isinstance(event, events.ObservationRequested) and event.adapter == ADAPTER:
                self._watch(event)
            elif isinstance(event, events.ObservationCancelled):
                self._watches.pop(event.request_id, None)
            elif isinstance(event, events.ActionCancelled):
                for handle, rid in sorted(self._running.items()):
                    if rid == event.request_id:
                        self.world.cancel(handle)
                        del self._running[handle]

    def settled(self) -> bool:
        """Every request that arrived is registered and no waiting observer already holds (the
        runner takes a script's next line only then)."""
        self.apply_requests()
        return all(w.mode == "while" or not self._holds(w) for w in self._watches.values())

    def start_body_action(self, actor: str, primitive: str, args: tuple[str, ...]) -> int:
        """A script's '@<agent> ...' line: `@scene reset`, or a body action of the robot."""
        return self.world.start(actor, primitive, list(args))

    def _finished_actions(self) -> list[inputs.Body]:
        out: list[inputs.Body] = []
        for handle in sorted(self._running):
            result = self.world.result(handle)
            if result is not None:
                out.append(inputs.ActionResult(request_id=self._running.pop(handle), ok=result.ok, reason=result.reason))
        return out

    # --- observers -----------------------------------------------------------------------
    def _watch(self, request: events.ObservationRequested) -> None:
        term = try_parse_term(request.predicate)
        negated = isinstance(term, Predicate) and term.name == "not" and term.arity == 1
        inner = term.args[0] if negated else term
        if not isinstance(inner, Predicate):
            self.client.send(inputs.ObservationResult(request_id=request.request_id, holds=False), time_ns=self.world.time_ns)
            return
        self._watches[request.request_id] = Watch(request.request_id, inner, negated, request.mode, request.deadline_ns)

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
        return bool(self.world.observe(w.predicate.name, [str(a) for a in w.predicate.args])) != w.negated

    # --- percepts ------------------------------------------------------------------------
    def _robot_pose(self) -> tuple[float, ...]:
        return self.world.percepts_body(()).agents[0].pose

    def percepts(self) -> inputs.Percepts:
        """One RFID read-out, with the robot's base pose."""
        return self.world.percepts_body(self.read(self.world.robot_xy, self.world.tag_positions()))
