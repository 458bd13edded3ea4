"""One teacher model for both tasks (issue 28.3): re-demonstration is a teacher's rule (show it
again when more of the goal looked wrong than they let pass), and the calibration fits both
tasks at once over several seeds with its error per target. Mechanisms only, never a value."""

from __future__ import annotations

import numpy as np
from hypothesis import given
from hypothesis import strategies as st

from engine.transparency import clarify, relations
from studies.teachers import model as teacher_model
from studies.transparency import experiment
from tests.transparency.teachers import NEVER_AGAIN, simulated_teacher

MODELS = relations.load_models()


def _first_share(task: str, index: int) -> float:
    spec, teacher = simulated_teacher(task, index, **NEVER_AGAIN)
    return experiment.non_transparent(spec, teacher, experiment.relation_models(spec), np.random.default_rng(index)).wrong_share


def test_a_teacher_shows_it_again_exactly_when_more_of_the_goal_looked_wrong_than_they_let_pass():
    share, index = next((s, i) for i in range(40) if (s := _first_share("cleanup", i)) > 0)
    assert 0 < share <= 1
    for threshold, demonstrations in ((share / 2, 2), (share, 1), (1.0, 1)):
        spec, teacher = simulated_teacher("cleanup", index, ntt__again_above=threshold)
        session = experiment.non_transparent(spec, teacher, experiment.relation_models(spec), np.random.default_rng(index))
        assert session.wrong_share == share  # the first execution is the same whatever they then decide
        assert session.demonstrations == demonstrations
        assert session.looked_wrong


def test_a_placement_the_teacher_judges_right_adds_nothing_wrong_and_a_stray_object_is_all_wrong():
    spec, teacher = simulated_teacher("cleanup", 0)
    table = teacher_model.Table(spec, dict(spec.initial_positions()))
    arch = table.positions["yellow_arch"]
    beside = (arch[0] + 0.05, arch[1], arch[2])
    assert teacher_model.placement_judgement(spec, teacher, table, "yellow_block", beside, set()) == (0, 1)
    assert teacher_model.placement_judgement(spec, teacher, table, "blue_block", beside, set()) == (1, 1)
    assert teacher_model.wrong_share(0, 0) == 0.0


@given(st.floats(0, 1), st.floats(0, 1), st.floats(0, 1), st.floats(0, 1))
def test_the_chance_of_showing_it_again_is_the_rules_over_the_drawn_thresholds(share, other, a, b):
    low, high = min(a, b), max(a, b)
    chance = experiment._again_chance(share, low, high)
    assert 0.0 <= chance <= 1.0
    if share <= low:
        assert chance == 0.0
    if share > high:
        assert chance == 1.0
    if other >= share:
        assert experiment._again_chance(other, low, high) >= chance


def test_the_calibration_fits_both_tasks_at_once_over_several_seeds_with_its_error_per_target(monkeypatch):
    monkeypatch.setattr(experiment, "NOTICE_GRID", (0.2, 0.5))
    monkeypatch.setattr(experiment, "GIVE_UP_GRID", (0.3,))
    monkeypatch.setattr(experiment, "CONTENT_GRID", (0.8,))
    result = experiment.calibrate(teachers=2, seeds=range(2))
    assert result["seeds"] == [0, 1]
    notices = [r["notice"] for r in result["tt_grid"]]  # one row per point evaluated
    assert notices == sorted(set(notices)) and all(0 <= n <= 1 for n in notices)
    best = result["best"]["tt.notice"]
    assert best == min(result["tt_grid"], key=lambda r: r["error"])["notice"]
    coarse = result["axes"]["tt.notice"]
    assert {0.2, 0.5} <= set(coarse) and set(result["refined"]["tt.notice"]) <= set(notices)
    assert not (best == coarse[0] > 0 or best == coarse[-1] < 1)  # never on an edge it could look beyond
    assert set(result["fit"]) == {f"{what}, {t}" for t in experiment.TASKS
                                  for what in ("clarifications", "share demonstrating twice")}
    for target in result["fit"].values():
        assert target["error"] == round(target["fitted"] - target["target"], 4)
    low, high = result["best"]["ntt.again_above"]
    assert 0 <= low <= high <= 1
    assert result["best"]["tt.content"] == 0.8
    text = experiment.format_calibration(result)
    assert "the fit, per target" in text and "again_above" in text


def test_the_grid_grows_a_step_where_its_best_point_is_on_its_edge_and_never_beyond_a_probability():
    axes = ((0.35, 0.5, 0.65), (0.3, 0.45), (0.8,))
    assert experiment.grown_axes(axes, (0.65, 0.3, 0.8)) == ((0.35, 0.5, 0.65, 0.8), (0.15, 0.3, 0.45), (0.8,))
    assert experiment.grown_axes(axes, (0.5, 0.45, 0.8)) == ((0.35, 0.5, 0.65), (0.3, 0.45, 0.6), (0.8,))
    assert experiment.grown_axes(((0.8, 0.95), (0.1, 0.5)), (0.95, 0.1)) == ((0.8, 0.95, 1.0), (0.0, 0.1, 0.5))
    at_bounds = ((0.8, 1.0), (0.0, 0.5))
    assert experiment.grown_axes(at_bounds, (1.0, 0.0)) == at_bounds
    inside = ((0.2, 0.4, 0.6),)
    assert experiment.grown_axes(inside, (0.4,)) == inside


def test_the_grid_is_searched_at_half_its_spacing_around_its_best_point_within_the_bounds():
    axes = ((0.5, 0.65, 0.8, 0.95, 1.0), (0.3, 0.45, 0.6), (0.8,))
    assert experiment.refined_axes(axes, (1.0, 0.45, 0.8)) == ((0.975, 1.0), (0.375, 0.45, 0.525), (0.8,))


def _listener(content: float) -> teacher_model.Listener:
    spec, teacher = simulated_teacher("cleanup_seed", 0, tt__notice=1.0, tt__misread=0.0, tt__wrong_forget=0.0,
                                      tt__only_consider=0.0, tt__content=content)
    return teacher_model.Listener(spec, teacher, "yellow_block")


GOAL_HEARD = (relations.parse_relation("Next_To(yellow_arch, yellow_block)"),
              relations.parse_relation("Top_Of(yellow_block, blue_block)"))


def test_a_teacher_who_hears_the_whole_goal_of_the_action_lets_the_rest_be_with_their_content():
    rng = np.random.default_rng(0)
    assert _listener(content=1.0).respond(GOAL_HEARD, rng) is None
    assert _listener(content=0.0).respond(GOAL_HEARD, rng) == clarify.Forget("blue_block")


def test_content_does_not_let_a_statement_pass_that_leaves_the_goal_out():
    wrong_only = GOAL_HEARD[1:]
    assert _listener(content=1.0).respond(wrong_only, np.random.default_rng(0)) == clarify.Forget("blue_block")


def test_the_teachers_long_statement_is_the_longest_the_robot_makes():
    """The teacher model knows that a statement of the robot's most objectives may leave goal
    relations out: its own constant (it imports nothing of the engine) must be the robot's."""
    assert teacher_model.LONG_STATEMENT == clarify.SAID_AT_MOST
