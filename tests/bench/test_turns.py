"""`python -m tests.bench.turns`: which interpreter runs each tree, and what it asks of run.py."""

from __future__ import annotations

import json
import subprocess
import sys

from tests.bench import turns


def test_a_tree_runs_with_its_own_venv_unless_one_python_is_asked(tmp_path):
    own = tmp_path / ".venv" / "bin" / "python"
    own.parent.mkdir(parents=True)
    own.write_text("")
    assert turns.python_of(tmp_path) == str(own)
    assert turns.python_of(tmp_path, one_python=True) == sys.executable
    assert turns.python_of(tmp_path / "no-venv-here") == sys.executable


def test_a_shorter_soak_is_asked_of_each_run(monkeypatch, tmp_path):
    asked = []

    def run(argv, **kwargs):
        asked.append(argv)
        return subprocess.CompletedProcess(argv, 0, json.dumps({"figure": "soak", "cpu_s": 1.0}) + "\n", "")

    monkeypatch.setattr(turns.subprocess, "run", run)
    assert turns.run_once(tmp_path, "soak", quick=False, soak_s=600.0) == [{"figure": "soak", "cpu_s": 1.0}]
    assert turns.run_once(tmp_path, "soak", quick=False) == [{"figure": "soak", "cpu_s": 1.0}]
    assert asked[0][-4:] == ["--only", "soak", "--soak-seconds", "600.0"]
    assert "--soak-seconds" not in asked[1]
