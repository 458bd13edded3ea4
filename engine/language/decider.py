"""The utterance decider: utterance -> parse -> follow-up -> resolved references -> goal or
command, each step recorded as an event. The NLU is imported here only, and only to decide."""

from __future__ import annotations

import functools

import msgspec

from engine import world
from engine.dialogue import descriptions, followups, offers, remarks, statements, unanswerable, unlearned
from engine.goals import placing
from engine.language import (acknowledgements, acts, attention, asides, complaints, correction_words, corrections, explanations, focused,
                             grid_places, house, known, later, lesson_steps, lessons, motion, naming, one_reply,
                             partly_understood, focused_question, pictures, places, promises, proposals, remembering, replies, retries, roles,
                             sentences, series, taking_back,
                             taught_verbs, undoing, unknown_words, which_again, which_answers, yes_no)
from engine.language.context import Heard, Turn
from engine.nlu import transcripts
from engine.language.turn import commands_in_order
from engine.settings import Settings
from engine.wording import generate
from engine.wording.said import say
from schemas import events, inputs
from schemas.references import ReferenceState
from schemas.terms import Predicate


def _knows(word: str) -> bool:
    from engine.nlu.lexicon import load

    return load().knows(word)


def _with_percepts(nlu, refs: ReferenceState, state, robot: str) -> ReferenceState:
    """The vision and agents consultants, brought up to date from the world model (`robot`: the
    robot's own id). Made once for the same state and references: an utterance that does not
    parse asks for them in each reply it tries."""
    last = _LAST_PERCEPTS[0]
    if last is not None and last[0] is state and last[1] is refs and last[2] == robot:
        return last[3]
    updated = _percepts_observed(nlu, refs, state, robot)
    _LAST_PERCEPTS[0] = (state, refs, robot, updated)  # the objects held, so no other can take their ids
    return updated


_LAST_PERCEPTS: list[tuple | None] = [None]


def _percepts_observed(nlu, refs: ReferenceState, state, robot: str) -> ReferenceState:
    w: world.World = state.world
    holders = {oid: ("self" if agent == robot else agent) for agent, oid in _held(w)}
    objects = [(o.id, o.type, o.colour, tuple(o.pose[:3]), tuple(o.size), holders.get(o.id, ""))
               for _, o in sorted(w.objects.items())]
    refs = nlu.observe_objects(refs, objects)
    bodies = placing.bodies({}, w.agents, robot)  # where placing takes each agent to be
    refs = nlu.observe_agents(refs, [(aid, b.position) for aid, b in bodies.items()])
    refs = nlu.observe_deeds(refs, [("self" if d.actor == robot else d.actor, d.name, d.args[0])
                                    for d in state.dialogue.done if d.args])
    for agent_id in sorted(w.agents):
        a = w.agents[agent_id]
        if all(x.id != agent_id for x in refs.agents):
            refs = nlu.add_agent(refs, agent_id, (a.kind, "agent", a.name.lower()))
    return refs


def decider(commands: frozenset[str], settings: Settings):
    """The utterance decider, knowing the dialogue commands the other subsystems take, hearing
    and answering as the robot of `settings` (its id and its name)."""

    def decide(state, seq: int, time_ns: int, record: inputs.Input) -> list:
        body: inputs.Utterance = record.body
        marked = "<" in body.text  # "<pause> turn left": a transcript's marks read as what they stand for
        if marked:
            body = msgspec.structs.replace(body, text=transcripts.spoken(body.text))
        if attention.only_called(body.text, settings.robot_name, marked):  # "Simon?", "um", "<throat clear>"
            return [say(seq, attention.reply(), body.speaker)]
        said = asides.joined_to_a_no(sentences.split(body.text))  # "No! The plate!": one correction
        said = asides.spliced(said, lambda text: _parses(state, body.speaker, text))
        said = complaints.joined_to_what_follows(said, settings.robot_name)  # "That's not it. Take the knife."
        if len(said) > 1 and remembering.recognise(body.text, settings.robot_name,  # "This is a marble, remember it."
                                                   lambda verb: known.action_params(state, verb) is not None):
            said = (body.text,)
        return decide_sentences(state, seq, time_ns, body.speaker, said, body.text)  # "The cup is blue, grab it."

    def _parses(state, speaker: str, text: str) -> bool:
        from engine import nlu

        naming_state = state.language.naming
        spelled = naming.spelled_out(naming_state, state.world, text)
        return taught_verbs.parsed(state, nlu, spelled, speaker, settings.robot_name, _agent_names(state, settings.robot)).ok

    def decide_left(state, seq: int, time_ns: int, event: events.SentencesLeft) -> list:
        out = decide_sentences(state, seq, time_ns, event.speaker, event.sentences, " ".join(event.sentences), alone=False)
        if asides.command_said_before(state, event.cause):  # "Grab the cup. It is the blue one.": one reply
            return asides.judged_here(state, settings, seq, time_ns, out)
        return out

    def decide_sentences(state, seq: int, time_ns: int, speaker: str, said: tuple[str, ...], text: str,
                         alone: bool = True) -> list:
        """Sentences that are all commands as one turn; otherwise the first, then the rest as the
        next turn (`engine.language.sentences`)."""
        if len(said) == 1:
            return decide_text(state, seq, inputs.Utterance(speaker=speaker, text=said[0]), alone=alone)
        from engine import nlu

        robot_name = settings.robot_name
        agents = _agent_names(state, settings.robot)
        naming_state = state.language.naming
        def parse(sentence: str):
            spelled = naming.spelled_out(naming_state, state.world, sentence)
            return taught_verbs.parsed(state, nlu, spelled, speaker, robot_name, agents)

        def knows_action(name: str) -> bool:
            return known.action_params(state, name) is not None

        together = sentences.as_one(parse, said, knows_action)
        if together is not None:
            return decide_text(state, seq, inputs.Utterance(speaker=speaker, text=text), together)
        line = None if state.goals.learning else one_reply.foreseen(parse, said, knows_action, robot_name)
        if line is not None:  # "Grab the knife. Twirl it gracefully.": one reply for the whole line
            return decide_text(state, seq, inputs.Utterance(speaker=speaker, text=text), line.parsed, line)
        # "There is a cup on the left.": looked for first ("I see a cup." before a question is answered)
        first = sentences.presented(said[0], before_a_command=False) or said[0]
        out = decide_text(state, seq, inputs.Utterance(speaker=speaker, text=first), alone=False)
        if asides.is_command(parse(said[1])):  # "The cup is blue. Grab it.": one reply
            out = asides.judged_here(state, settings, seq, time_ns, out) if asides.states(out) else asides.with_a_command(
                out)  # "There's a cup on your table. Can you grab it?": what it agrees with needs no sentence
        return out + [events.SentencesLeft(cause=seq, speaker=speaker, sentences=said[1:])]

    def decide_text(state, seq: int, body: inputs.Utterance, parsed=None, line=None, alone: bool = True) -> list:
        """One sentence's turn (`parsed`: its parse, when it was made already; `line`: how the line of
        several sentences it merges was decided as a whole, `one_reply.foreseen`; `alone`: the sentence is all
        the person said, not one of several, whose replies would mix with what it asks or leaves out)."""
        from engine import nlu  # the parser (NLTK) is for deciding, never for reading a journal

        robot_name = settings.robot_name
        agents = _agent_names(state, settings.robot)
        acted_instead = None
        if parsed is None:  # "if you can't tell me go over to it": where the condition ends, marked
            body = msgspec.structs.replace(body, text=_condition_marked(body.text))
        taught = None if parsed is not None else lesson_steps.decide(nlu, state, settings, seq, body.text, body.speaker,
                                                                      commands)
        if taught is not None:  # "The goal is that ...", "If ..., then ...", 'Say "..."'
            return taught
        for_later = None if parsed is not None else later.decide(
            nlu, state, settings, seq, body.text, body.speaker, commands, agents,
            _with_percepts(nlu, state.language.refs, state, settings.robot))
        if for_later is not None:  # "At 8:15, move the cup onto the plate.": no clock; proposed for now
            return for_later
        language = state.language
        named = None if parsed is not None else naming.decide(nlu, language, state, seq, body.speaker, body.text,
                                                              lambda: _with_percepts(nlu, language.refs, state, settings.robot), _knows,
                                                              robot_name)
        if named is not None:  # "Call the biggest block 'superblock'.", "Mauve is a colour."
            return named
        if parsed is None:
            parsed = taught_verbs.parsed(state, nlu, naming.spelled_out(language.naming, state.world, body.text),
                                         body.speaker, robot_name, agents)  # "Stack up." with `stack` taught
            parsed = lessons.closing_parse(state, parsed, body.text, body.speaker, robot_name) or parsed  # "Lesson over."
            parsed = undoing.undo_parse(parsed, body.text, body.speaker, robot_name) or parsed  # "undo last action"
            parsed = roles.reread(state, nlu, parsed, body.text, body.speaker, robot_name, agents) or parsed  # "Here you go."
            # "No, the other way.": the last move turned round
            parsed = followups.other_way(state, parsed, body.text, body.speaker, robot_name) or parsed
            pending = language.refs.pending
            if pending is not None:  # "Which block?" "Nah, never mind.": a no to it
                parsed = yes_no.answered_no(parsed, body.text, body.speaker, robot_name) or parsed
                parsed = yes_no.answered_yes(nlu, parsed, body.text, body.speaker, robot_name, agents, pending) or parsed
                parsed = which_answers.described(nlu, parsed, body.text, body.speaker, robot_name, agents,
                                                 pending) or parsed  # "Which block?" "It's next to the plate."
                if proposals.proposes(pending):  # "Do you mean the cup?" "Nope, the plate."
                    parsed = yes_no.answered_with_a_thing(nlu, parsed, body.text, body.speaker, robot_name, agents) or parsed
            else:  # "No, wait, stop.", "No!" while the robot grasps what the speaker asked for
                parsed = yes_no.stopping(state, parsed, body.text, body.speaker, robot_name) or parsed
            if (language.refs.pending is None and language.last_command
                    and not _particle_left_out(nlu, state, settings, seq, body, commands, parsed)):
                complained = _complained(nlu, state, parsed, body, robot_name, agents)  # "no that's not it"
                if complained is not None:
                    acted_instead = complained if complained.semantics.name == "INSTRUCT" \
                        and acts.core_name(complained.semantics) != retries.MISTAKE else None  # "wrong, take the cup"
                    parsed = complained
                else:  # "Not the red one, the blue one." (but "Pick the cup." with pick up known is pick up)
                    parsed = correction_words.reread(nlu, parsed, body.text, body.speaker, robot_name, agents) or parsed
                    acted_instead = correction_words.action_instead(nlu, parsed, body.text, body.speaker, robot_name, agents)
                    parsed = acted_instead or parsed  # "I said grab it.", "Not point, grab.": the last action corrected
                    parsed = series.goes_on(nlu, parsed, body.text, body.speaker, robot_name, agents,
                                            language.last_command) or parsed  # "The cup now.", "Next, the knife."
            elif language.refs.pending is None:  # "stupid robot", nothing done yet: what to do, asked
                parsed = _complained(nlu, state, parsed, body, robot_name, agents) or parsed
        out: list = [events.UtteranceParsed(
            cause=seq, speaker=body.speaker, text=body.text, ok=parsed.ok, semantics=_meaning(parsed),
            error=parsed.error, inferred_verbs=tuple(parsed.inferred_verbs), unknown_words=tuple(parsed.unknown_words))]
        elsewhere = house.reply(body.text, robot_name, frozenset(o.type for o in state.world.objects.values())) \
            or grid_places.refused(body.text)  # "add red blocks on row two column one": a screen's place
        point = motion.compass_point(body.text) if elsewhere is None else None
        elsewhere = motion.no_compass(point) if point is not None else elsewhere  # "face west": it has no compass
        if elsewhere is None and (acknowledgements.progress_said(body.text, robot_name)  # "OK, almost done": no step
                                  or promises.promised(body.text)):  # "okay i will do that": the person's own next step
            return out + [say(seq, generate.ok(), body.speaker)]
        if elsewhere is None and offers.offered(body.text):  # "can I answer any questions for you?": what it needs
            again = which_again.asked_again(nlu, _with_percepts(nlu, state.language.refs, state, settings.robot),
                                            body.speaker, seq, opener=offers.ASKED_AGAIN)
            return out + (again or [say(seq, offers.NO_QUESTION, body.speaker)])
        if elsewhere is not None:  # "take the cup to the dining room", "this is a bedroom": said in one sentence
            out.append(say(seq, elsewhere, body.speaker))
            return out + unlearned.note(state, seq, body.speaker, None, out)
        if not parsed.ok or parsed.semantics is None:
            if parsed.error.startswith("internal "):  # a fault of the parser's, not of the person's words
                out.append(say(seq, generate.own_reading_fault(), body.speaker))
                return out + unlearned.note(state, seq, body.speaker, None, out)
            if motion.moves_itself_in_part(body.text, body.speaker, robot_name, agents):  # "go through door on right"
                out.append(say(seq, motion.cannot_move_itself(), body.speaker))
                return out + unlearned.note(state, seq, body.speaker, None, out)
            if pictures.asked(body.text, robot_name):  # "take a picture of that let's see what we've got"
                out.append(say(seq, pictures.cannot_take_pictures(), body.speaker))
                return out + unlearned.note(state, seq, body.speaker, None, out)
            again = which_again.asked_again(nlu, _with_percepts(nlu, state.language.refs, state, settings.robot),
                                            body.speaker, seq, body.text, tuple(parsed.unknown_words))
            if again:  # "Which block?" "It has a square symbol on it.": the question again
                return out + again
            if _suggested_instead(nlu, state, seq, body, settings, commands, parsed, out):
                return out
            described = explanations.told(seq, body.speaker, body.text) or descriptions.statement(
                seq, body.speaker, body.text)  # "No, the drawer opens by pulling the handle."
            if described is not None:  # "a cup is an irregularly round object ...": kept as said
                return out + described
            remark = remarks.reply(body.text)
            if remark is not None:  # "well I didn't see a whole lot of the house": said back, nothing to do
                out.append(say(seq, remark, body.speaker))
                return out + unlearned.note(state, seq, body.speaker, None, out)
            believed = statements.told(seq, body.speaker, body.text)
            if believed is not None:  # "The code for crate 3 is 2580.": a belief kept, and said so
                return out + believed
            cannot = unanswerable.reply(body.text, list(parsed.unknown_words))
            if cannot is None and _modifier_set_aside(nlu, state, seq, body, settings, commands, parsed, out):
                return out + unlearned.note(state, seq, body.speaker, None, out)
            if cannot is None and (_refused_opening(nlu, state, seq, body, settings, commands, parsed, out)
                                   or _asked_about_the_thing(nlu, state, seq, body, settings, commands, parsed, out)
                                   or _refused_as_unknown_verb(nlu, state, seq, body, settings, commands, parsed, out)
                                   or _refused_as_unknown_thing(nlu, state, seq, body, settings, commands, parsed, out)):
                return out + unlearned.note(state, seq, body.speaker, None, out)
            elsewhere = cannot or places.reply(body.text, list(parsed.unknown_words), robot_name)
            if elsewhere is None and alone and _read_in_part(nlu, state, seq, body, settings, commands, out):
                return out + unlearned.note(state, seq, body.speaker, None, out)  # "take the knife nice and easy like"
            if elsewhere is None and alone and _asked_what_was_understood(nlu, state, seq, body, settings, commands, out):
                return out + unlearned.note(state, seq, body.speaker, None, out)  # "put red upper middle"
            out.append(say(seq, elsewhere or _not_understood(parsed), body.speaker))  # "the way things are in the building"
            return out + unlearned.note(state, seq, body.speaker, None, out)
        if acts.is_reply(parsed.semantics) and language.refs.pending is None and parsed.ignored_words:
            believed = statements.told(seq, body.speaker, body.text)  # "The code for crate 3 is 2580.": not "the code"
            if believed is not None:
                return out + believed
        refs = _with_percepts(nlu, state.language.refs, state, settings.robot)
        if refs.pending is not None and refs.pending.candidates:  # "Which block?" "It's the blue one."
            answer = corrections.claim_as_answer(parsed.semantics)
            parsed = parsed if answer is None else msgspec.structs.replace(parsed, semantics=answer, parts=[])
        follow = followups.resolve(parsed.semantics, body.text, settings, state, body.speaker, refs)
        if follow is not None:  # "Higher.", "A bit more.", "Actually, the cup.": the command it stands for
            out.append(follow.event(seq))
            if follow.semantics is None:  # "And down.", "Twenty degrees.": asked back when a look may be meant
                turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
                if not motion.ask_instead(turn, refs, parsed.semantics, motion.measures_said(parsed.ignored_words)):
                    out.append(say(seq, follow.reason, body.speaker))
                return out + unlearned.note(state, seq, body.speaker, follow.semantics, out)
            parsed = msgspec.structs.replace(parsed, semantics=follow.semantics, parts=[])
        turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
        if follow is not None and motion.turned_already(turn, refs, follow):  # "A bit more." after "Look left."
            return out + unlearned.note(state, seq, body.speaker, parsed.semantics, out)
        corrects = (follow is not None and follow.way == "correction" and acts.core(follow.semantics) is not None) or (
            follow is None and (acted_instead is not None
                                or followups.corrects_a_command(parsed.semantics, body.text, robot_name)
                                and not lessons.closes(state, parsed.semantics)))  # "No more steps.": the end
        if corrects and taking_back.taught_last(turn):  # "No, lower.", "No, grab the cup.": the wrong step is taken back first
            taking_back.take_back_step(turn)
        elif corrects and follow is None:  # "No, grab the plate." while the robot still grasps the cup
            taking_back.stop_what_it_corrects(turn)
        turn.heard = Heard(body.text, robot_name, agents, tuple(parsed.inferred_verbs),
                            tuple(parsed.ignored_words), len(parsed.parts or [parsed.semantics]),
                            tuple((said, meant) for said, meant in parsed.corrected))
        if acts.is_reply(parsed.semantics):
            replies.reply(turn, refs, parsed, state.language)
        elif line is not None and line.unclear:  # nothing done before the part not understood is asked about
            one_reply.ask(turn, refs, tuple(parsed.parts or [parsed.semantics]), line)
        else:
            turn.line_left_out = line.left_out if line is not None else ()
            commands_in_order(turn, refs, tuple(parsed.parts or [parsed.semantics]), said=True)
        return out + unlearned.note(state, seq, body.speaker, parsed.semantics, out)

    return _own_faults_said(decide, lambda record: record.body), _own_faults_said(decide_left, lambda event: event)


def _own_faults_said(decide, heard):
    """`decide`, with a fault of its own (an exception: a bug of ours) said to the speaker in one sentence and
    journaled as the utterance's internal error, so that the person hears why nothing happens and the input
    stays taken. `heard`: the utterance or the sentences left of the record decided on."""
    @functools.wraps(decide)
    def deciding(state, seq: int, time_ns: int, record) -> list:
        try:
            return decide(state, seq, time_ns, record)
        except Exception as err:  # noqa: BLE001 - deciding is pure: a replay raises and says the same
            body = heard(record)
            text = getattr(body, "text", None) or " ".join(getattr(body, "sentences", ()))
            error = f"internal decider error: {type(err).__name__}: {str(err)[:200]}"
            return [events.UtteranceParsed(cause=seq, speaker=body.speaker, text=text, ok=False, error=error),
                    say(seq, generate.own_deciding_fault(), body.speaker)]
    return deciding


def _complained(nlu, state, parsed, body: inputs.Utterance, robot_name: str, agents):
    """The parse of a complaint about what the robot just did as an instruction ("wrong you
    donkey", "that's not what i meant", "no that's not it grab the cup"), or None (`complaints`)."""
    if not complaints.may_judge(parsed):
        return None
    last = state.language.last_command
    teaching = bool(state.goals.learning) or known.task_execution(state) is not None
    return complaints.reread(nlu, parsed, body.text, body.speaker, robot_name, agents, teaching,
                             isinstance(last, Predicate) and last.name == "INSTRUCT")


def _condition_marked(text: str) -> str:
    """The text with a condition said after its command said first ("grab the cup if it is on the
    plate": "if the cup is on the plate, grab it"), and a comma after a condition said first
    without one (`engine.nlu.clauses`)."""
    first = text[:9].lstrip().lower().split(" ", 1)[0]
    if first not in ("if", "when", "whenever", "once", "unless") and " if " not in text.lower():
        return text  # most utterances
    from engine.nlu import utterances

    if utterances.finds_out_first(text):  # "check if the cup is on the plate": a question
        return text
    from engine.nlu import clauses, dictionary
    from engine.nlu.lexicon import load

    lexicon = load()
    text = clauses.condition_first(text, lexicon.is_function_word) if first != "if" else text
    return clauses.with_comma(
        text, lambda w: w in lexicon.verb_words or dictionary.is_verb(w),
        lambda w: w in lexicon.verb_words or w in motion.GOING or (
            dictionary.is_verb(w) and dictionary.NOUN not in dictionary.kinds(w)))


def _particle_left_out(nlu, state, settings: Settings, seq: int, body: inputs.Utterance, commands: frozenset[str],
                       parsed) -> bool:
    """'Pick the cup.' with pick up known: a verb phrase said without its particle, no correction."""
    if not parsed.inferred_verbs:  # most utterances: no Turn to build
        return False
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, [])
    return any(unknown_words.opens_one_verb_phrase(turn, w) for w in parsed.inferred_verbs)


def _suggested_instead(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                       parsed, out: list) -> bool:
    """'Pik up the cup.' (no parse): asked whether a known verb near an unknown word was meant."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 0)
    refs = _with_percepts(nlu, state.language.refs, state, settings.robot)
    return unknown_words.unparsed_by_meaning(turn, refs, list(parsed.unknown_words)) or any(
        unknown_words.suggest_unparsed(turn, refs, word) for word in parsed.unknown_words)


def _refused_as_unknown_verb(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                             parsed, out: list) -> bool:
    """'Deliver the stapler to the copy room.' (no parse, opened by an English verb it lacks):
    refused naming the verb, not listed among the words it did not understand."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 0)
    verb = unknown_words.unknown_verb_said_first(turn, list(parsed.unknown_words))
    if verb is None:
        return False
    unknown_words.refuse_unknown_verb(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), verb)
    return True


def _refused_as_unknown_thing(nlu, state, seq: int, body: inputs.Utterance, settings: Settings,
                              commands: frozenset[str], parsed, out: list) -> bool:
    """'Find the doorway.' (no parse, a known verb, a noun it lacks): refused naming the noun."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 0)
    return unknown_words.refuse_unknown_thing(turn, _with_percepts(nlu, state.language.refs, state, settings.robot),
                                     list(parsed.unknown_words))


def _modifier_set_aside(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                        parsed, out: list) -> bool:
    """'Pick up the blue block that is in between ...' (no parse, but 'pick up the blue block'
    understood): done with the one in sight, or asked which (`focused.set_aside_modifier`)."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 1)
    return focused.set_aside_modifier(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), body.text,
                                      tuple(parsed.unknown_words))


def _refused_opening(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                     parsed, out: list) -> bool:
    """'Close the plate.' (no parse, 'the plate' understood): no action opens or closes, said in one sentence."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 0)
    return unknown_words.refuse_opening(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), parsed)


def _asked_about_the_thing(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                          parsed, out: list) -> bool:
    """'Close the plate.' (no parse, but 'the plate' understood): one focused question about it."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    turn.heard = Heard(body.text, settings.robot_name, _agent_names(state, settings.robot), (), (), 0)
    return focused.ask_about_the_thing(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), parsed)


def _read_in_part(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                  out: list) -> bool:
    """'Grab the knife and then do the thing with the fork' (no parse): the largest part that reads as
    commands done, what was left out said, or one question naming it (`partly_understood`)."""
    turn, parse = _turn_and_parse(nlu, state, seq, body, settings, commands, out)
    return partly_understood.read_in_part(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), parse)


def _turn_and_parse(nlu, state, seq: int, body: inputs.Utterance, settings: Settings, commands: frozenset[str],
                    out: list):
    """The turn of a line heard as no command yet, and the decider's parse of a text (taught verbs and names
    included): what a reading of part of the line is made with."""
    turn = Turn(nlu, state, settings, seq, body.speaker, commands, out)
    agents = _agent_names(state, settings.robot)
    turn.heard = Heard(body.text, settings.robot_name, agents, (), (), 0)
    naming_state = state.language.naming

    def parse(text: str):
        return taught_verbs.parsed(state, nlu, naming.spelled_out(naming_state, state.world, text), body.speaker,
                                   settings.robot_name, agents)

    return turn, parse


def _asked_what_was_understood(nlu, state, seq: int, body: inputs.Utterance, settings: Settings,
                               commands: frozenset[str], out: list) -> bool:
    """'put red upper middle' (no reading at all, no part of it a command): one focused question about
    the things and verbs understood, or the only reading done (`focused_question`)."""
    turn, parse = _turn_and_parse(nlu, state, seq, body, settings, commands, out)
    return focused_question.answered(turn, _with_percepts(nlu, state.language.refs, state, settings.robot), parse)


def _held(w: world.World) -> list[tuple[str, str]]:
    """(agent, object) of every holding fact over two things, in order."""
    return sorted((str(f.args[0]), str(f.args[1])) for f in w.facts if isinstance(f, Predicate) and f.name == "holding"
                  and f.arity == 2 and not any(isinstance(a, Predicate) for a in f.args))


def _meaning(parsed) -> tuple:
    """A parse's meaning as its event carries it: each command's term, in the order said."""
    if parsed.parts:
        return tuple(parsed.parts)
    return () if parsed.semantics is None else (parsed.semantics,)


def _agent_names(state, robot: str) -> tuple[tuple[str, str], ...]:
    """(name, id) of the agents one may name, other than the robot (`robot`: its id; its name is a vocative)."""
    w: world.World = state.world
    return tuple((w.agents[a].name.lower(), a) for a in sorted(w.agents) if a != robot and w.agents[a].name)


def _not_understood(parsed) -> str:
    """The parser's own sentence names what it did not understand."""
    if parsed.error:
        return generate.sentence(parsed.error)
    if parsed.unknown_words:
        return generate.not_understood(parsed.unknown_words[0])
    return "Sorry, I did not understand that."
