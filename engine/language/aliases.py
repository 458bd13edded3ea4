"""A taught verb is the action's name; a synonym is an alias that points at a learned action.

The lexicon maps several verbs to one action ("hand", "give", "bring", "fetch" are `pass`), so
a parse names the lexicon's action, not the verb the person said. Teaching must not follow the
parse blindly: "I will teach you how to hand me the cup" with `pass` learned would replace the
lesson the person gave under another name. Here the verb said is found again in the
utterance's words:

- teaching it: a verb that names no known action becomes the new action's name ("hand"); a verb
  that is an alias of a known action asks first ("I know 'hand' as 'pass'. Shall I learn 'hand'
  as a new action?");
- a command or an announced action: the action the person taught under the verb said, else the
  lexicon's action when the robot knows it, else the one learned action its alias group has.
"""

from __future__ import annotations

import functools
import re
from typing import NamedTuple

import msgspec

from engine.goals import placing
from engine.language import acts
from engine.language.context import Turn
from engine.wording import generate
from engine.wording.generate import name_of
from schemas.references import Pending
from schemas.terms import Constant, Predicate, Term

TEACH, END = acts.LEARNING_GOALS  # startActionLearning, endActionLearning


class Taught(NamedTuple):
    """What a teaching command becomes: `semantics` to act on, or a question about `alias`."""

    semantics: Term
    alias: str = ""  # the verb said, when it is an alias of a known action and the robot asks first
    known_as: str = ""  # the action it is an alias of
    known_words: str = ""  # that action as the alias says it: 'move down' for 'lower'


def said_verb(words: tuple[str, ...], action: str) -> str | None:
    """The lexicon phrase of `action` that the words say (the longest at the first place one
    begins), or None when none does (an unknown verb read as one, an answer)."""
    phrases = _phrases(action)
    if not phrases:
        return None
    for i in range(len(words)):
        for phrase in phrases:
            if tuple(words[i:i + len(phrase)]) == phrase:
                return " ".join(phrase)
    return None


@functools.lru_cache(maxsize=256)
def _phrases(action: str) -> tuple[tuple[str, ...], ...]:
    """The lexicon's phrases of an action as words, longest first."""
    from engine.nlu.lexicon import load  # the parser's data, for deciding only

    return tuple(sorted((tuple(p.split()) for p in load().verb_phrases(action)), key=len, reverse=True))


@functools.lru_cache(maxsize=256)
def words_of(text: str) -> tuple[str, ...]:
    from engine.nlu import lexicon, utterances

    return tuple(w for w in utterances.words(text, lexicon.load()) if re.fullmatch(r"[a-z]+", w))


@functools.lru_cache(maxsize=256)
def group(action: str) -> tuple[str, ...]:
    """The action and the names its lexicon verbs would give, in the lexicon's order."""
    from engine.nlu.lexicon import load

    return tuple(dict.fromkeys([action, *(name_of(p) for p in load().verb_phrases(action))]))


def _is_known(state, name: str, scripts) -> bool:
    from engine import world

    return name in scripts or name == placing.PUT or world.primitive(state.world, name) is not None


def _renamed(semantics: Predicate, path: tuple[int, ...], name: str) -> Term:
    """`semantics` with the predicate at `path` (argument indexes from the act) renamed."""
    if not path:
        return Predicate(name, semantics.args)
    i, rest = path[0], path[1:]
    args = list(semantics.args)
    args[i] = _renamed(args[i], rest, name)
    return Predicate(semantics.name, tuple(args))


def action_path(semantics: Term) -> tuple[tuple[int, ...], Predicate, str] | None:
    """Where the action is in an act: (path, the action, how it is named: TEACH, END or ''
    for one to do). INSTRUCT's core, the action a teaching command names, and the action of
    'I will V ...'."""
    if not (isinstance(semantics, Predicate) and semantics.arity == 3 and semantics.name in ("INSTRUCT", "STATEMENT")):
        return None
    content = semantics.args[2]
    path: tuple[int, ...] = (2,)
    if isinstance(content, Predicate) and content.name == "and" and content.args:
        content, path = content.args[0], path + (0,)
    if not isinstance(content, Predicate):
        return None
    wrapper = {"INSTRUCT": (TEACH, END), "STATEMENT": ("will",)}[semantics.name]
    if content.name in wrapper and content.arity == 1 and isinstance(content.args[0], Predicate):
        return path + (0,), content.args[0], content.name if content.name != "will" else ""
    if semantics.name == "STATEMENT" or content.name in acts.LEARNING_GOALS:
        return None
    return path, content, ""


def taught(state, semantics: Term, text: str) -> Taught | None:
    """A teaching command with the verb said as the action's name, or asking first when the
    verb is an alias of a known action; the end of a lesson named by the verb it was begun
    with. None when it needs no change."""
    found = action_path(semantics)
    if found is None or not found[2]:
        return None
    path, action, kind = found
    said = said_verb(words_of(text), action.name)
    if said is None or said == generate.verb(action.name) or name_of(said) == action.name:
        return None
    name = name_of(said)
    renamed = _renamed(semantics, path, name)
    if kind == END:
        open_ = [ls.name for ls in state.goals.learning]
        return Taught(renamed) if name in open_ and action.name not in open_[-1:] else None
    scripts = state.goals.scripts
    if name in scripts:
        return Taught(renamed)  # taught again by its own name
    if _is_known(state, action.name, scripts):
        return Taught(renamed, alias=said, known_as=action.name, known_words=_as_said(action))
    learned = [n for n in group(action.name) if n in scripts]
    if len(learned) == 1:  # 'hand' with only 'fetch' learned: 'hand me the cup' does fetch, so ask first
        return Taught(renamed, alias=said, known_as=learned[0], known_words=generate.verb(learned[0]))
    return Taught(renamed)  # a new verb: the verb names it


def _as_said(action: Predicate) -> str:
    """The known action an alias stands for, with the direction its frame gives: 'move down'."""
    from engine.language import known

    directions = [a.name for a in action.args[1:] if isinstance(a, Constant) and known.is_direction(a.name)]
    return " ".join([generate.verb(action.name), *directions])


def pointed(state, semantics: Term, text: str) -> Term:
    """A command or an announced action with its action as the person taught it: the action
    learned under the verb said, else the lexicon's action when known, else the one learned
    action of its alias group."""
    found = action_path(semantics)
    if found is None or found[2]:
        return semantics  # teaching: `taught`
    path, action, _ = found
    scripts = state.goals.scripts
    said = said_verb(words_of(text), action.name)
    if said is not None and name_of(said) in scripts:
        name = name_of(said)
    elif _is_known(state, action.name, scripts):
        return semantics
    else:
        learned = [n for n in group(action.name) if n in scripts]
        if len(learned) != 1:
            return semantics
        name = learned[0]
    return semantics if name == action.name else _renamed(semantics, path, name)


def ask_alias(turn: Turn, refs, taught_: Taught):
    """'I will teach you how to hand me the cup' with 'hand' a verb of `pass`: asked first whether
    'hand' is to be learned as a new action, the lesson kept in the pending question."""
    pending = Pending(taught_.semantics, turn.speaker, "", (acts.ALIAS, taught_.alias, taught_.known_words), (),
                      rest=turn.rest)
    refs = msgspec.structs.replace(refs, pending=pending)
    question = generate.alias_question(taught_.alias, taught_.known_words)
    turn.record(refs, turn.nlu.Resolution("ambiguous", question=question,
                                          reason=f"'{taught_.alias}' is an alias of {taught_.known_as}"))
    turn.say(question)
    return refs


def answer_alias(turn: Turn, refs, pending, core: Term) -> None:
    """'Yes': the lesson under the verb said; 'no': nothing is learned, the alias stays."""
    from engine.language.turn import commands_in_order  # the turn goes on (turn.py imports this module)

    alias, known_words = pending.properties[1:3]
    answer = core.name if isinstance(core, Constant) else ""
    cleared = msgspec.structs.replace(refs, pending=None)
    if answer == acts.YES:
        commands_in_order(turn, cleared, (pending.semantics,) + pending.rest)
        return
    if answer == acts.NO:
        turn.record(cleared, turn.nlu.Resolution("failed", reason=f"'{alias}' stays '{known_words}'"))
        turn.say(generate.alias_kept(alias, known_words))
        return
    question = generate.alias_question(alias, known_words)
    turn.record(refs, turn.nlu.Resolution("ambiguous", question=question, reason="the answer is not yes or no"))
    turn.say(f"Please say yes or no: {question[:1].lower()}{question[1:]}")
