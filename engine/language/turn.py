"""One utterance's turn: each of its commands resolved, checked and acted on in order, as plain
functions over the turn's context (`context.Turn`). The checks, the unknown words, the aliases and
the retries are steps of `command` and `resolved` in their own modules; an answer to the robot's
question (`replies`) goes on with the commands it was waiting for here."""

from __future__ import annotations

import msgspec

from engine.dialogue import remarks, rules, table_parts
from engine.goals import hands, phrases
from engine.language import (acknowledgements, acts, aliases, announcements, belongings, checks, context, corrections, counted,
                             destinations, done_once, focused, free_hand, known, lessons, lifting, meant_thing, motion,
                             named_stacks, naming, one_reply, parallel_kind, pictures, places, pronouns, quantified, retries,
                             roles, table_destination, taking_back, unable, undoing, unknown_actions, unknown_words,
                             unmentioned)
from engine.language import promised
from engine.language.context import Turn
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Predicate, Term


def commands_in_order(turn: Turn, refs: ReferenceState, parts: tuple[Term, ...], said: bool = False) -> None:
    """'Grab the block and then release it': each in turn; a question stops the turn, and
    the commands after it wait in the pending question for its answer. `said`: they are the
    utterance's own commands (not ones an answer completes)."""
    mark = len(turn.out)
    parts = unknown_words.without_unknown_things(turn, parts) if said else parts  # "grab the stapler and the cup"
    parts = named_stacks.stacked(parts) if said else parts  # "stack the red block and the blue block"
    for i, part in enumerate(parts):
        turn.rest = parts[i + 1:]
        turn.index = i if said else -1
        refs, going_on = command(turn, _spoken_of_together(turn, refs, mark) if i else refs, part)
        if not going_on:
            break
    done_once.dropped_repeats(turn, mark)  # "grab the cup and give it to me": the grasp is the giving's own
    if len(parts) > 1:
        _spoken_of_together(turn, refs, mark, last=True)
        announcements.cover_every_goal(turn.out, mark, turn.plans, lambda core: quantified.verb_phrase(
            context.describer(turn, refs), core), lambda name: checks.robot_does(turn, name))  # "... the blocks and the cup."
    _one_hand(turn, refs, mark)
    taking_back.put_down_first(turn, refs, mark)
    unknown_actions.said_with_the_rest(turn, refs, mark)  # "I will grasp the cup; I do not know how to dance yet."
    one_reply.said_with_the_rest(turn, refs, mark)  # "Grab the cup. Yesterday was exhausting.": what was left out


def _spoken_of_together(turn: Turn, refs: ReferenceState, mark: int, last: bool = False) -> ReferenceState:
    """'Look at the knife and the spoon', 'There's a cup and a plate. ...': the things this turn's
    commands spoke of are one group ("them", "the longer one"), before the next command, and in
    the memory the turn's last resolution records (`last`)."""
    from engine.nlu import quantities  # the NLU is imported to decide only

    resolved = [i for i in range(mark, len(turn.out)) if isinstance(turn.out[i], events.ReferencesResolved)]
    spoken = [rid for i in resolved for rid in quantities.acted_on(turn.out[i].semantics, turn.out[i].bindings)]
    grouped = quantities.spoken_together(refs, spoken)
    if last and resolved and grouped is not refs:
        i = resolved[-1]
        memory = quantities.spoken_together(turn.out[i].memory, spoken)
        turn.out[i] = msgspec.structs.replace(turn.out[i], memory=memory)
    return grouped


def _one_hand(turn: Turn, refs: ReferenceState, mark: int) -> None:
    """'Grab the knife and the cup.': the robot has one hand, so what the turn asks before the
    second hold is done, the second hold and what follows it are set aside, and one reply says
    both before anything moves ("I will grasp the knife; I cannot hold the cup as well: I have
    one hand."); a single goal that would hold two is refused in one sentence (`engine.goals.hands`)."""
    submitted = [i for i in range(mark, len(turn.out))
                 if isinstance(turn.out[i], events.GoalSubmitted) and turn.out[i].by == turn.speaker]
    robot = turn.settings.robot
    scripts = turn.state.goals.scripts
    found = hands.second_hold_at([turn.out[i].goal for i in submitted], robot,
                                 lambda goal: free_hand.own_steps(goal, robot, scripts),  # "pick up the blocks": as learned
                                 context.entity(refs))  # "the blue block ... and a blue block": one thing
    if found is None:
        return
    at, both = found
    describe = context.describer(turn, refs)
    if at and describe(both.wanted) == describe(both.held):  # "the blue block in front of a red and a blue block"
        del turn.out[submitted[at]]  # the one thing said twice (a description not yet grounded): held once
        return
    kept = [turn.out[i].goal for i in submitted[:at]]
    turn.out[:] = [e for i, e in enumerate(turn.out) if i not in submitted[at:] and not any(e is p for p in turn.plans)]
    if not kept:
        turn.say(phrases.one_hand(describe, both.held, both.wanted))
        return
    doing = " and ".join(unknown_actions.doing(describe, g) for g in kept if isinstance(g, Predicate))
    turn.say(phrases.one_hand_rest(doing, describe(both.wanted)))


def command(turn: Turn, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool]:
    """Resolve one command and act on it; False when the turn stops here (a question, a failure)."""
    if taking_back.forgets_the_step(turn, semantics):
        taking_back.take_back_step(turn)
        return refs, True
    if acts.core_name(semantics) == acts.UNDO_STEP and taking_back.showing_a_task(turn):  # "undo that": the last clarification
        taking_back.take_back_clarification(turn)
        return refs, True
    if acts.core_name(semantics) == acts.UNDO_STEP and (taken := undoing.taken_last(turn, refs)) is not None:
        return undoing.put_back(turn, refs, taken)  # "Grab the red block." "Undo.": put down again
    if acts.core_name(semantics) == retries.MISTAKE:  # "You made a mistake, try again."
        return retries.mistake(turn, refs)
    if acts.core_name(semantics) == retries.NOT_NEEDED:  # "No, that is not needed."
        handled = retries.not_needed(turn, refs, semantics)
        if isinstance(handled, tuple):
            return handled
        semantics = handled
    if lessons.closes(turn.state, semantics):  # "That's all.": the lesson open ends
        closing = lessons.closing(turn.state, semantics)
        if closing is None and acknowledgements.approves(turn.heard.text, turn.heard.robot_name):
            turn.record(refs, turn.nlu.Resolution("resolved", reason="approved, no action is being taught"))
            turn.say(generate.ok())  # "Yes, that's it.", "Ok, you are done.": what it did was right
            return refs, False
        if closing is None:
            turn.record(refs, turn.nlu.Resolution("failed", reason="no action is being taught"))
            turn.say(generate.not_learning_anything())
            return refs, False
        semantics = closing
    semantics = belongings.as_placement(semantics, taking_back.showing_a_task(turn))  # "The cup goes on the plate."
    semantics = aliases.pointed(turn.state, semantics, turn.heard.text)
    taught = aliases.taught(turn.state, semantics, turn.heard.text)
    if taught is not None and taught.alias:
        return aliases.ask_alias(turn, refs, taught), False
    if taught is not None:
        semantics = taught.semantics
    if motion.moves_itself(semantics, motion.measures_said(turn.heard.ignored)):  # "go to the end of the hall"
        turn.record(refs, turn.nlu.Resolution("failed", reason="the robot cannot move itself"))
        turn.say(motion.cannot_move_itself(semantics))
        return refs, False
    remark = remarks.said_of_the_speaker(semantics, turn.heard.text) or remarks.the_speakers_own(
        semantics, turn.heard.text, turn.heard.inferred_verbs, bool(turn.state.goals.learning))
    if remark is not None:  # "I am tired": how the person is, nothing to do
        turn.record(refs, turn.nlu.Resolution("resolved", semantics=semantics, reason="a remark"))
        turn.say(remark)
        return refs, False
    judged = unknown_words.unknown_verb(turn, refs, semantics)
    if judged is not None:
        return judged
    elsewhere = places.place_acted_on(semantics)
    if elsewhere is not None:  # "find the kitchen", "stop turning when you see a doorway": no thing on its table
        turn.record(refs, turn.nlu.Resolution("failed", reason="a place the robot is not in"))
        turn.say(elsewhere)
        return refs, False
    if pictures.in_command(semantics):  # "take a picture of the cup": it sees, but keeps no pictures
        turn.record(refs, turn.nlu.Resolution("failed", reason="the robot takes no pictures"))
        turn.say(pictures.cannot_take_pictures())
        return refs, False
    undone = unable.refusal(semantics)
    if undone is not None:  # "add a red block", "put the cup between the blocks": what it cannot do, said
        turn.record(refs, turn.nlu.Resolution("failed", reason=undone))
        turn.say(undone)
        return refs, False
    semantics = table_destination.landmark_first(table_destination.attached(table_destination.as_place(
        semantics), turn.heard.text))  # "put it on the table"
    semantics = destinations.taken_from(semantics, turn.settings.robot)  # "take the block off the plate": a grasp
    semantics = destinations.brought_to(semantics, turn.settings.robot)  # "bring the knife to the plate": put
    offered = unknown_words.grasp_offered(turn, refs, semantics)  # "fetch a cup from the table", no hand-over
    if offered is not None:
        return offered
    the_table = places.the_table_asked_after(semantics)  # "where is the table?", "find the table"
    if the_table is not None:
        turn.record(refs, turn.nlu.Resolution("failed", reason="the table is what the things stand on"))
        turn.say(the_table)
        return refs, True
    semantics = places.looked_at_the_table(semantics)  # "look at the table": down at it
    on_the_table = places.table_itself(semantics, turn.heard.text, turn.heard.robot_name)
    if on_the_table is not None:  # "set the table", "grab the table": the table is no thing on it
        turn.record(refs, turn.nlu.Resolution("failed", reason="the table is no object of an action"))
        turn.say(on_the_table)
        return refs, False
    semantics = rules.with_anything(semantics)  # "don't break anything": no thing to look for
    semantics = table_parts.as_place(semantics)  # "is the cup in the middle of the table?"
    turn.asking = isinstance(semantics, Predicate) and semantics.name == "QUESTION"
    turn.requesting = acts.instructed(semantics) is not None
    if checks.told_as_a_whole(turn, refs, semantics):  # "a mug is a white object", "I counted two blocks"
        return refs, True
    judged = counted.judge(turn, refs, semantics)  # "there are two blocks next to the plate"
    if judged is not None:
        return judged, True
    before = refs
    refs, resolution = turn.nlu.resolve(refs, semantics, turn.speaker)
    resolution = pronouns.held_instead(turn.state, turn.settings.robot, semantics, refs, resolution, turn.speaker,
                                       lambda: free_hand.held_when_next_starts(
                                           turn.state, turn.settings.robot, turn.out, context.entity(refs), turn.speaker))
    if resolution.status == "ambiguous":
        refs, resolution = _settled_by_the_task(turn, refs, resolution, semantics)
    if resolution.status == "ambiguous":
        refs, resolution = checks.settled_by_owner(turn, refs, resolution)
    if resolution.status == "ambiguous":  # "Point at the blue one." after "Grab the red block."
        refs, resolution = _settled_by_the_last_kind(turn, before, refs, resolution, semantics)
    if resolution.status == "ambiguous":  # "put red on blue": the blue block, as the red is one
        refs, resolution = parallel_kind.settled(turn, before, refs, resolution, semantics)
    if (resolution.hypothesised and resolution.status == "resolved" and checks.unseen(turn, refs, resolution) is not None
            and (meant := meant_thing.asked(turn, before, semantics)) is not None):
        return meant  # "Grab the mug.": "I do not see a mug. Do you mean the cup?"
    if resolution.status == "failed" and (meant := meant_thing.asked(turn, before, semantics, failed=True)) is not None:
        return meant  # "Take the red doodad closest to you.": "... Do you mean the red block?"
    if resolution.status == "ambiguous" and not checks.known_or_asked(turn, semantics):
        # "stack the blocks": that it cannot stack is the answer, not which block
        turn.record(before, turn.nlu.Resolution("failed", reason="no known action to ask about"))
        turn.say(generate.unknown_action())
        return before, False
    if unmentioned.taken_as_a_remark(turn, before, semantics, resolution):  # "they are on the panel": of what?
        return before, False
    return resolved(turn, before, refs, resolution)


def _settled_by_the_task(turn: Turn, refs: ReferenceState, resolution, semantics: Term):
    """'Forget about the yellow one' while a task is shown, with a yellow block and a yellow arch
    in sight: the one the robot has asked to be moved in this showing is meant, when only one
    of them was (a clarification is about the task's moves)."""
    execution = known.task_execution(turn.state)
    pending = refs.pending
    if execution is None or pending is None or acts.core_name(semantics) not in acts.CLARIFICATIONS:
        return refs, resolution
    shown = set(execution.order[: execution.index + 1])
    named = [c for c in pending.candidates if c in shown]
    if len(named) != 1:
        return refs, resolution
    return turn.nlu.settle(refs, named[0])


def _settled_by_the_last_kind(turn: Turn, before: ReferenceState, refs: ReferenceState, resolution, semantics: Term):
    """'The blue one' with a blue cup and a blue block in sight, after a command about a
    block: the block, when the noun of the last command's object singles one out."""
    kind = corrections.with_last_kind(turn.state.language.last_command, semantics)
    if kind is None:
        return refs, resolution
    settled_refs, settled = turn.nlu.resolve(before, kind, turn.speaker)
    return (settled_refs, settled) if settled.status == "resolved" else (refs, resolution)


def resolved(turn: Turn, before: ReferenceState, refs: ReferenceState, resolution) -> tuple[ReferenceState, bool]:
    if resolution.status == "ambiguous":
        refs = context.keeping_rest(turn, refs)
        turn.record(refs, resolution)
        turn.say(resolution.question)
        return refs, False
    if resolution.status == "failed":
        turn.record(refs, resolution)
        turn.say(naming.none_of_that_size(resolution.reason) or checks.answered_by_failure(turn, resolution)
                 or checks.refused_by_failure(turn, resolution) or generate.not_resolved(resolution.reason))
        return refs, False
    unseen = checks.unseen(turn, refs, resolution)
    if unseen is not None:  # answered, then forgotten: it never becomes a referent
        turn.record(before, turn.nlu.Resolution("failed", reason=f"nothing I see is {generate.indefinite(unseen)}"))
        turn.say(unknown_words.thing_it_lacks(turn, resolution.semantics, unseen)
                 or checks.unseen_reply(turn, resolution.semantics, unseen))
        return before, False
    if table_destination.is_on_the_table(resolution.semantics):  # let go, put beside its support, or already there
        decided = table_destination.decided(resolution.semantics, context.entity(refs), turn.state.world,
                                            turn.settings.robot, turn.speaker, context.describer(turn, refs))
        already_there = decided.already and bool(turn.state.goals.learning)  # a step taught: asked where
        if decided.semantics is None and not already_there:
            turn.record(refs, msgspec.structs.replace(resolution, reason=decided.reply))
            turn.say(decided.reply)
            return refs, True  # nothing to do for it: the commands after it go on
        resolution = msgspec.structs.replace(resolution, semantics=decided.semantics if not already_there
                                             else table_destination.without_place(resolution.semantics))
    else:
        decided = None
    missing = checks.missing(turn, refs, resolution.semantics)
    if missing is not None:
        pending, question = missing
        if decided is not None and decided.already:  # "The cup is already on the table. Where should I put the cup?"
            question = f"{decided.reply} {question}"
        refs = context.keeping_rest(turn, msgspec.structs.replace(refs, pending=pending))
        turn.record(refs, turn.nlu.Resolution("ambiguous", semantics=resolution.semantics, bindings=resolution.bindings,
                                              question=question, reason="an argument is missing"))
        turn.say(question)
        return refs, False
    lifted = lifting.as_picked_up(resolution.semantics, turn.heard.text, lambda: free_hand.held_when_next_starts(
        turn.state, turn.settings.robot, turn.out, context.entity(refs), turn.speaker), context.entity(refs))
    if lifted is not resolution.semantics:  # "find the knife and lift it up": picked up
        resolution = msgspec.structs.replace(resolution, semantics=lifted)
    own_frame = motion.in_own_frame(turn.state, turn.settings.robot, resolution.semantics, context.entity(refs))
    resolution = msgspec.structs.replace(resolution, semantics=destinations.as_placed(
        turn.state, own_frame, context.entity(refs)))  # "move the block to the plate": on it
    turned = _turned_by_measure(turn, refs, resolution)
    if unknown_words.refused_measure(turn, refs, resolution):
        return refs, False
    resolution, left_out = unknown_words.leaving_out(turn, refs, resolution)
    left_out = turned + left_out
    resolution = msgspec.structs.replace(resolution, semantics=roles.announced(
        turn.state, turn.settings.robot, resolution.semantics, context.entity(refs)))
    aside = unknown_actions.set_aside(turn, refs, resolution)  # "grab the cup, then dance": dance set aside
    if aside is not None:
        return aside
    turn.record(refs, resolution)
    promising = promised.may_promise(turn, refs, resolution.semantics)  # else one refusal, no "I will ..." before it
    turn.out.extend(e for e in left_out if promising or not isinstance(e, events.Said))
    if promising:
        taken = focused.taken_without(turn, refs, resolution)  # "... the only one I see: none is left of the cup."
        if taken is not None:
            turn.say(taken)
    nested = lessons.nested_note(turn.state, resolution.semantics, turn.speaker)
    if nested is not None:
        turn.say(nested)
    each = quantified.asked_together([s for s in quantified.for_each(resolution, _nearest(turn, refs))  # once for each
                                      if not checks.ruled(turn, refs, s)])  # a rule kept or lifted, or one forbidden
    planned = quantified.one_by_one(each, lambda core: quantified.verb_phrase(
        context.describer(turn, refs), core), lambda name: checks.robot_does(turn, name))
    if planned is not None:  # "I will point to the blue block, then point to the red block."
        turn.say(planned)
        turn.plans.append(turn.out[-1])
    for semantics in each:
        turn.out.extend(acts.act(turn.seq, turn.speaker, rules.permitted(semantics), turn.commands,
                                 context.describer(turn, refs)))
    return refs, True


def _nearest(turn: Turn, refs: ReferenceState):
    """Of several reference ids, the one whose object is nearest the object of `placed`."""
    objects, entity = turn.state.world.objects, context.entity(refs)

    def at(ref: str):
        o = objects.get(entity(ref))
        return tuple(o.pose[:2]) if o is not None else None

    def nearest(placed: str, candidates: tuple[str, ...]) -> str:
        here = at(placed)
        if here is None:
            return candidates[0]
        return min(candidates, key=lambda c: (sum((a - b) ** 2 for a, b in zip(at(c) or (1e9, 1e9), here)), c))

    return nearest


def _turned_by_measure(turn: Turn, refs: ReferenceState, resolution) -> list:
    """'Turn forty five degrees to the right': a look that way, the measure left out and said
    (the events that say so; the measure taken off what was heard)."""
    measures = motion.measures_said(turn.heard.ignored)
    if not motion.measured_look(resolution.semantics, measures):
        return []
    turn.heard = turn.heard._replace(ignored=tuple(w for w in turn.heard.ignored if w not in measures))
    core = acts.core(resolution.semantics)
    done = phrases.verb_phrase(context.describer(turn, refs), core.name, [str(a) for a in core.args[1:]])
    return [*(events.WordJudged(cause=turn.seq, word=m, judged="ignored", action=core.name, command=core)
              for m in measures), say(turn.seq, motion.turned_by(done, measures), turn.speaker)]
