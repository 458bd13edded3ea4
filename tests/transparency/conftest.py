"""Engines with the tasks subsystem, until the lead registers it (see the report of issue 6).

`tasks_registered` makes `engine.subsystems.default_subsystems` include
`engine.transparency.subsystem`, and, while `engine/language.py` still answers a command
without arguments ("Did you see that, Simon?" = INSTRUCT(human,self,endAction)) with "Sorry,
I did not understand that.", a local copy of the language subsystem that turns such a
constant command into `command_understood`, as the fix asked of the lead does. Once both
lines are in, the fixture changes nothing.
"""

from __future__ import annotations

import types

import msgspec
import pytest

from engine import language, subsystems
from engine.transparency import subsystem as tasks
from schemas import events, inputs
from schemas.terms import Constant, Predicate, parse_term, try_parse_term


def _language_takes_constants() -> bool:
    out = language._act(1, "human", parse_term("INSTRUCT(human,self,endAction)"))
    return any(isinstance(e, events.CommandUnderstood) for e in out)


def _utterance_with_constants(value, seq, time_ns, record, state):
    new = language._utterance(value, seq, time_ns, record, state)
    out = list(new.outbox)
    for i in range(1, len(out)):
        before, ev = out[i - 1], out[i]
        if not (isinstance(ev, events.Said) and isinstance(before, events.ReferencesResolved) and before.status == "resolved"):
            continue
        term = try_parse_term(before.semantics)
        if isinstance(term, Predicate) and term.arity == 3 and isinstance(term.args[2], Constant) \
                and term.args[2].name in language.COMMANDS:
            out[i] = events.CommandUnderstood(cause=seq, act=term.name, speaker=record.body.speaker,
                                              command=term.args[2].name)
    return msgspec.structs.replace(new, outbox=tuple(out))


def language_subsystem():
    if _language_takes_constants():
        return language
    return types.SimpleNamespace(
        NAME=language.NAME, initial=language.initial, state_view=language.state_view,
        FOLDS={**language.FOLDS, inputs.Utterance: _utterance_with_constants}, DECIDERS=language.DECIDERS,
    )


def subsystem_list() -> list:
    base = subsystems.default_subsystems()
    base = [language_subsystem() if s is language else s for s in base]
    return base if tasks in base else base + [tasks]


@pytest.fixture
def tasks_registered(monkeypatch):
    chosen = subsystem_list()
    monkeypatch.setattr(subsystems, "default_subsystems", lambda: list(chosen))
    return chosen
