"""The rubble experiment (seed 001, IV-V): teach "Take the Rubble from Human" by tele-operated
demonstrations, learn its contexts (tables I-VI, printed beside the seed's), reproduce it
primed with concrete, then ask for it explicitly beside a person.

The seed's protocol (the default) shows the same person and objects in every demonstration;
the tutor tele-operates "Explore and Reach" by exploring until the target is in range. The
competing goals "Inspect Red Sign" and "Report the Victim" are demonstrated twice each; the
latter's "Report Victim" competes with "Get Rubble" once a person is found (seed Fig. 9)."""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Protocol

import numpy as np

from engine.contexts import carrying, inference
from engine.contexts.actions import GO_TO, GRIP, NEAR_M, PrimitiveCall, Seen, Situation
from engine.contexts.carrying import stroll_waypoint
from engine.contexts.learning import (
    Command, LearningState, begin_demonstration, end_demonstration, initial_learning_state,
    learn_contexts, observe, record_command, to_json_state,
)
from engine.contexts.network import Network, NetworkState, activate, activation_of, initial_state, load_network
from engine.contexts.ontology import default_ontology_path
from engine.contexts.rfid import ReaderModel, read
from studies.rubble import diagnosis, execution
from studies.rubble.scenes import (  # noqa: F401 - the study's callers take the scenes here too
    ALL_RUBBLE, GOAL, HUMANS, OTHER_GOAL, PERSON_M, REPORT_GOAL, SAFE_SIGN_M, SEED_HUMAN, SEED_RUBBLE, DemoSetup,
    competing_scenes, explicit_scene, layout, plan_demos, reproduction_scene, victim_setup,
)
from studies.rubble.tables import SEED_TABLES, context_tables, seed_tables
from studies.rubble.world import GRIP_S, SPEED_M_S, TICK_NS, World, make_world, tick

MAX_PHASE_TICKS = 1500
# explore: the tutor explores until the target is read (seed 001, IV); direct: straight to it;
# paced: straight to it at the pace that takes the seed's read-outs per context (PACE_READOUTS).
TUTORS = ("explore", "direct", "paced")


def seed_readouts(path: Path = SEED_TABLES) -> dict[str, int]:
    """The seed's read-outs per demonstration of each context, (TDF + 1) / (BDF + 1) of its
    tables: 108 / 4 = 27 in Find Human (table I), 86 / 4 = 21.5 (22) in Get Rubble (table III),
    92 / 4 = 23 in Move Rubble (table V)."""
    out = {}
    for table in tomllib.loads(path.read_text())["table"]:
        bdf, tdf = next(iter(table["rows"].values()))[3:6:2]
        out[table["context"]] = round((tdf + 1) / (bdf + 1))
    return out


# The paced tutor takes the seed's read-outs in each context of its tables; a context the seed
# does not tabulate (the competing goals') their mean, 24.
PACE_READOUTS = seed_readouts()
DEFAULT_PACE = round(sum(PACE_READOUTS.values()) / len(PACE_READOUTS))
REQUEST = "Take the rubble from the human"  # the explicit request of the explicit run
MAX_RUN_TICKS = 3000

Progress = Callable[[str], None] | None


class Stage(Protocol):
    """A world the robot acts in, one control tick (TICK_NS) at a time: the kinematic 2-D world
    (`KinematicStage`) or the SAPIEN rubble world (`adapters.sim.rubble.RubbleWorld`, which has
    these members too; the engine does not import it: the CLI hands in a factory)."""

    kind: str

    @property
    def time_ns(self) -> int: ...

    @property
    def robot_xy(self) -> tuple[float, float]: ...

    @property
    def holding_name(self) -> str | None: ...

    def bodies(self) -> dict[str, tuple[float, float]]: ...  # network name -> ground position

    def act(self, call: PrimitiveCall | None) -> None: ...  # one control tick

    def settle(self, max_s: float = 5.0) -> bool: ...  # stand still until loose things rest

    def snapshot(self) -> dict[str, Any]: ...


StageFactory = Callable[["DemoSetup", int], Stage]  # (scene setup, start time) -> stage


class KinematicStage:
    """The pure kinematic world (`studies.rubble.world`) behind the Stage interface."""

    kind = "kinematic 2-D"

    def __init__(self, world: World) -> None:
        self.world = world

    @property
    def time_ns(self) -> int:
        return self.world.time_ns

    @property
    def robot_xy(self) -> tuple[float, float]:
        return (self.world.x, self.world.y)

    @property
    def holding_name(self) -> str | None:
        return self.world.holding

    def bodies(self) -> dict[str, tuple[float, float]]:
        return {b.name: (b.x, b.y) for b in self.world.bodies}

    def act(self, call: PrimitiveCall | None) -> None:
        self.world = tick(self.world, call)

    def settle(self, max_s: float = 5.0) -> bool:
        return True  # nothing falls in the kinematic world

    def snapshot(self) -> dict[str, Any]:
        return _world_json(self.world)


def kinematic_stage(setup: "DemoSetup", time_ns: int) -> KinematicStage:
    """The default StageFactory: the kinematic world laid out for `setup`."""
    return KinematicStage(_world_for(setup, time_ns))


kinematic_stage.kind = KinematicStage.kind  # type: ignore[attr-defined]


def _as_stage(world: World | Stage) -> Stage:
    return KinematicStage(world) if isinstance(world, World) else world


def _distance(stage: Stage, name: str) -> float:
    x, y = stage.bodies()[name]
    rx, ry = stage.robot_xy
    return math.hypot(x - rx, y - ry)


def _percepts(net: Network, stage: Stage, rng: np.random.Generator, reader: ReaderModel) -> tuple[tuple[str, float], ...]:
    tags_of = {v: k for k, v in net.tags.items()}
    tags = tuple(sorted((tags_of[n], xy) for n, xy in stage.bodies().items() if n in tags_of))
    reads = read(stage.robot_xy, tags, rng, reader)
    return tuple(sorted((net.tags[r.tag], r.strength) for r in reads))


def _world_for(setup: DemoSetup, time_ns: int) -> World:
    pos = dict(setup.positions)
    if setup.bystander is not None:
        pos.setdefault(setup.bystander, (0.0, 0.0))
    offers = ((setup.human, setup.rubble),) if setup.offers else ()
    return make_world(pos, robot=setup.robot, offers=offers, bystander=setup.bystander, time_ns=time_ns)


class Explorer:
    """How the tutor tele-operates "Explore and Reach" (seed 001, IV: "by executing Explore and Reach
    action frequently via tele-operation until detecting a human"): the robot's own square spiral
    (`carrying.stroll_waypoint`) from where the robot stands, until the target's tag has been
    read or is within the reader's nominal range (the tutor watches the robot's camera: a tag
    missed at the edge of the range does not send them round the spiral again); from then on
    straight to the target."""

    def __init__(self, stage: "Stage", target: str, direct: bool = False, sure_m: float = 4.0) -> None:
        self.stage, self.target, self.sure_m = stage, target, sure_m
        self.anchor = stage.robot_xy
        self.index = 0
        self.seen = direct  # a direct tutor drives straight to the target from the start

    def call(self) -> PrimitiveCall:
        if self.seen:
            return PrimitiveCall(GO_TO, *self.stage.bodies()[self.target])
        x, y = self.stage.robot_xy
        wx, wy = stroll_waypoint(self.anchor, self.index)
        if math.hypot(wx - x, wy - y) <= 0.2:
            self.index += 1
            wx, wy = stroll_waypoint(self.anchor, self.index)
        return PrimitiveCall(GO_TO, x=wx, y=wy, stop_m=0.0)

    def saw(self, reads: dict[str, float]) -> None:
        self.seen = self.seen or self.target in reads or _distance(self.stage, self.target) <= self.sure_m


class _Teleop:
    """One demonstration being tele-operated: each phase's commands recorded, each tick's read-out observed."""

    def __init__(self, net: Network, state: LearningState, stage: "Stage", rng: np.random.Generator,
                 reader: ReaderModel, tutor: str = "explore") -> None:
        if tutor not in TUTORS:
            raise ValueError(f"unknown tutor {tutor!r} (one of {', '.join(TUTORS)})")
        self.net, self.state, self.stage, self.rng, self.reader = net, state, stage, rng, reader
        self.direct = tutor in ("direct", "paced")
        self.paced = tutor == "paced"

    def phase(self, label: str, call_of: Callable[[], PrimitiveCall], done: Callable[[], bool],
              saw: Callable[[dict[str, float]], None] = lambda _reads: None) -> None:
        stage = self.stage
        for _ in range(MAX_PHASE_TICKS):
            if done():
                return
            call = call_of()
            self.state = record_command(self.state, Command(call=call, time_ns=stage.time_ns,
                                                            holding=stage.holding_name is not None, context=label))
            stage.act(call)
            reads = dict(_percepts(self.net, stage, self.rng, self.reader))
            saw(reads)
            self.state = observe(self.net, self.state, reads, stage.time_ns)
        raise RuntimeError(f"demonstration phase {label!r} did not finish")

    def explore_and_reach(self, label: str, target: str) -> None:
        reached = lambda: _distance(self.stage, target) <= NEAR_M  # noqa: E731
        if self.paced:
            self.phase(label, Pacer(self.stage, target, PACE_READOUTS.get(label, DEFAULT_PACE)).call, reached)
            return
        explorer = Explorer(self.stage, target, self.direct, self.reader.range_m)
        self.phase(label, explorer.call, reached, explorer.saw)

    def grab(self, label: str, rubble: str) -> None:
        """Grip the rubble the person holds out; a paced tutor presses grip (aimed at nothing yet,
        so the gripper does not close) until the context has lasted all but the grip's own read-outs."""
        stage, start = self.stage, self.stage.time_ns
        pace = PACE_READOUTS.get(label, DEFAULT_PACE)
        wait_ns = (pace - round(GRIP_S * 1e9 / TICK_NS)) * TICK_NS if self.paced else 0
        self.phase(label, lambda: PrimitiveCall(GRIP, obj=rubble if stage.time_ns - start >= wait_ns else None,
                                                close=True),
                   lambda: stage.holding_name == rubble)


class Pacer:
    """A tutor who drives straight to the target at the pace that reaches it (within NEAR_M) in
    `readouts` read-outs: each tick a waypoint the remaining way over the remaining read-outs
    ahead, never faster than the robot's top speed (then it takes longer)."""

    def __init__(self, stage: "Stage", target: str, readouts: int = DEFAULT_PACE) -> None:
        self.stage, self.target, self.readouts, self.ticks = stage, target, readouts, 0

    def call(self) -> PrimitiveCall:
        x, y = self.stage.robot_xy
        tx, ty = self.stage.bodies()[self.target]
        d = math.hypot(tx - x, ty - y)
        self.ticks += 1
        step = (d - NEAR_M + 0.01) / max(1, self.readouts - self.ticks + 1)  # within NEAR_M at the last
        if d == 0.0 or step >= SPEED_M_S * TICK_NS / 1e9:
            return PrimitiveCall(GO_TO, tx, ty)
        return PrimitiveCall(GO_TO, x=x + (tx - x) / d * step, y=y + (ty - y) / d * step, stop_m=0.0)


def demonstrate_goal(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                     reader: ReaderModel, time_ns: int, stage_factory: StageFactory = kinematic_stage,
                       tutor: str = "explore") -> tuple[LearningState, Stage]:
    """The tutor tele-operates one demonstration: Find Human (exploring until the person is read),
    Get Rubble, Move Rubble (exploring until the safe sign is read), release."""
    stage = stage_factory(setup, time_ns)
    teleop = _Teleop(net, begin_demonstration(net, state, GOAL, stage.time_ns), stage, rng, reader, tutor)
    rubble = setup.rubble
    teleop.explore_and_reach("Find Human", setup.human)
    teleop.grab("Get Rubble", rubble)
    teleop.explore_and_reach("Move Rubble", "Safe Sign")
    release = PrimitiveCall(GRIP, obj=rubble, close=False)
    state = record_command(teleop.state, Command(call=release, time_ns=stage.time_ns, holding=True))
    stage.act(release)
    return end_demonstration(state, stage.time_ns), stage


def demonstrate_red_sign(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                         reader: ReaderModel, time_ns: int, stage_factory: StageFactory = kinematic_stage,
                       tutor: str = "explore") -> tuple[LearningState, Stage]:
    """A second, competing goal: explore until the red sign is read, then drive to it (one context)."""
    stage = stage_factory(setup, time_ns)
    teleop = _Teleop(net, begin_demonstration(net, state, OTHER_GOAL, stage.time_ns), stage, rng, reader, tutor)
    teleop.explore_and_reach("Find Red Sign", "Red Sign")
    return end_demonstration(teleop.state, stage.time_ns), stage


def demonstrate_report(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                       reader: ReaderModel, time_ns: int, stage_factory: StageFactory = kinematic_stage,
                       tutor: str = "explore") -> tuple[LearningState, Stage]:
    """The goal whose "Report Victim" context competes with "Get Rubble" once a person is found
    (seed 001, V.A, Fig. 9): find the victim, then report at the red sign (named by the tutor, so a
    second Explore and Reach context)."""
    stage = stage_factory(setup, time_ns)
    teleop = _Teleop(net, begin_demonstration(net, state, REPORT_GOAL, stage.time_ns), stage, rng, reader, tutor)
    teleop.explore_and_reach("Find Victim", setup.human)
    # The tutor knows where victims are reported: straight there.
    teleop.phase("Report Victim", lambda: PrimitiveCall(GO_TO, *stage.bodies()["Red Sign"]),
                 lambda: _distance(stage, "Red Sign") <= NEAR_M)
    return end_demonstration(teleop.state, stage.time_ns), stage


def situation_of(stage: Stage, memory: dict[str, tuple[float, float, int]], delay_ns: int) -> Situation:
    """What the robot believes: objects read within the last `delay_ns` (one missed reading is bridged)."""
    now = stage.time_ns
    seen = tuple(Seen(n, x, y) for n, (x, y, t) in sorted(memory.items()) if now - t <= delay_ns)
    x, y = stage.robot_xy
    return Situation(x=x, y=y, holding=stage.holding_name, seen=seen)


def reproduce(net: Network, state: LearningState, goal: str, world: World | Stage, network: NetworkState,
              rng: np.random.Generator, reader: ReaderModel, explicit: bool = False,
              max_ticks: int = MAX_RUN_TICKS, look_ticks: int = 1) -> dict[str, Any]:
    """Carry out `goal` in the world (kinematic or SAPIEN) until its contexts are done; returns the outcome.

    The robot first reads `look_ticks` times standing still, then determines the goal's pending
    contexts (leading ones whose effect already holds are skipped). Every tick it re-checks the
    running context's conditions (`execution.step`); when a context ends, the contexts the
    network activates then are recorded in `transitions`, competitors from other goals included
    (seed 001, V.A: after Find Human, Get Rubble and Report Victim)."""
    stage = _as_stage(world)
    memory: dict[str, tuple[float, float, int]] = {}

    def sense(network: NetworkState) -> NetworkState:
        reads = _percepts(net, stage, rng, reader)
        where = stage.bodies()
        for name, _ in reads:
            x, y = where[name]
            memory[name] = (x, y, stage.time_ns)
        return activate(net, network, dict(reads), stage.time_ns)

    for k in range(max(1, look_ticks)):
        if k:
            stage.act(None)
        network = sense(network)
    first = situation_of(stage, memory, net.delay_ns)
    remaining = inference.pending_contexts(net, state, goal, first)
    g = next(x for x in state.goals if x.name == goal)
    skipped = [c for c in g.contexts if c not in remaining]
    ex = execution.start(goal, remaining, state)
    ticks = 0
    transitions: list[dict[str, Any]] = []

    def here() -> tuple[float, float]:
        x, y = stage.robot_xy
        return (round(x, 3), round(y, 3))

    path = [here()]
    while not ex.done and not ex.gave_up and ticks < max_ticks:
        before = ex.remaining
        ex, call = execution.step(net, state, ex, situation_of(stage, memory, net.delay_ns))
        if ex.remaining != before:
            transitions.append(_transition(net, state, g, before, ex.remaining, network, ticks))
        if ex.done:
            break
        stage.act(call)
        network = sense(network)
        ticks += 1
        if ticks % 10 == 0:
            path.append(here())
    settled = stage.settle()
    return {
        "goal": goal,
        "explicit": explicit,
        "simulation": stage.kind,
        "checked": list(g.contexts),
        "pending": list(remaining),
        "skipped": skipped,
        "completed": ex.done,
        "gave_up": "" if ex.done else (ex.gave_up or _why_not(net, state, ex, ticks)),
        "ticks": ticks,
        "condition_checks": ticks + 1,  # the running context's conditions, once per tick
        "time_s": ticks * TICK_NS / 1e9,
        "settled": settled,
        "transitions": transitions,
        "log": list(ex.log),
        "path": path,
        "final_world": stage.snapshot(),
    }


def _why_not(net: Network, state: LearningState, ex: execution.Execution, ticks: int) -> str:
    """Why a carrying out that ran out of time did not finish, in words."""
    context = next(c for c in state.contexts if c.name == ex.remaining[0])
    if ex.attention is None:
        found = carrying.looked_for(net, context.attention)
        return f"I could not carry out {context.name}: in {ticks * TICK_NS / 1e9:.0f} s I found {found}"
    return f"I could not carry out {context.name}: in {ticks * TICK_NS / 1e9:.0f} s I did not get {ex.attention} done"


def _transition(net: Network, state: LearningState, goal, before: tuple[str, ...], after: tuple[str, ...],
                network: NetworkState, tick_no: int) -> dict[str, Any]:
    """A context ended: which contexts the network activates now, and the one the goal takes next."""
    scores = inference.context_activation(net, state.contexts, network)
    ranked = sorted(scores.items(), key=lambda kv: (-kv[1], kv[0]))
    owner = {c: x.name for x in state.goals for c in x.contexts}
    done = before[: len(before) - len(after)]
    nxt = after[0] if after else None
    others = [c for c, v in ranked if v > 0.0 and c not in goal.contexts]
    return {
        "tick": tick_no,
        "done": list(done),
        "next": nxt,
        "activation": {c: round(v, 4) for c, v in ranked if v > 0.0},
        "goal_of": {c: owner.get(c) for c, v in ranked if v > 0.0},
        "competitor": others[0] if others else None,  # the most activated context of another goal
    }


def _world_json(world: World) -> dict[str, Any]:
    return {
        "robot": [round(world.x, 4), round(world.y, 4)],
        "holding": world.holding,
        "bodies": {b.name: [round(b.x, 4), round(b.y, 4)] for b in world.bodies},
    }


@dataclass(frozen=True)
class Taught:
    """What teaching produced: the network, the learning state, the tables, and where time and the seed stand."""

    net: Network
    state: LearningState
    tables: list[dict[str, Any]]
    setups: list[DemoSetup]
    rng: np.random.Generator
    time_ns: int


Advance = Callable[[int, int], None] | None  # (steps done, steps in all): demonstrations, then the reproduction


def teach_rubble(demos: int = 4, seed: int = 0, progress: Progress = None, *,
                 setups: list[DemoSetup] | None = None, reader: ReaderModel = ReaderModel(),
                 ontology: str | None = None, other_goal: bool = True, protocol: str = "seed",
                 tutor: str = "explore", stage_factory: StageFactory = kinematic_stage, advance: Advance = None,
                 total_steps: int | None = None) -> Taught:
    """Demonstrate the rubble goal `demos` times (`protocol`: see PROTOCOLS; `tutor`: see TUTORS) and, with
    `other_goal`, two demonstrations of each competing goal (Inspect Red Sign, Report the Victim),
    then learn.

    The demonstrations run in the world `stage_factory` builds (kinematic 2-D by default)."""
    say = progress or (lambda _msg: None)
    net = load_network(ontology)
    rng = np.random.default_rng(seed)
    plans = list(setups) if setups is not None else plan_demos(rng, demos, protocol)
    if len(plans) < 2:
        raise ValueError("context learning needs at least two demonstrations")
    sensor_rng = np.random.default_rng([seed, 1])
    state = initial_learning_state(net)
    t = 0
    others = OTHER_DEMOS if other_goal else 0
    total = total_steps or (len(plans) + others)
    done = 0

    def step(message: str) -> None:
        nonlocal done
        say(message)
        done += 1
        if advance is not None:
            advance(done, total)

    for k, setup in enumerate(plans):
        state, stage = demonstrate_goal(net, state, setup, sensor_rng, reader, t, stage_factory, tutor)
        t = stage.time_ns + 1_000_000_000
        step(f"demonstration {k + 1}/{len(plans)}: {setup.human} hands over {setup.rubble}"
             + (f", {setup.bystander} in view throughout" if setup.bystander else ""))
    if other_goal:
        # The seed's protocol shows each goal twice in one scene; the varied one in two.
        signs, victims = competing_scenes(rng, protocol)
        for k in range(2):
            state, stage = demonstrate_red_sign(net, state, signs[k], sensor_rng, reader, t, stage_factory, tutor)
            t = stage.time_ns + 1_000_000_000
            step(f"demonstration {k + 1}/2 of {OTHER_GOAL!r}")
        for k, setup in enumerate(victims):
            state, stage = demonstrate_report(net, state, setup, sensor_rng, reader, t, stage_factory, tutor)
            t = stage.time_ns + 1_000_000_000
            step(f"demonstration {k + 1}/2 of {REPORT_GOAL!r}: {setup.human} found, reported at the red sign")
    state, tables = learn_contexts(net, state)
    tables = [tb for tb in tables if tb["goal"] == GOAL] + [tb for tb in tables if tb["goal"] != GOAL]
    say("learned contexts: " + ", ".join(c.name for c in state.contexts))
    return Taught(net=net, state=state, tables=tables, setups=plans, rng=rng, time_ns=t)


OTHER_DEMOS = 4  # two of Inspect Red Sign, two of Report the Victim


def rubble_outcome(run: dict[str, Any], rubble: str) -> dict[str, Any]:
    """Add where the handed-over rubble ended relative to the safe sign."""
    final = run["final_world"]["bodies"]
    cx, cy = final[rubble]
    sx, sy = final["Safe Sign"]
    dist = round(math.hypot(cx - sx, cy - sy), 4)
    at_sign = bool(run["completed"] and dist <= NEAR_M + 0.5 and run["final_world"]["holding"] is None
                   and run.get("settled", True))
    return {**run, "rubble": rubble, "rubble_to_safe_sign_m": dist, "rubble_at_safe_sign": at_sign}


# The semantic networks of `--network`: None is the engine's own (ontology/rubble.toml).
NETWORKS = {"ours": None, "seed": str(default_ontology_path().with_name("rubble_seed.toml"))}


def run_rubble(demos: int = 4, seed: int = 0, progress: Progress = None, *,
               setups: list[DemoSetup] | None = None, reader: ReaderModel = ReaderModel(),
               ontology: str | None = None, network: str = "ours", protocol: str = "seed", tutor: str = "explore",
               learning_stage: StageFactory = kinematic_stage,
               reproduction_stage: StageFactory = kinematic_stage, advance: Advance = None) -> dict[str, Any]:
    """Teach the rubble goal from `demos` seeded demonstrations, then, primed with concrete, carry it out;
    then ask for it explicitly with the robot next to a person (Find Human is skipped).

    `network`: "ours" (the engine's, engine/contexts/ontology/rubble.toml) or "seed" (exactly the
    nodes of the seed's tables I-VI, rubble_seed.toml); `ontology` (a path) overrides it.
    `protocol` and `tutor`: see PROTOCOLS and TUTORS. `learning_stage` builds the world of each
    demonstration and `reproduction_stage` the world the primed goal is carried out in (both
    kinematic 2-D by default; the CLI passes the SAPIEN rubble world for the reproduction); the
    explicit run is kinematic. `advance(done, total)` is told after each demonstration and after
    the reproduction."""
    say = progress or (lambda _msg: None)
    total = (len(setups) if setups is not None else demos) + OTHER_DEMOS + 1
    if network not in NETWORKS:
        raise ValueError(f"no network {network!r} (networks: {', '.join(NETWORKS)})")
    ontology = ontology or NETWORKS[network]
    taught = teach_rubble(demos, seed, progress, setups=setups, reader=reader, ontology=ontology, protocol=protocol,
                          tutor=tutor, stage_factory=learning_stage, advance=advance, total_steps=total)
    net, state, rng, t = taught.net, taught.state, taught.rng, taught.time_ns

    # Reproduction: a person (maybe never met) hands over a piece of concrete, never used in teaching.
    scene = reproduction_scene(rng)
    human = scene.human
    fresh = initial_state(net, t)
    unprimed = inference.select_goal(net, state, fresh, t)
    primed_net = inference.prime(net, fresh, ["Concrete"], t)
    primed = inference.select_goal(net, state, primed_net, t)
    facilitated = inference.select_goal(net, state, fresh, t, inference.observe_act((), "Grab", t))
    say(f"primed with Concrete: selected {primed.goal!r}")
    outcome: dict[str, Any] = {"selected": primed.goal, "human": human, "rubble": "Concrete"}
    if primed.goal is not None:
        stage = reproduction_stage(scene, t)
        run = reproduce(net, state, primed.goal, stage, primed_net, np.random.default_rng([seed, 2]), reader)
        outcome.update(rubble_outcome(run, "Concrete"))
        say(f"reproduction ({stage.kind}): {'rubble at the safe sign' if outcome['rubble_at_safe_sign'] else 'NOT completed'}"
            f" after {outcome['time_s']:.1f} s")
    explicit = explicit_run(net, state, scene, t, np.random.default_rng([seed, 3]), reader)
    say(f"explicit {REQUEST!r}: {explicit.get('goal')!r}, skipped {explicit.get('skipped')}")
    if advance is not None:
        advance(total, total)
    return _json_safe({
        "seed": seed,
        "protocol": protocol,
        "tutor": tutor,
        "network": network if ontology == NETWORKS.get(network) else str(ontology),
        "simulation": {"learning": _stage_kind(learning_stage, taught.setups[0], 0),
                       "reproduction": outcome.get("simulation", _stage_kind(reproduction_stage, scene, t))},
        "demos": [{"human": s.human, "rubble": s.rubble, "bystander": s.bystander,
                   "positions": {k: [round(v[0], 3), round(v[1], 3)] for k, v in sorted(s.positions.items())}}
                  for s in taught.setups],
        "tables": taught.tables,
        "disconnected": diagnosis.disconnected_nodes(net, state, taught.tables),
        "seed_tables": seed_tables(),
        "state": to_json_state(state),
        "selection": {
            "unprimed": _selection_json(unprimed),
            "primed_with_concrete": _selection_json(primed),
            "facilitated_by_grab": _selection_json(facilitated),
        },
        "primed_activation": {k: round(v, 4) for k, v in activation_of(net, primed_net).items() if v > 0},
        "outcome": outcome,
        "explicit": explicit,
    })


def explicit_run(net: Network, state: LearningState, scene: DemoSetup, time_ns: int, rng: np.random.Generator,
                 reader: ReaderModel) -> dict[str, Any]:
    """Explicit goal determination (seed 001, V.B): the user asks for the goal (REQUEST) while the
    robot stands next to the person of `scene`; the goal's contexts are checked top-down and
    Find Human, already satisfied, is skipped. Carried out in the kinematic world."""
    goal = inference.goal_from_request(state, REQUEST)
    if goal is None:
        return {"request": REQUEST, "goal": None}
    near = explicit_scene(scene)
    robot = near.robot
    run = reproduce(net, state, goal, _world_for(near, time_ns), initial_state(net, time_ns), rng, reader,
                    explicit=True, look_ticks=3)
    return {"request": REQUEST, "robot_start": [round(robot[0], 3), round(robot[1], 3)],
            **rubble_outcome(run, scene.rubble)}


def _stage_kind(factory: StageFactory, setup: DemoSetup, t: int) -> str:
    kind = getattr(factory, "kind", None)
    return kind if isinstance(kind, str) else factory(setup, t).kind


def _json_safe(value: Any) -> Any:
    """Strict-JSON copy: tuples become lists, an infinite F (no within-group spread) becomes "inf"."""
    if isinstance(value, float) and not math.isfinite(value):
        return "inf" if value > 0 else ("-inf" if value < 0 else "nan")
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    return value


def _selection_json(sel: inference.Selection) -> dict[str, Any]:
    return {"goal": sel.goal, "context": sel.context,
            "goal_scores": {k: round(v, 6) for k, v in sel.goal_scores},
            "context_scores": {k: round(v, 6) for k, v in sel.context_scores}}


def format_tables(result: dict[str, Any]) -> str:
    """Plain-text tables I-VI (per context: ANOVA values, then weights) beside the seed's, the
    other goals' tables, goal selection (implicit and explicit) and the outcomes."""
    out: list[str] = []
    out.extend(context_tables(result["tables"], result.get("seed_tables", [])))
    out.append("GOALS")
    for g, seq in result["state"]["goals"].items():
        out.append(f"  {g}: {' -> '.join(seq)}")
    out.extend(diagnosis.format_disconnected(result.get("disconnected", [])))
    out.append("")
    sel = result["selection"]
    out.append("")
    out.append(f"GOAL SELECTION (implicit)  unprimed: {sel['unprimed']['goal']}   primed with Concrete: "
               f"{sel['primed_with_concrete']['goal']}   after observing Grab: {sel['facilitated_by_grab']['goal']}")
    for g, s in sel["primed_with_concrete"]["goal_scores"].items():
        out.append(f"  {g}: {s:.4f}")
    o = result["outcome"]
    out.append("")
    if o.get("selected") is None:
        out.append("OUTCOME  no goal selected")
    else:
        out.extend(_run_lines("OUTCOME", o))
    e = result.get("explicit")
    if e:
        out.append("")
        if e.get("goal") is None:
            out.append(f"EXPLICIT  {e['request']!r}: no learned goal")
        else:
            out.append(f"EXPLICIT  {e['request']!r} -> {e['goal']}, the robot starting at {e['robot_start']} "
                       f"beside {o.get('human', 'the person')}: checked top-down {' -> '.join(e['checked'])}; "
                       f"skipped (already satisfied): {', '.join(e['skipped']) or 'none'}; "
                       f"pending: {' -> '.join(e['pending']) or 'none'}")
            out.extend(_run_lines("  ", e))
    return "\n".join(out)


def _run_lines(title: str, o: dict[str, Any]) -> list[str]:
    """One carrying out: the result, each context's end with the contexts competing then, the log."""
    where = f" in the {o['simulation']} world" if o.get("simulation") else ""
    lines = [f"{title}  {o['goal']}: {'completed' if o['completed'] else 'not completed'}{where} in {o['time_s']:.1f} s "
             f"(conditions re-checked every tick: {o.get('condition_checks', o['ticks'])} checks); "
             f"{o.get('human', 'the person')} handed over {o['rubble']}; rubble {o['rubble_to_safe_sign_m']:.2f} m from "
             f"the safe sign -> {'AT the safe sign' if o['rubble_at_safe_sign'] else 'NOT at the safe sign'}"]
    if o.get("gave_up"):
        lines.append(f"    {o['gave_up']}")
    for t in o.get("transitions", []):
        top = ", ".join(f"{c} {v:.3f}" for c, v in list(t["activation"].items())[:4])
        lines.append(f"    after {', '.join(t['done'])}: next {t['next'] or '(goal done)'}; competing from another goal: "
                     f"{t['competitor'] or 'none'}; activation {top}")
    lines.extend(f"    {line}" for line in o["log"])
    return lines
