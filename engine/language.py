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
from schemas import events, inputs
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Term

NAME = "language"
LEARNING_GOALS = ("startActionLearning", "endActionLearning")


class Language(msgspec.Struct, frozen=True):
    refs: ReferenceState = ReferenceState()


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
        parsed = nlu.parse(body.text, body.speaker, robot_name)
        out: list = [events.UtteranceParsed(
            cause=seq, speaker=body.speaker, text=body.text, ok=parsed.ok, semantics=parsed.text_form,
            error=parsed.error, inferred_verbs=tuple(parsed.inferred_verbs), unknown_words=tuple(parsed.unknown_words))]
        if not parsed.ok or parsed.semantics is None:
            out.append(events.Said(cause=seq, text=_not_understood(parsed), to=body.speaker))
            return out
        refs = _with_percepts(nlu, state[NAME].refs, state)
        if _is_reply(parsed.semantics) and refs.pending is not None:
            refs, resolution = nlu.answer(refs, parsed)
        else:
            refs, resolution = nlu.resolve(refs, parsed.semantics, body.speaker)
        out.append(events.ReferencesResolved(
            cause=seq, status=resolution.status,
            semantics=str(resolution.semantics) if resolution.semantics is not None else "",
            bindings=dict(sorted(resolution.bindings.items())), hypothesised=tuple(resolution.hypothesised),
            question=resolution.question, reason=resolution.reason,
            memory=msgspec.structs.replace(refs, percepts=())))
        if resolution.status == "ambiguous":
            out.append(events.Said(cause=seq, text=resolution.question, to=body.speaker))
        elif resolution.status == "failed":
            out.append(events.Said(cause=seq, text=f"Sorry, I do not know what you mean: {resolution.reason}.", to=body.speaker))
        else:
            out.extend(_act(seq, body.speaker, resolution.semantics, commands))
        return out

    return decide


def _not_understood(parsed) -> str:
    """The parser's own sentence names what it did not understand; internal errors are not for the user."""
    if parsed.error and not parsed.error.startswith("internal"):
        return parsed.error
    if parsed.unknown_words:
        return generate.not_understood(parsed.unknown_words[0])
    return "Sorry, I did not understand that."


def _is_reply(term: Term) -> bool:
    return isinstance(term, Predicate) and term.name == "REPLY"


def _act(seq: int, speaker: str, semantics: Term, commands: frozenset[str]) -> list:
    """What a resolved speech act asks of the robot: a goal, or a command for a subsystem."""
    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return [events.Said(cause=seq, text="Sorry, I did not understand that.", to=speaker)]
    act, content = semantics.name, semantics.args[2]
    if isinstance(content, Constant) and content.name in commands:  # commands without arguments
        return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=content.name)]
    if not isinstance(content, Predicate):
        return [events.Said(cause=seq, text="Sorry, I did not understand that.", to=speaker)]
    if act == "STATEMENT" and content.name == "will" and content.arity == 1 and isinstance(content.args[0], Predicate):
        return [events.GoalSubmitted(cause=seq, goal=str(content.args[0]), by=speaker, announce="now")]
    if act == "REPLY":
        return [events.Said(cause=seq, text="I did not ask anything.", to=speaker)]
    if act == "INSTRUCT" and (content.name in LEARNING_GOALS or content.name not in commands):
        return [events.GoalSubmitted(cause=seq, goal=str(content), by=speaker)]
    return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=str(content))]


# --- folds -------------------------------------------------------------------------------
def _resolved(language: Language, seq: int, time_ns: int, event: events.ReferencesResolved) -> Language:
    return Language(event.memory)


def _grounded(language: Language, seq: int, time_ns: int, event: events.ReferenceGrounded) -> Language:
    return Language(language.refs.bound(event.ref, event.entity))


FOLDS = {events.ReferencesResolved: _resolved, events.ReferenceGrounded: _grounded}


def state_view(language: Language) -> dict:
    return {"references": {e.ref_id: {"properties": list(e.properties), "entity": e.percept}
                           for e in language.refs.entities}}


def subsystem(commands: frozenset[str]) -> Subsystem:
    """The language subsystem, turning the given dialogue commands into `command_understood`."""
    return Subsystem(name=NAME, initial=initial, folds=FOLDS, deciders={inputs.Utterance: decider(commands)},
                     state_view=state_view)
