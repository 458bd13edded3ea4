"""Seed 002's simulated teachers: their traits, drawn from a data file of named, sourced and
calibrated parameters (`teachers.toml`), and what they do with them: demonstrate a task's steps
with their own notion of "next to" and their hand's noise (`Table`, `intended`), judge where the
robot points with their own eyes (`looks_right`, `placement_judgement`, `demonstrates_again`), and
clarify what the robot says it learned (`Listener`, `understood`, `times_missed`). The library
run (`studies.transparency.experiment`) and the teacher who talks to the engine
(`studies.teachers.spoken`) both decide with it; it imports nothing of the engine."""

from __future__ import annotations

import math
import tomllib
from pathlib import Path

import msgspec
import numpy as np

from common.relation_forms import normalise, normalised
from common.relation_models import BOTTOM_OF, LEFT_OF, NEXT_TO, RIGHT_OF, TOP_OF
from schemas.tasks import AlsoConsider, Forget, GoalEdit, OnlyConsider, Relation
from studies.tasks import spec as task_spec

TEACHERS_PATH = Path(__file__).parent / "teachers.toml"
LONG_STATEMENT = 5  # a statement this long may leave goal relations out: the robot states at most five (clarify.SAID_AT_MOST)
_SIDES = {"right": (1.0, 0.0), "left": (-1.0, 0.0), "above": (0.0, 1.0), "below": (0.0, -1.0)}


def load_model(path: str | Path = TEACHERS_PATH) -> dict:
    """teachers.toml as {section: {parameter: value}} (numbers, or [low, high] ranges)."""
    data = tomllib.loads(Path(path).read_text())
    model = {"design": dict(data["design"])}
    for section in ("demonstration", "ntt", "tt"):
        model[section] = {name: entry["value"] for name, entry in data[section].items()}
    return model


def parameter_table(path: str | Path = TEACHERS_PATH) -> list[tuple[str, str, str, str]]:
    """(parameter, value, kind, reason) rows: kind is source, calibrated or guess."""
    data = tomllib.loads(Path(path).read_text())
    rows = []
    for section in ("demonstration", "ntt", "tt"):
        for name, entry in data[section].items():
            kind = next(k for k in ("source", "calibrated", "guess") if k in entry)
            rows.append((f"{section}.{name}", str(entry["value"]), kind, " ".join(entry[kind].split())))
    return rows


def with_parameters(model: dict, **changes: float) -> dict:
    """A copy of the model with some parameters replaced: with_parameters(m, tt__notice=1.0)."""
    out = {section: dict(values) for section, values in model.items()}
    for key, value in changes.items():
        section, name = key.split("__")
        if name not in out[section]:
            raise KeyError(f"no parameter {section}.{name}")
        out[section][name] = value
    return out


def _draw(value, rng: np.random.Generator) -> float:
    """A teacher's own value of a parameter: the number, or a uniform draw from [low, high]."""
    if isinstance(value, list):
        return float(rng.uniform(value[0], value[1]))
    return float(value)


class Teacher(msgspec.Struct, frozen=True):
    """One simulated participant (teachers.toml explains every trait)."""

    index: int
    next_to_distance: float
    placement_noise: float
    bump_rate: float
    extra_move_rate: float
    max_demonstrations: int
    judge_next_to: float
    judge_margin: float
    again_above: float  # demonstrates again when more than this share of the goal looked wrong
    notice: float
    give_up: float
    content: float  # moves on when a statement names every goal relation of the action
    patience: int
    misread: float
    wrong_forget: float
    re_add: float
    add_missing: float
    unknown_relation: float
    only_consider: float
    miss_rate: float
    repeats: int
    sides: tuple[str, ...] = ()  # per "next to" step, the side they put the object on


def make_teacher(index: int, spec: task_spec.TaskSpec, rng: np.random.Generator, model: dict | None = None) -> Teacher:
    """Draw a teacher's traits from the model."""
    model = model or load_model()
    demo, ntt, tt = model["demonstration"], model["ntt"], model["tt"]
    drawn = {name: _draw(value, rng) for part in (demo, ntt, tt) for name, value in part.items()}
    hard = rng.random() < drawn.pop("hard_to_recognise")
    hard_rate = drawn.pop("hard_miss_rate")
    if hard:
        drawn["miss_rate"] = hard_rate
    for name in ("max_demonstrations", "patience", "repeats"):
        drawn[name] = int(round(drawn[name]))
    sides = tuple(str(rng.choice(s.sides)) if s.sides else "" for s in spec.steps)
    return Teacher(index=index, sides=sides, **drawn)


# ---- the tabletop and demonstrating ----------------------------------------------------

class Table:
    """The kinematic tabletop: positions of the objects, heights kept."""

    def __init__(self, spec: task_spec.TaskSpec, positions: dict[str, tuple[float, float, float]]):
        self.spec = spec
        self.positions = dict(positions)

    def put(self, obj: str, x: float, y: float) -> None:
        z = self.positions[obj][2]
        self.positions[obj] = (float(np.clip(x, -0.9, 0.9)), float(np.clip(y, -0.6, 0.6)), z)

    def put_by_hand(self, obj: str, xy, teacher: Teacher, rng: np.random.Generator) -> None:
        self.put(obj, xy[0] + rng.normal(0, teacher.placement_noise), xy[1] + rng.normal(0, teacher.placement_noise))

    def nudge(self, obj: str, rng: np.random.Generator, lo: float, hi: float) -> None:
        r, theta = rng.uniform(lo, hi), rng.uniform(-math.pi, math.pi)
        x, y, _ = self.positions[obj]
        self.put(obj, x + r * math.cos(theta), y + r * math.sin(theta))


def rearranged(spec: task_spec.TaskSpec, rng: np.random.Generator, noise: float) -> dict:
    """The starting arrangement, as a person resets it by hand (movable objects jittered)."""
    out = {}
    for o in sorted(spec.objects, key=lambda o: o.id):
        x, y, z = o.position
        if not o.fixed and noise > 0:
            x, y = x + rng.normal(0, noise), y + rng.normal(0, noise)
        out[o.id] = (x, y, z)
    return out


def step_target(step: task_spec.Step, side: str, distance: float, positions: dict) -> tuple[float, float]:
    """Where a step puts its object: its target, or `distance` from the object it goes next to,
    on `side` (right when none is said)."""
    if step.target is not None:
        return step.target
    nx, ny = positions[step.near][:2]
    dx, dy = _SIDES[side or "right"]
    return nx + dx * distance, ny + dy * distance


def intended(step: task_spec.Step, teacher: Teacher, side: str, table: Table) -> tuple[float, float]:
    """Where the teacher means to put the step's object: its target, or next to by their own notion."""
    return step_target(step, side, teacher.next_to_distance, table.positions)


class Session(msgspec.Struct, frozen=True):
    """One teacher teaching one task in one condition."""

    condition: str  # "NTT" or "TT"
    distance: int
    demonstrations: int
    after_demonstrations: tuple[int, ...]  # task distance after each demonstration
    clarifications: int = 0  # recognised goal edits (TT)
    attempts: int = 0  # goal-edit utterances, recognised or not (TT)
    looked_wrong: bool = False  # NTT: the first execution looked wrong to the teacher
    wrong_share: float = 0.0  # NTT: the share of the goal's relations that looked wrong in the first execution
    # TT, figure 17: per action, (objectives, action distance) before and after each clarification
    curves: tuple[tuple[tuple[int, int], ...], ...] = ()


# ---- the teacher's own judgement ----------------------------------------------------------

def looks_right(teacher: Teacher, r: Relation, positions: dict) -> bool:
    """Whether relation r holds by the teacher's own spatial model."""
    dx = positions[r.a][0] - positions[r.b][0]
    dy = positions[r.a][1] - positions[r.b][1]
    m = teacher.judge_margin
    return {
        NEXT_TO: math.hypot(dx, dy) <= teacher.judge_next_to,
        LEFT_OF: dx < -m,
        RIGHT_OF: dx > m,
        TOP_OF: dy > m,
        BOTTOM_OF: dy < -m,
    }[r.name]


def placement_judgement(spec: task_spec.TaskSpec, teacher: Teacher, table: Table, obj: str,
                        where: tuple[float, float, float], to_come: set[str]) -> tuple[int, int]:
    """(wrong, judged): of obj's goal relations with objects already placed, how many the robot's
    pointed place would not give it, by the teacher's own eyes, and how many they judged. An
    object the task never moves is one wrong of one."""
    if obj not in {s.object for s in spec.steps}:
        return 1, 1  # the robot wants something moved that the task never moves
    seen = dict(table.positions)
    seen[obj] = where
    judged = [looks_right(teacher, r, seen) for r in spec.expert_goal()
              if obj in (r.a, r.b) and not ({r.a, r.b} - {obj}) & to_come]
    return judged.count(False), len(judged)


def never_placed(spec: task_spec.TaskSpec, to_come: set[str]) -> int:
    """Goal relations of the objects the robot never asked to be moved: all of them look wrong."""
    return sum(1 for r in spec.expert_goal() if {r.a, r.b} & to_come)


def wrong_share(wrong: int, judged: int) -> float:
    """The share of the goal's relations that looked wrong (0 when nothing was judged)."""
    return wrong / judged if judged else 0.0


def demonstrates_again(teacher: Teacher, share: float) -> bool:
    """The teacher's rule: show it again when more of the goal looked wrong than they let pass."""
    return share > teacher.again_above


# ---- clarifying ---------------------------------------------------------------------------

class Listener:
    """A TT teacher's reaction to what the robot says about one action."""

    def __init__(self, spec: task_spec.TaskSpec, teacher: Teacher, obj: str):
        self.expert = normalised(spec.expert_goal())
        self.obj = obj
        self.mine = sorted(r for r in self.expert if obj in (r.a, r.b))  # the goal for this object
        self.relevant = {obj} | {x for r in self.mine for x in (r.a, r.b)}
        self.teacher = teacher
        self.pending: list[GoalEdit] = []  # what they have decided to say next

    def _heard_as_wrong(self, said, rng) -> list[Relation]:
        """Each wrong objective is noticed with `notice`; each right one misread with `misread`."""
        return [r for r in said
                if (rng.random() < self.teacher.notice if normalise(r) not in self.expert
                    else rng.random() < self.teacher.misread)]

    def _forget_for(self, w: Relation, rng) -> GoalEdit:
        """The forget (and what follows it) that the teacher means to drop objective w with."""
        if self.obj in (w.a, w.b) and rng.random() < self.teacher.wrong_forget:
            return Forget(self.obj)  # a wrong forget: the action's own object, not the other
        unrelated = [x for x in (w.a, w.b) if x not in self.relevant]
        if unrelated:
            return Forget(unrelated[0])
        other = w.b if w.a == self.obj else w.a
        # A wrong relation between goal objects goes only with a forget; the goal relations
        # lost with it are put back (or not).
        if rng.random() < self.teacher.re_add:
            self.pending = [AlsoConsider(r) for r in self.mine
                            if other in (r.a, r.b) and r != normalise(w)]
        return Forget(other)

    def _add_missing(self, said, rng) -> GoalEdit | None:
        if len(said) >= LONG_STATEMENT or rng.random() >= self.teacher.add_missing:
            return None  # a long statement may leave things out; or they do not notice
        heard = normalised(said)
        missing = [r for r in self.mine if r not in heard]
        return AlsoConsider(missing[0]) if missing else None

    def heard_whole_goal(self, said: tuple[Relation, ...]) -> bool:
        """Whether the statement names every goal relation of this action (none for a stray move)."""
        return bool(self.mine) and set(self.mine) <= normalised(said)

    def respond(self, said: tuple[Relation, ...], rng: np.random.Generator) -> GoalEdit | None:
        """The next clarification, or None to move on."""
        if self.pending:
            return self.pending.pop(0)
        if self.heard_whole_goal(said) and rng.random() < self.teacher.content:
            return None  # they hear what they taught and let the rest be (7.4.2: "sufficient")
        wrong = self._heard_as_wrong(said, rng)
        if not wrong:
            return self._add_missing(said, rng)
        if not self.mine:  # the robot moves something the task never needed moved
            return Forget(self.obj)
        w = wrong[0]
        if self.obj not in (w.a, w.b) and rng.random() < self.teacher.only_consider:
            return OnlyConsider(self.obj)
        return self._forget_for(w, rng)


def understood(reply: GoalEdit, teacher: Teacher, rng: np.random.Generator) -> bool:
    """Recognised by the speech recogniser and within the robot's grammar, after repeats."""
    if isinstance(reply, AlsoConsider) and rng.random() < teacher.unknown_relation:
        return False  # a relation the robot has no model for: nothing can be added
    return True


def times_missed(teacher: Teacher, rng: np.random.Generator) -> tuple[int, bool]:
    """How often the recogniser misses one reply the teacher says again up to `repeats`
    times, and whether it was heard at last: one draw per saying."""
    for misses in range(1 + teacher.repeats):
        if rng.random() >= teacher.miss_rate:
            return misses, True
    return 1 + teacher.repeats, False
