"""Shared fixtures: engines, generated sessions, the kinematic world."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

# every event the engines of the tests (and their subprocesses) journal is read back and compared
os.environ["TEACHBUS_CHECK_ROUND_TRIP"] = "1"

settings.register_profile("ci", deadline=None, suppress_health_check=[HealthCheck.too_slow], max_examples=60)
# `pytest --hypothesis-profile=deep` runs every property 2000 times (a search for rare failures)
settings.register_profile("deep", parent=settings.get_profile("ci"), max_examples=2000)
settings.load_profile("ci")


@pytest.fixture
def handover_lines():
    from adapters.session_script import load_script

    return load_script("adapters/sessions/handover.txt")


@pytest.fixture(autouse=True, scope="session")
def session_keys_runtime_dir(tmp_path_factory):
    """The session keys `teachbus engine` makes (`engine.session_keys`) go to a directory of the
    test run's own, not the user's: the engines the tests start find them there, and so do their
    subprocesses (which inherit the environment)."""
    import os

    from engine.session_keys import RUNTIME_ENV

    root = tmp_path_factory.mktemp("runtime")
    root.chmod(0o700)
    previous = os.environ.get(RUNTIME_ENV)
    os.environ[RUNTIME_ENV] = str(root)
    yield root
    if previous is None:
        os.environ.pop(RUNTIME_ENV, None)
    else:
        os.environ[RUNTIME_ENV] = previous
