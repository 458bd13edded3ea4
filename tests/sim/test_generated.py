"""Generated handover trials (issue 18, point 5): a small seeded sample; `make bench` runs more in SAPIEN."""

import subprocess
import sys
from pathlib import Path

import pytest

from adapters.sim.generate import trial, write
from tests.sim.trials import run_trial, summary

GENERATED = Path("tests/sessions/generated")
SAMPLE = range(1, 13)


def test_the_generator_writes_the_checked_in_trials_again(tmp_path):
    for seed in range(1, 7):
        for path in write(trial(seed), tmp_path):
            assert path.read_text() == (GENERATED / path.name).read_text(), path.name


def test_the_same_seed_gives_the_same_trial_in_another_process_whatever_its_hash_seed(tmp_path):
    code = "from adapters.sim.generate import trial; t = trial(9); print(t.scene_toml() + t.script)"
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                           env={"PYTHONHASHSEED": str(h), "PATH": "/usr/bin:/bin"}).stdout for h in (1, 2)]
    assert runs[0] == runs[1] == trial(9).scene_toml() + trial(9).script + "\n"


def test_layouts_put_objects_where_both_reach_and_where_only_one_does():
    objects = [o for seed in SAMPLE for o in trial(seed).objects]
    assert any(o.robot_reaches and o.human_reaches for o in objects)
    assert any(o.robot_reaches and not o.human_reaches for o in objects)
    assert any(o.human_reaches and not o.robot_reaches for o in objects)
    trials = [trial(seed) for seed in SAMPLE]
    assert {t.role for t in trials} == {"robot_gives", "human_gives"} and {t.depth for t in trials} == {1, 2, 3}
    assert {t.possible for t in trials} == {True, False}


def test_a_seeded_sample_on_the_tabletop_changes_hands_or_is_refused_with_the_true_reason(tmp_path):
    verdicts = [run_trial(trial(seed), tmp_path / str(seed), physics=False) for seed in SAMPLE]
    result = summary(verdicts)
    assert result["failed_trials"] == [] and result["success_rate"] == 1.0, result


@pytest.mark.slow
@pytest.mark.parametrize("seed", [2, 7, 10])  # the human gives a block; taught with the plate, the spoon, the robot gives
def test_generated_trials_in_the_physical_simulation(tmp_path, seed):
    t = trial(seed)
    verdict = run_trial(t, tmp_path, physics=True)
    assert verdict.ok, verdict
