"""One focused question for an utterance that did not parse as a whole but named a thing the robot
sees (issue 27.4): "close the plate" (no verb it knows) -> "What should I do with the white plate?".
The thing is resolved and recorded, so that the answer's "it" is that thing ("Grab it.")."""

from __future__ import annotations

from engine.language import acts
from engine.wording import generate


def ask_about_the_thing(turn, refs, parsed) -> bool:
    """Asked, when the longest part understood is a noun phrase that stands for one thing in
    sight; False (nothing said) otherwise."""
    if not parsed.understood or len(parsed.understood.split()) < 2:
        return False
    part = turn.nlu.parse(parsed.understood, turn.speaker, turn.heard.robot_name, turn.heard.agents)
    if not part.ok or not acts.is_reply(part.semantics):
        return False
    resolved_refs, resolution = turn.nlu.resolve(refs, part.semantics, turn.speaker)
    things = sorted(set(resolution.bindings.values()))
    seen = {e.ref_id for e in resolved_refs.entities if e.percept is not None}
    if resolution.status != "resolved" or len(things) != 1 or things[0] not in seen:
        return False  # "a block": several fit, or one only hypothesised
    turn.record(resolved_refs, resolution)
    turn.say(generate.what_to_do_with(turn._describer(resolved_refs)(things[0])))
    return True
