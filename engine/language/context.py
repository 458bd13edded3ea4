"""What one utterance's turn reads and writes, as one value passed to every function of the turn
(`turn`, `checks`, `unknown_words`, `aliases`, `retries`, `replies`, ...): the state it decides
on, the settings, the NLU, the events it emits (its outbox), and how far it has got."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, NamedTuple

import msgspec

from engine import world
from engine.settings import Settings
from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Term


class Heard(NamedTuple):
    """What the utterance said, as the decisions about its unknown words need it."""

    text: str
    robot_name: str
    agents: tuple[tuple[str, str], ...]
    inferred_verbs: tuple[str, ...]  # unknown words the parse took for verbs
    ignored: tuple[str, ...]  # how to act ("quickly"), taken out by the parser
    parts: int  # the commands the utterance holds
    corrected: tuple[tuple[str, str], ...] = ()  # (said, taken as): content words whose spelling was corrected


@dataclass(eq=False)
class Turn:
    """One utterance's turn: what it reads (`state`, `settings`, the `nlu`, who speaks, the dialogue
    commands the other subsystems take), the events it has decided (`out`), and how far it has got.
    Its only methods write to `out`; everything else is a function that takes the turn."""

    nlu: Any  # engine.nlu, imported by the decider only
    state: Any  # the engine's State
    settings: Settings
    seq: int  # the input the turn answers
    speaker: str
    commands: frozenset[str]  # the dialogue commands the other subsystems take
    out: list  # the events decided so far, in order
    rest: tuple[Term, ...] = ()  # the commands after the one being resolved
    heard: Heard = Heard("", "", (), (), (), 0)
    index: int = -1  # the utterance's command being decided (-1: one that answers a question)
    judging: bool = True  # False once the person said an unknown verb was meant as said ("no")
    asking: bool = False  # the command being resolved is a question
    requesting: bool = False  # the command being resolved is an instruction (a request of the robot)
    plans: list = field(default_factory=list)  # what it said it will do for each of a group, taken back if refused
    taken_as: tuple[tuple[str, str], ...] = ()  # (word said, known word taken for it): said with the command
    things_left_out: tuple[str, ...] = ()  # nouns it does not know, of commands set aside: said with the first done
    cannot_do: tuple[str, ...] = ()  # actions it has not got, of commands set aside: said with the rest
    line_left_out: tuple[str, ...] = ()  # sentences of the line set aside (engine/language/one_reply.py)

    def say(self, text: str) -> None:
        self.out.append(say(self.seq, text, self.speaker))

    def record(self, refs: ReferenceState, resolution) -> None:
        """How a command's references were resolved (the memory without its percepts, places and deeds)."""
        self.out.append(events.ReferencesResolved(
            cause=self.seq, status=resolution.status,
            semantics=resolution.semantics,
            bindings=dict(sorted(resolution.bindings.items())), hypothesised=tuple(resolution.hypothesised),
            question=resolution.question, reason=resolution.reason,
            memory=msgspec.structs.replace(refs, percepts=(), places=(), deeds=())))


def entity(refs: ReferenceState):
    """A reference id as the entity (object id) it is bound to; other values as they are."""
    bound = {e.ref_id: e.percept for e in refs.entities if e.percept is not None}
    return lambda value: bound.get(value, value)


def describer(turn: Turn, refs: ReferenceState):
    """A reference id as the robot names it: 'the knife' (for a refusal that names its object)."""
    w: world.World = turn.state.world
    bound = {e.ref_id: e.percept for e in refs.entities if e.percept is not None}

    def describe(value: str) -> str:
        entity_ = bound.get(value, value)
        if entity_ in w.objects:
            return generate.object_phrase(w.objects, entity_)
        if value == turn.speaker:
            return "you"
        agent = w.agents.get(value)
        if agent is not None:
            return agent.name or value
        words = refs.descriptions().get(value)  # a reference bound to nothing seen: its words, never its id
        return generate.noun_phrase(words) if words else value.replace("_", " ")

    return describe


def keeping_rest(turn: Turn, refs: ReferenceState) -> ReferenceState:
    """The pending question with the commands after this one kept in it, to go on with once answered."""
    if refs.pending is None or not turn.rest:
        return refs
    return msgspec.structs.replace(refs, pending=msgspec.structs.replace(refs.pending, rest=turn.rest))
