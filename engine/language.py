"""Language as a subsystem: utterance -> parse -> resolved references -> goal or command.

The decider parses and resolves (both pure) and records each step as an event, so the
journal shows how an utterance was understood; the projection is the discourse memory that
`references_resolved` carries, grounded further by `reference_grounded`. Reading a journal
needs no parser: the NLU is imported by the decider only.
"""

from __future__ import annotations

import msgspec

from engine import world
from engine.dialogue import generate
from engine.fold import Subsystem
from engine.goals import placing
from schemas import events, inputs
from schemas.references import Pending, ReferenceState
from schemas.tasks import IDLE
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute, try_parse_term

NAME = "language"
LEARNING_GOALS = ("startActionLearning", "endActionLearning")


class Language(msgspec.Struct, frozen=True):
    refs: ReferenceState = ReferenceState()
    last_command: str = ""  # the last command as parsed, before resolution: what a correction re-targets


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
            out.append(events.Said(cause=seq, text=_not_understood(parsed), to=body.speaker))
            return out
        refs = _with_percepts(nlu, state[NAME].refs, state)
        turn = _Turn(nlu, state, seq, body.speaker, commands, out)
        if _is_reply(parsed.semantics):
            turn.reply(refs, parsed, state[NAME])
        else:
            turn.commands_in_order(refs, tuple(parsed.parts or [parsed.semantics]))
        return out

    return decide


def _agent_names(state) -> tuple[tuple[str, str], ...]:
    """(name, id) of the agents one may name, other than the robot (whose name is a vocative)."""
    w: world.World = state[world.NAME]
    robot = getattr(state.get("settings"), "robot", "self")
    return tuple((w.agents[a].name.lower(), a) for a in sorted(w.agents) if a != robot and w.agents[a].name)


class _Turn:
    """One utterance's decisions: each command resolved, checked and acted on, in order."""

    def __init__(self, nlu, state, seq: int, speaker: str, commands: frozenset[str], out: list) -> None:
        self.nlu, self.state, self.seq, self.speaker, self.commands, self.out = nlu, state, seq, speaker, commands, out
        self.rest: tuple[Term, ...] = ()  # the commands after the one being resolved

    def commands_in_order(self, refs: ReferenceState, parts: tuple[Term, ...]) -> None:
        """'Grab the block and then release it': each in turn; a question stops the turn, and
        the commands after it wait in the pending question for its answer."""
        for i, part in enumerate(parts):
            self.rest = parts[i + 1:]
            refs, going_on = self.command(refs, part)
            if not going_on:
                return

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
        before = refs
        refs, resolution = self.nlu.resolve(refs, semantics, self.speaker)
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
        self.record(refs, resolution)
        self.out.extend(_act(self.seq, self.speaker, resolution.semantics, self.commands, self._describer(refs)))
        return refs, True

    def _describer(self, refs: ReferenceState):
        """A reference id as the robot names it: 'the knife' (for a refusal that names its object)."""
        w: world.World = self.state[world.NAME]
        bound = {e.ref_id: e.percept for e in refs.entities if e.percept is not None}

        def describe(value: str) -> str:
            o = w.objects.get(bound.get(value, value))
            if o is not None:
                shared = any(x.type == o.type for oid, x in w.objects.items() if oid != o.id)
                return generate.noun_phrase((o.colour, o.type) if shared and o.colour else (o.type,))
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
        if pending is not None and not (isinstance(core, Constant) and core.name == "acknowledged"):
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
                if self._taught_last():  # while teaching, the wrong step is taken back first
                    self.out.append(events.CommandUnderstood(cause=self.seq, act="INSTRUCT", speaker=self.speaker,
                                                             command="undoStep"))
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
            if not any(_fits(o, e.properties) for o in w.objects.values()):
                return tuple(e.properties)
        return None

    def _known_or_asked(self, semantics: Term) -> bool:
        if semantics.name != "INSTRUCT" or not isinstance(semantics, Predicate) or semantics.arity != 3:
            return True
        content = semantics.args[2]
        if isinstance(content, Predicate) and content.name == "and" and content.args:  # the action, then its descriptions
            content = content.args[0]
        if not isinstance(content, Predicate) or content.name in LEARNING_GOALS:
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
        scripts = getattr(self.state.get("goals"), "scripts", {})
        script = scripts.get(content.name)
        found = world.primitive(w, content.name)
        params = script.params if script is not None else (tuple(found[1].args) if found is not None else
                                                            placing.PARAMS if content.name == placing.PUT else ())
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
PLACEMENT = "placement"  # a pending question for the place of a putObject
PLACE_ANSWER = "placeAt"  # the core of a placement said alone ("On the plate."; engine/nlu/parser.py)
UNDO_STEP = "undoStep"  # the goal manager's command that takes back the last step taught
TASKS = "tasks"  # the task-learning subsystem's state (engine/transparency/subsystem.py, which imports this module)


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


def _fits(obj, description: tuple[str, ...]) -> bool:
    words = {obj.type, obj.colour, obj.id, "object", "thing", "one", obj.type.split("_")[-1]}
    if obj.colour:
        words.add(f"{obj.colour}_{obj.type}")
    return all(d in words for d in description)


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


FOLDS = {events.ReferencesResolved: _resolved, events.ReferenceGrounded: _grounded, events.UtteranceParsed: _parsed}


def state_view(language: Language) -> dict:
    return {"references": {e.ref_id: {"properties": list(e.properties), "entity": e.percept}
                           for e in language.refs.entities}}


def subsystem(commands: frozenset[str]) -> Subsystem:
    """The language subsystem, turning the given dialogue commands into `command_understood`."""
    return Subsystem(name=NAME, initial=initial, folds=FOLDS, deciders={inputs.Utterance: decider(commands)},
                     state_view=state_view)
