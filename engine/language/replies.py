"""Answers to the robot's questions (which one, where, which way, "do you mean"), and
corrections ("No, I meant the blue one"), which take back the wrong step or clarification."""

from __future__ import annotations

import msgspec

from engine.goals import placing
from engine.language import (acknowledgements, acts, aliases, checks, context, contrasts, corrections, focused,
                             lessons, motion, numbers_alone, place_alone, projection, proposals, retries, taking_back)
from engine.language.context import Turn
from engine.language.turn import command, commands_in_order, resolved
from engine.wording import generate
from schemas import events
from schemas.commands import Command
from schemas.references import Pending, ReferenceState
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute

ANSWER_STEP = "answerStep"  # the goal manager's answer to its question about a step (engine/goals/manager.py)


def reply(turn: Turn, refs: ReferenceState, parsed, language: projection.Language) -> None:
    content = corrections.correction_first(parsed.semantics.args[2])
    pending = refs.pending
    if content == Constant(acts.AGREED):  # "It's fine.", "Yes, it does.": a yes to a question, else taken
        if pending is None:
            turn.record(refs, turn.nlu.Resolution("resolved", reason="agreed, nothing asked"))
            turn.say(generate.ok())
            return
        content = Constant(acts.YES)
    if (content == Constant(acts.YES) and pending is None and not turn.state.goals.learning
            and acknowledgements.only_acknowledges(turn.heard.text, turn.heard.robot_name)):  # "okay": what it said, taken
        turn.record(refs, turn.nlu.Resolution("resolved", reason="an okay, nothing asked"))
        turn.say(generate.ok())
        return
        parsed = msgspec.structs.replace(parsed, semantics=Predicate(parsed.semantics.name,
                                                                     parsed.semantics.args[:2] + (content,)))
    if pending is not None and pending.properties == (retries.MISTAKE,) and retries.answer_to_mistake(turn, refs, content):
        return  # "What should I do instead?" "The blue one."
    if pending is None and language.last_command and (corrections.says_other(content)
                                                      or contrasts.contrasts(language.last_command, content)):
        content = corrections.as_correction(content)  # "The other one.", "Blue.", asked nothing: the last reference
    core = conjuncts(content)[0]
    if pending is not None and pending.candidates and isinstance(core, Predicate) and core.name == "correction":
        content = conj([core.args[0], *conjuncts(content)[1:]])  # "Which block?" "No, the red one.": its no an opener
        core = conjuncts(content)[0]
        parsed = msgspec.structs.replace(parsed, semantics=Predicate(parsed.semantics.name,
                                                                     parsed.semantics.args[:2] + (content,)))
    if proposals.proposes(pending):  # "Do you mean the cup?", "Do you mean grab the cup?", "Shall I grasp it?"
        proposals.answered(turn, refs, pending, content)
        return
    if pending is not None and pending.properties == (acts.WHAT_TO_DO,):  # "What should I do with the cup?"
        if focused.answered(turn, refs, content):
            return
        refs, pending = msgspec.structs.replace(refs, pending=None), None  # "The plate.": as if nothing were asked
    if core == Constant(acts.DROPPED):  # "Never mind." to any other question: as a no
        content = core = Constant(acts.NO)
    if pending is not None and pending.properties[:1] == (acts.ALIAS,):
        aliases.answer_alias(turn, refs, pending, core)
        return
    if pending is not None and isinstance(core, Constant) and core.name in (acts.YES, acts.NO):
        _yes_or_no_to_question(turn, refs, pending, core.name)
        return
    answer_to = _WHERE_ANSWERS.get(pending.properties) if pending is not None else None
    if answer_to is not None:  # "Where should I put it?", "Which way?"
        turn.rest = pending.rest
        refs, going_on = answer_to(turn, refs, pending, content)
        if going_on:
            commands_in_order(turn, refs, pending.rest)
        return
    if pending is not None and not (isinstance(core, Constant) and core.name in (acts.YES, acts.NO)):
        before = refs
        turn.rest = pending.rest
        refs, resolution = turn.nlu.answer(refs, parsed)
        refs, going_on = resolved(turn, before, refs, resolution)
        if going_on:
            commands_in_order(turn, refs, pending.rest)
        return
    if isinstance(core, Predicate) and core.name in ("correction", corrections.PLACE) and language.last_command:
        # "No, the blue one.": the reference re-described; "No, on the plate.": the place of the last placement
        corrected = (corrections.corrected(language.last_command, content) if core.name == "correction"
                     else corrections.placed_again(language.last_command, content))
        if corrected is not None:
            if taking_back.showing_a_task(turn) and acts.core_name(corrected) in acts.CLARIFICATIONS:
                if language.clarified:  # the wrong clarification first, kept as retracted
                    taking_back.take_back_clarification(turn)
            elif taking_back.taught_last(turn):  # while teaching, the wrong step is taken back first
                taking_back.take_back_step(turn)
            taking_back.stop_what_it_corrects(turn)
            mark = len(turn.out)
            refs, _ = command(turn, refs, corrected)
            taking_back.put_down_first(turn, refs, mark)
            return
    if pending is None and place_alone.asked_what(turn, refs, content):  # "On the plate.": what goes there?
        return
    if pending is None and numbers_alone.counts_nothing(content):  # "four": a count of nothing said
        turn.record(refs, turn.nlu.Resolution("failed", reason="a number said alone"))
        turn.say(numbers_alone.of_what(turn.heard.text))
        return
    refs, resolution = turn.nlu.resolve(refs, parsed.semantics, turn.speaker)
    refs = _asking_what_to_do(turn, refs, resolution, core)
    turn.record(refs, resolution)
    if resolution.status == "ambiguous":
        turn.say(resolution.question)
    elif resolution.status == "failed":
        turn.say(generate.not_resolved(resolution.reason))
    else:  # "A block, a red block.": the thing said, and nothing asked about it
        named = [e for e in refs.entities if e.ref_id in set(resolution.bindings.values())]
        if len(named) != 1 or not isinstance(core, Variable):  # a place, a correction: nothing asked
            turn.say(lessons.asked_nothing(turn.state))
        else:  # a thing in sight by its name, one only described ("a red block") as said
            thing = named[0]
            turn.say(generate.named_alone(context.describer(turn, refs)(thing.ref_id) if thing.percept is not None
                                              else generate.indefinite(thing.properties)))


def _asking_what_to_do(turn: Turn, refs: ReferenceState, resolution, core) -> ReferenceState:
    """A thing in sight named alone ("The red block.") is asked about ("What should I do with the red
    block?"): the question is kept open, so that "Yes." or "No." answers it (`focused.answered`)."""
    if resolution.status in ("ambiguous", "failed") or not isinstance(core, Variable):
        return refs
    bound = set(resolution.bindings.values())
    named = [e for e in refs.entities if e.ref_id in bound]
    if len(named) != 1 or named[0].percept is None:
        return refs
    asked = Pending(resolution.semantics, turn.speaker, "", (acts.WHAT_TO_DO,), (),
                    bindings=tuple(sorted(resolution.bindings.items())))
    return msgspec.structs.replace(refs, pending=asked)


def _yes_or_no_to_question(turn: Turn, refs: ReferenceState, pending, answer: str) -> None:
    """A yes or a no to the robot's own question that is not a yes/no question ("Which block
    do you mean?" "No."): a no drops the question and what it was for; a yes asks again."""
    asked = acts.core(pending.semantics)
    if answer == acts.YES:
        question = generate.which_answer(pending.properties[:1] == (acts.DIRECTION,),
                                         pending.properties == (acts.PLACEMENT,))
        turn.record(refs, turn.nlu.Resolution("ambiguous", question=question, reason="a yes does not say which"))
        turn.say(question)
        return
    cleared = msgspec.structs.replace(refs, pending=None)
    turn.record(cleared, turn.nlu.Resolution("failed", reason="the question was answered no"))
    if asked is not None and asked.name == ANSWER_STEP:  # a step of a running goal waits on it: that goal stops
        turn.out.append(events.CommandUnderstood(cause=turn.seq, act="INSTRUCT", speaker=turn.speaker,
                                                 command=Command("stopActing")))
        return
    turn.say(generate.dropped_question(generate.verb(asked.name) if asked is not None else ""))


def _direction(turn: Turn, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
    if not isinstance(content, Constant):
        turn.record(refs, turn.nlu.Resolution("ambiguous", question=checks.direction_question(pending), reason="the answer is not a direction"))
        turn.say(checks.direction_question(pending))
        return refs, False
    semantics = substitute(pending.semantics, {pending.variable: content})
    return command(turn, msgspec.structs.replace(refs, pending=None), semantics)


def _placement(turn: Turn, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
    """The answer to 'Where should I put the cup?': a placement ('on the plate') completes
    putObject; a direction along the table ('to the left') moves the object that way."""
    put = pending.semantics.args[2]
    core, *said = conjuncts(content)
    if isinstance(core, Predicate) and core.name == acts.PLACE_ANSWER and core.arity == 2:
        action = Predicate(put.name, put.args + core.args)
        semantics = Predicate(pending.semantics.name, pending.semantics.args[:2] + (conj([action, *said]),))
    elif isinstance(content, Constant) and (content.name in placing.DIRECTIONS or content.name in motion.OWN_SIDES):
        semantics = Predicate(pending.semantics.name, pending.semantics.args[:2] + (
            Predicate(placing.MOVE, put.args + (content,)),))
    else:
        question = checks.where_question(turn, refs, put)
        turn.record(refs, turn.nlu.Resolution("ambiguous", question=question, reason="the answer is not a place"))
        turn.say(question)
        return refs, False
    return command(turn, msgspec.structs.replace(refs, pending=None), semantics)


_WHERE_ANSWERS = {(acts.PLACEMENT,): _placement, (acts.DIRECTION,): _direction}  # a pending question -> its answer
