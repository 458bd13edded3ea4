"""Corrections that say what was wrong rather than what is right: "you made a mistake, try
again" (while teaching, the step just taught is taken back; otherwise the robot asks what it
should do instead, and an answer such as "the blue one" re-targets the last command), and "no,
that is not needed" (while a task is shown, the task learner's "forget" of that object; otherwise
the robot says it is doing nothing with it: nothing is kept as a rule)."""

from __future__ import annotations

import msgspec

from engine.wording import generate
from engine.language import acts, context, corrections, known, taking_back
from engine.language.context import Turn
from schemas.references import Pending, ReferenceState
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

MISTAKE = "mistakeMade"  # the lexicon's "you made a mistake", "that was a mistake, try again"
NOT_NEEDED = "notNeeded"  # the lexicon's "that is not needed", "the cup is not one of the objects needed"
FORGET = "forget"  # the task learner's clarification (engine/tasks)


def mistake(turn: Turn, refs: ReferenceState) -> tuple[ReferenceState, bool]:
    """'You made a mistake.': the step just taught taken back (the goal manager says which),
    else the question what to do instead; the turn stops either way."""
    if taking_back.taught_last(turn):
        taking_back.take_back_step(turn)
        return refs, False
    last = turn.state.language.last_command  # what the answer re-targets
    asked = last if isinstance(last, Predicate) else Predicate("INSTRUCT", (Constant(turn.speaker), Constant("self"),
                                                                             Constant(MISTAKE)))
    refs = msgspec.structs.replace(refs, pending=Pending(asked, turn.speaker, "", (MISTAKE,), ()))
    question = generate.what_instead(isinstance(last, Predicate))
    turn.record(refs, turn.nlu.Resolution("ambiguous", question=question, reason="the last thing done was wrong"))
    turn.say(question)
    return refs, False


def answer_to_mistake(turn: Turn, refs: ReferenceState, content: Term) -> bool:
    """The answer to 'What should I do instead?': a description ("the blue one") re-targets
    the command that went wrong, as a correction does; a yes or a no drops the question.
    False when the answer is something else (a command, taken as one)."""
    from engine.language.turn import command  # the turn goes on (turn.py imports this module)

    pending = refs.pending
    refs = msgspec.structs.replace(refs, pending=None)
    core = conjuncts(content)[0]
    if isinstance(core, Constant):
        turn.record(refs, turn.nlu.Resolution("failed", reason="the question was answered"))
        turn.say(generate.dropped_question(""))
        return True
    if not isinstance(core, Variable):
        return False
    corrected = corrections.corrected(pending.semantics, corrections.as_correction(content))
    if corrected is None:
        turn.record(refs, turn.nlu.Resolution("ambiguous", question=generate.what_instead(), reason="nothing to re-target"))
        turn.say(generate.what_instead())
        return True
    mark = len(turn.out)
    refs, _ = command(turn, refs, corrected)
    taking_back.put_down_first(turn, refs, mark)
    return True


def not_needed(turn: Turn, refs: ReferenceState, semantics: Predicate) -> tuple[ReferenceState, bool] | Term:
    """'That is not needed': while a task is shown or taught, the semantics as the task
    learner's forget; otherwise resolved and answered, with nothing changed."""
    from engine.language.turn import resolved  # the turn goes on (turn.py imports this module)

    if taking_back.showing_a_task(turn) or known.teaching_a_task(turn.state):
        return _renamed(semantics, FORGET)
    before = refs
    refs, resolution = turn.nlu.resolve(refs, semantics, turn.speaker)
    if resolution.status != "resolved":
        return resolved(turn, before, refs, resolution)
    turn.record(refs, resolution)
    core = acts.core(resolution.semantics)
    thing = context.describer(turn, refs)(str(core.args[0])) if core is not None and core.args else "it"
    turn.say(generate.doing_nothing_with(thing))
    return refs, True


def _renamed(semantics: Predicate, name: str) -> Predicate:
    """INSTRUCT(h,self,notNeeded(X) ∧ ...) -> INSTRUCT(h,self,forget(X) ∧ ...)."""
    core, *rest = conjuncts(semantics.args[2])
    core = Predicate(name, core.args) if isinstance(core, Predicate) else core
    return Predicate(semantics.name, semantics.args[:2] + (conj([core, *rest]),))
