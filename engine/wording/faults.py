"""What the robot says when deciding on an input met a fault of its own (an exception in a
decider: a bug of ours), for an input other than an utterance (whose decider says its own,
`generate.own_deciding_fault`): one sentence naming what it was handling, and that nothing it
had is lost. The journal keeps the fault itself (`input_rejected`)."""

from __future__ import annotations

# what the robot was handling, by the input's kind (`schemas.inputs`)
HANDLING = {
    "utterance": "what was said",
    "percepts": "what I sensed",
    "action_result": "the result of an action",
    "observation_result": "the answer to something I checked",
    "capabilities": "what a part of me can do",
    "adapter_left": "a part of me leaving",
    "tick": "the time going on",
    "tutor_command": "the tutor's command",
    "knowledge": "what I was given to know",
    "body_action": "what someone did",
    "observed": "what I saw happen",
}


def own_handling_fault(kind: str) -> str:
    """'Something went wrong on my side while handling what I sensed; I kept everything so far.'"""
    return f"Something went wrong on my side while handling {HANDLING.get(kind, 'that')}; I kept everything so far."
