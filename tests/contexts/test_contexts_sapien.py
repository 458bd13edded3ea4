"""The rubble experiment carried out in the SAPIEN rubble world, and `teachbus experiment rubble`."""

from __future__ import annotations

import json

import pytest

from adapters.sim.rubble import RubbleStages
from engine.cli import main as teachbus
from studies.rubble.experiment import GOAL, format_tables, run_rubble


@pytest.fixture(scope="module")
def in_sapien():
    return run_rubble(demos=4, seed=0, reproduction_stage=RubbleStages())


def test_selected_goal_is_carried_out_in_sapien_until_the_rubble_lies_at_the_safe_sign(in_sapien):
    assert in_sapien["simulation"] == {"learning": "kinematic 2-D", "reproduction": "SAPIEN 3 (PhysX CPU)"}
    out = in_sapien["outcome"]
    assert out["selected"] == GOAL and out["simulation"] == "SAPIEN 3 (PhysX CPU)"
    assert out["completed"] and out["settled"] and out["rubble_at_safe_sign"]
    assert out["final_world"]["holding"] is None
    assert out["final_world"]["heights"]["Concrete"] == pytest.approx(0.05, abs=0.01)  # lies on the ground
    assert "in the SAPIEN 3 (PhysX CPU) world" in format_tables(in_sapien)


def test_learning_is_the_same_whichever_world_reproduces(in_sapien):
    kinematic = run_rubble(demos=4, seed=0)
    assert kinematic["tables"] == in_sapien["tables"]
    assert kinematic["state"] == in_sapien["state"]


def test_demonstrations_can_run_in_sapien_too():
    result = run_rubble(demos=2, seed=3, learning_stage=RubbleStages(), reproduction_stage=RubbleStages())
    assert result["simulation"]["learning"] == "SAPIEN 3 (PhysX CPU)"
    assert result["state"]["goals"][GOAL] == ["Find Human", "Get Rubble", "Move Rubble"]
    assert result["outcome"]["rubble_at_safe_sign"]


def test_cli_experiment_rubble(capsys):
    assert teachbus(["experiment", "rubble", "--demos", "4", "--seed", "0", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["outcome"]["rubble_at_safe_sign"] and result["simulation"]["reproduction"].startswith("SAPIEN")
    rows = result["tables"][0]["rows"]
    assert {"node", "BG", "WG", "T", "BDF", "WDF", "TDF", "F", "F_crit", "kept", "weight"} <= set(rows[0])
    assert teachbus(["experiment", "rubble", "--demos", "3", "--seed", "0"]) == 0
    text = capsys.readouterr().out
    for numeral in ("TABLE I ", "TABLE II ", "TABLE III ", "TABLE IV ", "TABLE V ", "TABLE VI "):
        assert numeral in text
    assert "learning phase: kinematic 2-D world; reproduction: SAPIEN 3 (PhysX CPU)" in text
    try:  # refused by the argument parser (exit status 2) or by the command itself
        code = teachbus(["experiment", "rubble", "--demos", "1"])
    except SystemExit as exit_:
        code = exit_.code
    assert code == 2


def test_cli_transparency_dispatch_and_missing_module(monkeypatch, capsys):
    import sys
    import types

    from studies.transparency.experiment import SCALES

    fake = types.ModuleType("studies.transparency.experiment")
    fake.SCALES = SCALES  # --task door and cleanup name the tasks at the seed's scale (the default)
    calls = []

    def run_experiment(task, teachers, seed, progress=None):
        for i in range(teachers):
            progress(i + 1, teachers)
        calls.append((task, teachers, seed))
        return {"task": task, "teachers": teachers, "seed": seed}

    fake.run_experiment = run_experiment
    fake.format_table = lambda result: f"table for {result['task']}"
    monkeypatch.setitem(sys.modules, "studies.transparency.experiment", fake)
    assert teachbus(["experiment", "transparency", "--task", "door", "--teachers", "3", "--seed", "5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"task": "door_seed", "teachers": 3, "seed": 5}
    assert teachbus(["experiment", "transparency"]) == 0 and capsys.readouterr().out.strip() == "table for cleanup_seed"
    assert calls == [("door_seed", 3, 5), ("cleanup_seed", 18, 0)]
    monkeypatch.setitem(sys.modules, "studies.transparency.experiment", None)  # import fails
    assert teachbus(["experiment", "transparency"]) == 2
    assert "not available" in capsys.readouterr().err
