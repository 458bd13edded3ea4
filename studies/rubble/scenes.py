"""The scenes of the rubble study (seed 001, IV-V): who hands over which rubble where, in each
demonstration of each protocol, and the competing goals' scenes. Seeded with numpy only; the
library run (`studies.rubble.experiment`) and the run through the engine
(`studies.rubble.through_engine`) lay out the same scenes from the same seed."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

GOAL = "Take the Rubble from Human"
OTHER_GOAL = "Inspect Red Sign"
REPORT_GOAL = "Report the Victim"  # its second context, "Report Victim", competes with "Get Rubble" (seed Fig. 9)
HUMANS = ("David", "John", "Kate", "Mary")
TEACHING_RUBBLE = ("Brick", "Stone1", "Stone2")
ALL_RUBBLE = ("Brick", "Concrete", "Stone1", "Stone2")
# seed: every demonstration "with the same person and objects" (John, Stone1), as the seed ran
# it; varied: a seeded person and rubble per demonstration.
PROTOCOLS = ("seed", "varied")
SEED_HUMAN, SEED_RUBBLE = "John", "Stone1"  # "John picks up a piece of stone (Stone1)" (seed 001, IV)
SEED_VICTIM = "Kate"  # the victim of the competing goal's demonstrations (the seed names none)


@dataclass(frozen=True)
class DemoSetup:
    """One demonstration's scene: who hands over which rubble, where everything is, any bystander."""

    human: str
    rubble: str
    positions: dict[str, tuple[float, float]] = field(default_factory=dict)
    bystander: str | None = None
    offers: bool = True  # the person hands the rubble over (False: a victim, who lies still)
    robot: tuple[float, float] = (0.0, 0.0)  # where the robot starts


# How far the person lies from the robot's start and the safe sign from the person (metres, a
# guess): beyond the reader's range (4 m), so the tutor explores. The robot's top speed
# (world.SPEED_M_S) is what these need to keep the seed's pace: the farthest person reached
# (within NEAR_M) in 27 read-outs, the farthest sign in 23 from within NEAR_M of the person.
PERSON_M = (5.5, 7.0)
SAFE_SIGN_M = (5.0, 6.5)


def layout(rng: np.random.Generator, human: str, rubble: str) -> dict[str, tuple[float, float]]:
    """Seeded positions: the person PERSON_M away with the rubble at their feet, the safe sign
    SAFE_SIGN_M beyond, the red sign behind."""
    theta = float(rng.uniform(0.0, 2.0 * math.pi))
    dh = float(rng.uniform(*PERSON_M))
    hx, hy = dh * math.cos(theta), dh * math.sin(theta)
    back = theta + math.pi + float(rng.uniform(-0.8, 0.8))
    rx, ry = hx + 0.5 * math.cos(back), hy + 0.5 * math.sin(back)
    away = theta + float(rng.uniform(-0.7, 0.7))
    ds = float(rng.uniform(*SAFE_SIGN_M))
    sx, sy = hx + ds * math.cos(away), hy + ds * math.sin(away)
    behind = theta + math.pi + float(rng.uniform(-0.8, 0.8))
    dr = float(rng.uniform(5.5, 7.5))
    pos = {human: (hx, hy), rubble: (rx, ry), "Safe Sign": (sx, sy), "Red Sign": (dr * math.cos(behind), dr * math.sin(behind))}
    # Everyone and everything else is far away, out of the reader's range.
    spare = [n for n in HUMANS + ALL_RUBBLE if n not in pos]
    for k, name in enumerate(spare):
        pos[name] = (40.0 + 3.0 * k, 40.0)
    return pos


def plan_demos(rng: np.random.Generator, demos: int, protocol: str = "varied") -> list[DemoSetup]:
    """The demonstrations' scenes. "seed": one seeded scene, the same person (John), rubble
    (Stone1) and places in every demonstration, only the reader's noise differing; "varied": a
    seeded person, (teaching) rubble and layout per demonstration."""
    if protocol not in PROTOCOLS:
        raise ValueError(f"unknown protocol {protocol!r} (one of {', '.join(PROTOCOLS)})")
    if protocol == "seed":
        same = DemoSetup(human=SEED_HUMAN, rubble=SEED_RUBBLE, positions=layout(rng, SEED_HUMAN, SEED_RUBBLE))
        return [same] * demos
    plans = []
    for _ in range(demos):
        human = HUMANS[int(rng.integers(len(HUMANS)))]
        rubble = TEACHING_RUBBLE[int(rng.integers(len(TEACHING_RUBBLE)))]
        plans.append(DemoSetup(human=human, rubble=rubble, positions=layout(rng, human, rubble)))
    return plans


def victim_setup(rng: np.random.Generator, protocol: str = "varied") -> DemoSetup:
    """A scene of the competing goal: a person lying still (no rubble near them, nothing offered)."""
    victim = SEED_VICTIM if protocol == "seed" else HUMANS[int(rng.integers(len(HUMANS)))]
    positions = layout(rng, victim, "Concrete")
    positions["Concrete"] = (40.0 + 3.0 * len(positions), 40.0)  # out of the reader's range
    return DemoSetup(human=victim, rubble="Concrete", positions=positions, offers=False)


def competing_scenes(rng: np.random.Generator, protocol: str = "varied") -> tuple[list[DemoSetup], list[DemoSetup]]:
    """The scenes of the competing goals' two demonstrations each: Inspect Red Sign's, then Report
    the Victim's. The seed's protocol shows each goal twice in one scene; the varied one in two
    (its first victim scene drawn and not shown, as the study has always drawn them)."""
    signs = plan_demos(rng, 2, protocol)
    victim = victim_setup(rng, protocol)
    victims = [victim if protocol == "seed" else victim_setup(rng, protocol) for _ in range(2)]
    return signs, victims


def reproduction_scene(rng: np.random.Generator) -> DemoSetup:
    """The reproduction's scene: a person (maybe never met) holds out a piece of concrete, never
    used in teaching."""
    human = HUMANS[int(rng.integers(len(HUMANS)))]
    return DemoSetup(human=human, rubble="Concrete", positions=layout(rng, human, "Concrete"))


EXPLICIT_START_M = 0.8  # the explicit run starts the robot this far short of the person


def explicit_scene(scene: DemoSetup) -> DemoSetup:
    """The explicit run's scene: `scene` with the robot EXPLICIT_START_M short of the person, on
    the way from the start, so Find Human already holds."""
    hx, hy = scene.positions[scene.human]
    d = math.hypot(hx, hy) or 1.0
    robot = (hx - EXPLICIT_START_M * hx / d, hy - EXPLICIT_START_M * hy / d)
    return DemoSetup(human=scene.human, rubble=scene.rubble, positions=scene.positions, robot=robot)
