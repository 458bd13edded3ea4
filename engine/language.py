"""Language as a subsystem: utterance -> parse -> resolved references -> goal or command.

The decider parses and resolves (both pure) and records each step as an event, so the
journal shows how an utterance was understood; the projection is the discourse memory that
`references_resolved` carries, grounded further by `reference_grounded`. Reading a journal
needs no parser: the NLU is imported by the decider only.
"""

from __future__ import annotations

from typing import NamedTuple

import msgspec

from engine import world
from engine.dialogue import followups, generate, unlearned
from engine.fold import Subsystem
from engine.goals import descriptions as object_descriptions
from engine.goals import hands, phrases, placing
from schemas import events, inputs
from schemas.directions import split_degree
from schemas.references import Pending, ReferenceState
from schemas.tasks import EXECUTING, IDLE
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute, try_parse_term

NAME = "language"
LEARNING_GOALS = ("startActionLearning", "endActionLearning")


class Language(msgspec.Struct, frozen=True):
    refs: ReferenceState = ReferenceState()
    last_command: str = ""  # the last command as parsed, before resolution: what a correction re-targets
    judged: tuple[tuple[str, str, str], ...] = ()  # the latest words it could not use as said: (word, judgement, action)
    follow_up: str = ""  # the command the last follow-up stood for (engine/dialogue/followups.py)
    clarified: bool = False  # whether the task learner took the last clarification (not refused): a correction takes it back


def initial() -> Language:
    return Language()


def groundings(language: Language) -> dict[str, str]:
    """Reference id -> the entity (object id) it is bound to, for the bound ones."""
    return {e.ref_id: e.percept for e in language.refs.entities if e.percept is not None}


def descriptions(language: Language) -> dict[str, tuple[str, ...]]:
    """Reference id -> the words that describe it ("red", "block"), for every object reference."""
    return {e.ref_id: tuple(e.properties) for e in language.refs.entities}


def _with_percepts(nlu, refs: ReferenceState, state) -> ReferenceState:
    """The vision and agents consultants, brought up to date from the world model."""
    w: world.World = state[world.NAME]
    objects = [(o.id, o.type, o.colour, tuple(o.pose[:3])) for _, o in sorted(w.objects.items())]
    refs = nlu.observe_objects(refs, objects)
    for agent_id in sorted(w.agents):
        a = w.agents[agent_id]
        if all(x.id != agent_id for x in refs.agents):
            refs = nlu.add_agent(refs, agent_id, (a.kind, "agent", a.name.lower()))
    return refs


# --- the decider ---------------------------------------------------------------------------
def decider(commands: frozenset[str]):
    """The utterance decider, knowing the dialogue commands the other subsystems take."""

    def decide(state, seq: int, time_ns: int, record: inputs.Input) -> list:
        from engine import nlu  # the parser (NLTK) is for deciding, never for reading a journal

        body: inputs.Utterance = record.body
        robot_name = getattr(state.get("settings"), "robot_name", "Simon")
        parsed = nlu.parse(body.text, body.speaker, robot_name, _agent_names(state))
        out: list = [events.UtteranceParsed(
            cause=seq, speaker=body.speaker, text=body.text, ok=parsed.ok, semantics=parsed.text_form,
            error=parsed.error, inferred_verbs=tuple(parsed.inferred_verbs), unknown_words=tuple(parsed.unknown_words))]
        if not parsed.ok or parsed.semantics is None:
            if _suggested_instead(nlu, state, seq, body, robot_name, commands, parsed, out):
                return out
            out.append(events.Said(cause=seq, text=_not_understood(parsed), to=body.speaker))
            return out + unlearned.note(state, seq, body.speaker, None, out)
        refs = _with_percepts(nlu, state[NAME].refs, state)
        follow = followups.resolve(parsed.semantics, body.text, robot_name, state, body.speaker, refs)
        if follow is not None:  # "Higher.", "A bit more.", "Actually, the cup.": the command it stands for
            out.append(follow.event(seq))
            if follow.semantics is None:
                out.append(events.Said(cause=seq, text=follow.reason, to=body.speaker))
                return out + unlearned.note(state, seq, body.speaker, follow.semantics, out)
            parsed = msgspec.structs.replace(parsed, semantics=follow.semantics, parts=[])
        turn = _Turn(nlu, state, seq, body.speaker, commands, out)
        turn.heard = _Heard(body.text, robot_name, _agent_names(state), tuple(parsed.inferred_verbs),
                            tuple(parsed.ignored_words), len(parsed.parts or [parsed.semantics]))
        if _is_reply(parsed.semantics):
            turn.reply(refs, parsed, state[NAME])
        else:
            turn.commands_in_order(refs, tuple(parsed.parts or [parsed.semantics]), said=True)
        return out + unlearned.note(state, seq, body.speaker, parsed.semantics, out)

    return decide


def _suggested_instead(nlu, state, seq: int, body: inputs.Utterance, robot_name: str, commands: frozenset[str],
                       parsed, out: list) -> bool:
    """'Pik up the cup.' (no parse): asked whether a known verb near an unknown word was meant."""
    turn = _Turn(nlu, state, seq, body.speaker, commands, out)
    turn.heard = _Heard(body.text, robot_name, _agent_names(state), (), (), 0)
    refs = _with_percepts(nlu, state[NAME].refs, state)
    return any(turn.suggest_unparsed(refs, word) for word in parsed.unknown_words)


def _agent_names(state) -> tuple[tuple[str, str], ...]:
    """(name, id) of the agents one may name, other than the robot (whose name is a vocative)."""
    w: world.World = state[world.NAME]
    robot = getattr(state.get("settings"), "robot", "self")
    return tuple((w.agents[a].name.lower(), a) for a in sorted(w.agents) if a != robot and w.agents[a].name)


class _Heard(NamedTuple):
    """What the utterance said, as the decisions about its unknown words need it."""

    text: str
    robot_name: str
    agents: tuple[tuple[str, str], ...]
    inferred_verbs: tuple[str, ...]  # unknown words the parse took for verbs
    ignored: tuple[str, ...]  # how to act ("quickly"), taken out by the parser
    parts: int  # the commands the utterance holds


class _Turn:
    """One utterance's decisions: each command resolved, checked and acted on, in order."""

    def __init__(self, nlu, state, seq: int, speaker: str, commands: frozenset[str], out: list) -> None:
        self.nlu, self.state, self.seq, self.speaker, self.commands, self.out = nlu, state, seq, speaker, commands, out
        self.rest: tuple[Term, ...] = ()  # the commands after the one being resolved
        self.heard = _Heard("", "", (), (), (), 0)
        self.index = -1  # the utterance's command being decided (-1: one that answers a question)
        self.judging = True  # False once the person said an unknown verb was meant as said ("no")

    def commands_in_order(self, refs: ReferenceState, parts: tuple[Term, ...], said: bool = False) -> None:
        """'Grab the block and then release it': each in turn; a question stops the turn, and
        the commands after it wait in the pending question for its answer. `said`: they are the
        utterance's own commands (not ones an answer completes)."""
        mark = len(self.out)
        for i, part in enumerate(parts):
            self.rest = parts[i + 1:]
            self.index = i if said else -1
            refs, going_on = self.command(refs, part)
            if not going_on:
                break
        self._one_hand(refs, mark)

    def _one_hand(self, refs: ReferenceState, mark: int) -> None:
        """'Grab the knife and the cup.': the robot has one hand, so the turn's goals are not
        submitted, and it says why in one sentence before anything moves (`engine.goals.hands`)."""
        submitted = [i for i in range(mark, len(self.out))
                     if isinstance(self.out[i], events.GoalSubmitted) and self.out[i].by == self.speaker]
        robot = getattr(self.state.get("settings"), "robot", "self")
        both = hands.second_hold([self.out[i].goal for i in submitted], robot)
        if both is None:
            return
        self.out[:] = [e for i, e in enumerate(self.out) if i not in submitted]
        self.say(phrases.one_hand(self._describer(refs), both.held, both.wanted))

    def say(self, text: str) -> None:
        self.out.append(events.Said(cause=self.seq, text=text, to=self.speaker))

    def record(self, refs: ReferenceState, resolution) -> None:
        self.out.append(events.ReferencesResolved(
            cause=self.seq, status=resolution.status,
            semantics=str(resolution.semantics) if resolution.semantics is not None else "",
            bindings=dict(sorted(resolution.bindings.items())), hypothesised=tuple(resolution.hypothesised),
            question=resolution.question, reason=resolution.reason,
            memory=msgspec.structs.replace(refs, percepts=())))

    def command(self, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool]:
        """Resolve one command and act on it; False when the turn stops here (a question, a failure)."""
        if self._forgets_the_step(semantics):
            self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                     command=UNDO_STEP))
            return refs, True
        if _core_name(semantics) == UNDO_STEP and self._showing_a_task():  # "undo that": the last clarification
            self._take_back_clarification()
            return refs, True
        judged = self._unknown_verb(refs, semantics)
        if judged is not None:
            return judged
        before = refs
        refs, resolution = self.nlu.resolve(refs, semantics, self.speaker)
        if resolution.status == "ambiguous":
            refs, resolution = self._settled_by_the_task(refs, resolution, semantics)
        if resolution.status == "ambiguous" and not self._known_or_asked(semantics):
            # "stack the blocks": that it cannot stack is the answer, not which block
            self.record(before, self.nlu.Resolution("failed", reason="no known action to ask about"))
            self.say(generate.unknown_action())
            return before, False
        return self.resolved(before, refs, resolution)

    def resolved(self, before: ReferenceState, refs: ReferenceState, resolution) -> tuple[ReferenceState, bool]:
        if resolution.status == "ambiguous":
            refs = self._keeping_rest(refs)
            self.record(refs, resolution)
            self.say(resolution.question)
            return refs, False
        if resolution.status == "failed":
            self.record(refs, resolution)
            self.say(generate.not_resolved(resolution.reason))
            return refs, False
        unseen = self._unseen(refs, resolution)
        if unseen is not None:  # answered, then forgotten: it never becomes a referent
            self.record(before, self.nlu.Resolution("failed", reason=f"nothing I see is {generate.indefinite(unseen)}"))
            self.say(self._unseen_reply(resolution.semantics, unseen))
            return before, False
        missing = self._missing(refs, resolution.semantics)
        if missing is not None:
            pending, question = missing
            refs = self._keeping_rest(msgspec.structs.replace(refs, pending=pending))
            self.record(refs, self.nlu.Resolution("ambiguous", semantics=resolution.semantics, bindings=resolution.bindings,
                                                  question=question, reason="an argument is missing"))
            self.say(question)
            return refs, False
        resolution, left_out = self._leaving_out(refs, resolution)
        self.record(refs, resolution)
        self.out.extend(left_out)
        self.out.extend(_act(self.seq, self.speaker, resolution.semantics, self.commands, self._describer(refs)))
        return refs, True

    # --- words it could not use as said ----------------------------------------------------------
    def _unknown_verb(self, refs: ReferenceState, semantics: Term) -> tuple[ReferenceState, bool] | None:
        """An unknown word taken for a verb of no known action: a known verb close to it is
        offered ("Do you mean pick up the cup?"), a word said alone is named ("qwerty"); None
        leaves it to the goal manager ("Sorry, I don't know how to do that.", the seed's reply)."""
        core = _core(semantics)
        if (not self.judging or core is None or core.name not in self.heard.inferred_verbs
                or core.name in self.commands or self._known_or_asked(semantics)):
            return None
        suggested = self._suggestion(core.name)
        if suggested is not None:
            return self._ask_suggestion(refs, (semantics,) + self.rest, core.name, *suggested)
        if core.arity == 1 and self.heard.parts == 1 and self.index == 0:
            self.out.append(events.WordJudged(cause=self.seq, word=core.name, judged="named"))
            self.record(refs, self.nlu.Resolution("failed", reason=f"'{core.name}' is not a word I know"))
            self.say(generate.unknown_word(core.name))
            return refs, False
        return None

    def _suggestion(self, word: str):
        """(the reworded utterance, its parse, the part meant) when a known verb near the word
        makes this command one the robot knows."""
        if self.index < 0:
            return None
        found = self._reworded(word)
        if found is None:
            return None
        parts = tuple(found.parsed.parts or [found.parsed.semantics])
        if len(parts) != self.heard.parts or _is_reply(parts[self.index]) or not self._known_or_asked(parts[self.index]):
            return None
        return found, parts[self.index:]

    def suggest_unparsed(self, refs: ReferenceState, word: str) -> bool:
        """An utterance that did not parse, asked about when a known verb near `word` makes all of it
        commands the robot knows."""
        found = self._reworded(word)
        if found is None:
            return False
        meant = tuple(found.parsed.parts or [found.parsed.semantics])
        if not all(_core(p) is not None and self._known_or_asked(p) for p in meant):
            return False
        self._ask_suggestion(refs, (), word, found, meant)
        return True

    def _reworded(self, word: str):
        from engine.nlu import suggest

        found = suggest.reworded(self.heard.text, word, self._verb_phrases(), self.speaker, self.heard.robot_name,
                                 self.heard.agents)
        if found is None or not found.parsed.ok or word in found.parsed.inferred_verbs:
            return None
        return found

    def _ask_suggestion(self, refs: ReferenceState, otherwise: tuple[Term, ...], word: str, found, meant: tuple[Term, ...]):
        action = _core(meant[0])
        pending = Pending(meant[0], self.speaker, "", (SUGGESTION,), (), rest=meant[1:], otherwise=otherwise)
        refs = msgspec.structs.replace(refs, pending=pending)
        question = generate.did_you_mean(found.said)
        self.out.append(events.WordJudged(cause=self.seq, word=word, judged="suggested",
                                          action=action.name if action is not None else found.near.action,
                                          command=found.said))
        self.record(refs, self.nlu.Resolution("ambiguous", question=question,
                                              reason=f"'{word}' is close to '{found.near.phrase}'"))
        self.say(question)
        return refs, False

    def _answer_suggestion(self, refs: ReferenceState, pending: Pending, core: Term) -> None:
        """'Yes': the command as reworded; 'no': as said, the word a verb to teach."""
        answer = core.name if isinstance(core, Constant) else ""
        if answer not in (YES, NO):
            self.record(refs, self.nlu.Resolution("ambiguous", question=generate.yes_or_no(), reason="the answer is not yes or no"))
            self.say(generate.yes_or_no())
            return
        self.judging = answer == YES
        if answer == NO and not pending.otherwise:  # it did not parse as said: nothing to teach
            self.record(msgspec.structs.replace(refs, pending=None), self.nlu.Resolution("failed", reason="the suggestion was declined"))
            self.say(generate.say_it_another_way())
            return
        self.commands_in_order(msgspec.structs.replace(refs, pending=None),
                               (pending.semantics,) + pending.rest if answer == YES else pending.otherwise)

    def _verb_phrases(self) -> tuple[tuple[str, str], ...]:
        """(action, verb phrase) of every action the robot knows now, in name order."""
        from engine.nlu.lexicon import load

        w: world.World = self.state[world.NAME]
        names = set(getattr(self.state.get("goals"), "scripts", {})) | {placing.PUT}
        names |= {spec.name for adapter in w.adapters.values() for spec in adapter.primitives}
        lexicon = load()
        return tuple((name, phrase) for name in sorted(names)
                     for phrase in dict.fromkeys([generate.verb(name), *lexicon.verb_phrases(name)]))

    def _leaving_out(self, refs: ReferenceState, resolution) -> tuple[object, list]:
        """A known action said with a direction it does not take ("raise the cup up high") or how
        to do it ("quickly"): done without them, and said so (the resolution kept, and the events
        that say what was left out)."""
        core = _core(resolution.semantics)
        if core is None or core.name in self.commands or core.name in LEARNING_GOALS or not self._known_or_asked(resolution.semantics):
            return resolution, []
        params = _action_params(self.state, core.name)
        extra = core.args[len(params):] if params is not None else ()
        if not all(isinstance(a, Constant) and _is_direction(a.name) for a in extra):
            extra = ()
        directions, manners = [a.name.replace("_", " ") for a in extra], list(self.heard.ignored)
        left_out = directions + manners
        if not left_out:
            return resolution, []
        self.heard = self.heard._replace(ignored=())  # said once, with the first command that leaves them out
        kept = Predicate(core.name, core.args[: len(core.args) - len(extra)])
        act = resolution.semantics
        notes: list = [events.WordJudged(cause=self.seq, word=words, judged="ignored", action=core.name, command=str(kept))
                       for words in left_out]
        done = phrases.verb_phrase(self._describer(refs), kept.name, [str(a) for a in kept.args[1:]])
        notes.append(events.Said(cause=self.seq, text=generate.leaving_out(done, generate.verb(kept.name), directions, manners),
                                 to=self.speaker))
        return msgspec.structs.replace(resolution, semantics=Predicate(act.name, act.args[:2] + (kept,))), notes

    def _describer(self, refs: ReferenceState):
        """A reference id as the robot names it: 'the knife' (for a refusal that names its object)."""
        w: world.World = self.state[world.NAME]
        bound = {e.ref_id: e.percept for e in refs.entities if e.percept is not None}

        def describe(value: str) -> str:
            entity = bound.get(value, value)
            if entity in w.objects:
                return generate.object_phrase(w.objects, entity)
            if value == self.speaker:
                return "you"
            agent = w.agents.get(value)
            return (agent.name or value) if agent is not None else value.replace("_", " ")

        return describe

    def _keeping_rest(self, refs: ReferenceState) -> ReferenceState:
        if refs.pending is None or not self.rest:
            return refs
        return msgspec.structs.replace(refs, pending=msgspec.structs.replace(refs.pending, rest=self.rest))

    # --- answers to the robot's questions, and corrections --------------------------------------
    def reply(self, refs: ReferenceState, parsed, language: "Language") -> None:
        content = parsed.semantics.args[2]
        core = conjuncts(content)[0]
        pending = refs.pending
        if pending is not None and pending.properties == (SUGGESTION,):
            self._answer_suggestion(refs, pending, core)
            return
        if pending is not None and pending.properties == (PLACEMENT,):
            self.rest = pending.rest
            refs, going_on = self._placement(refs, pending, content)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if pending is not None and pending.properties == (DIRECTION,):
            self.rest = pending.rest
            refs, going_on = self._direction(refs, pending, content)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if pending is not None and not (isinstance(core, Constant) and core.name in (YES, NO)):
            before = refs
            self.rest = pending.rest
            refs, resolution = self.nlu.answer(refs, parsed)
            refs, going_on = self.resolved(before, refs, resolution)
            if going_on:
                self.commands_in_order(refs, pending.rest)
            return
        if isinstance(core, Predicate) and core.name == "correction" and language.last_command:
            corrected = _corrected(language.last_command, content)
            if corrected is not None:
                if self._showing_a_task() and _core_name(corrected) in CLARIFICATIONS:
                    if language.clarified:  # the wrong clarification first, kept as retracted
                        self._take_back_clarification()
                elif self._taught_last():  # while teaching, the wrong step is taken back first
                    self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                             command=UNDO_STEP))
                mark = len(self.out)
                self.command(refs, corrected)
                self._put_back_before_grasping(mark)
                return
        refs, resolution = self.nlu.resolve(refs, parsed.semantics, self.speaker)
        self.record(refs, resolution)
        if resolution.status == "ambiguous":
            self.say(resolution.question)
        elif resolution.status == "failed":
            self.say(generate.not_resolved(resolution.reason))
        else:
            self.say(generate.nothing_asked())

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
        tasks = self.state.get(TASKS)
        if getattr(getattr(tasks, "learning", None), "mode", IDLE) != IDLE:
            return False
        return bool(getattr(self.state.get("goals"), "learning", ()))

    def _showing_a_task(self) -> bool:
        """Whether the task-learning subsystem is showing a task (its clarification dialogue)."""
        return _task_execution(self.state) is not None

    def _take_back_clarification(self) -> None:
        self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                 command=UNDO_CLARIFICATION))

    def _settled_by_the_task(self, refs: ReferenceState, resolution, semantics: Term):
        """'Forget about the yellow one' while a task is shown, with a yellow block and a yellow arch
        in sight: the one the robot has asked to be moved in this showing is meant, when only one
        of them was (a clarification is about the task's moves)."""
        execution = _task_execution(self.state)
        pending = refs.pending
        if execution is None or pending is None or _core_name(semantics) not in CLARIFICATIONS:
            return refs, resolution
        shown = set(execution.order[: execution.index + 1])
        named = [c for c in pending.candidates if c in shown]
        if len(named) != 1:
            return refs, resolution
        return self.nlu.settle(refs, named[0])

    def _put_back_before_grasping(self, mark: int) -> None:
        """"Grab the block." "The red one." "No, I meant the blue one.": the robot has one hand,
        so when the correction asks for a grasp, what it holds is set down first, as the engine's
        own goal (never said, never learned as a step)."""
        at = next((i for i, e in enumerate(self.out[mark:], mark)
                   if isinstance(e, events.GoalSubmitted) and e.goal.startswith("graspObject(")), None)
        if at is None:
            return
        robot = getattr(self.state.get("settings"), "robot", "self")
        releases = [events.GoalSubmitted(cause=self.seq, goal=f"releaseObject({robot},{oid})", by="engine", announce="never")
                    for oid in world.held_by(self.state[world.NAME], robot)]
        self.out[at:at] = releases

    def _taught_last(self) -> bool:
        """Whether the speaker's last goal succeeded while an action is being taught (so it is its last step)."""
        goals = self.state.get("goals")
        learning = getattr(goals, "learning", ())
        if not learning or not learning[-1].steps:
            return False
        mine = [r for r in getattr(goals, "records", {}).values() if r.by == self.speaker and r.announce != "now"]
        last = max(mine, key=lambda r: r.goal_id, default=None)
        return last is not None and last.status == "succeeded" and not last.goal.startswith(LEARNING_GOALS)

    def _direction(self, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
        if not isinstance(content, Constant):
            self.record(refs, self.nlu.Resolution("ambiguous", question=_direction_question(pending), reason="the answer is not a direction"))
            self.say(_direction_question(pending))
            return refs, False
        semantics = substitute(pending.semantics, {pending.variable: content})
        return self.command(msgspec.structs.replace(refs, pending=None), semantics)

    def _placement(self, refs: ReferenceState, pending, content: Term) -> tuple[ReferenceState, bool]:
        """The answer to 'Where should I put the cup?': a placement ('on the plate') completes
        putObject; a direction along the table ('to the left') moves the object that way."""
        put = pending.semantics.args[2]
        core, *said = conjuncts(content)
        if isinstance(core, Predicate) and core.name == PLACE_ANSWER and core.arity == 2:
            action = Predicate(put.name, put.args + core.args)
            semantics = Predicate(pending.semantics.name, pending.semantics.args[:2] + (conj([action, *said]),))
        elif isinstance(content, Constant) and content.name in placing.DIRECTIONS:
            semantics = Predicate(pending.semantics.name, pending.semantics.args[:2] + (
                Predicate(placing.MOVE, put.args + (content,)),))
        else:
            question = self._where_question(refs, put)
            self.record(refs, self.nlu.Resolution("ambiguous", question=question, reason="the answer is not a place"))
            self.say(question)
            return refs, False
        return self.command(msgspec.structs.replace(refs, pending=None), semantics)

    def _where_question(self, refs: ReferenceState, put: Predicate) -> str:
        return f"Where should I {generate.verb(put.name)} {self._describer(refs)(str(put.args[1]))}?"

    # --- checks before acting -------------------------------------------------------------------------
    def _unseen(self, refs: ReferenceState, resolution) -> tuple[str, ...] | None:
        """The description of a hypothesised object nothing in sight fits, for a robot's action or a question."""
        w: world.World = self.state[world.NAME]
        if not w.objects or not resolution.hypothesised or not _acts_or_asks(resolution.semantics, self.commands):
            return None
        if not self._known_or_asked(resolution.semantics):
            return None  # "stack the blocks": that it cannot stack is the answer, not what it sees
        for rid in resolution.hypothesised:
            e = next((x for x in refs.entities if x.ref_id == rid), None)
            if e is None or not e.properties:
                continue
            if not any(object_descriptions.fits_words(o, e.properties) for o in w.objects.values()):
                return tuple(e.properties)
        return None

    def _known_or_asked(self, semantics: Term) -> bool:
        if semantics.name != "INSTRUCT" or not isinstance(semantics, Predicate) or semantics.arity != 3:
            return True
        content = semantics.args[2]
        if isinstance(content, Predicate) and content.name == "and" and content.args:  # the action, then its descriptions
            content = content.args[0]
        if not isinstance(content, Predicate) or content.name in LEARNING_GOALS or content.name in self.commands:
            return True
        scripts = getattr(self.state.get("goals"), "scripts", {})
        if content.name == placing.PUT:  # the engine's own action (engine/goals/placing.py)
            return True
        return content.name in scripts or world.primitive(self.state[world.NAME], content.name) is not None

    def _unseen_reply(self, semantics: Term, description: tuple[str, ...]) -> str:
        w: world.World = self.state[world.NAME]
        similar = _similar(w, description)
        if isinstance(semantics, Predicate) and semantics.name == "QUESTION":
            return generate.not_seen(description, similar)
        return generate.not_found(description, similar)

    def _missing(self, refs: ReferenceState, semantics: Term):
        """A robot's action named with fewer arguments than it takes: the pending question to ask."""
        if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
            return None
        content = semantics.args[2]
        if not isinstance(content, Predicate) or content.name in self.commands or not content.args:
            return None
        if content.name == placing.PUT and content.arity == 2:  # "Put the cup.": where?
            return Pending(semantics, self.speaker, "P9", (PLACEMENT,), ()), self._where_question(refs, content)
        w: world.World = self.state[world.NAME]
        params = _action_params(self.state, content.name) or ()
        if len(params) <= content.arity:
            return None
        param = params[content.arity]
        variable = "X9" if param != "?direction" else "D9"
        asked = Predicate(content.name, content.args + (Variable(variable),))
        incomplete = Predicate(semantics.name, semantics.args[:2] + (asked,))
        verb = generate.verb(content.name)
        if param == "?direction":
            pending = Pending(incomplete, self.speaker, variable, (DIRECTION,), ())
            return pending, _direction_question(pending)
        candidates = tuple(sorted(w.objects))
        return Pending(incomplete, self.speaker, variable, (), candidates), generate.what_question(verb)


DIRECTION = "direction"
SUGGESTION = "suggestion"  # a pending "Do you mean pick up the cup?"
YES, NO = "acknowledged", "declined"  # the cores of a yes and a no (lexicon.toml)
PLACEMENT = "placement"  # a pending question for the place of a putObject
PLACE_ANSWER = "placeAt"  # the core of a placement said alone ("On the plate."; engine/nlu/parser.py)
UNDO_STEP = "undoStep"  # the goal manager's command that takes back the last step taught
UNDO_CLARIFICATION = "undoClarification"  # the task learner's, that takes back the last clarification
CLARIFICATIONS = ("forget", "onlyConsider", "alsoConsider")  # the task learner's commands about a move shown
TASKS = "tasks"  # the task-learning subsystem's state (engine/transparency/subsystem.py, which imports this module)


def _instructed(semantics: Term | None) -> Term | None:
    """The first conjunct of an instruction's content: pick(self,X) of INSTRUCT(h,self,pick(self,X) ∧ cup(X))."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return None
    return conjuncts(semantics.args[2])[0]


def _core(semantics: Term | None) -> Predicate | None:
    """The action an instruction asks for: pick(self,X) of INSTRUCT(h,self,pick(self,X) ∧ cup(X))."""
    core = _instructed(semantics)
    return core if isinstance(core, Predicate) else None


def _core_name(semantics: Term | None) -> str:
    """The name of an instruction's core: 'forget' of INSTRUCT(h,self,forget(X) ∧ ...), 'undoStep'."""
    core = _instructed(semantics)
    return core.name if isinstance(core, (Predicate, Constant)) else ""


def _task_execution(state):
    """The task being shown by the task-learning subsystem (engine/transparency), or None."""
    learning = getattr(state.get(TASKS), "learning", None)
    if getattr(learning, "mode", IDLE) != EXECUTING:
        return None
    return getattr(learning, "execution", None)


def _action_params(state, name: str) -> tuple[str, ...] | None:
    """The parameters of a known action, the actor first; None for one the robot does not know."""
    script = getattr(state.get("goals"), "scripts", {}).get(name)
    if script is not None:
        return tuple(script.params)
    found = world.primitive(state[world.NAME], name)
    if found is not None:
        return tuple(found[1].args)
    return tuple(placing.PARAMS) if name == placing.PUT else None


def _is_direction(value: str) -> bool:
    from engine.nlu.lexicon import load

    return split_degree(value)[0] in load().settings.degree_directions


def _direction_question(pending) -> str:
    action = pending.semantics.args[2] if isinstance(pending.semantics, Predicate) else None
    name = action.name if isinstance(action, Predicate) else ""
    return generate.which_way_question(generate.verb(name) if name else "move", name == "look")


def _acts_or_asks(semantics: Term, commands: frozenset[str]) -> bool:
    """A question, or an instruction that becomes a goal (not a task command such as 'forget')."""
    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return False
    if semantics.name == "QUESTION":
        return True
    content = semantics.args[2]
    return semantics.name == "INSTRUCT" and isinstance(content, Predicate) and (
        content.name in LEARNING_GOALS or content.name not in commands)


def _similar(w: world.World, description: tuple[str, ...]) -> list[tuple[str, str]]:
    """(colour, type) of the objects of the described type, when the rest of the description does not fit."""
    return [(o.colour, o.type) for _, o in sorted(w.objects.items()) if o.type in description or
            any(d.endswith("_" + o.type) for d in description)]


def _corrected(last: str, correction: Term) -> Term | None:
    """The last command with its reference re-described: 'grab the block' + 'the blue one' ->
    'grab the blue block' (the kind is kept, the other properties replaced); 'grab the plate' +
    'the knife' -> 'grab the knife' (a kind said replaces the kind)."""
    term = try_parse_term(last)
    if not isinstance(term, Predicate) or term.arity != 3:
        return None
    core, *refs = conjuncts(term.args[2])
    said = [p for p in conjuncts(correction)[1:] if isinstance(p, Predicate) and p.arity == 1]
    words = [p.name for p in said if p.name not in ("definite", "indefinite", "familiar", "activated", "inFocus")]
    variables_ = [r.args[0] for r in refs if isinstance(r, Predicate) and r.arity == 1]
    if not variables_ or not words:
        return None
    target = variables_[-1]
    kinds = [r for r in refs if isinstance(r, Predicate) and r.args[0] == target and r.name not in _ADJECTIVE_LIKE
             and r.name not in ("definite", "indefinite", "familiar", "activated", "inFocus")]
    if any(w not in _ADJECTIVE_LIKE for w in words):
        kinds = []
    elif kinds and "_" in kinds[0].name and kinds[0].name.split("_", 1)[0] in _ADJECTIVE_LIKE:
        kinds = [Predicate(kinds[0].name.split("_", 1)[1], (target,))]  # "red_block" + "the blue one": a block
    kept = [r for r in refs if not (isinstance(r, Predicate) and r.args[0] == target)]
    new = kept + kinds[:1] + [Predicate(w, (target,)) for w in words if w not in {k.name for k in kinds}] + [
        Predicate("definite", (target,))]
    return Predicate(term.name, term.args[:2] + (conj([core, *new]),))


_ADJECTIVE_LIKE = ("red", "blue", "green", "yellow", "white", "black", "orange", "purple", "grey", "brown", "silver",
                   "left", "right", "middle", "big", "small", "large", "one", "thing", "other")


def _not_understood(parsed) -> str:
    """The parser's own sentence names what it did not understand; internal errors are not for the user."""
    if parsed.error and not parsed.error.startswith("internal"):
        return generate.sentence(parsed.error)
    if parsed.unknown_words:
        return generate.not_understood(parsed.unknown_words[0])
    return "Sorry, I did not understand that."


def _is_reply(term: Term) -> bool:
    return isinstance(term, Predicate) and term.name == "REPLY"


def _act(seq: int, speaker: str, semantics: Term, commands: frozenset[str], describe=None) -> list:
    """What a resolved speech act asks of the robot: a goal, or a command for a subsystem."""
    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return [events.Said(cause=seq, text="Sorry, I did not understand that.", to=speaker)]
    act, content = semantics.name, semantics.args[2]
    if act == "SOCIAL":
        return [events.Said(cause=seq, text=generate.social(str(content)), to=speaker)]
    if act == "QUESTION":
        return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=str(content))]
    if act == "REPLY":
        return [events.Said(cause=seq, text=generate.nothing_asked(), to=speaker)]
    if isinstance(content, Constant) and content.name in commands:  # commands without arguments
        return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=content.name)]
    if not isinstance(content, Predicate):
        return [events.Said(cause=seq, text="Sorry, I did not understand that.", to=speaker)]
    if act == "INSTRUCT" and content.name == "dontDo" and content.arity == 1:
        return [events.Said(cause=seq, text=generate.refuse_negation(content.args[0], describe), to=speaker)]
    if act == "STATEMENT" and content.name == "will" and content.arity == 1 and isinstance(content.args[0], Predicate):
        return [events.GoalSubmitted(cause=seq, goal=str(content.args[0]), by=speaker, announce="now")]
    if act == "INSTRUCT" and (content.name in LEARNING_GOALS or content.name not in commands):
        return [events.GoalSubmitted(cause=seq, goal=str(content), by=speaker)]
    if content.name not in commands:  # no subsystem takes it ("I about"): said so, never silence
        return [events.Said(cause=seq, text=generate.not_understood(content.name), to=speaker)]
    return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=str(content))]


# --- folds -------------------------------------------------------------------------------
def _resolved(language: Language, seq: int, time_ns: int, event: events.ReferencesResolved) -> Language:
    return msgspec.structs.replace(language, refs=event.memory)


def _grounded(language: Language, seq: int, time_ns: int, event: events.ReferenceGrounded) -> Language:
    return msgspec.structs.replace(language, refs=language.refs.bound(event.ref, event.entity))


def _parsed(language: Language, seq: int, time_ns: int, event: events.UtteranceParsed) -> Language:
    """An instruction's parse (the last command of a sequence) is what a later correction re-targets."""
    last = event.semantics.rsplit(" ; ", 1)[-1]
    if not event.ok or not last.startswith("INSTRUCT("):
        return language
    return msgspec.structs.replace(language, last_command=last)


def _judged(language: Language, seq: int, time_ns: int, event: events.WordJudged) -> Language:
    judged = (language.judged + ((event.word, event.judged, event.action),))[-JUDGED_KEPT:]
    return msgspec.structs.replace(language, judged=judged)


def _clarified(language: Language, seq: int, time_ns: int, event: events.TaskGoalClarified) -> Language:
    return msgspec.structs.replace(language, clarified=not event.edit.startswith("retract("))


def _task_refused(language: Language, seq: int, time_ns: int, event: events.TaskCommandRefused) -> Language:
    """A clarification refused ("I do not see a plate") leaves nothing for a correction to take back."""
    return msgspec.structs.replace(language, clarified=False)


JUDGED_KEPT = 8
FOLDS = {events.ReferencesResolved: _resolved, events.ReferenceGrounded: _grounded, events.UtteranceParsed: _parsed,
         events.FollowUpResolved: followups.folded, events.WordJudged: _judged, events.TaskGoalClarified: _clarified,
         events.TaskCommandRefused: _task_refused}


def state_view(language: Language) -> dict:
    view = {"references": {e.ref_id: {"properties": list(e.properties), "entity": e.percept}
                           for e in language.refs.entities}}
    if language.judged:
        view["words_judged"] = [{"word": w, "judged": j, "action": a} for w, j, a in language.judged]
    return view | ({"follow_up": language.follow_up} if language.follow_up else {})


def subsystem(commands: frozenset[str]) -> Subsystem:
    """The language subsystem, turning the given dialogue commands into `command_understood`."""
    return Subsystem(name=NAME, initial=initial, folds=FOLDS, deciders={inputs.Utterance: decider(commands)},
                     state_view=state_view)
