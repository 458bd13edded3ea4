
from engine.transparency import experiment, world


def test_the_door_task_has_twenty_one_tags_and_the_expert_goal_of_table_3():
    door = world.load_task("door")
    assert len(door.objects) == 21
    assert len(door.expert_goal()) == 10
    named = {x for r in door.expert_goal() for x in (r.a, r.b)}
    assert {"tag_15", "tag_17", "tag_18"} <= named
    assert all(o.fixed for o in door.objects if o.id.startswith("tag_"))
    assert len(world.load_task("cleanup").expert_goal()) == 2


def test_with_eighteen_teachers_transparency_wins_in_both_tasks():
    cleanup = experiment.run_experiment("cleanup", teachers=18, seed=0)
    door = experiment.run_experiment("door", teachers=18, seed=0)
    for result in (cleanup, door):
        assert result["tt_mean"] < result["ntt_mean"]
        assert result["p_value"] < 0.001
        assert len(result["rows"]) == 18
    assert cleanup["tt_mean"] <= 0.3
    assert door["tt_mean"] <= 16
    table = experiment.format_table(door)
    assert "Mean Distance" in table and "Median Distance" in table and "< .001" in table


def test_the_experiment_is_deterministic_for_a_seed():
    a = experiment.run_experiment("cleanup", teachers=4, seed=11)
    b = experiment.run_experiment("cleanup", teachers=4, seed=11)
    assert a == b
    assert experiment.run_experiment("door", teachers=2, seed=5) == experiment.run_experiment("door", teachers=2, seed=5)
