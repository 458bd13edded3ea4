"""One utterance's turn: what was heard, and each of its commands resolved, checked and acted
on in order (the checks, the unknown words and the replies are in their own modules)."""

from __future__ import annotations

import msgspec

from engine.dialogue import remarks, rules, table_parts
from engine.goals import hands, phrases
from engine.language import (acts, aliases, checks, context, corrections, counted, destinations, focused, free_hand,
                             lessons, meant_thing, motion, naming, pictures, places, pronouns, quantified, replies,
                             retries, roles, unknown_words)
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.commands import Command
from schemas.references import ReferenceState
from schemas.terms import Predicate, Term


class Turn(replies.Replies, context.Turn):
    """One utterance's decisions: each command resolved, checked and acted on, in order."""

    def commands_in_order(self, refs: ReferenceState, parts: tuple[Term, ...], said: bool = False) -> None:
        """'Grab the block and then release it': each in turn; a question stops the turn, and
        the commands after it wait in the pending question for its answer. `said`: they are the
        utterance's own commands (not ones an answer completes)."""
        mark = len(self.out)
        parts = unknown_words.without_unknown_things(self, parts) if said else parts  # "grab the stapler and the cup"
        for i, part in enumerate(parts):
            self.rest = parts[i + 1:]
            self.index = i if said else -1
            refs, going_on = self.command(self._spoken_of_together(refs, mark) if i else refs, part)
            if not going_on:
                break
        if len(parts) > 1:
            self._spoken_of_together(refs, mark, last=True)
        self._one_hand(refs, mark)
        free_hand.put_down_first(self.state, self.settings.robot, self.out, mark, context.entity(refs), context.describer(self, refs),
                                 lambda text: say(self.seq, text, self.speaker))

    def _spoken_of_together(self, refs: ReferenceState, mark: int, last: bool = False) -> ReferenceState:
        """'Look at the knife and the spoon', 'There's a cup and a plate. ...': the things this turn's
        commands spoke of are one group ("them", "the longer one"), before the next command, and in
        the memory the turn's last resolution records (`last`)."""
        from engine.nlu import quantities  # the NLU is imported to decide only

        resolved = [i for i in range(mark, len(self.out)) if isinstance(self.out[i], events.ReferencesResolved)]
        spoken = [rid for i in resolved for rid in self.out[i].bindings.values()]
        grouped = quantities.spoken_together(refs, spoken)
        if last and resolved and grouped is not refs:
            i = resolved[-1]
            memory = quantities.spoken_together(self.out[i].memory, spoken)
            self.out[i] = msgspec.structs.replace(self.out[i], memory=memory)
        return grouped

    def _one_hand(self, refs: ReferenceState, mark: int) -> None:
        """'Grab the knife and the cup.': the robot has one hand, so the turn's goals are not
        submitted, and it says why in one sentence before anything moves (`engine.goals.hands`)."""
        submitted = [i for i in range(mark, len(self.out))
                     if isinstance(self.out[i], events.GoalSubmitted) and self.out[i].by == self.speaker]
        robot = self.settings.robot
        both = hands.second_hold([self.out[i].goal for i in submitted], robot)
        if both is None:
            return
        self.out[:] = [e for i, e in enumerate(self.out) if i not in submitted and not any(e is p for p in self.plans)]
        self.say(phrases.one_hand(context.describer(self, refs), both.held, both.wanted))

    def command(self, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool]:
        """Resolve one command and act on it; False when the turn stops here (a question, a failure)."""
        if self._forgets_the_step(semantics):
            self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                     command=Command(acts.UNDO_STEP)))
            return refs, True
        if acts.core_name(semantics) == acts.UNDO_STEP and self._showing_a_task():  # "undo that": the last clarification
            self._take_back_clarification()
            return refs, True
        if acts.core_name(semantics) == retries.MISTAKE:  # "You made a mistake, try again."
            return retries.mistake(self, refs)
        if acts.core_name(semantics) == retries.NOT_NEEDED:  # "No, that is not needed."
            handled = retries.not_needed(self, refs, semantics)
            if isinstance(handled, tuple):
                return handled
            semantics = handled
        if lessons.closes(self.state, semantics):  # "That's all.": the lesson open ends
            closing = lessons.closing(self.state, semantics)
            if closing is None:
                self.record(refs, self.nlu.Resolution("failed", reason="no action is being taught"))
                self.say(generate.not_learning_anything())
                return refs, False
            semantics = closing
        semantics = aliases.pointed(self.state, semantics, self.heard.text)
        taught = aliases.taught(self.state, semantics, self.heard.text)
        if taught is not None and taught.alias:
            return aliases.ask_alias(self, refs, taught), False
        if taught is not None:
            semantics = taught.semantics
        if motion.moves_itself(semantics, motion.measures_said(self.heard.ignored)):  # "go to the end of the hall"
            self.record(refs, self.nlu.Resolution("failed", reason="the robot cannot move itself"))
            self.say(motion.cannot_move_itself(semantics))
            return refs, False
        remark = remarks.said_of_the_speaker(semantics, self.heard.text)
        if remark is not None:  # "I am tired": how the person is, nothing to do
            self.record(refs, self.nlu.Resolution("resolved", semantics=semantics, reason="a remark"))
            self.say(remark)
            return refs, False
        judged = unknown_words.unknown_verb(self, refs, semantics)
        if judged is not None:
            return judged
        elsewhere = places.place_acted_on(semantics)
        if elsewhere is not None:  # "find the kitchen", "stop turning when you see a doorway": no thing on its table
            self.record(refs, self.nlu.Resolution("failed", reason="a place the robot is not in"))
            self.say(elsewhere)
            return refs, False
        if pictures.in_command(semantics):  # "take a picture of the cup": it sees, but keeps no pictures
            self.record(refs, self.nlu.Resolution("failed", reason="the robot takes no pictures"))
            self.say(pictures.cannot_take_pictures())
            return refs, False
        semantics = destinations.taken_from(semantics, self.settings.robot)  # "take the block off the plate": a grasp
        semantics = destinations.brought_to(semantics, self.settings.robot)  # "bring the knife to the plate": put
        offered = unknown_words.grasp_offered(self, refs, semantics)  # "fetch a cup from the table", no hand-over
        if offered is not None:
            return offered
        on_the_table = places.table_itself(semantics, self.heard.text, self.heard.robot_name)
        if on_the_table is not None:  # "set the table", "grab the table": the table is no thing on it
            self.record(refs, self.nlu.Resolution("failed", reason="the table is no object of an action"))
            self.say(on_the_table)
            return refs, False
        semantics = rules.with_anything(semantics)  # "don't break anything": no thing to look for
        semantics = table_parts.as_place(semantics)  # "is the cup in the middle of the table?"
        self.asking = isinstance(semantics, Predicate) and semantics.name == "QUESTION"
        if checks.told_as_a_whole(self, refs, semantics):  # "a mug is a white object", "I counted two blocks"
            return refs, True
        judged = counted.judge(self, refs, semantics)  # "there are two blocks next to the plate"
        if judged is not None:
            return judged, True
        before = refs
        refs, resolution = self.nlu.resolve(refs, semantics, self.speaker)
        resolution = pronouns.held_instead(self.state, self.settings.robot, semantics, refs, resolution, self.speaker)
        if resolution.status == "ambiguous":
            refs, resolution = self._settled_by_the_task(refs, resolution, semantics)
        if resolution.status == "ambiguous":
            refs, resolution = checks.settled_by_owner(self, refs, resolution)
        if resolution.status == "ambiguous":  # "Point at the blue one." after "Grab the red block."
            refs, resolution = self._settled_by_the_last_kind(before, refs, resolution, semantics)
        if (resolution.hypothesised and resolution.status == "resolved" and checks.unseen(self, refs, resolution) is not None
                and (meant := meant_thing.asked(self, before, semantics)) is not None):
            return meant  # "Grab the mug.": "I do not see a mug. Do you mean the cup?"
        if resolution.status == "ambiguous" and not checks.known_or_asked(self, semantics):
            # "stack the blocks": that it cannot stack is the answer, not which block
            self.record(before, self.nlu.Resolution("failed", reason="no known action to ask about"))
            self.say(generate.unknown_action())
            return before, False
        return self.resolved(before, refs, resolution)

    def _settled_by_the_last_kind(self, before: ReferenceState, refs: ReferenceState, resolution, semantics: Term):
        """'The blue one' with a blue cup and a blue block in sight, after a command about a
        block: the block, when the noun of the last command's object singles one out."""
        kind = corrections.with_last_kind(self.state.language.last_command, semantics)
        if kind is None:
            return refs, resolution
        settled_refs, settled = self.nlu.resolve(before, kind, self.speaker)
        return (settled_refs, settled) if settled.status == "resolved" else (refs, resolution)

    def resolved(self, before: ReferenceState, refs: ReferenceState, resolution) -> tuple[ReferenceState, bool]:
        if resolution.status == "ambiguous":
            refs = context.keeping_rest(self, refs)
            self.record(refs, resolution)
            self.say(resolution.question)
            return refs, False
        if resolution.status == "failed":
            self.record(refs, resolution)
            self.say(naming.none_of_that_size(resolution.reason) or checks.answered_by_failure(self, resolution)
                     or quantified.miscounted(resolution.reason)
                     or generate.not_resolved(resolution.reason))
            return refs, False
        unseen = checks.unseen(self, refs, resolution)
        if unseen is not None:  # answered, then forgotten: it never becomes a referent
            self.record(before, self.nlu.Resolution("failed", reason=f"nothing I see is {generate.indefinite(unseen)}"))
            self.say(unknown_words.thing_it_lacks(self, resolution.semantics, unseen)
                     or checks.unseen_reply(self, resolution.semantics, unseen))
            return before, False
        missing = checks.missing(self, refs, resolution.semantics)
        if missing is not None:
            pending, question = missing
            refs = context.keeping_rest(self, msgspec.structs.replace(refs, pending=pending))
            self.record(refs, self.nlu.Resolution("ambiguous", semantics=resolution.semantics, bindings=resolution.bindings,
                                                  question=question, reason="an argument is missing"))
            self.say(question)
            return refs, False
        own_frame = motion.in_own_frame(self.state, self.settings.robot, resolution.semantics, context.entity(refs))
        resolution = msgspec.structs.replace(resolution, semantics=destinations.as_placed(
            self.state, own_frame, context.entity(refs)))  # "move the block to the plate": on it
        turned = self._turned_by_measure(refs, resolution)
        if unknown_words.refused_measure(self, refs, resolution):
            return refs, False
        resolution, left_out = unknown_words.leaving_out(self, refs, resolution)
        left_out = turned + left_out
        resolution = msgspec.structs.replace(resolution, semantics=roles.announced(
            self.state, self.settings.robot, resolution.semantics, context.entity(refs)))
        self.record(refs, resolution)
        self.out.extend(left_out)
        taken = focused.taken_without(self, refs, resolution)  # "... the only one I see: none is left of the cup."
        if taken is not None:
            self.say(taken)
        nested = lessons.nested_note(self.state, resolution.semantics, self.speaker)
        if nested is not None:
            self.say(nested)
        each = [s for s in quantified.for_each(resolution, self._nearest(refs))  # "point at every block": once for each
                if not checks.ruled(self, refs, s)]  # a rule kept or lifted, or a request a rule forbids
        planned = quantified.one_by_one(each, lambda core: quantified.verb_phrase(
            context.describer(self, refs), core), lambda name: checks.robot_does(self, name))
        if planned is not None:  # "I will point to the blue block, then point to the red block."
            self.say(planned)
            self.plans.append(self.out[-1])
        for semantics in each:
            self.out.extend(acts.act(self.seq, self.speaker, rules.permitted(semantics), self.commands,
                                     context.describer(self, refs)))
        return refs, True

    def _nearest(self, refs: ReferenceState):
        """Of several reference ids, the one whose object is nearest the object of `placed`."""
        objects, entity = self.state.world.objects, context.entity(refs)

        def at(ref: str):
            o = objects.get(entity(ref))
            return tuple(o.pose[:2]) if o is not None else None

        def nearest(placed: str, candidates: tuple[str, ...]) -> str:
            here = at(placed)
            if here is None:
                return candidates[0]
            return min(candidates, key=lambda c: (sum((a - b) ** 2 for a, b in zip(at(c) or (1e9, 1e9), here)), c))

        return nearest

    def _turned_by_measure(self, refs: ReferenceState, resolution) -> list:
        """'Turn forty five degrees to the right': a look that way, the measure left out and said
        (the events that say so; the measure taken off what was heard)."""
        measures = motion.measures_said(self.heard.ignored)
        if not motion.measured_look(resolution.semantics, measures):
            return []
        self.heard = self.heard._replace(ignored=tuple(w for w in self.heard.ignored if w not in measures))
        core = acts.core(resolution.semantics)
        done = phrases.verb_phrase(context.describer(self, refs), core.name, [str(a) for a in core.args[1:]])
        return [*(events.WordJudged(cause=self.seq, word=m, judged="ignored", action=core.name, command=str(core))
                  for m in measures), say(self.seq, motion.turned_by(done, measures), self.speaker)]

