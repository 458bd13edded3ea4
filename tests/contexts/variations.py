"""Seeded variations of the seed-001 rubble scenario (parameters: rubble_variations.toml).

`variation(seed)` draws one: a layout (where the person, the rubble, the signs and spare rubble
lie), how many demonstrations, a tutor fault, a reproduction scene with rubble the tutor never
used, an unreachable victim, a weak priming strength and a goal name the robot does not know.

Two ways to run one:
* `KinematicTeleop` drives the engine in-process with the kinematic 2-D world of the experiment
  (`studies.rubble.world`): tutor_command inputs and one RFID read-out (percepts) per tick;
* `session_files` writes a session script and a rubble scene file for `teachbus run --scene
  <scene> --script <script>` (the SAPIEN rubble world, over the bus adapter):

    PYTHONPATH=. .venv/bin/python -c "from pathlib import Path; from tests.contexts.variations import *; \
        print(session_files(variation(105), Path('runs/v105')))"
    teachbus run --scene runs/v105/rubble_105.toml --script runs/v105/rubble_105.txt
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from engine import app
from engine.contexts import subsystem as contexts
from engine.contexts.actions import GO_TO, GRIP, NEAR_M, PrimitiveCall
from engine.contexts.carrying import entity
from studies.rubble.experiment import ALL_RUBBLE, GOAL, HUMANS, REPORT_GOAL
from engine.contexts.rfid import seeded_reader
from studies.rubble.world import World, make_world, tick
from engine.settings import Settings
from schemas import inputs
from schemas.terms import pred

PARAMS_FILE = Path(__file__).with_name("rubble_variations.toml")
PARAMS = tomllib.loads(PARAMS_FILE.read_text())
CONTEXTS = ("Find Human", "Get Rubble", "Move Rubble")
REPORT_CONTEXTS = ("Find Victim", "Report Victim")
# Faults in which a second tutor shows every other demonstration: "disagree" names the contexts
# otherwise, "other_place" takes the rubble to the red sign.
SECOND_TUTOR = ("disagree", "other_place")


def words(name: str) -> str:
    """A name as one tutor-command argument ("Find Human" -> Find_Human)."""
    return name.replace(" ", "_")


@dataclass(frozen=True)
class Layout:
    """One scene: the person who hands over the rubble, where every tagged thing lies."""

    human: str
    rubble: str
    positions: dict[str, tuple[float, float]]
    spares: tuple[str, ...] = ()  # rubble lying near the person that nobody hands over


@dataclass(frozen=True)
class Variation:
    """Everything one seed draws (see the module's docstring)."""

    seed: int
    fault: str
    demos: tuple[Layout, ...]  # of the rubble goal, in the order the tutor shows them
    victims: tuple[Layout, ...]  # of "Report the Victim" (rubble: none handed over)
    faulty: int  # which demonstration of the rubble goal the fault is in (0-based)
    reproduction: Layout  # rubble the tutor never used
    unreachable: Layout  # the victim too far away to find
    priming: float
    unknown_goal: str
    other_names: tuple[str, ...] = ()

    @property
    def unused_rubble(self) -> str:
        return self.reproduction.rubble


def _uniform(rng: np.random.Generator, pair) -> float:
    return float(rng.uniform(float(pair[0]), float(pair[1])))


def _integer(rng: np.random.Generator, pair) -> int:
    return int(rng.integers(int(pair[0]), int(pair[1]) + 1))


def _polar(x: float, y: float, r: float, theta: float) -> tuple[float, float]:
    return (x + r * math.cos(theta), y + r * math.sin(theta))


def layout(rng: np.random.Generator, human: str, rubble: str | None, spares: int,
           person_m: float | None = None) -> Layout:
    """A seeded scene around `human` (see the [layout] ranges); `rubble` lies at their feet."""
    p = PARAMS["layout"]
    theta = float(rng.uniform(0.0, 2.0 * math.pi))
    hx, hy = _polar(0.0, 0.0, person_m if person_m is not None else _uniform(rng, p["person_m"]), theta)
    pos = {human: (hx, hy)}
    if rubble is not None:
        pos[rubble] = _polar(hx, hy, _uniform(rng, p["rubble_at_feet_m"]), theta + math.pi + float(rng.uniform(-0.8, 0.8)))
    pos["Safe Sign"] = _polar(hx, hy, _uniform(rng, p["safe_sign_m"]), theta + float(rng.uniform(-0.7, 0.7)))
    pos["Red Sign"] = _polar(0.0, 0.0, _uniform(rng, p["red_sign_m"]), theta + math.pi + float(rng.uniform(-0.8, 0.8)))
    free = [r for r in ALL_RUBBLE if r not in pos]
    chosen = tuple(sorted(free[int(k)] for k in rng.permutation(len(free))[:spares]))
    for name in chosen:
        pos[name] = _polar(hx, hy, _uniform(rng, p["spare_at_m"]), float(rng.uniform(0.0, 2.0 * math.pi)))
    fx, fy = p["far"]
    for k, name in enumerate(n for n in HUMANS + ALL_RUBBLE if n not in pos):
        pos[name] = (float(fx) + 3.0 * k, float(fy))
    return Layout(human=human, rubble=rubble or "", positions=pos, spares=chosen)


def variation(seed: int) -> Variation:
    """The variation of `seed` (a seed of [sets] seeds, or any other)."""
    rng = np.random.default_rng(seed)
    tutor, layout_p, inference_p = PARAMS["tutor"], PARAMS["layout"], PARAMS["inference"]
    faults = tutor["faults"]
    fault = faults[seed % len(faults)]
    n = _integer(rng, tutor["demos"])
    human = HUMANS[int(rng.integers(len(HUMANS)))]
    teaching = [r for r in ALL_RUBBLE if r != "Concrete"]
    rubble = teaching[int(rng.integers(len(teaching)))]
    # The seed's protocol: the same person and rubble in every demonstration, the places drawn once.
    scene = layout(rng, human, rubble, _integer(rng, layout_p["spare_rubble"]))
    demos = tuple(scene for _ in range(n))
    victim = HUMANS[int(rng.integers(len(HUMANS)))]
    victims = tuple(layout(rng, victim, None, 0) for _ in range(int(tutor["competing_demos"])))
    unused_ones = [r for r in ALL_RUBBLE if r != rubble]  # concrete, or another the tutor never handed over
    unused = unused_ones[int(rng.integers(len(unused_ones)))]
    other = HUMANS[int(rng.integers(len(HUMANS)))]
    reproduction = layout(rng, other, unused, _integer(rng, layout_p["spare_rubble"]))
    unreachable = layout(rng, victim, None, 0, person_m=float(layout_p["unreachable_victim_m"]))
    unknown = inference_p["unknown_goals"]
    return Variation(seed=seed, fault=fault, demos=demos, victims=victims, faulty=int(rng.integers(n)),
                     reproduction=reproduction, unreachable=unreachable, priming=_uniform(rng, inference_p["weak_priming"]),
                     unknown_goal=unknown[int(rng.integers(len(unknown)))], other_names=tuple(tutor["other_names"]))


def variations() -> list[Variation]:
    """One variation per seed of the data file's [sets] seeds."""
    return [variation(int(s)) for s in PARAMS["sets"]["seeds"]]


# --- the kinematic world driving the engine ---------------------------------------------------
class KinematicTeleop:
    """The engine in-process, with the experiment's kinematic world as the sim: an RFID reader
    sending one `percepts` input per tick, tutors whose commands are `tutor_command` inputs (the
    tutor drives the world too: no adapter offers the primitives, so the engine only records)."""

    def __init__(self, seed: int, journal=None) -> None:
        self.engine = app.fresh_engine(Settings(), journal) if journal is not None else app.fresh_engine(Settings())
        self.read = seeded_reader(seed)
        self.tags_of = {node: tag for tag, node in contexts.semantic_network().tags.items()}
        self.world: World | None = None
        self._ids: dict[str, int] = {}
        self._reported: tuple[str, ...] = ()

    @property
    def time_ns(self) -> int:
        return self.world.time_ns if self.world is not None else 0

    def scene(self, scene: Layout, offers: bool = True, robot: tuple[float, float] = (0.0, 0.0)) -> None:
        """A fresh scene, a second after the last input."""
        start = self.engine.state["intake"].clock_ns + 1_000_000_000
        handed = ((scene.human, scene.rubble),) if offers and scene.rubble else ()
        self.world = make_world(scene.positions, robot=robot, offers=handed, time_ns=start)
        self.report()

    def report(self) -> None:
        """What the world sees its gripper hold, when that changed (an `observed` input, as a world
        adapter sends it): a fresh scene empties the gripper."""
        facts = () if self.world.holding is None else (pred("holding", "self", entity(self.world.holding)),)
        if facts != self._reported:
            self._reported = facts
            things = ("self",) + tuple(sorted(entity(b.name) for b in self.world.bodies))
            self.send("sim_kinematic", inputs.Observed(predicates=("holding",), things=things, facts=facts))

    def send(self, source: str, body) -> None:
        self._ids[source] = self._ids.get(source, 0) + 1
        self.engine.accept_input(inputs.Input(source=source, input_id=self._ids[source], time_ns=self.time_ns, body=body))

    def sense(self) -> None:
        """One read-out: each read tag placed at the robot plus its read distance towards the tag."""
        w = self.world
        tags = tuple(sorted((self.tags_of[b.name], (b.x, b.y)) for b in w.bodies if b.name in self.tags_of))
        where = dict(tags)
        objects = []
        for r in sorted(self.read((w.x, w.y), tags), key=lambda r: r.tag):
            x, y = where[r.tag]
            d = math.hypot(x - w.x, y - w.y)
            ux, uy = ((x - w.x) / d, (y - w.y) / d) if d > 1e-9 else (1.0, 0.0)
            pose = (round(w.x + ux * r.distance_m, 6), round(w.y + uy * r.distance_m, 6), 0.0, 1.0, 0.0, 0.0, 0.0)
            objects.append(inputs.ObjectPercept(id=r.tag, type="tag", colour="none", size=(0.05, 0.05, 0.01), pose=pose))
        robot = inputs.AgentPercept(id="self", kind="robot", name="Simon", pose=(w.x, w.y, 0.0, 1.0, 0.0, 0.0, 0.0))
        self.send(contexts.READER_SOURCE, inputs.Percepts(objects=tuple(objects), agents=(robot,)))

    def tutor(self, command: str, *args: str, source: str = "tutor") -> None:
        self.send(source, inputs.TutorCommand(command=command, args=tuple(args)))

    def say(self, speaker: str, text: str) -> None:
        self.send(speaker, inputs.Utterance(speaker=speaker, text=text))

    def run(self, call: PrimitiveCall | None, done, max_ticks: int = 400) -> bool:
        for _ in range(max_ticks):
            if done():
                return True
            self.world = tick(self.world, call)
            self.report()
            self.sense()
        return bool(done())

    def drive(self, x: float, y: float, stop_m: float = 0.8, near_m: float = NEAR_M) -> bool:
        return self.run(PrimitiveCall(GO_TO, x=x, y=y, stop_m=stop_m),
                        lambda: math.hypot(x - self.world.x, y - self.world.y) <= max(near_m, stop_m + 1e-6))

    def go_to(self, name: str, source: str = "tutor") -> bool:
        """`go_to <name>`: the tutor drives the robot until it is near."""
        self.tutor("go_to", words(name), source=source)
        b = self.world.body(name)
        return self.drive(b.x, b.y)

    def go_to_point(self, x: float, y: float, source: str = "tutor") -> bool:
        self.tutor("go_to", f"{x:.3f}", f"{y:.3f}", source=source)
        return self.drive(x, y, stop_m=0.0, near_m=0.05)

    def grip(self, name: str, source: str = "tutor") -> bool:
        self.tutor("grip", words(name), source=source)
        return self.run(PrimitiveCall(GRIP, obj=name, close=True), lambda: self.world.holding == name)

    def release(self, source: str = "tutor") -> None:
        held = self.world.holding
        self.tutor("release", source=source)
        self.world = tick(self.world, PrimitiveCall(GRIP, obj=held, close=False))
        self.report()
        self.sense()

    @property
    def journal(self):
        return self.engine.journal


def demonstrate(t: KinematicTeleop, scene: Layout, *, names: tuple[str, ...] = CONTEXTS, cut_short: bool = False,
                undo: bool = False, source: str = "tutor", to: str = "Safe Sign") -> None:
    """One tele-operated demonstration of the rubble goal, the rubble taken `to` a sign. `cut_short`:
    the tutor ends it as soon as the robot holds the rubble; `undo`: on the way to the safe sign the
    tutor drives towards the red sign and back, and lets the rubble go halfway and grips it again
    (wrong steps undone)."""
    t.scene(scene)
    t.tutor("demonstrate", words(GOAL), source=source)
    t.sense()
    t.tutor("context", words(names[0]), source=source)
    assert t.go_to(scene.human, source=source)
    t.tutor("context", words(names[1]), source=source)
    assert t.grip(scene.rubble, source=source)
    if cut_short:
        t.tutor("end", source=source)
        return
    t.tutor("context", words(names[2]), source=source)
    if undo:
        sx, sy = t.world.body("Safe Sign").x, t.world.body("Safe Sign").y
        rx, ry = t.world.body("Red Sign").x, t.world.body("Red Sign").y
        x, y = t.world.x, t.world.y
        assert t.go_to_point(x + 0.3 * (rx - x), y + 0.3 * (ry - y), source=source)  # the wrong way ...
        assert t.go_to_point(x + 0.5 * (sx - x), y + 0.5 * (sy - y), source=source)  # ... and back on the way
        t.release(source=source)  # let go too early ...
        assert t.grip(scene.rubble, source=source)  # ... and picked up again
    assert t.go_to(to, source=source)
    t.release(source=source)
    t.tutor("end", source=source)


def demonstrate_report(t: KinematicTeleop, scene: Layout) -> None:
    """One demonstration of "Report the Victim": find the victim, then report at the red sign."""
    t.scene(scene, offers=False)
    t.tutor("demonstrate", words(REPORT_GOAL))
    t.sense()
    t.tutor("context", words(REPORT_CONTEXTS[0]))
    assert t.go_to(scene.human)
    t.tutor("context", words(REPORT_CONTEXTS[1]))
    assert t.go_to("Red Sign")
    t.tutor("end")


def teach(v: Variation, journal=None) -> KinematicTeleop:
    """Every demonstration of `v` with its fault, then `@tutor learn`."""
    t = KinematicTeleop(v.seed, journal)
    rubble = list(v.demos)
    if v.fault == "one_fewer":
        rubble = rubble[:-1]
    plan: list[tuple[str, int]] = [("rubble", k) for k in range(len(rubble))]
    victims = list(range(len(v.victims) - (1 if v.fault == "one_fewer" else 0)))
    plan += [("victim", k) for k in victims]
    if v.fault == "reorder":  # the goals' demonstrations interleaved, in a seeded order
        rng = np.random.default_rng([v.seed, 7])
        plan = [plan[int(i)] for i in rng.permutation(len(plan))]
    for kind, k in plan:
        if kind == "victim":
            demonstrate_report(t, v.victims[k])
            continue
        faulty = k == v.faulty
        second = v.fault in SECOND_TUTOR and k % 2 == 1  # a second tutor shows every other one
        demonstrate(t, rubble[k], cut_short=faulty and v.fault == "cut_short", undo=faulty and v.fault == "undo",
                    names=v.other_names if second and v.fault == "disagree" else CONTEXTS,
                    to="Red Sign" if second and v.fault == "other_place" else "Safe Sign",
                    source="tutor2" if second else "tutor")
    t.tutor("learn")
    return t


# --- session scripts for the SAPIEN rubble world -------------------------------------------
RUBBLE_SCENE = Path(__file__).resolve().parents[2] / "adapters" / "sim" / "scenes" / "rubble.toml"
REQUEST = "Take the rubble from the human"


def scene_text(scene: Layout, ids: dict[str, str]) -> str:
    """The rubble scene file with `scene`'s places and its person handing over its rubble."""
    blocks = RUBBLE_SCENE.read_text().split("\n[[")
    out = [blocks[0]]
    for block in blocks[1:]:
        if block.startswith("offers]]"):
            block = (f'offers]]\nperson = "{ids[scene.human]}"\nobject = "{ids[scene.rubble]}"\n')
        else:
            name = next((line.split("=", 1)[1].strip().strip('"') for line in block.splitlines()
                         if line.startswith("name =")), None)
            if name in scene.positions:
                x, y = scene.positions[name]
                block = "\n".join(f"pose = [{x:.3f}, {y:.3f}]" if line.startswith("pose =") else line
                                  for line in block.splitlines()) + "\n"
        out.append(block)
    return "\n[[".join(out)


def script_text(v: Variation, far_xy: tuple[float, float]) -> str:
    """The session of `v` as `@tutor` lines: its rubble demonstrations with the fault (a second
    tutor's, for SECOND_TUTOR, as the same tutor's words), learning, the explicit request, a
    goal it does not know, then the request again with the robot driven far from everyone."""
    scene = v.demos[0]
    demos = v.demos[:-1] if v.fault == "one_fewer" else v.demos
    lines = [f"# generated by tests/contexts/variations.py: seed {v.seed}, fault {v.fault}", ""]
    for k in range(len(demos)):
        faulty = k == v.faulty
        second = v.fault in SECOND_TUTOR and k % 2 == 1
        names = v.other_names if second and v.fault == "disagree" else CONTEXTS
        place = "Red_Sign" if second and v.fault == "other_place" else "Safe_Sign"
        lines += [f"# demonstration {k + 1}", f"@tutor demonstrate {words(GOAL)}", f"@tutor context {words(names[0])}",
                  f"@tutor go_to {scene.human}", f"@tutor context {words(names[1])}", f"@tutor grip {scene.rubble}"]
        if not (faulty and v.fault == "cut_short"):
            lines.append(f"@tutor context {words(names[2])}")
            if faulty and v.fault == "undo":
                (hx, hy), (sx, sy) = scene.positions[scene.human], scene.positions["Safe Sign"]
                lines += [f"@tutor go_to {(hx + sx) / 2:.3f} {(hy + sy) / 2:.3f}", "@tutor release",
                          f"@tutor grip {scene.rubble}"]
            lines += [f"@tutor go_to {place}", "@tutor release"]
        lines += ["@tutor end", "@scene reset", ""]
    lines += ["@tutor learn", f"human: {REQUEST}", f"@tutor pursue {words(v.unknown_goal)}",
              f"@tutor go_to {far_xy[0]:.3f} {far_xy[1]:.3f}", f"human: {REQUEST}", ""]
    return "\n".join(lines)


def session_files(v: Variation, directory: Path) -> tuple[Path, Path]:
    """Write `v`'s scene and script into `directory`: (scene file, script file)."""
    from adapters.sim.rubble import load_rubble_scene

    ids = {t.name: t.id for t in load_rubble_scene(RUBBLE_SCENE).things()}
    scene = v.demos[0]
    hx, hy = scene.positions[scene.human]
    d = math.hypot(hx, hy) or 1.0
    far = (-hx / d * 20.0, -hy / d * 20.0)  # 20 m from the start, away from the person
    directory.mkdir(parents=True, exist_ok=True)
    scene_path, script_path = directory / f"rubble_{v.seed}.toml", directory / f"rubble_{v.seed}.txt"
    scene_path.write_text(scene_text(scene, ids))
    script_path.write_text(script_text(v, far))
    return scene_path, script_path
