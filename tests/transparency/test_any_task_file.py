"""Any task file is a study (issue 28.4): the seed's design gives it groups with one condition
each, as its file says or group A without transparency by default; the paired design gives
every teacher both; a task file without a scene of its own is taught through the engine in a
scene made from its objects. Groups and journals are checked, never the outcome."""

from __future__ import annotations

import msgspec
import numpy as np
import pytest

from replay.reader import read_journal
from studies.tasks import spec as task_spec
from studies.transparency import experiment, scenes
from studies.transparency.sessions import journal_path, through_engine

KINDS = (("cup", "red"), ("plate", "white"), ("block", "green"), ("spoon", "silver"), ("bowl", "blue"))


def _new_task_file(tmp_path, seed: int, ntt_group: str = "") -> task_spec.TaskSpec:
    """A task no test has seen: three objects of our kinds at seeded places, two Next_To goals."""
    rng = np.random.default_rng(seed)
    kinds = [KINDS[i] for i in rng.permutation(len(KINDS))[:3]]
    ids = [f"{colour}_{kind}" for kind, colour in kinds]
    lines = [f'name = "task_{seed}"', 'phrase = "tidy the corner"', f'goal = ["Next_To({ids[1]}, {ids[0]})", "Next_To({ids[2]}, {ids[0]})"]']
    if ntt_group:
        lines.append(f'ntt_group = "{ntt_group}"')
    for (kind, colour), oid in zip(kinds, ids):
        x, y = rng.uniform(-0.4, 0.4), rng.uniform(-0.3, 0.3)
        lines += ["[[objects]]", f'id = "{oid}"', f'type = "{kind}"', f'colour = "{colour}"', f"position = [{x:.3f}, {y:.3f}, 0.02]"]
    for oid in ids[1:]:
        lines += ["[[steps]]", f'object = "{oid}"', f'near = "{ids[0]}"', "distance = 0.10", 'sides = ["right", "left"]']
    path = tmp_path / f"task_{seed}.toml"
    path.write_text("\n".join(lines) + "\n")
    return path


@pytest.mark.parametrize("ntt_group", ["", "B"])
def test_the_seed_design_gives_a_new_task_two_groups_of_one_condition(tmp_path, ntt_group):
    path = _new_task_file(tmp_path, 11, ntt_group)
    result = experiment.run_experiment(str(path), teachers=6, seed=2)
    rows = result["rows"]
    expected_ntt = ntt_group or "A"
    assert result["ntt_group"] == expected_ntt
    assert {r["group"] for r in rows} == {"A", "B"}
    for r in rows:
        assert (r["ntt"] is not None) == (r["group"] == expected_ntt)
        assert (r["tt"] is not None) == (r["group"] != expected_ntt)
    assert result["ntt"]["n"] > 0 and result["tt"]["n"] > 0
    table = experiment.format_table(result)
    assert table.startswith("Task accuracy: task_11") and "-" in table.splitlines()[2]


def test_the_paired_design_gives_every_teacher_of_a_new_task_both_conditions(tmp_path):
    result = experiment.run_experiment(str(_new_task_file(tmp_path, 12)), teachers=3, seed=4, design="paired")
    assert all(r["ntt"] is not None and r["tt"] is not None for r in result["rows"])


def test_a_bad_ntt_group_is_refused_with_its_reason(tmp_path):
    path = _new_task_file(tmp_path, 13, ntt_group="C")
    with pytest.raises(ValueError, match="ntt_group must be"):
        experiment.run_experiment(str(path), teachers=2, seed=0)


def test_a_task_file_without_a_scene_is_taught_through_the_engine_in_one_made_from_its_objects(tmp_path):
    path = _new_task_file(tmp_path, 14)
    spec = task_spec.load_task(str(path))
    scene = scenes.scene_for(spec, tmp_path / "journals")
    from adapters.sim.scene import load_scene

    laid = load_scene(scene)
    assert sorted(o.id for o in laid.objects) == sorted(o.id for o in spec.objects)
    result = experiment.run_experiment(str(path), teachers=2, seed=0, session=through_engine(tmp_path / "journals"))
    for row in result["rows"]:
        condition = "NTT" if row["ntt"] is not None else "TT"
        journal = read_journal(journal_path(tmp_path / "journals", spec.name, row["teacher"], condition))
        assert not journal.damage
        said = [e.record.body.text for e in journal.entries if type(getattr(e.record, "body", None)).__name__ == "Utterance"]
        assert said[0] == "I want to teach you to tidy the corner"


def test_a_task_learned_with_the_seeds_alphabet_is_teachable_and_an_unknown_one_is_refused_with_its_reason():
    experiment.check_teachable(task_spec.load_task("door_seed"))
    spec = msgspec.structs.replace(task_spec.load_task("door_seed"), relations="models_nowhere")
    with pytest.raises(ValueError, match="no relation alphabet 'models_nowhere'"):
        experiment.check_teachable(spec)
