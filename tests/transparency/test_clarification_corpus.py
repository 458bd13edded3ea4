"""The clarification dialogue of seed 002 across a corpus of a person's own words, other layouts
and contradicting demonstrations (tests/transparency/clarification_corpus.toml).

Answers run on an engine fed by hand (tests/transparency/table_session.py); whole sessions run
in the kinematic tabletop world, are journaled and replayed with `replay --check`.
"""

from __future__ import annotations

import itertools
import random
import tomllib
from pathlib import Path

import numpy as np
import pytest

from adapters.session_script import parse_script
from engine.tasks.projection import clarification_text
from engine import app, subsystems, world
from engine.cli.session import run_local
from engine.settings import Settings
from common.relation_forms import normalised
from engine.transparency import learning, relations
from studies.transparency.goal_distance import goal_distance
from engine.tasks import view as tasks_view
from engine.tasks import subsystem as tasks
from studies.tasks import spec as task_world
from replay.check import check
from replay.reader import read_journal
from schemas import events
from tests.nlu.corpus import dialogue_acts
from tests.transparency.table_session import TableSession, of_kind, said, scene_objects, task_objects

CORPUS = tomllib.loads((Path(__file__).parent / "clarification_corpus.toml").read_text())
TEACHING = CORPUS["teaching"]
SPEC = task_world.load_task(TEACHING["task"])
MODELS = relations.load_models()
CHOSEN = subsystems.default_subsystems


def _generated(answer: dict, index: int) -> list[str]:
    """`count` phrasings drawn (seeded) from the answer's openers x phrasings x closers."""
    spec = answer.get("generated")
    if not spec:
        return []
    every = sorted({f"{o}{p}{c}" for o, p, c in itertools.product(spec["openers"], spec["phrasings"], spec["closers"])})
    return random.Random(CORPUS["seed"] + index).sample(every, spec["count"])


def _cases(key: str) -> list:
    out = []
    for i, answer in enumerate(CORPUS["answers"]):
        phrasings = answer.get(key, []) + (_generated(answer, i) if key == "phrasings" else [])
        out += [pytest.param(answer, text, id=f"{answer['edit']}: {text}") for text in phrasings]
    return out


def _shown() -> TableSession:
    """The taught state every answer starts from: the robot showing the keystone's move."""
    s = TableSession(CHOSEN, task_objects(SPEC))
    s.run(TEACHING["demonstration"] + TEACHING["showing"])
    assert s.value.learning.mode == learning.EXECUTING and s.value.learning.execution.phase == "place"
    return s


def _answer(text: str) -> tuple[TableSession, learning.LearningState, list]:
    s = _shown()
    before = s.value.learning
    return s, before, s.say(text)


@pytest.fixture(scope="module")
def canonical() -> dict[str, events.TaskGoalClarified]:
    """Each answer's canonical phrase and the one clarification it makes."""
    out = {}
    for answer in CORPUS["answers"]:
        _, _, records = _answer(answer["canonical"])
        (clarified,) = of_kind(records, events.TaskGoalClarified)
        out[answer["edit"]] = clarified
    return out


def test_every_canonical_phrase_makes_its_edit_and_changes_the_objectives(canonical):
    for answer in CORPUS["answers"]:
        clarified = canonical[answer["edit"]]
        assert clarification_text(clarified) == answer["edit"]
        assert clarified.object == "blue_keystone" and clarified.before != clarified.after


@pytest.mark.parametrize("answer, text", _cases("phrasings"))
def test_a_phrasing_of_an_answer_makes_the_edit_of_its_canonical_phrase(answer, text, canonical):
    s, _, records = _answer(text)
    (clarified,) = of_kind(records, events.TaskGoalClarified)
    expected = canonical[answer["edit"]]
    assert (clarified.edit, clarified.before, clarified.after, clarified.goal) == (
        expected.edit, expected.before, expected.after, expected.goal)
    assert not of_kind(records, events.TaskCommandRefused)


@pytest.mark.parametrize("answer, text", _cases("unparsed"))
def test_words_the_lexicon_lacks_are_answered_and_lose_nothing(answer, text):
    s, before, records = _answer(text)
    assert said(records), text  # never silence
    assert s.value.learning == before
    # and the dialogue goes on where it was: the canonical phrase still works
    assert of_kind(s.say(answer["canonical"]), events.TaskGoalClarified)


@pytest.mark.parametrize("text", CORPUS["unasked"]["phrasings"])
def test_an_answer_to_a_question_not_asked_is_said_so_and_changes_nothing(text):
    s, before, records = _answer(text)
    assert len(said(records)) == 1, said(records)
    assert s.value == _shown().value and s.value.learning == before
    assert not of_kind(records, events.TaskGoalClarified) and not of_kind(records, events.TaskCommandRefused)


@pytest.mark.parametrize("text", dialogue_acts())
def test_a_yes_or_an_okay_while_a_move_is_shown_is_never_a_follow_up_and_is_answered_as_when_idle(text):
    s, before, records = _answer(text)
    idle = TableSession(CHOSEN, task_objects(SPEC))
    assert not of_kind(records, events.FollowUpResolved) and not of_kind(records, events.GoalSubmitted), text
    assert s.value.learning == before
    assert said(records) == said(idle.say(text)) and len(said(records)) == 1, (text, said(records))


@pytest.mark.parametrize("case", CORPUS["unknown"], ids=lambda c: c["line"])
def test_an_object_not_on_the_table_is_named_and_changes_nothing(case):
    s, before, records = _answer(case["line"])
    assert said(records) == [case["says"]]
    (refused,) = of_kind(records, events.TaskCommandRefused)
    assert case["says"].startswith(f"Sorry, {refused.reason}")
    assert s.value.learning == before


@pytest.mark.parametrize("case", CORPUS["unchanged"], ids=lambda c: c["line"])
def test_a_clarification_that_changes_nothing_is_said_so_and_kept(case):
    s, before, records = _answer(case["line"])
    assert said(records) == [case["says"]]
    (clarified,) = of_kind(records, events.TaskGoalClarified)
    assert normalised(clarified.after) == normalised(clarified.before)
    clarifications = learning.task(s.value.learning).clarifications
    assert len(clarifications) == len(learning.task(before).clarifications) + 1  # what was said is kept


@pytest.mark.parametrize("case", CORPUS["corrections"], ids=lambda c: " / ".join(c["lines"]))
def test_a_corrected_answer_is_answered_in_words_each_time(case):
    s = _shown()
    for line in case["lines"]:
        assert said(s.say(line)), line


@pytest.mark.parametrize("case", CORPUS["corrections"], ids=lambda c: " / ".join(c["lines"]))
def test_a_corrected_answer_leaves_the_objectives_the_right_answer_leaves(case):
    s = _shown()
    for line in case["lines"]:
        s.say(line)
    right = _shown()
    right.say(case["canonical"])
    assert learning.current_action(s.value.learning) == learning.current_action(right.value.learning)


# --- whole sessions on other layouts ----------------------------------------------------------
@pytest.fixture(scope="module")
def sessions(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("corpus")
    runs = {}
    for session in CORPUS["sessions"]:
        log = out / f"{session['name']}.mcap"
        outcome = run_local(session["scene"], parse_script(session["lines"]), log, Settings(), physics=False)
        assert outcome.result.completed, (session["name"], outcome.result.problem)
        runs[session["name"]] = (outcome, read_journal(outcome.log))
    return runs


def _records(read, kind: type) -> list:
    return [e.record for e in read.entries if isinstance(e.record, kind)]


@pytest.mark.parametrize("session", CORPUS["sessions"], ids=lambda s: s["name"])
def test_a_session_on_another_layout_does_what_a_person_expects(session, sessions):
    outcome, read = sessions[session["name"]]
    expect = session["expect"]
    robot = [t.removeprefix("robot: ") for t in outcome.result.transcript if t.startswith("robot: ")]
    for line in expect.get("says", []):
        assert line in robot, (line, robot)
    for part in expect.get("never", []):
        assert not [t for t in robot if part in t], (part, robot)
    assert len(_records(read, events.TaskCommandRefused)) == expect.get("refused", 0)
    if "clarified" in expect:
        assert [clarification_text(c) for c in _records(read, events.TaskGoalClarified)] == expect["clarified"]

    state = app.fold_entries(read.entries)
    spec = task_world.load_task(session["task"])
    (name,) = [t.name for t in state[tasks.NAME].learning.tasks]
    learned = tasks_view.learned_goal(state[tasks.NAME], name)
    if expect.get("expert_goal_holds"):
        table = {oid: tuple(o.pose[:3]) for oid, o in state[world.NAME].objects.items()}
        assert [r for r in spec.expert_goal() if not relations.holds(MODELS, r, table)] == []
    for oid in expect.get("goal_lacks", []):
        assert not [r for r in learned if oid in (r.a, r.b)]
    ended = _records(read, events.TaskDemonstrationEnded)[-1]
    assert list(ended.lost_moves) == expect.get("lost_moves", [])
    assert set(expect.get("dropped", [])) <= {str(r) for r in ended.dropped}
    started = _records(read, events.TaskExecutionStarted)[-1]
    if expect.get("goal_unchanged_by_layout"):
        assert started.goal == ended.goal
    if expect.get("distance_not_above"):
        shown = list(started.goal)
        assert goal_distance(spec.expert_goal(), learned) <= goal_distance(spec.expert_goal(), shown)

    result = check(read.entries, read.metadata)
    assert result.divergence is None, result.divergence


# --- seeded layouts -----------------------------------------------------------------------------
LAYOUTS = CORPUS["layouts"]
PARTNER = {x: y for r in SPEC.expert_goal() for x, y in ((r.a, r.b), (r.b, r.a))}  # who goes next to whom


def _layouts() -> list[dict[str, tuple[float, float]]]:
    rng = np.random.default_rng(LAYOUTS["seed"])
    ids = sorted(o.id for o in SPEC.objects)
    out = []
    while len(out) < LAYOUTS["count"]:
        xy = np.column_stack([rng.uniform(*LAYOUTS["x"], len(ids)), rng.uniform(*LAYOUTS["y"], len(ids))])
        gaps = [np.linalg.norm(xy[i] - xy[j]) for i, j in itertools.combinations(range(len(ids)), 2)]
        if min(gaps) >= LAYOUTS["min_separation"]:
            out.append({oid: (round(float(x), 3), round(float(y), 3)) for oid, (x, y) in zip(ids, xy)})
    return out


def _lay_out(s: TableSession, layout: dict) -> None:
    for oid, (x, y) in sorted(layout.items()):
        s.move(oid, x, y)


def _demonstrated(layout: dict | None = None) -> TableSession:
    s = TableSession(CHOSEN, task_objects(SPEC))
    s.run(TEACHING["demonstration"])
    if layout is not None:
        _lay_out(s, layout)
    return s


@pytest.mark.parametrize("layout", _layouts(), ids=lambda l: "layout-" + "-".join(f"{x}_{y}" for x, y in l.values()))
def test_on_another_layout_the_robot_keeps_the_learned_goal_and_places_each_object_by_it(layout):
    s = _demonstrated(layout)
    learned = learning.learned_goal(s.value.learning)
    out = s.say(f"Will you show me how to {SPEC.phrase}?")
    while s.value.learning.mode == learning.EXECUTING:
        action = learning.current_action(s.value.learning)
        out += s.say("Okay Simon, I did that.")
        out += s.say(f"Only consider {SPEC.names()[PARTNER[action.object]]}")
        out += s.run("@human placeObject " + action.object + " pointed")
        out += s.say("Okay Simon, let's move on.")
    assert of_kind(out, events.TaskExecutionStarted)[0].goal == tuple(learned)
    assert not [t for t in said(out) if t.startswith("Sorry")], said(out)
    assert [r for r in SPEC.expert_goal() if not relations.holds(MODELS, r, s.positions)] == []
    after = learning.learned_goal(s.value.learning)
    assert goal_distance(SPEC.expert_goal(), after) < goal_distance(SPEC.expert_goal(), learned)
    assert check(s.engine.journal.entries, {}).divergence is None


@pytest.mark.parametrize("layout", _layouts(), ids=lambda l: "layout-" + "-".join(f"{x}_{y}" for x, y in l.values()))
def test_a_second_demonstration_on_another_layout_and_side_keeps_only_what_both_share(layout):
    s = _demonstrated()
    first = learning.learned_goal(s.value.learning)
    _lay_out(s, layout)
    offset = LAYOUTS["side_offset"]
    lines = ["human: Let me show you again"]
    for obj in learning.task(s.value.learning).demonstrations[0].order:
        side = -1.0 if _right_in_first(s, obj) else 1.0  # the other side of its partner than demonstration 1
        x, y = s.positions[PARTNER[obj]][0] + side * offset, s.positions[PARTNER[obj]][1]
        lines += ["human: I am moving an object", f"@human placeObject {obj} {x:.3f},{y:.3f}",
                  "human: Did you see that, Simon?"]
    lines.append(f"human: That's it Simon, that's how you {SPEC.phrase}")
    out = s.run("\n".join(lines))
    second = learning.learned_goal(s.value.learning)
    (ended,) = of_kind(out, events.TaskDemonstrationEnded)
    assert ended.demonstrations == 2 and ended.lost_moves == ()
    assert set(ended.dropped) == set(first) - set(second)
    assert normalised(SPEC.expert_goal()) <= normalised(second)  # what both share stays
    assert goal_distance(SPEC.expert_goal(), second) < goal_distance(SPEC.expert_goal(), first)
    sides = {r.name for r in second if r.name in (relations.LEFT_OF, relations.RIGHT_OF)}
    assert not sides, second  # the sides contradict each other, so neither is a goal
    assert check(s.engine.journal.entries, {}).divergence is None


def _right_in_first(s: TableSession, obj: str) -> bool:
    """Whether demonstration 1 put `obj` to the right of its partner."""
    first = learning.task(s.value.learning).demonstrations[0]
    (move,) = [m for m in first.moves if m.object == obj]
    return relations.Relation(relations.RIGHT_OF, obj, PARTNER[obj]) in move.objectives


def test_the_corpus_layout_scenes_are_other_layouts_of_the_task():
    """The scene files the sessions use hold the task's objects elsewhere, one more or one fewer."""
    for session in CORPUS["sessions"]:
        task = {o.id: o for o in task_objects(task_world.load_task(session["task"]))}
        scene = {o.id: o for o in scene_objects(session["scene"])}
        assert all(scene[oid].type == task[oid].type for oid in set(scene) & set(task))
        assert len(set(scene) ^ set(task)) <= 1, session["scene"]
    task = {o.id: o for o in task_objects(SPEC)}
    moved = {o.id: o for o in scene_objects("cleanup_moved")}
    assert sorted(moved) == sorted(task) and all(moved[i].position[:2] != task[i].position[:2] for i in task)


@pytest.mark.parametrize("layout", _layouts(), ids=lambda l: "layout-" + "-".join(f"{x}_{y}" for x, y in l.values()))
def test_where_the_taught_objectives_cannot_all_hold_the_robot_points_where_one_reference_s_do(layout):
    """After a relayout the demonstration's objectives name references now far apart: the robot's
    compromise keeps every relation with one of them, rather than a point between them where none holds."""
    from engine.transparency import placement

    s = _demonstrated(layout)
    beliefs = tasks.beliefs_of(s.engine.state)
    for action in learning.plan(s.value.learning).actions:
        chosen = placement.placement(action, beliefs, MODELS)
        if chosen.satisfiable:
            continue
        by_reference = {}
        for r in action.objectives:
            other = r.b if r.a == action.object else r.a
            by_reference.setdefault(other, []).append(r in chosen.satisfied)
        assert any(all(held) for held in by_reference.values()), (action.object, chosen)


@pytest.mark.parametrize("layout", _layouts(), ids=lambda l: "layout-" + "-".join(f"{x}_{y}" for x, y in l.values()))
def test_the_non_transparent_robot_shows_the_task_on_another_layout_without_stating_a_relation(layout):
    """Non-transparent (7.1): speech and pointing say what to do, never the internal representation,
    even where the taught objectives cannot all hold on the new layout."""
    s = TableSession(CHOSEN, task_objects(SPEC), Settings(transparent=False))
    s.run(TEACHING["demonstration"])
    _lay_out(s, layout)
    out = s.say(f"Will you show me how to {SPEC.phrase}?")
    while s.value.learning.mode == learning.EXECUTING:
        out += s.say("Okay Simon, I did that.")
        out += s.run(f"@human placeObject {learning.current_action(s.value.learning).object} pointed")
        out += s.say("Okay Simon, let's move on.")
    spoken = said(out)
    assert len(of_kind(out, events.TaskPlacementChosen)) == 2 and spoken[-1] == f"That is how you {SPEC.phrase}."
    phrases = ("next to", "left of", "right of", "on top of", "below")
    assert [t for t in spoken if any(p in t for p in phrases)] == []
