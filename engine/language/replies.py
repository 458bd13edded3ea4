"""Answers to the robot's questions (which one, where, which way, "do you mean"), and
corrections ("No, I meant the blue one"), which take back the wrong step or clarification."""

from __future__ import annotations

import msgspec

from engine.goals import placing
from engine.language import (acts, aliases, checks, context, corrections, free_hand, known, lessons, meant_thing, motion,
                             projection, retries, unknown_words)
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.commands import Command
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute

ANSWER_STEP = "answerStep"  # the goal manager's answer to its question about a step (engine/goals/manager.py)


class Replies:
    """How `turn.Turn` takes a reply: an answer to its pending question, or a correction."""

    def reply(self, refs: ReferenceState, parsed, language: projection.Language) -> None:
        content = corrections.correction_first(parsed.semantics.args[2])
        pending = refs.pending
        if content == Constant(acts.AGREED):  # "It's fine.", "Yes, it does.": a yes to a question, else taken
            if pending is None:
                self.record(refs, self.nlu.Resolution("resolved", reason="agreed, nothing asked"))
                self.say(generate.ok())
                return
            content = Constant(acts.YES)
            parsed = msgspec.structs.replace(parsed, semantics=Predicate(parsed.semantics.name,
                                                                         parsed.semantics.args[:2] + (content,)))
        if pending is not None and pending.properties == (retries.MISTAKE,) and retries.answer_to_mistake(self, refs, content):
            return  # "What should I do instead?" "The blue one."
        if pending is None and language.last_command and corrections.says_other(content):
            content = corrections.as_correction(content)  # "The other one.", asked nothing: the last reference
        core = conjuncts(content)[0]
        if pending is not None and pending.candidates and isinstance(core, Predicate) and core.name == "correction":
            content = conj([core.args[0], *conjuncts(content)[1:]])  # "Which block?" "No, the red one.": its no an opener
            core = conjuncts(content)[0]
            parsed = msgspec.structs.replace(parsed, semantics=Predicate(parsed.semantics.name,
                                                                         parsed.semantics.args[:2] + (content,)))
        if pending is not None and pending.properties == (meant_thing.PROPOSED,):
            meant_thing.answered(self, refs, pending, content)  # "Do you mean the cup?", "Shall I grasp it?"
            return
        if pending is not None and pending.properties == (acts.SUGGESTION,):
            unknown_words.answer_suggestion(self, refs, pending, core)
            return
        if pending is not None and pending.properties[:1] == (acts.ALIAS,):
            aliases.answer_alias(self, refs, pending, core)
            return
        if pending is not None and isinstance(core, Constant) and core.name in (acts.YES, acts.NO):
            self._yes_or_no_to_question(refs, pending, core.name)
            return
        if pending is not None and pending.properties == (acts.PLACEMENT,):
            self.rest = pending.rest
            refs, going_on = self._placement(refs, pending, content)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if pending is not None and pending.properties == (acts.DIRECTION,):
            self.rest = pending.rest
            refs, going_on = self._direction(refs, pending, content)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if pending is not None and not (isinstance(core, Constant) and core.name in (acts.YES, acts.NO)):
            before = refs
            self.rest = pending.rest
            refs, resolution = self.nlu.answer(refs, parsed)
            refs, going_on = self.resolved(before, refs, resolution)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if isinstance(core, Predicate) and core.name in ("correction", corrections.PLACE) and language.last_command:
            # "No, the blue one.": the reference re-described; "No, on the plate.": the place of the last placement
            corrected = (corrections.corrected(language.last_command, content) if core.name == "correction"
                         else corrections.placed_again(language.last_command, content))
            if corrected is not None:
                if self._showing_a_task() and acts.core_name(corrected) in acts.CLARIFICATIONS:
                    if language.clarified:  # the wrong clarification first, kept as retracted
                        self._take_back_clarification()
                elif self._taught_last():  # while teaching, the wrong step is taken back first
                    self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                             command=Command(acts.UNDO_STEP)))
                self.stop_what_it_corrects()
                mark = len(self.out)
                refs, _ = self.command(refs, corrected)
                self._put_back_before_grasping(refs, mark)
                return
        refs, resolution = self.nlu.resolve(refs, parsed.semantics, self.speaker)
        self.record(refs, resolution)
        if resolution.status == "ambiguous":
            self.say(resolution.question)
        elif resolution.status == "failed":
            self.say(generate.not_resolved(resolution.reason))
        else:  # "A block, a red block.": the thing said, and nothing asked about it
            named = [e for e in refs.entities if e.ref_id in set(resolution.bindings.values())]
            if len(named) != 1 or not isinstance(core, Variable):  # a place, a correction: nothing asked
                self.say(lessons.asked_nothing(self.state))
            else:  # a thing in sight by its name, one only described ("a red block") as said
                thing = named[0]
                self.say(generate.named_alone(context.describer(self, refs)(thing.ref_id) if thing.percept is not None
                                                  else generate.indefinite(thing.properties)))

    def stop_what_it_corrects(self) -> None:
        """'No, the knife.' said while the robot still grasps the cup it was asked for: the goal
        that runs is stopped first (and what waits behind it dropped), as "stop" would."""
        goals = self.state.goals
        if goals.active is not None and goals.active.by == self.speaker:
            self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                     command=Command("stopActing")))

    def _yes_or_no_to_question(self, refs: ReferenceState, pending, answer: str) -> None:
        """A yes or a no to the robot's own question that is not a yes/no question ("Which block
        do you mean?" "No."): a no drops the question and what it was for; a yes asks again."""
        asked = acts.core(pending.semantics)
        if answer == acts.YES:
            question = generate.which_answer(pending.properties[:1] == (acts.DIRECTION,),
                                             pending.properties == (acts.PLACEMENT,))
            self.record(refs, self.nlu.Resolution("ambiguous", question=question, reason="a yes does not say which"))
            self.say(question)
            return
        cleared = msgspec.structs.replace(refs, pending=None)
        self.record(cleared, self.nlu.Resolution("failed", reason="the question was answered no"))
        if asked is not None and asked.name == ANSWER_STEP:  # a step of a running goal waits on it: that goal stops
            self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                     command=Command("stopActing")))
            return
        self.say(generate.dropped_question(generate.verb(asked.name) if asked is not None else ""))

    def _forgets_the_step(self, semantics: Term) -> bool:
        """'Forget that.' while an action is taught (and no task is being shown or taught by the
        task-learning subsystem, whose 'forget' drops an object from a task): take back the step."""
        if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
            return False
        core, *said = conjuncts(semantics.args[2])
        if not (isinstance(core, Predicate) and core.name == "forget" and core.arity == 1):
            return False
        if any(not (isinstance(p, Predicate) and p.name in ("activated", "familiar", "inFocus")) for p in said):
            return False  # "forget about the blue window" names an object
        if known.teaching_a_task(self.state):
            return False
        return bool(self.state.goals.learning)

    def _showing_a_task(self) -> bool:
        """Whether the task-learning subsystem is showing a task (its clarification dialogue)."""
        return known.task_execution(self.state) is not None

    def _take_back_clarification(self) -> None:
        self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                 command=Command(acts.UNDO_CLARIFICATION)))

    def _settled_by_the_task(self, refs: ReferenceState, resolution, semantics: Term):
        """'Forget about the yellow one' while a task is shown, with a yellow block and a yellow arch
        in sight: the one the robot has asked to be moved in this showing is meant, when only one
        of them was (a clarification is about the task's moves)."""
        execution = known.task_execution(self.state)
        pending = refs.pending
        if execution is None or pending is None or acts.core_name(semantics) not in acts.CLARIFICATIONS:
            return refs, resolution
        shown = set(execution.order[: execution.index + 1])
        named = [c for c in pending.candidates if c in shown]
        if len(named) != 1:
            return refs, resolution
        return self.nlu.settle(refs, named[0])

    def _put_back_before_grasping(self, refs: ReferenceState, mark: int) -> None:
        """"Grab the block." "The red one." "No, I meant the blue one.": the robot has one hand,
        so when the correction asks for a grasp, what it holds is set down first and said, as the
        engine's own goal (never learned as a step), as for any command (`free_hand`)."""
        free_hand.put_down_first(self.state, self.settings.robot, self.out, mark, context.entity(refs), context.describer(self, refs),
                                 lambda text: say(self.seq, text, self.speaker))

    def _taught_last(self) -> bool:
        """Whether the speaker's last goal succeeded while an action is being taught (so it is its last step)."""
        goals = self.state.goals
        learning = goals.learning
        if not learning or not learning[-1].steps:
            return False
        mine = [r for r in goals.records.values() if r.by == self.speaker and r.announce != "now"]
        last = max(mine, key=lambda r: r.goal_id, default=None)
        return last is not None and last.status == "succeeded" and not (isinstance(last.goal, Predicate) and last.goal.name in acts.LEARNING_GOALS)

    def _direction(self, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
        if not isinstance(content, Constant):
            self.record(refs, self.nlu.Resolution("ambiguous", question=checks.direction_question(pending), reason="the answer is not a direction"))
            self.say(checks.direction_question(pending))
            return refs, False
        semantics = substitute(pending.semantics, {pending.variable: content})
        return self.command(msgspec.structs.replace(refs, pending=None), semantics)

    def _placement(self, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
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
            question = self._where_question(refs, put)
            self.record(refs, self.nlu.Resolution("ambiguous", question=question, reason="the answer is not a place"))
            self.say(question)
            return refs, False
        return self.command(msgspec.structs.replace(refs, pending=None), semantics)

    def _where_question(self, refs: ReferenceState, put: Predicate) -> str:
        return f"Where should I {generate.verb(put.name)} {context.describer(self, refs)(str(put.args[1]))}?"
