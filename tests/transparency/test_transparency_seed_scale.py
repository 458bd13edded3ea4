"""The tasks at the seed's scale (issue 19, point 3): the relation alphabet of the "seed"
profile, the larger door, task files by name or path."""

from __future__ import annotations

import json

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine.transparency import relations
from studies.transparency import experiment
from studies.tasks import spec as world
from engine.transparency.relations import Relation
from engine.transparency.relations_data import generate

SEED_MODELS = relations.DATA_DIR / "models_seed.json"
SEED_EXAMPLES = relations.DATA_DIR / "examples_seed.json"


def test_the_default_examples_are_what_the_generator_makes():
    assert json.loads(relations.EXAMPLES_PATH.read_text()) == generate.generate()


def test_the_seed_models_are_trained_from_the_seed_examples():
    examples = generate.generate(profile="seed")
    assert json.loads(SEED_EXAMPLES.read_text()) == examples
    # Each example also one of its converse (7.2's identities), so Right_Of mirrors Left_Of.
    trained = relations.train_models(relations.load_examples(SEED_EXAMPLES).examples, converses=True)
    assert trained == relations.load_models(SEED_MODELS)
    assert trained.get("Left_Of").n == 2 * relations.train_models(relations.load_examples(SEED_EXAMPLES).examples).get("Left_Of").n


def test_under_the_seed_models_a_next_to_placement_is_also_its_direction_and_a_diagonal_both():
    today, seed = relations.load_models(), relations.load_models(SEED_MODELS)
    at = {"a": (0.12, 0.0, 0.0), "b": (0.0, 0.0, 0.0)}  # a 12 cm to the right of b: "to the right of" (2.2)
    for models in (today, seed):
        assert relations.holds(models, Relation("Next_To", "a", "b"), at) and relations.holds(models, Relation("Right_Of", "a", "b"), at)
        assert not relations.holds(models, Relation("Top_Of", "a", "b"), at) and not relations.holds(models, Relation("Bottom_Of", "a", "b"), at)
    diagonal = {"a": (-0.4, -0.4, 0.0), "b": (0.0, 0.0, 0.0)}  # as G2's panel is Left_Of and Bottom_Of tag 17
    assert relations.holds(seed, Relation("Left_Of", "a", "b"), diagonal) and relations.holds(seed, Relation("Bottom_Of", "a", "b"), diagonal)
    assert not relations.holds(today, Relation("Left_Of", "a", "b"), diagonal)
    out_of_reach = {"a": (0.3, -1.1, 0.0), "b": (0.0, 0.0, 0.0)}
    assert not any(relations.holds(seed, Relation(n, "a", "b"), out_of_reach) for n in relations.RELATION_NAMES)


@settings(max_examples=200, deadline=None)
@given(st.floats(-1.5, 1.5), st.floats(-1.5, 1.5))
def test_under_the_seed_models_no_pair_is_both_left_and_right_or_both_top_and_bottom(dx, dy):
    seed = relations.load_models(SEED_MODELS)
    at = {"a": (dx, dy, 0.0), "b": (0.0, 0.0, 0.0)}
    holds = {n: relations.holds(seed, Relation(n, "a", "b"), at) for n in relations.RELATION_NAMES}
    assert not (holds["Left_Of"] and holds["Right_Of"]) and not (holds["Top_Of"] and holds["Bottom_Of"])


def test_the_doors_pieces_relate_to_nothing_before_they_are_moved():
    """Every relation a move of the door brings about is changed by it (5.2), none held from the
    pieces' starting places: they start beyond every relation's reach of the door (side by side,
    so the panel is Left_Of the window there, which the window's move changes)."""
    spec = world.load_task("door_seed")
    start = relations.true_relations(experiment.relation_models(spec), spec.initial_positions())
    moved = {s.object for s in spec.steps}
    assert [r for r in start if {r.a, r.b} & moved] == [Relation("Left_Of", "panel", "window"), Relation("Right_Of", "window", "panel")]


def test_the_door_at_the_seeds_scale_changes_more_than_thirty_relations_per_action():
    spec = world.load_task("door_seed")
    assert spec.seed_task == "door" and spec.relations == "models_seed"
    assert all(n > 30 for n in experiment.relations_per_action("door_seed"))
    positions = dict(spec.initial_positions())
    for step in spec.steps:
        positions[step.object] = (*step.target, positions[step.object][2])
    models = experiment.relation_models(spec)
    assert all(relations.holds(models, g, positions) for g in spec.expert_goal())


def test_tasks_load_by_name_or_file_and_a_bad_one_is_a_clear_error(tmp_path):
    assert world.load_task("door_seed").name == "door_seed"
    mine = tmp_path / "tidy.toml"
    mine.write_text(world.task_path("cleanup").read_text().replace('name = "cleanup"', 'name = "tidy"'))
    assert world.load_task(mine).name == "tidy"
    with pytest.raises(ValueError, match="no task 'nosuch'.*door_seed"):
        world.load_task("nosuch")
    broken = tmp_path / "broken.toml"
    broken.write_text("name = ")
    with pytest.raises(ValueError, match="broken.toml"):
        world.load_task(broken)


def test_any_task_file_runs_the_study(tmp_path):
    mine = tmp_path / "tidy.toml"
    mine.write_text(world.task_path("cleanup").read_text().replace('name = "cleanup"', 'name = "tidy"'))
    result = experiment.run_experiment(str(mine), teachers=2, seed=0)
    assert result["seed_task"] == "tidy" and result["seed_results"] is None
    assert result["ntt"]["n"] + result["tt"]["n"] == 2
    assert "tidy" in experiment.format_table(result)
    door = experiment.run_experiment("door_seed", teachers=2, seed=0)
    assert door["seed_task"] == "door" and door["seed_results"]["ntt_mean"] == 80.38
    assert "(door_seed)" in experiment.format_table(door) and "more than 30" in experiment.format_table(door)


def test_the_cli_takes_a_task_name_and_refuses_an_unknown_one(capsys):
    from engine.cli import main as teachbus

    assert teachbus(["experiment", "transparency", "--task", "nosuch"]) == 2
    assert "no task 'nosuch'" in capsys.readouterr().err
    assert teachbus(["experiment", "transparency", "--task", "cleanup_seed", "--teachers", "2", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["task"] == "cleanup_seed" and out["seed_task"] == "cleanup"
    assert np.isfinite(out["ntt"]["mean"] if out["ntt"]["n"] else 0.0)


def test_the_one_demonstration_measure_is_every_teachers_first_demonstration_learned_and_unclarified():
    result = experiment.run_experiment("door_seed", teachers=3, seed=0, design="paired")
    firsts = [r[c]["after_demonstrations"][0] for r in result["rows"] for c in ("ntt", "tt")]
    assert sorted(result["one_demonstration"]["distances"]) == sorted(firsts)
    assert result["one_demonstration"]["n"] == 6
    text = experiment.format_table(result)
    assert "After one demonstration" in text and "80.38" in text.split("After one demonstration")[1].splitlines()[0]


def test_relations_per_action_counted_once_count_a_relation_and_its_converse_as_one():
    stored, once = experiment.relations_per_action("door_seed"), experiment.relations_per_action("door_seed", once=True)
    assert len(stored) == len(once) == 2
    assert all(0 < o < s for o, s in zip(once, stored))


def test_the_sessions_the_calibration_counts_with_are_the_studys_without_the_pointing():
    """`counting_session` skips where the robot points in TT; every measure is the same."""
    for task in ("door_seed", "cleanup_seed"):
        study = experiment.run_rows(task, 2, 0, "paired")
        counted = experiment.run_rows(task, 2, 0, "paired", session=experiment.counting_session)
        assert counted == study
