"""The language projection: the discourse memory (references and what grounds them), the last
command a correction re-targets, the words judged, the last follow-up and the names and word
kinds the person taught; and its folds. It imports `schemas` and the kernel's `engine.fold` only
(tests/core/test_layering.py): what recognises a naming or a follow-up is the decider's
(engine/language/naming.py, engine/dialogue/followups.py)."""

from __future__ import annotations

import msgspec

from engine import fold
from schemas import events
from schemas.references import ReferenceState
from schemas.terms import Predicate, Term

NAME = "language"


class Naming(msgspec.Struct, frozen=True):
    """What the person named and taught: name -> entity, the name asked about, word -> kind."""

    names: tuple[tuple[str, str], ...] = ()  # (name, entity), sorted by name
    asked: tuple[str, ...] = ()  # (name, entity) whose move the robot asked about ("" none)
    words: tuple[tuple[str, str, str], ...] = ()  # (word, kind, of), sorted by word


def named(naming: Naming, event: events.ThingNamed) -> Naming:
    if not event.confirmed:
        return msgspec.structs.replace(naming, asked=(event.name, event.entity))
    names = dict(naming.names) | {event.name: event.entity}
    return msgspec.structs.replace(naming, names=tuple(sorted(names.items())), asked=())


def taught(naming: Naming, event: events.WordTaught) -> Naming:
    words = {w: (k, o) for w, k, o in naming.words} | {event.word: (event.word_kind, event.of)}
    return msgspec.structs.replace(naming, words=tuple((w, k, o) for w, (k, o) in sorted(words.items())))


def heard_another(naming: Naming) -> Naming:
    """Any utterance after the question about a name answers it or leaves it (the name stays)."""
    return msgspec.structs.replace(naming, asked=()) if naming.asked else naming


class Language(msgspec.Struct, frozen=True):
    refs: ReferenceState = ReferenceState()
    last_command: Term | None = None  # the last command as parsed, before resolution: what a correction re-targets
    judged: tuple[tuple[str, str, str], ...] = ()  # the latest words it could not use as said: (word, judgement, action)
    follow_up: Term | None = None  # the command the last follow-up stood for (engine/dialogue/followups.py)
    clarified: bool = False  # whether the task learner took the last clarification (not refused): a correction takes it back
    naming: Naming = Naming()  # the names and word kinds the person taught (engine/language/naming.py)


def initial() -> Language:
    return Language()


def groundings(language: Language) -> dict[str, str]:
    """Reference id -> the entity (object id) it is bound to, for the bound ones."""
    return language.refs.groundings()


def descriptions(language: Language) -> dict[str, tuple[str, ...]]:
    """Reference id -> the words that describe it ("red", "block"), for every object reference."""
    return language.refs.descriptions()


def _resolved(language: Language, seq: int, time_ns: int, event: events.ReferencesResolved) -> Language:
    return msgspec.structs.replace(language, refs=event.memory)


def _grounded(language: Language, seq: int, time_ns: int, event: events.ReferenceGrounded) -> Language:
    return msgspec.structs.replace(language, refs=language.refs.bound(event.ref, event.entity))


def _parsed(language: Language, seq: int, time_ns: int, event: events.UtteranceParsed) -> Language:
    """An instruction's parse (the last command of a sequence) is what a later correction re-targets."""
    language = msgspec.structs.replace(language, naming=heard_another(language.naming))
    last = event.semantics[-1] if event.semantics else None
    if not event.ok or not isinstance(last, Predicate) or last.name != "INSTRUCT":
        return language
    return msgspec.structs.replace(language, last_command=last)


def _followed_up(language: Language, seq: int, time_ns: int, event: events.FollowUpResolved) -> Language:
    """The last follow-up's command (engine/dialogue/followups.py), what 'state' shows."""
    return msgspec.structs.replace(language, follow_up=event.command)


def _judged(language: Language, seq: int, time_ns: int, event: events.WordJudged) -> Language:
    judged = (language.judged + ((event.word, event.judged, event.action),))[-JUDGED_KEPT:]
    return msgspec.structs.replace(language, judged=judged)


def _clarified(language: Language, seq: int, time_ns: int, event: events.TaskGoalClarified) -> Language:
    return msgspec.structs.replace(language, clarified=not event.retracted)


def _task_refused(language: Language, seq: int, time_ns: int, event: events.TaskCommandRefused) -> Language:
    """A clarification refused ("I do not see a plate") leaves nothing for a correction to take back."""
    return msgspec.structs.replace(language, clarified=False)


def _named(language: Language, seq: int, time_ns: int, event: events.ThingNamed) -> Language:
    return msgspec.structs.replace(language, naming=named(language.naming, event))


def _taught(language: Language, seq: int, time_ns: int, event: events.WordTaught) -> Language:
    return msgspec.structs.replace(language, naming=taught(language.naming, event))


JUDGED_KEPT = 8
FOLDS = {events.ReferencesResolved: _resolved, events.ReferenceGrounded: _grounded, events.UtteranceParsed: _parsed,
         events.FollowUpResolved: _followed_up, events.WordJudged: _judged, events.TaskGoalClarified: _clarified,
         events.TaskCommandRefused: _task_refused, events.ThingNamed: _named, events.WordTaught: _taught}


def state_view(language: Language) -> dict:
    view = {"references": {e.ref_id: {"properties": list(e.properties), "entity": e.percept}
                           for e in language.refs.entities}}
    if language.judged:
        view["words_judged"] = [{"word": w, "judged": j, "action": a} for w, j, a in language.judged]
    if language.naming.names:
        view["names"] = dict(language.naming.names)
    if language.naming.words:
        view["words_taught"] = [{"word": w, "kind": k, "of": o} for w, k, o in language.naming.words]
    return view | ({"follow_up": str(language.follow_up)} if language.follow_up is not None else {})


PROJECTION = fold.Subsystem(name=NAME, initial=initial, folds=FOLDS, state_view=state_view)
