"""The study of chapter 7 with simulated teachers on a kinematic tabletop.

The teachers' behaviour is a model with named parameters (teachers.toml: each with the
seed's passage it comes from, the observation it is calibrated to, or why it is a guess).

* Demonstrating (both conditions): the teacher carries out the task's steps (tasks/*.toml)
  with their own notion of "next to" (the distance they put things at), hand noise, bumps
  of other objects and the odd extra move; the robot learns from what it sees.
* Non-transparent (NTT): "Will you show me how to <task>?"; the teacher places each object
  where the robot points and judges it with their own spatial model (not the robot's
  relation models). They demonstrate again ("Let me show you again") when more of the
  task's goal relations looked wrong than they will let pass (their own share, drawn per
  teacher), at most twice in all: a rule of the person, the same for every task.
* Transparent (TT): one demonstration, then during the execution the robot states up to
  five sampled objectives per action and the teacher clarifies (table 1): each wrong
  objective heard is noticed with some chance; a correct one is sometimes misread as
  wrong; "Forget about <object>" names the unrelated referent, or (a wrong forget) the
  moved object itself; a wrong relation between two goal objects can only go with a
  forget, after which the goal relations lost are put back ("Also consider") or not; a
  goal relation missing from a short statement is added, sometimes as a relation the
  robot has no model for; utterances go unrecognised and are repeated; after each
  clarification the teacher may give up on the action.

Design ("seed", the default): groups of 8 and 10 (scaled to the number of teachers);
group A does NTT door then TT clean up, group B NTT clean up then TT door (table 2), and
each task is compared by a one-tailed independent Student's t-test (7.4). "paired": every
teacher teaches each task in both conditions, one-tailed paired t-test. Simulated
teachers do not learn from one session to the next, so the order is recorded, not used.

Recorded, as in 7.1.1: the distance of section 7.2 after each demonstration and, per
action, after each clarification (figure 17: change in specificity per clarification).
Same task, teachers, design and seed → the same figures: one numpy Generator per session.
"""

from __future__ import annotations

import itertools
import math
import warnings
import zlib
from pathlib import Path
from typing import Callable, Literal, Sequence

import msgspec
import numpy as np
from scipy import stats

from common.relation_forms import normalise, normalised
from engine.transparency import beliefs as beliefs_
from engine.transparency import clarify, demonstration, learning, placement, relations
from engine.transparency.relations import Relation
from studies.teachers.model import (Listener, Session, Table, Teacher, demonstrates_again, intended, load_model,
                                    make_teacher, never_placed, placement_judgement, rearranged, step_target, times_missed,
                                    understood, with_parameters, wrong_share)
from studies.tasks import spec as task_spec
from studies.transparency import floor
from studies.transparency.goal_distance import goal_distance

Task = Literal["cleanup", "door"]
Design = Literal["seed", "paired"]
TASKS: tuple[Task, ...] = ("cleanup", "door")
_TASK_CODE = {"cleanup": 1, "door": 2}

# Tables 4 and 5, section 7.4.1 and 7.4.2 of the seed.
SEED_RESULTS = {
    "cleanup": {"ntt_mean": 1.8, "ntt_median": 2.0, "tt_mean": 0.63, "tt_median": 1.0, "p_value": "< .001",
                "clarifications_mean": 1.13, "demonstrated_twice": "3 of the NTT group"},
    "door": {"ntt_mean": 80.38, "ntt_median": 77.5, "tt_mean": 33.2, "tt_median": 27.0, "p_value": "< .001",
             "clarifications_mean": 4.2, "demonstrated_twice": "0 of 8"},
}


# ---- the tabletop and demonstrating ----------------------------------------------------

def relation_models(spec: task_spec.TaskSpec) -> relations.RelationModels:
    """The relation alphabet a task is learned and judged with (the engine's `relations` setting)."""
    return relations.alphabet(spec.relations)


def task_beliefs(spec: task_spec.TaskSpec, positions: dict[str, tuple[float, float, float]]) -> beliefs_.Beliefs:
    """The task learner's beliefs of a task's table with its objects at `positions`."""
    kinds = {o.id: {"type": o.type, "colour": o.colour, "shape": o.shape} for o in spec.objects}
    return beliefs_.from_positions(positions, kinds)


def beliefs_of(table: Table) -> beliefs_.Beliefs:
    return task_beliefs(table.spec, table.positions)


def check_teachable(spec: task_spec.TaskSpec) -> None:
    """A task whose relation alphabet the engine does not have cannot be taught through it
    (ValueError, saying why); any shipped alphabet is passed to the engine as its `relations`
    setting."""
    try:
        relations.alphabet(spec.relations)
    except ValueError as err:
        raise ValueError(f"the task {spec.name!r} cannot be taught through the engine: {err}") from None


def _demonstrate(
    state: learning.LearningState, spec: task_spec.TaskSpec, teacher: Teacher, table: Table,
    models: relations.RelationModels, rng: np.random.Generator, first: bool,
) -> learning.LearningState:
    """One demonstration, from "I want to teach you…"/"Let me show you again" to "That's it"."""
    state = (learning.start_task(state, spec.name, beliefs_of(table)) if first
             else learning.show_again(state, beliefs_of(table)))
    steps = list(enumerate(spec.steps))
    if all(s.target is None for _, s in steps) and rng.random() < 0.5:
        steps.reverse()  # clean up can be done in either order
    movable = spec.movable()
    for i, step in steps:
        others = [o for o in movable if o != step.object]
        if others and rng.random() < teacher.extra_move_rate:
            state = learning.begin_move(state, beliefs_of(table))
            table.nudge(str(rng.choice(others)), rng, 0.05, 0.20)
            state, _ = learning.end_move(state, beliefs_of(table), models)
        state = learning.begin_move(state, beliefs_of(table))
        table.put_by_hand(step.object, intended(step, teacher, teacher.sides[i], table), teacher, rng)
        if others and rng.random() < teacher.bump_rate:
            table.nudge(str(rng.choice(others)), rng, 0.01, 0.06)
        state, _ = learning.end_move(state, beliefs_of(table), models)
    return learning.end_demonstration(state, beliefs_of(table), models)


def _distance(spec: task_spec.TaskSpec, state: learning.LearningState) -> int:
    return goal_distance(spec.expert_goal(), learning.learned_goal(state))


# ---- non-transparent: the teacher's own judgement ------------------------------------------

def _execute_ntt(state, spec, teacher, models, rng) -> tuple[learning.LearningState, float]:
    """'Will you show me how to <task>?' without transparency: place where pointed, judge it;
    the share of the goal that looked wrong."""
    table = Table(spec, rearranged(spec, rng, 0.01))
    state = learning.start_execution(state, seed=int(rng.integers(2**31)))
    to_come = {s.object for s in spec.steps}
    wrong = judged = 0
    while (action := learning.current_action(state)) is not None:
        state = learning.apply_clarification(state, clarify.DidThat())
        where = placement.placement(action, beliefs_of(table), models).position
        to_come.discard(action.object)
        w, j = placement_judgement(spec, teacher, table, action.object, where, to_come)
        wrong, judged = wrong + w, judged + j
        table.put_by_hand(action.object, where, teacher, rng)
        state = learning.apply_clarification(state, clarify.MoveOn())
    missing = never_placed(spec, to_come)
    return state, wrong_share(wrong + missing, judged + missing)


def non_transparent(spec: task_spec.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                    rng: np.random.Generator) -> Session:
    """NTT session: demonstrate, watch the execution, perhaps demonstrate again."""
    state = learning.LearningState()
    after: list[int] = []
    shares: list[float] = []
    while True:
        table = Table(spec, rearranged(spec, rng, 0.01 if after else 0.0))
        state = _demonstrate(state, spec, teacher, table, models, rng, first=not after)
        after.append(_distance(spec, state))
        state, share = _execute_ntt(state, spec, teacher, models, rng)
        shares.append(share)
        if len(after) >= teacher.max_demonstrations or not demonstrates_again(teacher, share):
            break
    return Session("NTT", after[-1], len(after), tuple(after), looked_wrong=shares[0] > 0, wrong_share=shares[0])


# ---- transparent: the dialogue -------------------------------------------------------------

def _action_point(spec: task_spec.TaskSpec, state: learning.LearningState, obj: str) -> tuple[int, int]:
    """(number of objectives, distance to the expert's goal for obj) of the current action."""
    action = learning.current_action(state)
    expert = [r for r in spec.expert_goal() if obj in (r.a, r.b)]
    return len(normalised(action.objectives)), goal_distance(expert, action.objectives)


def _clarify_action(state, spec, teacher, rng) -> tuple[learning.LearningState, int, int, tuple]:
    """The dialogue about the current action: (state, recognised, attempts, curve)."""
    obj = learning.current_action(state).object
    listener = Listener(spec, teacher, obj)
    curve = [_action_point(spec, state, obj)]
    made = attempts = 0
    while attempts < teacher.patience:
        said = clarify.sample_objectives(learning.current_action(state).objectives, rng)
        reply = listener.respond(said, rng)
        if reply is None:
            break
        misses, recognised = times_missed(teacher, rng)
        attempts += misses + recognised
        if not recognised or not understood(reply, teacher, rng):
            continue
        state = learning.apply_clarification(state, reply)
        made += 1
        curve.append(_action_point(spec, state, obj))
        if not listener.pending and rng.random() < teacher.give_up:
            break
    return state, made, attempts, tuple(curve)


def transparent(spec: task_spec.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                rng: np.random.Generator, place: bool = True) -> Session:
    """TT session: one demonstration, then the execution with the clarification dialogue.

    Nothing the session measures depends on where the robot points (the dialogue and the learned
    goal never look at the table), so `place=False` skips the placement's optimisation, most of
    a door session's time: the teacher's hand then puts the object back where it was, with the
    same draws of hand noise, and the session is the same (`counting_session`)."""
    table = Table(spec, rearranged(spec, rng, 0.0))
    state = _demonstrate(learning.LearningState(), spec, teacher, table, models, rng, first=True)
    after_demo = _distance(spec, state)
    table = Table(spec, rearranged(spec, rng, 0.01))
    state = learning.start_execution(state, seed=int(rng.integers(2**31)))
    made = attempts = 0
    curves = []
    while learning.current_action(state) is not None:
        state = learning.apply_clarification(state, clarify.DidThat())
        state, m, a, curve = _clarify_action(state, spec, teacher, rng)
        made, attempts = made + m, attempts + a
        curves.append(curve)
        action = learning.current_action(state)
        where = (placement.placement(action, beliefs_of(table), models).position if place
                 else table.positions[action.object])
        table.put_by_hand(action.object, where, teacher, rng)
        state = learning.apply_clarification(state, clarify.MoveOn())
    return Session("TT", _distance(spec, state), 1, (after_demo,), made, attempts, curves=tuple(curves))


# ---- the study ---------------------------------------------------------------------------

class TeacherRow(msgspec.Struct, frozen=True):
    """One teacher in one task: their group and the sessions they did."""

    teacher: int
    group: str  # "A", "B", or "" in the paired design
    ntt: Session | None
    tt: Session | None


def group_sizes(teachers: int, model: dict) -> tuple[int, int]:
    """Groups A and B in the seed's proportion (8 : 10 of 18)."""
    a, b = model["design"]["group_a"], model["design"]["group_b"]
    size_a = int(round(teachers * a / (a + b)))
    return size_a, teachers - size_a


# Table 2: group A teaches the door without transparency and the clean up with it; group B the
# other way round. A task of neither kind says its NTT group in its file (`ntt_group`), else A.
SEED_NTT_GROUP = {"door": "A", "cleanup": "B"}


def ntt_group_of(spec: task_spec.TaskSpec) -> str:
    """The group that teaches `spec` without transparency in the seed's design."""
    group = spec.ntt_group or SEED_NTT_GROUP.get(seed_task_of(spec), "A")
    if group not in ("A", "B"):
        raise ValueError(f"task {spec.name!r}: ntt_group must be \"A\" or \"B\", not {group!r}")
    return group


def conditions(ntt_group: str, group: str) -> tuple[str, ...]:
    """The conditions a teacher of `group` teaches a task in: both in the paired design (no
    group), else NTT in the task's NTT group and TT in the other."""
    if not group:
        return ("NTT", "TT")
    return ("NTT",) if group == ntt_group else ("TT",)


def seed_task_of(spec: task_spec.TaskSpec) -> str:
    """The seed's task a task stands for (its seed values and its teachers' draws): `seed_task`
    in the task file, else its name."""
    return spec.seed_task or spec.name


def _task_code(task: str) -> int:
    """The task's part of the random seeds: the seed task's (door_seed's teachers are the door's)."""
    return _TASK_CODE.get(task, zlib.crc32(task.encode()) & 0xFFFF)


def session_rng(seed: int, task: Task, teacher: int, condition: str) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, _task_code(task), teacher, 1 if condition == "NTT" else 2]))


def teacher_rng(seed: int, task: Task, teacher: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([seed, teacher, _task_code(task)]))


# How the floor's perfect demonstrations are taught: task -> each one's learned goal, objectives and table.
# The library's own (below) by default; `studies.transparency.floor.through_engine` teaches them through the engine.
PerfectRunner = Callable[[str], Sequence[floor.Demonstrated]]


def library_perfect(task: str) -> tuple[floor.Demonstrated, ...]:
    """Every perfect demonstration of `task` (`floor.ways`) with the library's transitions called directly."""
    spec = task_spec.load_task(task)
    models = relation_models(spec)
    out = []
    for way in floor.ways(spec):
        table = Table(spec, dict(spec.initial_positions()))
        state = learning.start_task(learning.LearningState(), spec.name, beliefs_of(table))
        objectives = []
        for i in way.order:
            step = spec.steps[i]
            state = learning.begin_move(state, beliefs_of(table))
            table.put(step.object, *step_target(step, way.sides[i], step.distance, table.positions))
            state, seen = learning.end_move(state, beliefs_of(table), models)
            objectives.append(tuple(seen.objectives))
        state = learning.end_demonstration(state, beliefs_of(table), models)
        out.append(floor.Demonstrated(way, tuple(learning.learned_goal(state)), tuple(objectives), dict(table.positions)))
    return tuple(out)


def _per_action(demonstrated: floor.Demonstrated, once: bool) -> list[int]:
    return [len(normalised(o)) if once else len(o) for o in demonstrated.objectives]


def relations_per_action(task: str, once: bool = False, perfect: PerfectRunner = library_perfect) -> list[int]:
    """Raw relations per action: how many relations each of the task's steps changes when
    carried out exactly (no hand noise, no bumps; on the first side each "next to" step names, in
    the task file's order), with the task's relation models; as the robot stores them, or (`once`) a
    relation and its converse counted once, as section 7.2 counts."""
    return _per_action(perfect(task)[0], once)


def stored_goal_distance(expert, learned) -> int:
    """Section 7.2's distance without its normalisation: every relation as the robot stores it
    (Left_Of(A, B) and its converse Right_Of(B, A) count as two), the expert's as table 3 writes
    them. What the distance would be had the seed's code counted them so (docs/studies.md)."""
    e, p = set(expert), set(learned)
    return len(e | p) - len(e & p)


def _distances(spec: task_spec.TaskSpec, demonstrated: Sequence[floor.Demonstrated], distance: Callable) -> list[int]:
    return sorted(distance(spec.expert_goal(), d.goal) for d in demonstrated)


def perfect_demonstration_distances(task: str, distance: Callable = goal_distance,
                                    perfect: PerfectRunner = library_perfect) -> list[int]:
    """The floor of the goal distance: what each perfect demonstration (`floor.ways`: every side of each
    "next to" step, both orders where the steps may come in either) gets, learned and unclarified, sorted."""
    return _distances(task_spec.load_task(task), perfect(task), distance)


_AXES = ((relations.LEFT_OF, relations.RIGHT_OF), (relations.TOP_OF, relations.BOTTOM_OF))


def _pair_directions(a: str, b: str, axis: tuple[str, str]) -> set[Relation]:
    """Both directions of one axis between a and b, normalised (one relation per direction)."""
    return {normalise(Relation(name, x, y)) for name in axis for x, y in ((a, b), (b, a))}


def _extraneous_kind(spec: task_spec.TaskSpec, r: Relation) -> str:
    partners = {frozenset((s.object, s.near)) for s in spec.steps if s.near}
    fixed = {o.id for o in spec.objects if o.fixed}
    if frozenset((r.a, r.b)) in partners:
        return "with the object it was put next to"
    return "with a fixed object" if {r.a, r.b} & fixed else "with another movable object"


def floor_breakdown(task: str, perfect: PerfectRunner = library_perfect) -> dict:
    """Where the floor comes from, as a mean over the perfect demonstrations: the learned goal's
    extraneous relations by whom they relate, the expert relations it lacks, and, for every pair
    of a moved object with another object (each pair once), which of its two possible directions
    (one left/right, one top/bottom, after normalising) and Next_To were learned, and why a
    direction was not: it held before the move already (unchanged, so not an objective), the pair
    lies along the other axis (a direction holds on that one only), or no direction holds at all
    (beyond every direction's reach)."""
    return _breakdown(task_spec.load_task(task), perfect(task))


def _breakdown(spec: task_spec.TaskSpec, demonstrated: Sequence[floor.Demonstrated]) -> dict:
    ways, extraneous, missing = 0, {}, 0
    coverage = {"pairs": 0, "directions_learned": 0, "next_to_learned": 0,
                "held before the move": 0, "along the other axis": 0, "beyond reach": 0}
    models, expert = relation_models(spec), normalised(spec.expert_goal())
    for d in demonstrated:
        ways += 1
        learned = normalised(d.goal)
        for r in sorted(learned - expert):
            kind = _extraneous_kind(spec, r)
            extraneous[kind] = extraneous.get(kind, 0) + 1
        missing += len(expert - learned)
        now = normalised(relations.true_relations(models, d.table))
        moved = [s.object for s in spec.steps]
        pairs = sorted({tuple(sorted((m, o))) for m in moved for o in d.table if o != m})
        for a, b in pairs:
            coverage["pairs"] += 1
            coverage["next_to_learned"] += normalise(Relation(relations.NEXT_TO, a, b)) in learned
            directions = [_pair_directions(a, b, axis) for axis in _AXES]
            for direction in directions:
                if direction & learned:
                    coverage["directions_learned"] += 1
                elif direction & now:
                    coverage["held before the move"] += 1
                elif any(other & now for other in directions):
                    coverage["along the other axis"] += 1
                else:
                    coverage["beyond reach"] += 1
    per_way = lambda n: n / ways if ways else 0.0  # noqa: E731
    return {"ways": ways, "extraneous": {k: per_way(v) for k, v in sorted(extraneous.items())},
            "expert_missing": per_way(missing), "coverage": {k: per_way(v) for k, v in coverage.items()}}


# How one session is taught: (condition, spec, teacher, models, rng) -> Session. The library's
# own (below) by default; `studies.transparency.sessions` teaches it through the engine instead.
SessionRunner = Callable[[str, task_spec.TaskSpec, Teacher, relations.RelationModels, np.random.Generator], Session]


def library_session(condition: str, spec: task_spec.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                    rng: np.random.Generator) -> Session:
    """A session with the library's transitions called directly (no parser, dialogue or journal)."""
    return (non_transparent if condition == "NTT" else transparent)(spec, teacher, models, rng)


def counting_session(condition: str, spec: task_spec.TaskSpec, teacher: Teacher, models: relations.RelationModels,
                     rng: np.random.Generator) -> Session:
    """The library's session with TT's pointing skipped (`transparent(place=False)`): the same
    session, for the calibration and the sensitivity table, which run thousands. NTT keeps its
    pointing: the teacher judges the placement to decide whether to show it again."""
    if condition == "TT":
        return transparent(spec, teacher, models, rng, place=False)
    return non_transparent(spec, teacher, models, rng)


def run_rows(task: Task, teachers: int, seed: int, design: Design = "seed", model: dict | None = None,
             only: str = "", progress: Callable[[int, int], None] | None = None,
             session: SessionRunner = library_session) -> list[TeacherRow]:
    """Every teacher's sessions in one task (only="NTT"/"TT" skips the other condition)."""
    model = model or load_model()
    spec = task_spec.load_task(task)
    models, key, ntt_group = relation_models(spec), seed_task_of(spec), ntt_group_of(spec)
    size_a, _ = group_sizes(teachers, model)
    rows = []
    for i in range(teachers):
        group = "" if design == "paired" else ("A" if i < size_a else "B")
        teacher = make_teacher(i, spec, teacher_rng(seed, key, i), model)
        todo = [c for c in conditions(ntt_group, group) if not only or c == only]
        sessions = {c: session(c, spec, teacher, models, session_rng(seed, key, i, c)) for c in todo}
        rows.append(TeacherRow(i, group, sessions.get("NTT"), sessions.get("TT")))
        if progress is not None:
            progress(i + 1, teachers)
    return rows


def one_tailed_p(ntt: np.ndarray, tt: np.ndarray, paired: bool) -> float | None:
    """One-tailed t-test that NTT distances exceed TT distances (None: too few teachers)."""
    if paired and len(ntt) < 2 or not paired and (len(ntt) < 2 or len(tt) < 2):
        return None
    spread = (ntt - tt).std() if paired else ntt.std() + tt.std()
    if spread < 1e-12:  # no variance: the test is degenerate, decide by the means
        return 0.0 if ntt.mean() > tt.mean() else 1.0
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # tiny samples: scipy warns on precision
        if paired:
            return float(stats.ttest_rel(ntt, tt, alternative="greater").pvalue)
        return float(stats.ttest_ind(ntt, tt, alternative="greater").pvalue)  # Student's: equal variances


def clarification_curve(sessions: list[Session]) -> list[dict]:
    """Figure 17: per clarification k, the mean change in the action's specificity (objectives)
    and its mean distance to the expert's action, over the actions with at least k."""
    curves = [c for s in sessions for c in s.curves]
    out = []
    for k in range(max((len(c) for c in curves), default=0)):
        reached = [c for c in curves if len(c) > k]
        change = [c[k][0] - c[k - 1][0] for c in reached] if k else [0] * len(reached)
        out.append({"clarification": k, "actions": len(reached),
                    "specificity_change": float(np.mean(change)),
                    "objectives": float(np.mean([c[k][0] for c in reached])),
                    "action_distance": float(np.mean([c[k][1] for c in reached]))})
    return out


def demonstration_curve(sessions: list[Session]) -> list[dict]:
    """Task distance after each demonstration, over the sessions with at least that many."""
    out = []
    for k in range(max((len(s.after_demonstrations) for s in sessions), default=0)):
        reached = [s.after_demonstrations[k] for s in sessions if len(s.after_demonstrations) > k]
        out.append({"demonstration": k + 1, "teachers": len(reached), "distance": float(np.mean(reached))})
    return out


def one_demonstration(sessions: list[Session]) -> dict:
    """Issue 28.1's measure: the distance of the goal the robot learned from each teacher's first
    demonstration, unclarified (every session, either condition, before anything else happened)."""
    return _summary([s.after_demonstrations[0] for s in sessions if s.after_demonstrations])


def _summary(values: list[int]) -> dict:
    a = np.asarray(values, float)
    return {"n": len(values), "mean": float(a.mean()) if len(a) else None,
            "median": float(np.median(a)) if len(a) else None, "distances": list(values)}


def summarise(task: Task, rows: list[TeacherRow], design: Design, seed: int,
              perfect: PerfectRunner = library_perfect) -> dict:
    """Tables 4/5, the clarification counts, the curves, the floor (`perfect` teaches its perfect
    demonstrations) and the rows of one task."""
    ntt = [r.ntt for r in rows if r.ntt is not None]
    tt = [r.tt for r in rows if r.tt is not None]
    d_ntt = np.array([s.distance for s in ntt], float)
    d_tt = np.array([s.distance for s in tt], float)
    summary_ntt, summary_tt = _summary([s.distance for s in ntt]), _summary([s.distance for s in tt])
    spec = task_spec.load_task(task)
    demonstrated = perfect(task)
    return {
        "task": task, "task_name": spec.name, "design": design, "teachers": len(rows), "seed": seed,
        "ntt": summary_ntt, "tt": summary_tt,
        "ntt_mean": summary_ntt["mean"], "ntt_median": summary_ntt["median"],
        "tt_mean": summary_tt["mean"], "tt_median": summary_tt["median"],
        "test": "one-tailed paired t-test" if design == "paired" else "one-tailed independent Student's t-test",
        "p_value": one_tailed_p(d_ntt, d_tt, paired=design == "paired"),
        "clarifications_mean": float(np.mean([s.clarifications for s in tt])) if tt else None,
        "clarifications": [s.clarifications for s in tt],
        "attempts_mean": float(np.mean([s.attempts for s in tt])) if tt else None,
        "ntt_demonstrations_mean": float(np.mean([s.demonstrations for s in ntt])) if ntt else None,
        "demonstrated_twice": sum(s.demonstrations >= 2 for s in ntt),
        "accuracy_after_demonstration": {"NTT": demonstration_curve(ntt), "TT": demonstration_curve(tt)},
        "one_demonstration": one_demonstration(ntt + tt),
        "accuracy_after_clarification": clarification_curve(tt),
        "seed_task": seed_task_of(spec),
        "ntt_group": ntt_group_of(spec) if design == "seed" else "",
        "seed_results": SEED_RESULTS.get(seed_task_of(spec)),
        "raw_relations_per_action": _per_action(demonstrated[0], once=False),
        "relations_per_action_once": _per_action(demonstrated[0], once=True),
        "perfect_demonstration": _summary(_distances(spec, demonstrated, goal_distance)),
        "perfect_demonstration_stored": _summary(_distances(spec, demonstrated, stored_goal_distance)),
        "floor_breakdown": _breakdown(spec, demonstrated),
        "rows": [msgspec.to_builtins(r) for r in rows],
    }


def run_experiment(task: Task, teachers: int = 18, seed: int = 0, progress: Callable[[int, int], None] | None = None,
                   design: Design = "seed", model: dict | None = None, session: SessionRunner = library_session,
                   perfect: PerfectRunner = library_perfect) -> dict:
    """Run the study for one task (the seed's design by default; `session` teaches each session,
    `perfect` the floor's perfect demonstrations)."""
    return summarise(task, run_rows(task, teachers, seed, design, model, progress=progress, session=session),
                     design, seed, perfect)


# ---- calibration ----------------------------------------------------------------------

# The grid the calibration starts from; it grows by a step wherever its best point lies on its
# edge (`grown_axes`), so the fit never sits on an edge it could have looked beyond.
NOTICE_GRID = (0.5, 0.65, 0.8, 0.95)
GIVE_UP_GRID = (0.3, 0.45, 0.6)
CONTENT_GRID = (0.5, 0.6, 0.7, 0.8)
AGAIN_GRID = tuple(round(x * 0.05, 2) for x in range(21))
TARGET_CLARIFICATIONS = {"cleanup": 1.13, "door": 4.2}  # 7.4.2
TARGET_TWICE = {"cleanup": 3 / 10, "door": 0 / 8}  # 7.4.1: of the NTT groups (B: clean up, A: door)
CALIBRATION_SEEDS = range(1000, 1010)  # seeds of its own: the study's teachers are not the ones fitted on


# The task files of the two tasks, per scale: the seed's (the default: the seed's relation alphabet,
# the door's 21 tags) or today's (the engine's own scenes and models.json).
SCALES = {"seed": {"cleanup": "cleanup_seed", "door": "door_seed"}, "today": {"cleanup": "cleanup", "door": "door"}}


def grown_axes(axes: tuple[tuple[float, ...], ...], best: tuple[float, ...]) -> tuple[tuple[float, ...], ...]:
    """The grid's axes, each one step longer where the best point lies on its first or last value
    (the axis's own step on, or to the probability's bound 0 or 1 when that is nearer); an axis
    of one value has no step and stays, and so does one whose edge is the bound."""
    out = []
    for axis, value in zip(axes, best):
        axis = tuple(sorted(axis))
        if len(axis) > 1:
            if value == axis[0] and axis[0] > 0:
                axis = (max(0.0, round(axis[0] - (axis[1] - axis[0]), 4)), *axis)
            elif value == axis[-1] and axis[-1] < 1:
                axis = (*axis, min(1.0, round(axis[-1] + (axis[-1] - axis[-2]), 4)))
        out.append(axis)
    return tuple(out)


def refined_axes(axes: tuple[tuple[float, ...], ...], best: tuple[float, ...]) -> tuple[tuple[float, ...], ...]:
    """Around the best point, half a step of each axis either side (within 0 and 1): the grid
    once more at half its spacing where the fit is, after it has stopped growing."""
    out = []
    for axis, value in zip(axes, best):
        axis = tuple(sorted(axis))
        half = min(b - a for a, b in zip(axis, axis[1:])) / 2 if len(axis) > 1 else 0.0
        out.append(tuple(sorted({round(v, 4) for v in (value - half, value, value + half) if 0 <= v <= 1})))
    return tuple(out)


def _again_chance(share: float, low: float, high: float) -> float:
    """P(share > a threshold drawn uniformly from [low, high]): the rule ntt.again_above, exactly."""
    if high <= low:
        return float(share > low)
    return float(np.clip((share - low) / (high - low), 0.0, 1.0))


def calibrate(teachers: int = 18, seeds: range = CALIBRATION_SEEDS, model: dict | None = None,
              progress: Callable[[int, int], None] | None = None, scale: str = "seed") -> dict:
    """Fit one teacher model to both tasks of `scale` at once, over several seeds: (notice,
    give_up, content) to the clarifications per TT teacher (7.4.2) and the range of ntt.again_above to
    the share of NTT teachers demonstrating twice (7.4.1). Never to a distance, a p-value or a
    direction. Each error is relative for the counts, absolute for the shares. The grid of (notice,
    give_up, content) starts as NOTICE_GRID x GIVE_UP_GRID x CONTENT_GRID and grows a step wherever
    its best point is on its edge, until it is inside or at a probability's bound; then it is
    searched once more at half its spacing around that point."""
    model = model or load_model()
    files = SCALES[scale]
    axes = (NOTICE_GRID, GIVE_UP_GRID, CONTENT_GRID)
    done = 0

    def advance():
        nonlocal done
        done += 1
        if progress:
            progress(done, (math.prod(len(a) for a in axes) + 1) * len(TASKS) * len(seeds))

    def fitted_point(notice: float, give_up: float, content: float) -> dict:
        m = with_parameters(model, tt__notice=notice, tt__give_up=give_up, tt__content=content)
        means = {}
        for task in TASKS:
            counts = []
            for seed in seeds:
                counts += [r.tt.clarifications
                           for r in run_rows(files[task], teachers, seed, "paired", m, only="TT", session=counting_session)]
                advance()
            means[task] = float(np.mean(counts))
        error = sum((means[t] / TARGET_CLARIFICATIONS[t] - 1) ** 2 for t in TASKS)
        return {"notice": notice, "give_up": give_up, "content": content,
                **{f"{t}_clarifications": means[t] for t in TASKS}, "error": error}

    evaluated: dict[tuple[float, float, float], dict] = {}

    def best_point() -> tuple[float, float, float]:
        best = min(evaluated.values(), key=lambda r: r["error"])
        return best["notice"], best["give_up"], best["content"]

    def evaluate(grid) -> None:
        for point in itertools.product(*grid):
            if point not in evaluated:
                evaluated[point] = fitted_point(*point)

    while True:
        evaluate(axes)
        wider = grown_axes(axes, best_point())
        if wider == axes:
            break
        axes = wider
    fine = refined_axes(axes, best_point())
    evaluate(fine)
    tt_rows = [evaluated[p] for p in sorted(evaluated)]
    # Demonstrating again is decided after the first execution from the share that looked wrong:
    # with nobody demonstrating again (a threshold of 1; a range, so the teachers' other traits
    # are drawn as in the study), each teacher's share, then every range's chance exactly.
    once = with_parameters(model, ntt__again_above=[1.0, 1.0])
    shares = {}
    for task in TASKS:
        shares[task] = []
        for seed in seeds:
            shares[task] += [r.ntt.wrong_share for r in run_rows(files[task], teachers, seed, "paired", once, only="NTT")]
            advance()
    ntt_rows = []
    for low in AGAIN_GRID:
        for high in (h for h in AGAIN_GRID if h >= low):
            twice = {t: float(np.mean([_again_chance(s, low, high) for s in shares[t]])) for t in TASKS}
            ntt_rows.append({"low": low, "high": high, **{f"{t}_twice": twice[t] for t in TASKS},
                             "error": sum((twice[t] - TARGET_TWICE[t]) ** 2 for t in TASKS)})
    best_tt = min(tt_rows, key=lambda r: r["error"])
    best_ntt = min(ntt_rows, key=lambda r: (round(r["error"], 12), r["high"] - r["low"], r["low"]))
    fit = {f"clarifications, {t}": (best_tt[f"{t}_clarifications"], TARGET_CLARIFICATIONS[t]) for t in TASKS}
    fit.update({f"share demonstrating twice, {t}": (best_ntt[f"{t}_twice"], TARGET_TWICE[t]) for t in TASKS})
    looked_wrong = {t: float(np.mean([s > 0 for s in shares[t]])) for t in TASKS}
    wrong_shares = {t: float(np.mean(shares[t])) for t in TASKS}
    return {"teachers": teachers, "seeds": list(seeds), "scale": scale, "tasks": dict(files), "tt_grid": tt_rows,
            "axes": {"tt.notice": list(axes[0]), "tt.give_up": list(axes[1]), "tt.content": list(axes[2])},
            "refined": {"tt.notice": list(fine[0]), "tt.give_up": list(fine[1]), "tt.content": list(fine[2])},
            "looked_wrong": looked_wrong, "wrong_share": wrong_shares,
            "best": {"tt.notice": best_tt["notice"], "tt.give_up": best_tt["give_up"], "tt.content": best_tt["content"],
                     "ntt.again_above": [best_ntt["low"], best_ntt["high"]]},
            "best_tt": best_tt, "best_ntt": best_ntt,
            "fit": {k: {"fitted": round(v, 4), "target": round(t, 4), "error": round(v - t, 4)} for k, (v, t) in fit.items()}}


def format_calibration(result: dict) -> str:
    """The calibration as text (kept in docs/calibration.txt)."""
    t = TARGET_CLARIFICATIONS
    seeds = result["seeds"]
    lines = [
        f"Calibration of teachers.toml: one model for both tasks ({', '.join(result['tasks'].values())}), "
        f"{result['teachers']} simulated teachers per task, grid point and seed, seeds {seeds[0]}-{seeds[-1]}",
        "",
        f"Clarifications per TT teacher; seed 002 (7.4.2): clean up {t['cleanup']}, door {t['door']}",
        "grid (grown until its best point is inside it or at a probability's bound): "
        + "; ".join(f"{k} {', '.join(f'{v:g}' for v in values)}" for k, values in result["axes"].items()),
        "then at half its spacing around that point: "
        + "; ".join(f"{k} {', '.join(f'{v:g}' for v in values)}" for k, values in result["refined"].items()),
        f"{'notice':>8}{'give_up':>9}{'content':>9}{'clean up':>10}{'door':>8}{'error':>9}",
    ]
    for r in result["tt_grid"]:
        mark = "  <- chosen" if r == result["best_tt"] else ""
        lines.append(f"{r['notice']:>8.3f}{r['give_up']:>9.3f}{r['content']:>9.3f}{r['cleanup_clarifications']:>10.2f}"
                     f"{r['door_clarifications']:>8.2f}{r['error']:>9.3f}{mark}")
    w, share, b = result["looked_wrong"], result["wrong_share"], result["best_ntt"]
    lines += [
        "",
        "Demonstrating twice (NTT), the rule ntt.again_above; seed 002 (7.4.1): clean up 3 of 10, door 0 of 8",
        f"first execution: looked wrong at all to the teacher (own eyes): clean up {w['cleanup']:.2f}, door {w['door']:.2f};"
        f" share of the goal that looked wrong, mean: clean up {share['cleanup']:.2f}, door {share['door']:.2f}",
        f"chosen: again_above drawn from [{b['low']:.2f}, {b['high']:.2f}]"
        f" -> expected share twice: clean up {b['cleanup_twice']:.2f}, door {b['door_twice']:.2f}",
        "",
        "chosen parameters: " + ", ".join(f"{k} = {v}" for k, v in result["best"].items()),
        "",
        f"{'the fit, per target':40}{'fitted':>8}{'seed':>8}{'error':>8}",
        *(f"{k:40}{v['fitted']:>8.2f}{v['target']:>8.2f}{v['error']:>+8.2f}" for k, v in result.get("fit", {}).items()),
    ]
    return "\n".join(lines)


# ---- how the outcome moves with the teacher model's guessed parameters -------------------

SENSITIVITY_NOTICE = (0.2, 0.35, 0.5, 0.65, 0.8, 0.975)
SENSITIVITY_GIVE_UP = (0.3, 0.45, 0.9)


def sensitivity(seeds: range = range(10), teachers: int = 18, scale: str = "seed", model: dict | None = None,
                notices: tuple[float, ...] = SENSITIVITY_NOTICE, give_ups: tuple[float, ...] = SENSITIVITY_GIVE_UP,
                progress: Callable[[int, int], None] | None = None) -> list[dict]:
    """For each (notice, give_up): per task, over the study seeds, the clarifications per TT
    teacher, the mean NTT and TT distances and in how many seeds p < .05 (the seed's design).
    What the study's outcome rests on; never fitted to."""
    model = model or load_model()
    files = SCALES[scale]
    rows, total, done = [], len(notices) * len(give_ups) * len(TASKS) * len(seeds), 0
    for notice in notices:
        for give_up in give_ups:
            m = with_parameters(model, tt__notice=notice, tt__give_up=give_up)
            row: dict = {"notice": notice, "give_up": give_up}
            for task in TASKS:
                results = []
                for seed in seeds:
                    results.append(run_experiment(files[task], teachers, seed, model=m, session=counting_session))
                    done += 1
                    if progress:
                        progress(done, total)
                row[task] = {
                    "clarifications": float(np.mean([r["clarifications_mean"] for r in results])),
                    "ntt_mean": float(np.mean([r["ntt_mean"] for r in results])),
                    "tt_mean": float(np.mean([r["tt_mean"] for r in results])),
                    "significant": sum(r["p_value"] is not None and r["p_value"] < 0.05 for r in results),
                    "seeds": len(results),
                }
            rows.append(row)
    return rows


def format_sensitivity(rows: list[dict]) -> str:
    """The sensitivity table as text."""
    lines = [f"{'notice':>7}{'give_up':>8}  " + "  ".join(f"{t + ': clar., NTT, TT, p<.05':>34}" for t in TASKS)]
    for r in rows:
        cells = [f"{r[t]['clarifications']:>8.2f}{r[t]['ntt_mean']:>8.2f}{r[t]['tt_mean']:>8.2f}"
                 f"{r[t]['significant']:>6} of {r[t]['seeds']}" for t in TASKS]
        lines.append(f"{r['notice']:>7.3f}{r['give_up']:>8.3f}  " + "  ".join(f"{c:>34}" for c in cells))
    return "\n".join(lines)


# ---- output ---------------------------------------------------------------------------

_TITLES = {"cleanup": ("Table 4", "Clean Up Task Accuracy"), "door": ("Table 5", "Build a Door Task Accuracy")}


_NO_SEED_RESULTS = {k: "-" for k in ("ntt_mean", "ntt_median", "tt_mean", "tt_median", "p_value",
                                     "clarifications_mean", "demonstrated_twice")}


def _title(result: dict) -> tuple[str, str]:
    """Table 4 or 5 and its title, after the seed task a task stands for (its own name beside)."""
    task, key = result["task_name"], result.get("seed_task") or result["task_name"]
    if key not in _TITLES:
        return "Task accuracy", f"{task} (no table of the seed to compare)"
    number, title = _TITLES[key]
    return number, title if key == task else f"{title} ({task})"


def _num(v) -> str:
    if v is None:
        return "-"
    if isinstance(v, str):
        return v
    return f"{v:.2f}".rstrip("0").rstrip(".")


def _range(values: list[int]) -> str:
    return f"{min(values)}-{max(values)}" if values else "-"


def _p_text(p: float | None) -> str:
    if p is None:
        return "-"
    return "< .001" if p < 0.001 else f"{p:.3f}"


def _floor_text(breakdown: dict) -> str:
    """One line of `floor_breakdown`: what a perfect demonstration's goal holds, and what it lacks."""
    cov = breakdown["coverage"]
    extra = ", ".join(f"{_num(n)} {kind}" for kind, n in breakdown["extraneous"].items()) or "none"
    return (f"extraneous {extra}; the moved objects' {_num(cov['pairs'])} pairs carry {_num(cov['directions_learned'])}"
            f" of {_num(2 * cov['pairs'])} directions (not: {_num(cov['held before the move'])} held before the move,"
            f" {_num(cov['along the other axis'])} along the other axis, {_num(cov['beyond reach'])} beyond reach)"
            f" and {_num(cov['next_to_learned'])} Next_To (mean over the ways)")


def format_table(result: dict, per_teacher: bool = False) -> str:
    """Table 4 or 5: the simulation's figures beside the seed's, then the curves."""
    number, title = _title(result)
    seed = result.get("seed_results") or _NO_SEED_RESULTS
    ntt, tt, one = result["ntt"], result["tt"], result["one_demonstration"]
    lines = [
        f"{number}: {title} ({result['teachers']} simulated teachers, {result['design']} design, seed {result['seed']};"
        f" NTT n={ntt['n']}, TT n={tt['n']})",
        f"{'':30}{'NTT':>10}{'NTT seed':>10}{'TT':>10}{'TT seed':>10}",
        f"{'Mean Distance':30}{_num(ntt['mean']):>10}{_num(seed['ntt_mean']):>10}{_num(tt['mean']):>10}{_num(seed['tt_mean']):>10}",
        f"{'Median Distance':30}{_num(ntt['median']):>10}{_num(seed['ntt_median']):>10}"
        f"{_num(tt['median']):>10}{_num(seed['tt_median']):>10}",
        f"{'p-value (' + ('paired' if result['design'] == 'paired' else 'independent') + ')':30}"
        f"{_p_text(result['p_value']):>20}{seed['p_value']:>20}"
        + (f"   (p = {result['p_value']:.2g}, one-tailed)" if result["p_value"] is not None else ""),
        f"{'Clarifications per teacher':30}{'':>20}{_num(result['clarifications_mean']):>10}{_num(seed['clarifications_mean']):>10}",
        f"{'Demonstrated twice':30}{result['demonstrated_twice']:>10}{seed['demonstrated_twice']:>22}",
        f"{'A perfect single demonstration':30}{_num(result['perfect_demonstration']['median']):>10}"
        f"   (median; {min(result['perfect_demonstration']['distances'])}-{max(result['perfect_demonstration']['distances'])}"
        f" over {result['perfect_demonstration']['n']} ways: the floor of the distance;"
        f" {_num(result['perfect_demonstration_stored']['median'])} counting each relation and its converse)",
        f"{'After one demonstration':30}{_num(one['mean']):>10}{_num(seed['ntt_mean']):>10}"
        f"   (mean; median {_num(one['median'])}, range {_range(one['distances'])} over every teacher's first"
        f" demonstration, n={one['n']}, learned and unclarified; beside it the seed's NTT)",
        f"{'Where the floor comes from':30}{_floor_text(result['floor_breakdown'])}",
        f"{'Raw relations per action':30}{' '.join(str(n) for n in result.get('raw_relations_per_action', [])):>10}"
        f"   (as the robot stores them; counted once, a relation and its converse one:"
        f" {' '.join(str(n) for n in result.get('relations_per_action_once', []))})"
        + ("   (seed: \"more than 30\", 6.2)" if result.get("seed_task") == "door" else ""),
        *([f"Sessions taught through the engine; journals: {result['journals']}"] if result.get("journals") else []),
        "",
        "Accuracy after each demonstration (mean task distance): "
        + "; ".join(f"{c} " + ", ".join(f"#{d['demonstration']} {_num(d['distance'])} (n={d['teachers']})"
                                          for d in result["accuracy_after_demonstration"][c]) for c in ("NTT", "TT")),
        "Figure 17, per clarification k: actions reaching k, mean change in specificity, mean action distance",
    ]
    for c in result["accuracy_after_clarification"]:
        lines.append(f"  k={c['clarification']:<3}{c['actions']:>4} actions{c['specificity_change']:>+9.2f}{c['action_distance']:>9.2f}")
    if per_teacher:
        lines.append(f"{'teacher':>8}{'group':>6}{'NTT distance':>14}{'demos':>7}{'TT distance':>13}{'clarifications':>16}")
        for r in result["rows"]:
            n, t = r["ntt"] or {}, r["tt"] or {}
            lines.append(f"{r['teacher']:>8}{r['group']:>6}{n.get('distance', '-'):>14}{n.get('demonstrations', '-'):>7}"
                         f"{t.get('distance', '-'):>13}{t.get('clarifications', '-'):>16}")
    return "\n".join(lines)


def plot(results: list[dict], path: str | Path) -> Path:
    """Figure 17 and the accuracy curves (`figure`) to a PNG."""
    import matplotlib.pyplot as plt

    fig = figure(results)
    path = Path(path)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def figure(results: list[dict]):
    """Figure 17 and the accuracy curves, one column per task; each panel compares like with
    like: per action (top two: the change in specificity and the action's distance to the
    expert's, per clarification, TT) or per whole task (bottom: NTT and TT after each
    demonstration, and TT after its clarifications)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    fig, axes = plt.subplots(3, len(results), figsize=(5 * len(results), 10), squeeze=False)
    for col, result in enumerate(results):
        full = result["accuracy_after_clarification"]
        curve = [c for c in full if c["clarification"] > 0]
        top, middle, bottom = axes[0][col], axes[1][col], axes[2][col]
        top.bar([c["clarification"] for c in curve], [c["specificity_change"] for c in curve], color="tab:blue")
        top.axhline(0, color="black", linewidth=0.5)
        top.set_title(f"{_title(result)[1]}: Fig. 17 (simulated)", fontsize=9)
        top.set_xlabel("clarification")
        top.set_ylabel("per action: mean change in\nspecificity (objectives)")
        middle.plot([c["clarification"] for c in full], [c["action_distance"] for c in full], "o-", color="tab:green",
                    label="TT, per action")
        middle.set_xlabel("clarification")
        middle.set_ylabel("per action: distance to\nthe expert's objectives")
        middle.legend(fontsize=7)
        for condition, style in (("NTT", "s--"), ("TT", "o-")):
            demos = result["accuracy_after_demonstration"][condition]
            bottom.plot([d["demonstration"] for d in demos], [d["distance"] for d in demos], style,
                        label=f"{condition}, whole task, after each demonstration")
        tt = result["tt"]
        if tt["n"]:
            last = max((d["demonstration"] for d in result["accuracy_after_demonstration"]["TT"]), default=1)
            bottom.plot([last + 0.5], [tt["mean"]], "o", color="tab:orange", markerfacecolor="none",
                        label="TT, whole task, after its clarifications")
        bottom.set_xlabel("demonstration (the open circle: TT after its clarifications)")
        for axis in (top, middle):
            axis.xaxis.set_major_locator(MaxNLocator(integer=True))
        shown = [d["demonstration"] for c in ("NTT", "TT") for d in result["accuracy_after_demonstration"][c]]
        bottom.set_xticks(range(1, max(shown, default=1) + 1))  # whole demonstrations only, even when all showed it once
        bottom.set_ylabel("whole task: distance\nto the expert's goal")
        bottom.legend(fontsize=7)
    fig.tight_layout()
    return fig


if __name__ == "__main__":
    import sys

    numbers = [int(a) for a in sys.argv[1:] if a.isdigit()]
    n, s = (numbers + [18, 0][len(numbers):])[:2]
    chosen: Design = "paired" if "--paired" in sys.argv else "seed"
    for name in TASKS:
        print(format_table(run_experiment(name, n, s, design=chosen), per_teacher="--rows" in sys.argv))
        print()
