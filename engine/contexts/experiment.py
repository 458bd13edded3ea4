"""The rubble experiment: teach "Take the Rubble from Human" by demonstration, then reproduce it primed with concrete."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Callable

import numpy as np

from engine.contexts import execution, inference
from engine.contexts.actions import GO_TO, GRIP, NEAR_M, PrimitiveCall, Seen, Situation
from engine.contexts.learning import (
    Command, LearningState, begin_demonstration, end_demonstration, initial_learning_state,
    learn_contexts, observe, record_command, to_json_state,
)
from engine.contexts.network import Network, NetworkState, activate, activation_of, initial_state, load_network
from engine.contexts.rfid import ReaderModel, read
from engine.contexts.world import TICK_NS, World, make_world, tag_positions, tick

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


def _percepts(net: Network, world: World, rng: np.random.Generator, reader: ReaderModel) -> tuple[tuple[str, float], ...]:
    tags_of = {v: k for k, v in net.tags.items()}
    reads = read((world.x, world.y), tag_positions(world, tags_of), rng, reader)
    return tuple(sorted((net.tags[r.tag], r.strength) for r in reads))


def _world_for(setup: DemoSetup, time_ns: int) -> World:
    pos = dict(setup.positions)
    if setup.bystander is not None:
        pos.setdefault(setup.bystander, (0.0, 0.0))
    return make_world(pos, offers=((setup.human, setup.rubble),), bystander=setup.bystander, time_ns=time_ns)


def demonstrate_goal(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                     reader: ReaderModel, time_ns: int) -> tuple[LearningState, World]:
    """The tutor tele-operates one demonstration: Find Human, Get Rubble, Move Rubble, release."""
    world = _world_for(setup, time_ns)
    state = begin_demonstration(net, state, GOAL, world.time_ns)

    def run(state: LearningState, world: World, label: str, call_of: Callable[[World], PrimitiveCall],
            done: Callable[[World], bool]) -> tuple[LearningState, World]:
        for _ in range(MAX_PHASE_TICKS):
            if done(world):
                return state, world
            call = call_of(world)
            state = record_command(state, Command(call=call, time_ns=world.time_ns, holding=world.holding is not None, context=label))
            world = tick(world, call)
            state = observe(net, state, dict(_percepts(net, world, rng, reader)), world.time_ns)
        raise RuntimeError(f"demonstration phase {label!r} did not finish")

    human, rubble = setup.human, setup.rubble
    state, world = run(state, world, "Find Human",
                       lambda w: PrimitiveCall(GO_TO, *_xy(w, human)), lambda w: w.distance(human) <= NEAR_M)
    state, world = run(state, world, "Get Rubble",
                       lambda w: PrimitiveCall(GRIP, obj=rubble, close=True), lambda w: w.holding == rubble)
    state, world = run(state, world, "Move Rubble",
                       lambda w: PrimitiveCall(GO_TO, *_xy(w, "Safe Sign")), lambda w: w.distance("Safe Sign") <= NEAR_M)
    release = PrimitiveCall(GRIP, obj=rubble, close=False)
    state = record_command(state, Command(call=release, time_ns=world.time_ns, holding=True))
    world = tick(world, release)
    return end_demonstration(state, world.time_ns), world


def demonstrate_red_sign(net: Network, state: LearningState, setup: DemoSetup, rng: np.random.Generator,
                         reader: ReaderModel, time_ns: int) -> tuple[LearningState, World]:
    """A second, competing goal: drive to the red sign (one context, Explore and Reach)."""
    world = _world_for(setup, time_ns)
    state = begin_demonstration(net, state, OTHER_GOAL, world.time_ns)
    for _ in range(MAX_PHASE_TICKS):
        if world.distance("Red Sign") <= NEAR_M:
            break
        call = PrimitiveCall(GO_TO, *_xy(world, "Red Sign"))
        state = record_command(state, Command(call=call, time_ns=world.time_ns, holding=False, context="Find Red Sign"))
        world = tick(world, call)
        state = observe(net, state, dict(_percepts(net, world, rng, reader)), world.time_ns)
    return end_demonstration(state, world.time_ns), world


def _xy(world: World, name: str) -> tuple[float, float]:
    b = world.body(name)
    return b.x, b.y


def situation_of(world: World, memory: dict[str, tuple[float, float, int]], delay_ns: int) -> Situation:
    """What the robot believes: objects read within the last `delay_ns` (one missed reading is bridged)."""
    seen = tuple(Seen(n, x, y) for n, (x, y, t) in sorted(memory.items()) if world.time_ns - t <= delay_ns)
    return Situation(x=world.x, y=world.y, holding=world.holding, seen=seen)


def reproduce(net: Network, state: LearningState, goal: str, world: World, network: NetworkState,
              rng: np.random.Generator, reader: ReaderModel, explicit: bool = False,
              max_ticks: int = MAX_RUN_TICKS) -> dict[str, Any]:
    """Carry out `goal` in the world until its contexts are done; returns the outcome."""
    memory: dict[str, tuple[float, float, int]] = {}

    def sense(world: World, network: NetworkState) -> NetworkState:
        reads = _percepts(net, world, rng, reader)
        for name, _ in reads:
            b = world.body(name)
            memory[name] = (b.x, b.y, world.time_ns)
        return activate(net, network, dict(reads), world.time_ns)

    network = sense(world, network)
    first = situation_of(world, memory, net.delay_ns)
    remaining = inference.pending_contexts(net, state, goal, first)
    g = next(x for x in state.goals if x.name == goal)
    skipped = [c for c in g.contexts if c not in remaining]
    ex = execution.start(goal, remaining)
    ticks = 0
    path = [(round(world.x, 3), round(world.y, 3))]
    while not ex.done and ticks < max_ticks:
        ex, call = execution.step(net, state, ex, situation_of(world, memory, net.delay_ns))
        if ex.done:
            break
        world = tick(world, call)
        network = sense(world, network)
        ticks += 1
        if ticks % 10 == 0:
            path.append((round(world.x, 3), round(world.y, 3)))
    return {
        "goal": goal,
        "explicit": explicit,
        "skipped": skipped,
        "completed": ex.done,
        "ticks": ticks,
        "time_s": ticks * TICK_NS / 1e9,
        "log": list(ex.log),
        "path": path,
        "final_world": _world_json(world),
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


def teach_rubble(demos: int = 4, seed: int = 0, progress: Progress = None, *,
                 setups: list[DemoSetup] | None = None, reader: ReaderModel = ReaderModel(),
                 ontology: str | None = None, other_goal: bool = True) -> Taught:
    """Demonstrate the rubble goal `demos` times (and two demonstrations of a competing goal), then learn."""
    say = progress or (lambda _msg: None)
    net = load_network(ontology)
    rng = np.random.default_rng(seed)
    plans = list(setups) if setups is not None else plan_demos(rng, demos)
    if len(plans) < 2:
        raise ValueError("context learning needs at least two demonstrations")
    sensor_rng = np.random.default_rng([seed, 1])
    state = initial_learning_state(net)
    t = 0
    for k, setup in enumerate(plans):
        state, world = demonstrate_goal(net, state, setup, sensor_rng, reader, t)
        t = world.time_ns + 1_000_000_000
        say(f"demonstration {k + 1}/{len(plans)}: {setup.human} hands over {setup.rubble}"
            + (f", {setup.bystander} in view throughout" if setup.bystander else ""))
    for k in range(2 if other_goal else 0):
        setup = plan_demos(rng, 1)[0]
        state, world = demonstrate_red_sign(net, state, setup, sensor_rng, reader, t)
        t = world.time_ns + 1_000_000_000
        say(f"demonstration {k + 1}/2 of {OTHER_GOAL!r}")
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
    at_sign = bool(run["completed"] and dist <= NEAR_M + 0.5 and run["final_world"]["holding"] is None)
    return {**run, "rubble": rubble, "rubble_to_safe_sign_m": dist, "rubble_at_safe_sign": at_sign}


def run_rubble(demos: int = 4, seed: int = 0, progress: Progress = None, *,
               setups: list[DemoSetup] | None = None, reader: ReaderModel = ReaderModel(),
               ontology: str | None = None) -> dict[str, Any]:
    """Teach the rubble goal from `demos` seeded demonstrations, then, primed with concrete, carry it out."""
    say = progress or (lambda _msg: None)
    taught = teach_rubble(demos, seed, progress, setups=setups, reader=reader, ontology=ontology)
    net, state, rng, t = taught.net, taught.state, taught.rng, taught.time_ns

    # Reproduction: a person (maybe never met) hands over a piece of concrete, never used in teaching.
    human = HUMANS[int(rng.integers(len(HUMANS)))]
    scene = DemoSetup(human=human, rubble="Concrete", positions=layout(rng, human, "Concrete"))
    world = _world_for(scene, t)
    fresh = initial_state(net, t)
    unprimed = inference.select_goal(net, state, fresh, t)
    primed_net = inference.prime(net, fresh, ["Concrete"], t)
    primed = inference.select_goal(net, state, primed_net, t)
    facilitated = inference.select_goal(net, state, fresh, t, inference.observe_act((), "Grab", t))
    say(f"primed with Concrete: selected {primed.goal!r}")
    outcome: dict[str, Any] = {"selected": primed.goal, "human": human, "rubble": "Concrete"}
    if primed.goal is not None:
        run = reproduce(net, state, primed.goal, world, primed_net, np.random.default_rng([seed, 2]), reader)
        outcome.update(rubble_outcome(run, "Concrete"))
        say(f"reproduction: {'rubble at the safe sign' if outcome['rubble_at_safe_sign'] else 'NOT completed'}"
            f" after {outcome['time_s']:.1f} s")
    return _json_safe({
        "seed": seed,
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
        out.append(f"OUTCOME  {o['goal']}: {'completed' if o['completed'] else 'not completed'} in {o['time_s']:.1f} s; "
                   f"{o['human']} handed over {o['rubble']}; rubble {o['rubble_to_safe_sign_m']:.2f} m from the safe sign"
                   f" -> {'AT the safe sign' if o['rubble_at_safe_sign'] else 'NOT at the safe sign'}")
        out.extend(f"  {line}" for line in o["log"])
    return "\n".join(out)
