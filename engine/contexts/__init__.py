"""Goal-based learning from several demonstrations (seed 001): semantic network, MD context learning, goal inference."""

from engine.contexts.learning import (
    Command, Context, Goal, LearningState, begin_demonstration, end_demonstration,
    initial_learning_state, learn_contexts, observe, record_command, to_json_state,
)
from engine.contexts.network import Network, NetworkState, activate, initial_state, load_network

__all__ = [
    "Command", "Context", "Goal", "LearningState", "Network", "NetworkState", "activate",
    "begin_demonstration", "end_demonstration", "initial_learning_state", "initial_state",
    "learn_contexts", "load_network", "observe", "record_command", "to_json_state",
]
