"""The rubble experiment: teach "Take the Rubble from Human" by demonstration, then reproduce it primed with concrete."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

import numpy as np

from engine.contexts import execution, inference
from engine.contexts.actions import GO_TO, GRIP, NEAR_M, PrimitiveCall, Seen, Situation
from engine.contexts.learning import (
    Command, LearningState, begin_demonstration, end_demonstration, initial_learning_state,
    learn_contexts, observe, record_command, to_json_state,
)
from engine.contexts.network import Network, NetworkState, activate, activation_of, initial_state, load_network
from engine.contexts.rfid import ReaderModel, read
from engine.contexts.world import TICK_NS, World, make_world, tick

GOAL = "Take the Rubble from Human"
OTHER_GOAL = "Inspect Red Sign"
HUMANS = ("David", "John", "Kate", "Mary")
TEACHING_RUBBLE = ("Brick", "Stone1", "Stone2")
ALL_RUBBLE = ("Brick", "Concrete", "Stone1", "Stone2")
MAX_PHASE_TICKS = 400
MAX_RUN_TICKS = 3000

Progress = Callable[[str], None] | None


@dataclass(frozen=True)
class DemoSetup:
    """One demonstration's scene: who hands over which rubble, where everything is, any bystander."""

    human: str
    rubble: str
    positions: dict[str, tuple[float, float]] = field(default_factory=dict)
    bystander: str | None = None


def layout(rng: np.random.Generator, human: str, rubble: str) -> dict[str, tuple[float, float]]:
    """Seeded positions: the person 5.5-7 m away with the rubble at their feet, the safe sign beyond, the red sign behind."""
    theta = float(rng.uniform(0.0, 2.0 * math.pi))
    dh = float(rng.uniform(5.5, 7.0))
    hx, hy = dh * math.cos(theta), dh * math.sin(theta)
    back = theta + math.pi + float(rng.uniform(-0.8, 0.8))
    rx, ry = hx + 0.5 * math.cos(back), hy + 0.5 * math.sin(back)
    away = theta + float(rng.uniform(-0.7, 0.7))
    ds = float(rng.uniform(5.0, 6.5))
    sx, sy = hx + ds * math.cos(away), hy + ds * math.sin(away)
    behind = theta + math.pi + float(rng.uniform(-0.8, 0.8))
    dr = float(rng.uniform(5.5, 7.5))
    pos = {human: (hx, hy), rubble: (rx, ry), "Safe Sign": (sx, sy), "Red Sign": (dr * math.cos(behind), dr * math.sin(behind))}
    # Everyone and everything else is far away, out of the reader's range.
    spare = [n for n in HUMANS + ALL_RUBBLE if n not in pos]
    for k, name in enumerate(spare):
        pos[name] = (40.0 + 3.0 * k, 40.0)
    return pos


def plan_demos(rng: np.random.Generator, demos: int) -> list[DemoSetup]:
    """Vary which person, which (teaching) rubble and the positions, from the seeded generator."""
    plans = []
    for _ in range(demos):
        human = HUMANS[int(rng.integers(len(HUMANS)))]
        rubble = TEACHING_RUBBLE[int(rng.integers(len(TEACHING_RUBBLE)))]
        plans.append(DemoSetup(human=human, rubble=rubble, positions=layout(rng, human, rubble)))
    return plans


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
    """The pure kinematic world (`engine.contexts.world`) behind the Stage interface."""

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
    return make_world(pos, offers=((setup.human, setup.rubble),), bystander=setup.bystander, time_ns=time_ns)


def demonstrate_goal(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                     reader: ReaderModel, time_ns: int, stage_factory: StageFactory = kinematic_stage) -> tuple[LearningState, Stage]:
    """The tutor tele-operates one demonstration: Find Human, Get Rubble, Move Rubble, release."""
    stage = stage_factory(setup, time_ns)
    state = begin_demonstration(net, state, GOAL, stage.time_ns)

    def run(state: LearningState, label: str, call_of: Callable[[], PrimitiveCall], done: Callable[[], bool]) -> LearningState:
        for _ in range(MAX_PHASE_TICKS):
            if done():
                return state
            call = call_of()
            state = record_command(state, Command(call=call, time_ns=stage.time_ns, holding=stage.holding_name is not None, context=label))
            stage.act(call)
            state = observe(net, state, dict(_percepts(net, stage, rng, reader)), stage.time_ns)
        raise RuntimeError(f"demonstration phase {label!r} did not finish")

    human, rubble = setup.human, setup.rubble
    state = run(state, "Find Human", lambda: PrimitiveCall(GO_TO, *stage.bodies()[human]), lambda: _distance(stage, human) <= NEAR_M)
    state = run(state, "Get Rubble", lambda: PrimitiveCall(GRIP, obj=rubble, close=True), lambda: stage.holding_name == rubble)
    state = run(state, "Move Rubble", lambda: PrimitiveCall(GO_TO, *stage.bodies()["Safe Sign"]),
                lambda: _distance(stage, "Safe Sign") <= NEAR_M)
    release = PrimitiveCall(GRIP, obj=rubble, close=False)
    state = record_command(state, Command(call=release, time_ns=stage.time_ns, holding=True))
    stage.act(release)
    return end_demonstration(state, stage.time_ns), stage


def demonstrate_red_sign(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                         reader: ReaderModel, time_ns: int, stage_factory: StageFactory = kinematic_stage) -> tuple[LearningState, Stage]:
    """A second, competing goal: drive to the red sign (one context, Explore and Reach)."""
    stage = stage_factory(setup, time_ns)
    state = begin_demonstration(net, state, OTHER_GOAL, stage.time_ns)
    for _ in range(MAX_PHASE_TICKS):
        if _distance(stage, "Red Sign") <= NEAR_M:
            break
        call = PrimitiveCall(GO_TO, *stage.bodies()["Red Sign"])
        state = record_command(state, Command(call=call, time_ns=stage.time_ns, holding=False, context="Find Red Sign"))
        stage.act(call)
        state = observe(net, state, dict(_percepts(net, stage, rng, reader)), stage.time_ns)
    return end_demonstration(state, stage.time_ns), stage


def situation_of(stage: Stage, memory: dict[str, tuple[float, float, int]], delay_ns: int) -> Situation:
    """What the robot believes: objects read within the last `delay_ns` (one missed reading is bridged)."""
    now = stage.time_ns
    seen = tuple(Seen(n, x, y) for n, (x, y, t) in sorted(memory.items()) if now - t <= delay_ns)
    x, y = stage.robot_xy
    return Situation(x=x, y=y, holding=stage.holding_name, seen=seen)


def reproduce(net: Network, state: LearningState, goal: str, world: World | Stage, network: NetworkState,
              rng: np.random.Generator, reader: ReaderModel, explicit: bool = False,
              max_ticks: int = MAX_RUN_TICKS) -> dict[str, Any]:
    """Carry out `goal` in the world (kinematic or SAPIEN) until its contexts are done; returns the outcome."""
    stage = _as_stage(world)
    memory: dict[str, tuple[float, float, int]] = {}

    def sense(network: NetworkState) -> NetworkState:
        reads = _percepts(net, stage, rng, reader)
        where = stage.bodies()
        for name, _ in reads:
            x, y = where[name]
            memory[name] = (x, y, stage.time_ns)
        return activate(net, network, dict(reads), stage.time_ns)

    network = sense(network)
    first = situation_of(stage, memory, net.delay_ns)
    remaining = inference.pending_contexts(net, state, goal, first)
    g = next(x for x in state.goals if x.name == goal)
    skipped = [c for c in g.contexts if c not in remaining]
    ex = execution.start(goal, remaining)
    ticks = 0

    def here() -> tuple[float, float]:
        x, y = stage.robot_xy
        return (round(x, 3), round(y, 3))

    path = [here()]
    while not ex.done and ticks < max_ticks:
        ex, call = execution.step(net, state, ex, situation_of(stage, memory, net.delay_ns))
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
        "skipped": skipped,
        "completed": ex.done,
        "ticks": ticks,
        "time_s": ticks * TICK_NS / 1e9,
        "settled": settled,
        "log": list(ex.log),
        "path": path,
        "final_world": stage.snapshot(),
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
                 ontology: str | None = None, other_goal: bool = True,
                 stage_factory: StageFactory = kinematic_stage, advance: Advance = None,
                 total_steps: int | None = None) -> Taught:
    """Demonstrate the rubble goal `demos` times (and two demonstrations of a competing goal), then learn.

    The demonstrations run in the world `stage_factory` builds (kinematic 2-D by default)."""
    say = progress or (lambda _msg: None)
    net = load_network(ontology)
    rng = np.random.default_rng(seed)
    plans = list(setups) if setups is not None else plan_demos(rng, demos)
    if len(plans) < 2:
        raise ValueError("context learning needs at least two demonstrations")
    sensor_rng = np.random.default_rng([seed, 1])
    state = initial_learning_state(net)
    t = 0
    others = 2 if other_goal else 0
    total = total_steps or (len(plans) + others)
    done = 0
    for k, setup in enumerate(plans):
        state, stage = demonstrate_goal(net, state, setup, sensor_rng, reader, t, stage_factory)
        t = stage.time_ns + 1_000_000_000
        say(f"demonstration {k + 1}/{len(plans)}: {setup.human} hands over {setup.rubble}"
            + (f", {setup.bystander} in view throughout" if setup.bystander else ""))
        done += 1
        if advance is not None:
            advance(done, total)
    for k in range(others):
        setup = plan_demos(rng, 1)[0]
        state, stage = demonstrate_red_sign(net, state, setup, sensor_rng, reader, t, stage_factory)
        t = stage.time_ns + 1_000_000_000
        say(f"demonstration {k + 1}/2 of {OTHER_GOAL!r}")
        done += 1
        if advance is not None:
            advance(done, total)
    state, tables = learn_contexts(net, state)
    tables = [tb for tb in tables if tb["goal"] == GOAL] + [tb for tb in tables if tb["goal"] != GOAL]
    say("learned contexts: " + ", ".join(c.name for c in state.contexts))
    return Taught(net=net, state=state, tables=tables, setups=plans, rng=rng, time_ns=t)


def rubble_outcome(run: dict[str, Any], rubble: str) -> dict[str, Any]:
    """Add where the handed-over rubble ended relative to the safe sign."""
    final = run["final_world"]["bodies"]
    cx, cy = final[rubble]
    sx, sy = final["Safe Sign"]
    dist = round(math.hypot(cx - sx, cy - sy), 4)
    at_sign = bool(run["completed"] and dist <= NEAR_M + 0.5 and run["final_world"]["holding"] is None
                   and run.get("settled", True))
    return {**run, "rubble": rubble, "rubble_to_safe_sign_m": dist, "rubble_at_safe_sign": at_sign}


def run_rubble(demos: int = 4, seed: int = 0, progress: Progress = None, *,
               setups: list[DemoSetup] | None = None, reader: ReaderModel = ReaderModel(),
               ontology: str | None = None, learning_stage: StageFactory = kinematic_stage,
               reproduction_stage: StageFactory = kinematic_stage, advance: Advance = None) -> dict[str, Any]:
    """Teach the rubble goal from `demos` seeded demonstrations, then, primed with concrete, carry it out.

    `learning_stage` builds the world of each demonstration and `reproduction_stage` the world the
    selected goal is carried out in (both kinematic 2-D by default; the CLI passes the SAPIEN
    rubble world for the reproduction). `advance(done, total)` is told after each demonstration
    and after the reproduction."""
    say = progress or (lambda _msg: None)
    total = (len(setups) if setups is not None else demos) + 2 + 1
    taught = teach_rubble(demos, seed, progress, setups=setups, reader=reader, ontology=ontology,
                          stage_factory=learning_stage, advance=advance, total_steps=total)
    net, state, rng, t = taught.net, taught.state, taught.rng, taught.time_ns

    # Reproduction: a person (maybe never met) hands over a piece of concrete, never used in teaching.
    human = HUMANS[int(rng.integers(len(HUMANS)))]
    scene = DemoSetup(human=human, rubble="Concrete", positions=layout(rng, human, "Concrete"))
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
    if advance is not None:
        advance(total, total)
    return _json_safe({
        "seed": seed,
        "simulation": {"learning": _stage_kind(learning_stage, taught.setups[0], 0),
                       "reproduction": outcome.get("simulation", _stage_kind(reproduction_stage, scene, t))},
        "demos": [{"human": s.human, "rubble": s.rubble, "bystander": s.bystander,
                   "positions": {k: [round(v[0], 3), round(v[1], 3)] for k, v in sorted(s.positions.items())}}
                  for s in taught.setups],
        "tables": taught.tables,
        "state": to_json_state(state),
        "selection": {
            "unprimed": _selection_json(unprimed),
            "primed_with_concrete": _selection_json(primed),
            "facilitated_by_grab": _selection_json(facilitated),
        },
        "primed_activation": {k: round(v, 4) for k, v in activation_of(net, primed_net).items() if v > 0},
        "outcome": outcome,
    })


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


ROMAN = ("I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII")


def format_tables(result: dict[str, Any]) -> str:
    """Plain-text tables I-VI (per context: ANOVA values, then weights), goals and the outcome."""
    out: list[str] = []
    n = 0
    for tb in result["tables"]:
        title = tb["context"].upper()
        out.append(f"TABLE {ROMAN[n] if n < len(ROMAN) else n + 1}  \"{title}\" CONTEXT LEARNING VALUES  "
                   f"(goal {tb['goal']!r}, action {tb['action']!r}, samples {tb['samples']})")
        out.append(f"{'Node':<11}{'BG':>10}{'WG':>10}{'T':>10}{'BDF':>5}{'WDF':>5}{'TDF':>5}{'Cal. F':>11}{'F crit':>8}  kept")
        for r in tb["rows"]:
            f = r["F"] if isinstance(r["F"], str) else f"{r['F']:.4g}"
            out.append(f"{r['node']:<11} {r['BG']:>9.4g} {r['WG']:>9.4g} {r['T']:>9.4g}{r['BDF']:>5}{r['WDF']:>5}{r['TDF']:>5}"
                       f" {f:>10}{r['F_crit']:>8.4g}  {'yes' if r['kept'] else 'NO'}")
        out.append("")
        n += 1
        out.append(f"TABLE {ROMAN[n] if n < len(ROMAN) else n + 1}  \"{title}\" WEIGHT VALUES  (object of attention: {tb['attention']})")
        out.append(f"{'Node':<11}{'Weight':>8}")
        for r in tb["rows"]:
            out.append(f"{r['node']:<11}{r['weight']:>8.4f}" + ("" if r["kept"] else "  (disconnected)"))
        out.append("")
        n += 1
    out.append("GOALS")
    for g, seq in result["state"]["goals"].items():
        out.append(f"  {g}: {' -> '.join(seq)}")
    sel = result["selection"]
    out.append("")
    out.append(f"GOAL SELECTION  unprimed: {sel['unprimed']['goal']}   primed with Concrete: {sel['primed_with_concrete']['goal']}"
               f"   after observing Grab: {sel['facilitated_by_grab']['goal']}")
    for g, s in sel["primed_with_concrete"]["goal_scores"].items():
        out.append(f"  {g}: {s:.4f}")
    o = result["outcome"]
    out.append("")
    if o.get("selected") is None:
        out.append("OUTCOME  no goal selected")
    else:
        where = f" in the {o['simulation']} world" if o.get("simulation") else ""
        out.append(f"OUTCOME  {o['goal']}: {'completed' if o['completed'] else 'not completed'}{where} in {o['time_s']:.1f} s; "
                   f"{o['human']} handed over {o['rubble']}; rubble {o['rubble_to_safe_sign_m']:.2f} m from the safe sign"
                   f" -> {'AT the safe sign' if o['rubble_at_safe_sign'] else 'NOT at the safe sign'}")
        out.extend(f"  {line}" for line in o["log"])
    return "\n".join(out)
