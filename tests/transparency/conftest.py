"""The engine's subsystems, for the tests that run a whole engine (the tasks subsystem is one of them).

`engine.subsystems` is imported inside the fixture, so the tests of the pure task learning do
not need the rest of the engine to import.
"""

from __future__ import annotations

import pytest


@pytest.fixture
def tasks_registered():
    """The engine's subsystems as a function of the settings (`engine.subsystems.default_subsystems`)."""
    from engine import subsystems

    return subsystems.default_subsystems


@pytest.fixture
def forbid_task_learner(monkeypatch):
    """`forbid_task_learner()` makes every transition and model of task learning raise, for
    the rest of the test: what folding a journal must never need."""
    from engine.transparency import demonstration, learning, placement, plans
    from engine.tasks import subsystem as tasks

    def boom(*args, **kwargs):
        raise AssertionError("folding ran the task learner")

    def arm() -> None:
        for module, names in (
            (learning, ("start_task", "show_again", "begin_move", "end_move", "end_demonstration", "plan",
                        "learned_goal", "start_execution", "current_action", "apply_clarification",
                        "explain_current", "action_objectives", "live_clarifications", "last_clarification")),
            (demonstration, ("observe_move", "changed_relations", "object_of_attention")),
            (placement, ("placement",)),
            (plans, ("learn_plan", "linearise")),
            (tasks, ("beliefs_of", "ground")),
        ):
            for name in names:
                monkeypatch.setattr(module, name, boom)

    return arm
