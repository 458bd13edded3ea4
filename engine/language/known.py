"""What the state says the robot knows: its actions and their parameters, the directions it
takes, and the task the task-learning subsystem is showing."""

from __future__ import annotations

from engine import world
from engine.goals import placing
from schemas.directions import split_degree
from schemas.tasks import EXECUTING, IDLE


def task_execution(state):
    """The task being shown by the task-learning subsystem (engine/transparency), or None."""
    learning = state.tasks.learning
    return learning.execution if learning.mode == EXECUTING else None


def teaching_a_task(state) -> bool:
    """Whether the task-learning subsystem is being taught or shows a task."""
    return state.tasks.learning.mode != IDLE


def action_params(state, name: str) -> tuple[str, ...] | None:
    """The parameters of a known action, the actor first; None for one the robot does not know."""
    script = state.goals.scripts.get(name)
    if script is not None:
        return tuple(script.params)
    found = world.primitive(state.world, name)
    if found is not None:
        return tuple(found[1].args)
    return tuple(placing.PARAMS) if name == placing.PUT else None


def is_direction(value: str) -> bool:
    from engine.nlu.lexicon import load

    return split_degree(value)[0] in load().settings.degree_directions
