"""The floor of the seed 002 tables through the engine: every perfect demonstration taught as a
journaled session, what the robot learned read from its journal.

A perfect demonstration carries out each step exactly as the task file says (at its distance, no
hand noise, no bump, no extra move), on every side a teacher may choose for its "next to" steps and,
for a task whose steps may come in either order, in both orders (cleanup: 3 x 3 sides x 2 orders,
door: 1). Each is said and done as the study's teacher does it (`studies.teachers.spoken`: "I want to
teach you to ...", "I am moving an object", `@human placeObject`, "Did you see that, Simon?",
"That's it ...") to an engine with the task's relation alphabet, on the kinematic tabletop of the
task's scene (`sessions.journaled_session`). From the journal: the learned goal
(`task_demonstration_ended.goal`), each move's objectives (`task_move_observed`) and the table after
the demonstration (the last percepts). `experiment` measures the floor on these.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

from engine.settings import Settings
from schemas import events, inputs
from schemas.tasks import Relation
from studies.tasks import spec as task_spec
from studies.teachers.model import step_target
from studies.teachers.spoken import Conversation
from studies.transparency import scenes


@dataclass(frozen=True)
class Way:
    """One perfect demonstration: the side of each step (in the task file's order) and the order of the steps."""

    sides: tuple[str, ...]
    order: tuple[int, ...]


@dataclass(frozen=True)
class Demonstrated:
    """What the engine learned from one perfect demonstration, read from its journal."""

    way: Way
    goal: tuple[Relation, ...]  # the learned goal, unclarified
    objectives: tuple[tuple[Relation, ...], ...]  # each move's, in the order made
    table: dict[str, tuple[float, float, float]]  # every object's position after the demonstration


def ways(spec: task_spec.TaskSpec) -> list[Way]:
    """Every perfect demonstration of a task, the steps' first sides in their file's order first."""
    orders = [tuple(range(len(spec.steps)))]
    if len(spec.steps) > 1 and all(s.target is None for s in spec.steps):
        orders.append(orders[0][::-1])
    return [Way(sides, order) for sides in itertools.product(*[s.sides or ("",) for s in spec.steps]) for order in orders]


def _place(obj: str, x: float, y: float) -> str:
    return f"@human placeObject {obj} {x:.6f},{y:.6f}"


def perfect_lines(spec: task_spec.TaskSpec, way: Way):
    """The teacher's lines of one perfect demonstration, each decided on what was heard (the table as
    it is now: a step next to an object goes by where that object stands)."""
    heard = yield None
    heard = yield f"human: I want to teach you to {spec.phrase}"
    for i in way.order:
        step = spec.steps[i]
        heard = yield "human: I am moving an object"
        x, y = step_target(step, way.sides[i], step.distance, dict(heard.table))
        heard = yield _place(step.object, x, y)
        heard = yield "human: Did you see that, Simon?"
    yield f"human: That's it Simon, that's how you {spec.phrase}"
    return {}


def demonstrate(out_dir: Path, spec: task_spec.TaskSpec, index: int, way: Way) -> Demonstrated:
    """One perfect demonstration through the engine, journaled into `out_dir`."""
    from studies.transparency.sessions import journaled_session  # the engine's session: only where one runs

    scene = scenes.scene_for(spec, out_dir)
    log = Path(out_dir) / spec.name / f"perfect-{index:02d}.mcap"
    header = f"# Seed 002, {spec.name}: perfect demonstration {index} (sides {way.sides}, order {way.order})\n"
    records = journaled_session(log, Settings(relations=spec.relations), scene, f"seed 002, {spec.name}, floor {index}",
                                Conversation(perfect_lines(spec, way)), header)
    ended = [r for r in records if isinstance(r, events.TaskDemonstrationEnded)]
    percepts = [r.body for r in records if isinstance(r, inputs.Input) and isinstance(r.body, inputs.Percepts)
                and r.body.objects]
    table = {o.id: (o.pose[0], o.pose[1], o.pose[2]) for o in percepts[-1].objects} if percepts else {}
    return Demonstrated(way, tuple(ended[-1].goal) if ended else (),
                        tuple(tuple(r.objectives) for r in records if isinstance(r, events.TaskMoveObserved)), table)


def through_engine(out_dir: Path) -> Callable[[str], tuple[Demonstrated, ...]]:
    """The floor's runner for `experiment.run_experiment` (its `PerfectRunner`): every perfect
    demonstration of a task taught through the engine, journaled into `out_dir`/<task>/perfect-NN.mcap."""
    def perfect(task: str) -> tuple[Demonstrated, ...]:
        spec = task_spec.load_task(task)
        return tuple(demonstrate(Path(out_dir), spec, i, way) for i, way in enumerate(ways(spec)))

    return perfect
