"""The study of chapter 7 with simulated teachers on a kinematic tabletop.

Each simulated teacher has their own placement noise, their own habit of bumping or
moving objects other than the one they mean to move, their own patience, diligence and
speech-recognition miss rate. Every teacher teaches each task's expert goal (table 3)
once in each mode:

* non-transparent (NTT): demonstrate, ask "Will you show me how to <task>?", place the
  objects where the robot points, and demonstrate again ("Let me show you again") when
  the result on the table is not what they were asked to teach (up to their limit);
* transparent (TT): demonstrate once, then during the robot's execution listen to the
  (at most five, sampled) objectives it states for each action and clarify about what it
  said: each wrong objective they hear they notice with their own diligence; they forget
  an object that has nothing to do with that action's goal (the moved object itself when
  the task never moves it), forget and re-add when a wrong relation is between goal
  objects, sometimes only consider the moved object when a stated objective is between
  other things, and also consider a goal relation missing from a statement short enough
  to be complete (under five objectives); they move on when they hear nothing wrong or
  their patience for new corrections ends (a forget-then-re-add begun is finished).
  Each utterance may go unrecognised (their miss rate), and is then said again.

The learned goal is scored against the expert goal with the distance of section 7.2.
Same task, teachers and seed → the same figures: one numpy Generator stream per teacher.
"""

from __future__ import annotations

import math
import warnings
from typing import Callable, Literal

import msgspec
import numpy as np
from scipy import stats

from engine.transparency import clarify, learning, placement, relations, world
from engine.transparency.distance import goal_distance, normalise, normalised
from engine.transparency.relations import Relation

Task = Literal["cleanup", "door"]
_TASK_CODE = {"cleanup": 1, "door": 2}
_SIDES = {"right": (1.0, 0.0), "left": (-1.0, 0.0), "above": (0.0, 1.0), "below": (0.0, -1.0)}


class Teacher(msgspec.Struct, frozen=True):
    """One simulated participant."""

    index: int
    placement_noise: float  # metres, per coordinate
    bump_rate: float  # chance a move also shifts another object
    extra_move_rate: float  # chance of moving some other object as an action of its own
    max_demonstrations: int  # NTT: how many times they will demonstrate at most
    patience: int  # TT: clarifications they will attempt per action
    diligence: float  # TT: chance they notice each wrong objective they hear
    only_consider_bias: float  # TT: chance they say "only consider" for an unrelated objective
    miss_rate: float  # chance an utterance of theirs is not recognised
    sides: tuple[str, ...] = ()  # per "next to" step, the side they put the object on


class TeacherRow(msgspec.Struct, frozen=True):
    """One teacher's outcome in one task."""

    teacher: int
    ntt_distance: int
    tt_distance: int
    ntt_demonstrations: int
    tt_clarifications: int
    tt_attempts: int


def make_teacher(index: int, spec: world.TaskSpec, rng: np.random.Generator) -> Teacher:
    """Draw a teacher's traits."""
    sides = tuple(str(rng.choice(s.sides)) if s.sides else "" for s in spec.steps)
    return Teacher(
        index=index,
        placement_noise=float(rng.uniform(0.005, 0.025)),
        bump_rate=float(rng.uniform(0.05, 0.35)),
        extra_move_rate=float(rng.uniform(0.0, 0.15)),
        max_demonstrations=int(rng.integers(2, 4)),
        patience=int(rng.integers(3, 9)),
        diligence=float(rng.uniform(0.8, 1.0)),
        only_consider_bias=float(rng.uniform(0.0, 0.6)),
        miss_rate=float(rng.uniform(0.0, 0.15)),
        sides=sides,
    )


class _Table:
    """The kinematic tabletop: positions of the objects, heights kept."""

    def __init__(self, spec: world.TaskSpec, positions: dict[str, tuple[float, float, float]]):
        self.spec = spec
        self.positions = dict(positions)

    def beliefs(self):
        return self.spec.beliefs(self.positions)

    def put(self, obj: str, x: float, y: float) -> None:
        z = self.positions[obj][2]
        self.positions[obj] = (float(np.clip(x, -0.9, 0.9)), float(np.clip(y, -0.6, 0.6)), z)

    def nudge(self, obj: str, rng: np.random.Generator, lo: float, hi: float) -> None:
        r, theta = rng.uniform(lo, hi), rng.uniform(-math.pi, math.pi)
        x, y, _ = self.positions[obj]
        self.put(obj, x + r * math.cos(theta), y + r * math.sin(theta))


def _rearranged(spec: world.TaskSpec, rng: np.random.Generator, noise: float) -> dict:
    """The starting arrangement, as a person resets it by hand (movable objects jittered)."""
    out = {}
    for o in sorted(spec.objects, key=lambda o: o.id):
        x, y, z = o.position
        if not o.fixed and noise > 0:
            x, y = x + rng.normal(0, noise), y + rng.normal(0, noise)
        out[o.id] = (x, y, z)
    return out


def _intended(step: world.Step, side: str, table: _Table) -> tuple[float, float]:
    if step.target is not None:
        return step.target
    nx, ny, _ = table.positions[step.near]
    dx, dy = _SIDES[side or "right"]
    return nx + dx * step.distance, ny + dy * step.distance


def _demonstrate(
    state: learning.LearningState, spec: world.TaskSpec, teacher: Teacher, table: _Table,
    models: relations.RelationModels, rng: np.random.Generator, first: bool,
) -> learning.LearningState:
    """One demonstration, from "I want to teach you…"/"Let me show you again" to "That's it"."""
    state = (learning.start_task(state, spec.name, table.beliefs()) if first
             else learning.show_again(state, table.beliefs()))
    steps = list(enumerate(spec.steps))
    if all(s.target is None for _, s in steps) and rng.random() < 0.5:
        steps.reverse()  # clean up can be done in either order
    movable = spec.movable()
    for i, step in steps:
        others = [o for o in movable if o != step.object]
        if others and rng.random() < teacher.extra_move_rate:
            state = learning.begin_move(state, table.beliefs())
            table.nudge(str(rng.choice(others)), rng, 0.05, 0.20)
            state, _ = learning.end_move(state, table.beliefs(), models)
        state = learning.begin_move(state, table.beliefs())
        x, y = _intended(step, teacher.sides[i], table)
        table.put(step.object, x + rng.normal(0, teacher.placement_noise), y + rng.normal(0, teacher.placement_noise))
        if others and rng.random() < teacher.bump_rate:
            table.nudge(str(rng.choice(others)), rng, 0.01, 0.06)
        state, _ = learning.end_move(state, table.beliefs(), models)
    return learning.end_demonstration(state, table.beliefs(), models)


def _pointed_right(spec: world.TaskSpec, table: _Table, obj: str, where: placement.Placement,
                   models: relations.RelationModels, to_come: set[str]) -> bool:
    """The teacher's judgement of where the robot points: the goal's relations for `obj` hold there."""
    if obj not in {s.object for s in spec.steps}:
        return False  # the robot wants something moved that the task never moves
    seen = dict(table.positions)
    seen[obj] = where.position
    return all(
        relations.holds(models, r, seen)
        for r in spec.expert_goal()
        if obj in (r.a, r.b) and not ({r.a, r.b} - {obj}) & to_come
    )


def _execute_ntt(state, spec, teacher, models, rng) -> tuple[learning.LearningState, bool]:
    """'Will you show me how to <task>?' without transparency: pick up, place where pointed."""
    table = _Table(spec, _rearranged(spec, rng, 0.01))
    state = learning.start_execution(state, seed=int(rng.integers(2**31)))
    to_come = {s.object for s in spec.steps}
    right = True
    while (action := learning.current_action(state)) is not None:
        state = learning.apply_clarification(state, clarify.DidThat())
        where = placement.placement(action, table.beliefs(), models)
        to_come.discard(action.object)
        right = right and _pointed_right(spec, table, action.object, where, models, to_come)
        table.put(action.object, where.position[0] + rng.normal(0, teacher.placement_noise),
                  where.position[1] + rng.normal(0, teacher.placement_noise))
        state = learning.apply_clarification(state, clarify.MoveOn())
    return state, right and not to_come


def non_transparent(spec: world.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                    rng: np.random.Generator) -> tuple[int, int, learning.LearningState]:
    """NTT session: (distance, demonstrations, final state)."""
    state = learning.LearningState()
    demos = 0
    while True:
        state = _demonstrate(state, spec, teacher, _Table(spec, _rearranged(spec, rng, 0.01 if demos else 0.0)),
                             models, rng, first=demos == 0)
        demos += 1
        state, right = _execute_ntt(state, spec, teacher, models, rng)
        if right or demos >= teacher.max_demonstrations:
            break
    return goal_distance(spec.expert_goal(), learning.learned_goal(state)), demos, state


class _Listener:
    """A TT teacher's reaction to what the robot says about one action."""

    def __init__(self, spec: world.TaskSpec, teacher: Teacher, obj: str):
        self.expert = normalised(spec.expert_goal())
        self.obj = obj
        self.mine = sorted(r for r in self.expert if obj in (r.a, r.b))  # the goal for this object
        self.relevant = {obj} | {x for r in self.mine for x in (r.a, r.b)}
        self.teacher = teacher
        self.pending: list[clarify.GoalEdit] = []

    def respond(self, said: tuple[Relation, ...], rng: np.random.Generator) -> clarify.GoalEdit | None:
        """The next clarification, or None to move on."""
        if self.pending:
            return self.pending.pop(0)
        wrong = [r for r in said if normalise(r) not in self.expert]
        noticed = [r for r in wrong if rng.random() < self.teacher.diligence]  # each can slip by
        if wrong and not noticed:
            return None
        if noticed:
            if not self.mine:  # the robot moves something the task never needed moved
                return clarify.Forget(self.obj)
            w = noticed[0]
            if self.obj not in (w.a, w.b) and rng.random() < self.teacher.only_consider_bias:
                return clarify.OnlyConsider(self.obj)
            unrelated = [x for x in (w.a, w.b) if x not in self.relevant]
            if unrelated:
                return clarify.Forget(unrelated[0])
            other = w.b if w.a == self.obj else w.a
            # The only way to drop a wrong relation between goal objects: forget, then re-add.
            self.pending = [clarify.AlsoConsider(r) for r in self.mine if other in (r.a, r.b)]
            return clarify.Forget(other)
        if len(said) < clarify.SAID_AT_MOST:  # a short statement is the whole objective
            heard = normalised(said)
            missing = [r for r in self.mine if r not in heard]
            if missing:
                return clarify.AlsoConsider(missing[0])
        return None


def transparent(spec: world.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                rng: np.random.Generator) -> tuple[int, int, int, learning.LearningState]:
    """TT session: (distance, clarifications recognised, clarifications attempted, final state)."""
    state = _demonstrate(learning.LearningState(), spec, teacher, _Table(spec, _rearranged(spec, rng, 0.0)),
                         models, rng, first=True)
    table = _Table(spec, _rearranged(spec, rng, 0.01))
    state = learning.start_execution(state, seed=int(rng.integers(2**31)))
    made = attempts = 0
    while (action := learning.current_action(state)) is not None:
        state = learning.apply_clarification(state, clarify.DidThat())
        listener = _Listener(spec, teacher, action.object)
        tries = 0
        while True:
            action = learning.current_action(state)
            said = clarify.sample_objectives(action.objectives, rng)
            # Patience limits new corrections; a forget-then-re-add already begun is finished.
            reply = listener.respond(said, rng) if tries < teacher.patience or listener.pending else None
            if reply is None:
                break
            tries += 1
            attempts += 1
            if rng.random() < teacher.miss_rate:
                listener.pending.insert(0, reply)  # not recognised: they will say it again
                continue
            state = learning.apply_clarification(state, reply)
            made += 1
        where = placement.placement(action, table.beliefs(), models)
        table.put(action.object, where.position[0] + rng.normal(0, teacher.placement_noise),
                  where.position[1] + rng.normal(0, teacher.placement_noise))
        state = learning.apply_clarification(state, clarify.MoveOn())
    return goal_distance(spec.expert_goal(), learning.learned_goal(state)), made, attempts, state


def _one_tailed_p(ntt: np.ndarray, tt: np.ndarray, paired: bool = True) -> float:
    """One-tailed t-test that NTT distances exceed TT distances; paired: same teachers in both."""
    diff = ntt - tt
    spread = diff.std() if paired else ntt.std() + tt.std()
    if len(ntt) < 2 or spread < 1e-12:  # no variance: the test is degenerate, decide by the means
        return 0.0 if ntt.mean() > tt.mean() else 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # tiny samples: scipy warns on precision
        if paired:
            return float(stats.ttest_rel(ntt, tt, alternative="greater").pvalue)
        return float(stats.ttest_ind(ntt, tt, alternative="greater").pvalue)


def run_experiment(task: Task, teachers: int = 18, seed: int = 0,
                   progress: Callable[[int, int], None] | None = None) -> dict:
    """Run the study for one task; figures of tables 4/5 plus one row per teacher."""
    spec = world.load_task(task)
    models = relations.load_models()
    profiles = np.random.SeedSequence(seed).spawn(teachers)
    rows: list[TeacherRow] = []
    for i in range(teachers):
        teacher = make_teacher(i, spec, np.random.default_rng(profiles[i]))
        ntt_rng, tt_rng = (np.random.default_rng(s) for s in np.random.SeedSequence([seed, _TASK_CODE[task], i]).spawn(2))
        d_ntt, demos, _ = non_transparent(spec, teacher, models, ntt_rng)
        d_tt, made, tried, _ = transparent(spec, teacher, models, tt_rng)
        rows.append(TeacherRow(i, d_ntt, d_tt, demos, made, tried))
        if progress is not None:
            progress(i + 1, teachers)
    ntt = np.array([r.ntt_distance for r in rows], float)
    tt = np.array([r.tt_distance for r in rows], float)
    return {
        "task": task,
        "teachers": teachers,
        "seed": seed,
        "ntt_mean": float(ntt.mean()),
        "ntt_median": float(np.median(ntt)),
        "tt_mean": float(tt.mean()),
        "tt_median": float(np.median(tt)),
        "p_value": _one_tailed_p(ntt, tt),
        "p_value_independent": _one_tailed_p(ntt, tt, paired=False),
        "clarifications_mean": float(np.mean([r.tt_clarifications for r in rows])),
        "ntt_demonstrations_mean": float(np.mean([r.ntt_demonstrations for r in rows])),
        "rows": [msgspec.to_builtins(r) for r in rows],
    }


def format_table(result: dict, per_teacher: bool = False) -> str:
    """Tables 4 and 5 of the seed: mean and median distance per mode, p-value, clarifications."""
    title = {"cleanup": "Clean Up Task Accuracy", "door": "Build a Door Task Accuracy"}.get(result["task"], result["task"])
    p = result["p_value"]
    p_text = "< .001" if p < 0.001 else f"{p:.3f}"

    def num(v: float) -> str:
        return f"{v:.2f}".rstrip("0").rstrip(".")

    lines = [
        f"{title} ({result['teachers']} simulated teachers, seed {result['seed']})",
        f"{'':28}{'Non-Task-Transparent':>22}{'Task-Transparent':>18}",
        f"{'Mean Distance':28}{num(result['ntt_mean']):>22}{num(result['tt_mean']):>18}",
        f"{'Median Distance':28}{num(result['ntt_median']):>22}{num(result['tt_median']):>18}",
        f"{'p-value (one-tailed, paired)':28}{p_text + f'  ({p:.1e})':>40}",
        f"{'Demonstrations per teacher':28}{num(result['ntt_demonstrations_mean']):>22}{'1':>18}",
        f"{'Clarifications per teacher':28}{'-':>22}{num(result['clarifications_mean']):>18}",
    ]
    if per_teacher:
        lines.append(f"{'teacher':>8}{'NTT distance':>14}{'demos':>7}{'TT distance':>13}{'clarifications':>16}")
        for r in result["rows"]:
            lines.append(f"{r['teacher']:>8}{r['ntt_distance']:>14}{r['ntt_demonstrations']:>7}"
                         f"{r['tt_distance']:>13}{r['tt_clarifications']:>16}")
    return "\n".join(lines)


if __name__ == "__main__":
    import sys

    numbers = [int(a) for a in sys.argv[1:] if a.isdigit()]
    n, s = (numbers + [18, 0][len(numbers):])[:2]
    for name in ("cleanup", "door"):
        print(format_table(run_experiment(name, n, s), per_teacher="--rows" in sys.argv))
        print()
