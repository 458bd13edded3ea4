"""Shared fixtures: engines, generated sessions, the kinematic world."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, settings

settings.register_profile("ci", deadline=None, suppress_health_check=[HealthCheck.too_slow], max_examples=60)
settings.load_profile("ci")


@pytest.fixture
def handover_lines():
    from adapters.session_script import load_script

    return load_script("adapters/sessions/handover.txt")
