"""Shared fixtures: one kinematic knife-handover session, journaled once per test run."""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HANDOVER = ROOT / "adapters" / "sessions" / "handover.txt"
sys.path.insert(0, str(Path(__file__).resolve().parent))


@pytest.fixture(scope="session")
def handover_log(tmp_path_factory) -> Path:
    """The journal directory of the seed 000 handover, run on the kinematic tabletop."""
    from adapters.session_script import load_script
    from engine.cli import session
    from engine.settings import Settings

    log = tmp_path_factory.mktemp("people") / "handover"
    outcome = session.run_local("handover", load_script(HANDOVER), log, Settings(), physics=False, seed=3, script=HANDOVER)
    assert outcome.result.completed, outcome.result.problem
    return log


@pytest.fixture(scope="session")
def handover_read(handover_log):
    from replay.reader import read_journal

    return read_journal(handover_log)
