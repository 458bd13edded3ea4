"""Goal inference and the rubble experiment: priming, facilitation, explicit goals, determinism."""

import json

import numpy as np
import pytest

from engine.contexts import inference
from engine.contexts.actions import Seen, Situation
from studies.rubble.experiment import (
    GOAL, DemoSetup, _world_for, format_tables, reproduce, rubble_outcome, run_rubble, teach_rubble,
)
from engine.contexts.network import initial_state
from engine.contexts.rfid import ReaderModel


@pytest.fixture(scope="module")
def result():
    return run_rubble(demos=4, seed=0)


@pytest.fixture(scope="module")
def taught():
    return teach_rubble(seed=0)


def test_primed_with_concrete_selects_the_rubble_goal_and_carries_it_out(result):
    assert "Concrete" not in {d["rubble"] for d in result["demos"]}  # never used in teaching
    sel = result["selection"]
    assert sel["primed_with_concrete"]["goal"] == GOAL
    assert sel["primed_with_concrete"]["goal_scores"][GOAL] > sel["primed_with_concrete"]["goal_scores"]["Inspect Red Sign"]
    assert sel["unprimed"]["goal"] is None  # nothing in view and no priming: no goal
    out = result["outcome"]
    assert out["completed"] and out["rubble_at_safe_sign"]
    assert out["rubble"] == "Concrete" and out["final_world"]["holding"] is None


def test_result_is_strict_json_and_prints_six_tables(result):
    json.dumps(result, allow_nan=False)
    text = format_tables(result)
    for numeral in ("TABLE I ", "TABLE II ", "TABLE III ", "TABLE IV ", "TABLE V ", "TABLE VI "):
        assert numeral in text
    assert "AT the safe sign" in text


def test_response_facilitation_raises_the_observed_act(taught):
    fresh = initial_state(taught.net, taught.time_ns)
    t = taught.time_ns
    assert inference.select_goal(taught.net, taught.state, fresh, t).goal is None
    facs = inference.observe_act((), "Grab", t)
    sel = inference.select_goal(taught.net, taught.state, fresh, t + 1_000_000_000, facs)
    assert sel.goal == GOAL and sel.context == "Get Rubble"
    later = inference.facilitation_at(facs, t + 100 * inference.FACILITATION_HALF_LIFE_NS)
    assert later["Grab"] < 1e-20


def test_explicit_goal_skips_a_context_whose_conditions_already_hold(taught):
    net, state = taught.net, taught.state
    assert inference.goal_from_request(state, "Take the rubble from the human") == GOAL
    assert inference.goal_from_request(state, "inspect the red sign") == "Inspect Red Sign"
    assert inference.goal_from_request(state, "dance") is None
    near = Situation(x=0.0, y=0.0, holding=None, seen=(Seen("Mary", 0.8, 0.0), Seen("Brick", 0.6, 0.3)))
    assert inference.pending_contexts(net, state, GOAL, near) == ("Get Rubble", "Move Rubble")
    far = Situation(x=0.0, y=0.0, holding=None, seen=(Seen("Mary", 3.0, 0.0),))
    assert inference.pending_contexts(net, state, GOAL, far) == ("Find Human", "Get Rubble", "Move Rubble")
    holding = Situation(x=0.0, y=0.0, holding="Brick", seen=(Seen("Brick", 0.0, 0.0),))
    assert inference.pending_contexts(net, state, GOAL, holding) == ("Move Rubble",)

    # And carried out: the robot starts next to Mary, who hands over a brick.
    positions = {"Mary": (0.8, 0.0), "Brick": (1.2, 0.3), "Safe Sign": (6.0, 3.0), "Red Sign": (-6.0, -2.0),
                 "John": (40.0, 40.0), "Kate": (43.0, 40.0), "David": (46.0, 40.0), "Stone1": (49.0, 40.0),
                 "Stone2": (52.0, 40.0), "Concrete": (55.0, 40.0)}
    world = _world_for(DemoSetup(human="Mary", rubble="Brick", positions=positions), taught.time_ns)
    goal = inference.goal_from_request(state, "Take the rubble from the human")
    run = rubble_outcome(reproduce(net, state, goal, world, initial_state(net, taught.time_ns),
                                   np.random.default_rng(5), ReaderModel(), explicit=True), "Brick")
    assert run["skipped"] == ["Find Human"]
    assert run["rubble_at_safe_sign"]


def test_same_seed_same_result_different_seed_different_run(result):
    again = run_rubble(demos=4, seed=0)
    assert json.dumps(again, sort_keys=True) == json.dumps(result, sort_keys=True)
    other = run_rubble(demos=4, seed=1)
    assert other["demos"] != result["demos"]
    assert other["outcome"]["rubble_at_safe_sign"]


@pytest.mark.parametrize("seed", [2, 3, 4, 5])
def test_other_seeds_carry_the_rubble_to_the_sign_or_say_why_not(seed):
    # Whether a seed's run succeeds is the study's outcome (docs/studies.md), not a test's.
    outcome = run_rubble(demos=4, seed=seed)["outcome"]
    assert outcome["rubble_at_safe_sign"] or outcome["gave_up"]


def test_two_demonstrations_are_enough_and_one_is_not():
    assert run_rubble(demos=2, seed=11)["state"]["goals"][GOAL] == ["Find Human", "Get Rubble", "Move Rubble"]
    with pytest.raises(ValueError):
        run_rubble(demos=1, seed=0)
