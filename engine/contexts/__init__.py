"""Goal-based learning from several demonstrations (seed 001): semantic network, MD context learning, goal inference."""

from engine.contexts.learning import (
    Command, Context, Goal, LearningState, begin_demonstration, end_demonstration,
    initial_learning_state, learn_contexts, observe, record_command, to_json_state,
)
from engine.contexts.network import Network, NetworkState, activate, initial_state, load_network



def state_view(value):
    """The `contexts` subsystem's view (see engine.contexts.subsystem); found here by engine.views."""
    from engine.contexts.subsystem import state_view as view

    return view(value)


__all__ = [
    "Command", "Context", "Goal", "LearningState", "Network", "NetworkState", "activate",
    "begin_demonstration", "end_demonstration", "initial_learning_state", "initial_state",
    "learn_contexts", "load_network", "observe", "record_command", "state_view", "to_json_state",
]
