"""A sentence of several commands, one of them an action the robot has not got ("Grab the cup, then
dance.", "Wash the cup and put it on the plate."; docs/language/dialogue.md, section 9).

The one it cannot do is set aside and the others are done, with one reply that says both ("I will
grasp the cup; I do not know how to dance yet."), unless a later command acts on the thing the one
it cannot do acts on: what it cannot do may be what the later one needs, so it asks first, before
anything after it moves ("I do not know how to wash the cup yet. Shall I put the cup on the plate
anyway?", a proposal answered as every proposal is: engine/language/proposals.py). A sentence of
one command keeps the seed's reply ("Sorry, I don't know how to do that.", then it can be taught).
"""

from __future__ import annotations

import msgspec

from engine.goals import phrases
from engine.language import acts, checks, context, known, proposals, quantified
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Predicate


def set_aside(turn, refs: ReferenceState, resolution) -> tuple[ReferenceState, bool] | None:
    """The resolved command of an action the robot has not got, one of several said together:
    (refs, True) once it is set aside to be said with the others, (refs, False) once the robot
    asked whether to do the later ones without it; None when it is the utterance's only command
    or one that answers a question (the goal manager refuses it, as the seed does)."""
    core = acts.core(resolution.semantics)
    if turn.heard.parts < 2 or turn.index < 0 or core is None or checks.known_or_asked(turn, resolution.semantics):
        return None
    phrase = _verb_phrase(turn, refs, resolution)
    things = set(resolution.bindings.values())
    later = [part for part in turn.rest if things and things & _acted_on(turn, refs, part)]
    turn.record(refs, msgspec.structs.replace(resolution, status="failed", reason=f"no action is '{core.name}'"))
    if not later:
        turn.cannot_do += (phrase,)
        return refs, True
    asked_refs, asked = turn.nlu.resolve(refs, turn.rest[0], turn.speaker)
    rest = (doing(context.describer(turn, asked_refs), acts.core(asked.semantics)) if asked.status == "resolved"
            else "do the rest")
    question = f"{_cannot(phrase)}. Shall I {rest} anyway?"
    proposals.ask_to_do(turn, refs, turn.rest, question, f"a later command needs '{core.name}'")
    return refs, False


def said_with_the_rest(turn, refs: ReferenceState, mark: int) -> None:
    """What the turn set aside, said in the one reply of the turn (the events since `mark`): after
    what it will do ("I will grasp the cup; I do not know how to dance yet."), before the question
    it asked, or alone when nothing else was said or done."""
    if not turn.cannot_do:
        return
    cannot, turn.cannot_do = _cannot(" or ".join(dict.fromkeys(turn.cannot_do))), ()  # once each: not "pass or pass"
    said = [i for i in range(mark, len(turn.out)) if isinstance(turn.out[i], events.Said)]
    if said:
        last = turn.out[said[-1]]
        text = f"{cannot}. {last.text}" if last.text.rstrip().endswith("?") else f"{last.text.rstrip('.')}; {cannot}."
        turn.out[said[-1]] = msgspec.structs.replace(last, text=text)
        return
    goals = [e.goal for e in turn.out[mark:] if isinstance(e, events.GoalSubmitted) and e.by == turn.speaker]
    done = [doing(context.describer(turn, refs), g) for g in goals if isinstance(g, Predicate)]
    turn.say(f"I will {' and '.join(done)}; {cannot}." if done else f"{cannot}.")


def doing(describe, goal: Predicate) -> str:
    """'grasp the cup', 'point to the knife', 'look at the plate', 'look up'."""
    if goal.arity == 2 and known.is_direction(str(goal.args[1])):
        return phrases.verb_phrase(describe, goal.name, [str(goal.args[1])])
    return quantified.verb_phrase(describe, goal)


def _cannot(phrase: str) -> str:
    return f"I do not know how to {phrase} yet"


def _verb_phrase(turn, refs: ReferenceState, resolution) -> str:
    """'dance', 'wash the cup': the action it has not got, with the things in sight it acts on."""
    core = acts.core(resolution.semantics)
    seen = {e.ref_id for e in refs.entities if e.percept is not None}
    args = [str(a) for a in core.args[1:]]
    if not all(a in seen for a in args):
        return core.name.replace("_", " ")
    return quantified.verb_phrase(context.describer(turn, refs), core)


def _acted_on(turn, refs: ReferenceState, command) -> set[str]:
    """The reference ids a later command acts on, resolved after the one set aside ("it": its thing)."""
    resolution = turn.nlu.resolve(refs, command, turn.speaker)[1]
    return set(resolution.bindings.values()) if resolution.status == "resolved" else set()
