"""Generated handover trials (issue 18, point 5): a small seeded sample; `make bench` runs more in SAPIEN."""

import subprocess
import sys
from pathlib import Path

import pytest

from adapters.sim import phrasings
from adapters.sim.generate import trial, write
from tests.sim.trials import Verdict, run_seeds, run_trial, summary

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


def test_sessions_are_worded_as_the_utterance_corpus_words_teaching_asking_and_offering():
    words = phrasings.load()
    corpus = Path("tests/nlu/utterances.toml").read_text() + Path("tests/nlu/corpus.toml").read_text()
    assert {"pass me", "hand me", "give me", "bring me"} <= set(words.verbs)
    for template in words.ask + words.offer:
        assert any(template.format(what=f"the {o}") in corpus for o in ("cup", "knife", "plate", "spoon")), template
    verbs, asks = set(), set()
    for t in (trial(seed) for seed in range(1, 41)):
        said = [line.removeprefix("human: ") for line in t.script.splitlines() if line.startswith("human: ")]
        verbs.add(next(v for v in words.verbs if f" {v} the " in said[0]))  # the first line starts the teaching
        what = "the " + next(o.spoken for o in t.objects if o.id == t.asked)
        request = said[-1]  # the last line asks for the object or offers it
        assert request in {p.format(what=what) for p in (words.ask if t.role == "robot_gives" else words.offer)}
        asks.add(request.replace(what, "{what}"))
    assert len(verbs) >= 4 and len(asks) >= 6, (verbs, asks)


def test_the_impossible_trials_name_the_reach_of_the_one_who_cannot_reach():
    trials = [trial(seed) for seed in SAMPLE]
    for t in trials:
        if not t.possible:
            whose = "my" if t.role == "robot_gives" else "your"
            assert t.reason.endswith(f"is out of {whose} reach"), t
    assert {t.role for t in trials if not t.possible} == {"robot_gives", "human_gives"}


def test_failures_are_counted_by_what_went_wrong_not_by_which_object():
    verdicts = [Verdict("t1", True, False, "failed: I was not able to grasp the cup: my gripper closed on nothing."),
                Verdict("t2", True, False, "failed: I was not able to grasp the knife: my gripper closed on nothing."),
                Verdict("t3", False, True, "")]
    result = summary(verdicts)
    assert result["failures_by_reason"] == {"failed: my gripper closed on nothing.": 2}
    assert result["success_rate"] == 0.0 and result["refused_with_reason"] == 1


@pytest.fixture(scope="module")
def sample() -> list[Verdict]:
    """The seeded sample on the kinematic tabletop, shared out over two processes as `make bench` does."""
    return run_seeds(reversed(SAMPLE), physics=False, workers=2)


def test_a_seeded_sample_on_the_tabletop_changes_hands_or_is_refused_with_the_true_reason(sample):
    result = summary(sample)
    assert result["failed_trials"] == [] and result["success_rate"] == 1.0, result
    assert result["refused_with_reason"] == result["impossible"] > 0 and result["seconds_per_trial"] > 0


def test_trials_shared_over_processes_give_the_verdicts_of_one_process_in_seed_order(sample):
    assert [v.name for v in sample] == [f"trial_{seed:04d}" for seed in SAMPLE]
    alone = run_seeds([3, 2], physics=False, workers=1)  # in this process, in another order
    assert [v._replace(seconds=0.0) for v in alone] == [v._replace(seconds=0.0) for v in sample[1:3]]


@pytest.mark.slow
@pytest.mark.parametrize("seed", [2, 7, 10])  # the human gives a block; taught with the plate, the spoon, the robot gives
def test_generated_trials_in_the_physical_simulation(tmp_path, seed):
    t = trial(seed)
    verdict = run_trial(t, tmp_path, physics=True)
    assert verdict.ok, verdict
