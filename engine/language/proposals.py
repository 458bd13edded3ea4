"""The robot's own proposals, and the one reader of their answers (docs/language/dialogue.md, section 8).

The robot proposes one thing to do and asks yes or no: a thing in sight for one it lacks ("I do not
see a mug. Do you mean the cup?"), a known verb for an unknown one ("Do you mean grab the cup?"),
the part of a request it can do ("Shall I grasp the cup?"), a look for a fragment ("should I look
down?"), the commands of a sentence it can do without the one it cannot. Whatever it proposed, the
answer means the same: a yes does it, a drop ("never mind") drops it, a thing named ("nope, the
plate", "yes, the plate") does it on that thing. Only a bare no differs: a proposed verb was not
what the person meant, so the words are taken as said (an unknown verb the robot can be taught);
any other proposal is declined.
"""

from __future__ import annotations

import msgspec

from engine.language import acts, corrections
from engine.wording import generate
from schemas.references import Pending, ReferenceState
from schemas.terms import Constant, Predicate, Term, Variable, conjuncts

KINDS = ((acts.PROPOSED,), (acts.SUGGESTION,))  # a thing or a part proposed; a verb proposed


def ask(turn, refs: ReferenceState, pending: Pending, question: str, reason: str) -> ReferenceState:
    """`question` asked, `pending` waiting for its answer, recorded as an ambiguous resolution for
    `reason`; the references it leaves."""
    asked = msgspec.structs.replace(refs, pending=pending)
    turn.record(asked, turn.nlu.Resolution("ambiguous", question=question, reason=reason))
    turn.say(question)
    return asked


def ask_to_do(turn, refs: ReferenceState, parts, question: str, reason: str) -> ReferenceState:
    """Nothing done yet: `question` asked ("Shall I grasp the knife?"), the commands `parts` kept as a
    proposal whose yes does them all and whose no drops them (`answered`)."""
    return ask(turn, refs, Pending(parts[0], turn.speaker, "", (acts.PROPOSED,), (), rest=tuple(parts[1:])),
               question, reason)


def ask_if_meant(turn, refs: ReferenceState, meant, otherwise, question: str, reason: str) -> ReferenceState:
    """A known verb proposed for an unknown one ("Do you mean grab the cup?"): a yes does the commands
    `meant`, a bare no the commands `otherwise` (the words as said), a drop neither (`answered`)."""
    return ask(turn, refs, Pending(meant[0], turn.speaker, "", (acts.SUGGESTION,), (), rest=tuple(meant[1:]),
                                   otherwise=tuple(otherwise)), question, reason)


def proposes(pending: Pending | None) -> bool:
    """Whether the pending question is one of the robot's proposals (a yes/no question)."""
    return pending is not None and pending.properties in KINDS


def answered(turn, refs: ReferenceState, pending: Pending, content: Term) -> None:
    """The answer to a proposal: yes, the proposal and the commands said after it; a drop, or a no
    to anything but a verb, nothing; a no to a verb, the words as said (`pending.otherwise`); a
    thing named, the proposal on that thing; anything else, asked again for a yes or a no."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module's callers)

    cleared = msgspec.structs.replace(refs, pending=None)
    core = conjuncts(content)[0]
    answer = core.name if isinstance(core, Constant) else ""
    verb = pending.properties == (acts.SUGGESTION,)
    if answer == acts.YES:
        commands_in_order(turn, cleared, (pending.semantics,) + pending.rest)
        return
    if answer == acts.NO and verb:  # "Do you mean grab the cup?" "No.": the word meant as said
        turn.judging = False
        if pending.otherwise:
            commands_in_order(turn, cleared, pending.otherwise)
            return
        turn.record(cleared, turn.nlu.Resolution("failed", reason="the suggestion was declined"))
        turn.say(generate.say_it_another_way())
        return
    if answer in (acts.NO, acts.DROPPED):
        reason = "the question was dropped" if answer == acts.DROPPED else "the question was answered no"
        turn.record(cleared, turn.nlu.Resolution("failed", reason=reason))
        turn.say(generate.dropped_question(generate.verb(acts.core(pending.semantics).name)))
        return
    if pointed_back(content):  # "yeah, that one": the one proposed, as a yes
        commands_in_order(turn, cleared, (pending.semantics,) + pending.rest)
        return
    described = isinstance(core, Variable) or isinstance(core, Predicate) and core.name == "correction"
    instead = corrections.corrected(pending.semantics, content) if described else None
    if instead is None:
        turn.record(refs, turn.nlu.Resolution("ambiguous", question=generate.yes_or_no(), reason="the answer is not yes or no"))
        turn.say(generate.yes_or_no())
        return
    commands_in_order(turn, cleared, (instead,) + pending.rest)


def pointed_back(content: Term) -> bool:
    """Whether an answer names a thing only by pointing back to one given ("that one", "this one",
    "that"): no kind or property of its own, so the thing the question proposed."""
    thing, *said = conjuncts(content)
    return (isinstance(thing, Variable) and bool(said)
            and all(isinstance(p, Predicate) and p.args == (thing,) and p.name in _PRONOUN_MARKS for p in said))


def on_it(semantics: Term, proposed: Term) -> bool:
    """Whether a command said after a yes is the proposed one again on "it" ("Yes, grab it." to "Do
    you mean the cup?" for "Grab the mug."): its action the proposal's, its thing only a pronoun."""
    core, proposed_core = acts.core(semantics), acts.core(proposed)
    if core is None or proposed_core is None or core.name != proposed_core.name or core.arity < 2:
        return False
    thing = core.args[1]
    said = [p for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.args == (thing,)]
    return isinstance(thing, Variable) and bool(said) and all(p.name in _PRONOUN_MARKS for p in said)


_PRONOUN_MARKS = ("inFocus", "activated", "familiar")
