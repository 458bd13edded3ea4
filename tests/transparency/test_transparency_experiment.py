"""The simulated study of seed 002: the teacher model's mechanisms, the design, the output.

No test here asserts the direction or the size of the TT/NTT difference: that is the
study's result (docs/studies.md), not a requirement.
"""

import numpy as np
import pytest

from engine.transparency import relations
from studies.teachers import model as teacher_model
from studies.transparency import experiment
from studies.tasks import spec as world
from tests.transparency.teachers import IDEAL_TT, NEVER_AGAIN, simulated_teacher



def test_the_door_task_has_twenty_one_tags_and_the_expert_goal_of_table_3():
    door = world.load_task("door")
    assert len(door.objects) == 21
    assert len(door.expert_goal()) == 10
    named = {x for r in door.expert_goal() for x in (r.a, r.b)}
    assert {"tag_15", "tag_17", "tag_18"} <= named
    assert all(o.fixed for o in door.objects if o.id.startswith("tag_"))
    assert len(world.load_task("cleanup").expert_goal()) == 2


def test_every_parameter_of_the_teacher_model_says_where_it_comes_from():
    rows = teacher_model.parameter_table()
    names = {name for name, *_ in rows}
    assert {"ntt.again_above", "tt.misread", "tt.wrong_forget", "tt.unknown_relation", "tt.give_up",
            "demonstration.next_to_distance", "ntt.judge_next_to"} <= names
    assert all(kind in ("source", "calibrated", "guess") and reason for _, _, kind, reason in rows)


@pytest.mark.parametrize("task,index", [("cleanup", 0), ("cleanup", 3), ("door", 1)])
def test_a_teacher_who_never_clarifies_ends_with_the_distance_of_one_demonstration(task, index):
    spec, teacher = simulated_teacher(task, index, tt__notice=0.0, tt__misread=0.0, tt__add_missing=0.0, **NEVER_AGAIN)
    models = relations.load_models()
    tt = experiment.transparent(spec, teacher, models, np.random.default_rng(7))
    ntt = experiment.non_transparent(spec, teacher, models, np.random.default_rng(7))
    assert tt.clarifications == 0
    assert tt.distance == tt.after_demonstrations[0]
    assert ntt.demonstrations == 1
    assert tt.distance == ntt.distance  # the same demonstration, and nothing said about it


@pytest.mark.parametrize("index", range(4))
def test_a_teacher_without_errors_and_with_unlimited_patience_teaches_the_clean_up_exactly(index):
    spec, teacher = simulated_teacher("cleanup", index, **IDEAL_TT)
    session = experiment.transparent(spec, teacher, relations.load_models(), np.random.default_rng(100 + index))
    assert session.distance == 0
    assert session.clarifications == session.attempts  # nothing went unrecognised


def test_a_wrong_forget_increases_the_distance():
    models = relations.load_models()
    worse = 0
    for index in range(3):
        spec, careful = simulated_teacher("cleanup", index, **{**IDEAL_TT, "tt__add_missing": 0.0, "tt__patience": 20})
        _, confused = simulated_teacher("cleanup", index, **{**IDEAL_TT, "tt__add_missing": 0.0, "tt__patience": 20, "tt__wrong_forget": 1.0})
        right = experiment.transparent(spec, careful, models, np.random.default_rng(index))
        wrong = experiment.transparent(spec, confused, models, np.random.default_rng(index))
        assert wrong.distance >= right.distance
        worse += wrong.distance > right.distance
    assert worse >= 1


def test_a_teacher_who_is_never_satisfied_demonstrates_as_often_as_they_will():
    spec, teacher = simulated_teacher("cleanup", 0, ntt__again_above=-1.0)
    session = experiment.non_transparent(spec, teacher, relations.load_models(), np.random.default_rng(0))
    assert session.demonstrations == teacher.max_demonstrations == 2
    assert len(session.after_demonstrations) == 2 and session.distance == session.after_demonstrations[-1]


def test_the_teacher_judges_with_their_own_notion_of_next_to():
    spec, teacher = simulated_teacher("cleanup", 0)
    near = relations.Relation(relations.NEXT_TO, "a", "b")
    just_inside = {"a": (0.0, 0.0, 0.0), "b": (teacher.judge_next_to - 0.001, 0.0, 0.0)}
    just_outside = {"a": (0.0, 0.0, 0.0), "b": (teacher.judge_next_to + 0.001, 0.0, 0.0)}
    assert teacher_model.looks_right(teacher, near, just_inside)
    assert not teacher_model.looks_right(teacher, near, just_outside)


def test_the_seed_design_has_counterbalanced_groups_with_one_condition_per_task():
    model = teacher_model.load_model()
    assert experiment.group_sizes(18, model) == (8, 10)
    door, cleanup = (experiment.ntt_group_of(world.load_task(t)) for t in ("door", "cleanup"))
    assert experiment.conditions(door, "A") == ("NTT",) and experiment.conditions(cleanup, "A") == ("TT",)
    assert experiment.conditions(door, "B") == ("TT",) and experiment.conditions(cleanup, "B") == ("NTT",)
    result = experiment.run_experiment("cleanup", teachers=4, seed=3)
    assert result["test"] == "one-tailed independent Student's t-test"
    assert all((r["ntt"] is None) != (r["tt"] is None) for r in result["rows"])
    assert result["ntt"]["n"] + result["tt"]["n"] == 4


def test_the_paired_design_gives_every_teacher_both_conditions_and_the_output_has_the_curves(tmp_path):
    result = experiment.run_experiment("door", teachers=2, seed=5, design="paired")
    assert all(r["ntt"] is not None and r["tt"] is not None for r in result["rows"])
    assert result["test"] == "one-tailed paired t-test"
    curve = result["accuracy_after_clarification"]
    assert curve and curve[0]["clarification"] == 0 and curve[0]["specificity_change"] == 0
    assert result["accuracy_after_demonstration"]["NTT"][0]["teachers"] == 2
    text = experiment.format_table(result, per_teacher=True)
    assert "Table 5" in text and "Mean Distance" in text and "80.38" in text and "Figure 17" in text
    assert experiment.plot([result], tmp_path / "fig17.png").stat().st_size > 0


def test_each_row_of_the_figure_plots_like_with_like_and_says_which():
    """Fig. 17 (issue 28.5): the top two rows per action, the bottom row per whole task, each
    panel's axis and every curve's label saying so."""
    import matplotlib.pyplot as plt

    result = experiment.run_experiment("door", teachers=2, seed=5, design="paired")
    fig = experiment.figure([result, result])
    try:
        rows = [[ax for ax in fig.axes if ax.get_subplotspec().rowspan.start == row] for row in range(3)]
        assert [len(r) for r in rows] == [2, 2, 2]
        for ax in rows[0] + rows[1]:
            assert ax.get_ylabel().startswith("per action")
            assert all("whole task" not in t.get_text() for t in (ax.get_legend().get_texts() if ax.get_legend() else []))
        for ax in rows[2]:
            assert ax.get_ylabel().startswith("whole task")
            labels = [t.get_text() for t in ax.get_legend().get_texts()]
            assert labels and all("whole task" in label for label in labels)
    finally:
        plt.close(fig)


def test_the_experiment_is_deterministic_for_a_seed():
    a = experiment.run_experiment("cleanup", teachers=4, seed=11)
    assert a == experiment.run_experiment("cleanup", teachers=4, seed=11)
    assert experiment.run_experiment("door", teachers=2, seed=5) == experiment.run_experiment("door", teachers=2, seed=5)


def test_a_teacher_without_errors_demonstrating_once_lands_on_the_perfect_demonstrations_floor():
    """The floor `perfect_demonstration_distances` prints is what an error-free NTT teacher gets."""
    floor = experiment.perfect_demonstration_distances("cleanup")
    assert len(floor) == 18  # 3 sides x 3 sides x 2 orders
    exact = dict(NEVER_AGAIN, demonstration__placement_noise=0.0, demonstration__bump_rate=0.0,
                 demonstration__extra_move_rate=0.0, demonstration__next_to_distance=0.10)
    for index in range(4):
        spec, teacher = simulated_teacher("cleanup", index, **exact)
        session = experiment.non_transparent(spec, teacher, experiment.relation_models(spec), np.random.default_rng(index))
        assert session.demonstrations == 1 and session.distance in floor
