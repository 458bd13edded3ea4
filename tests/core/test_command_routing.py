"""Dialogue commands are routed by the registry (issue 26.3): each `command_understood` goes to
the one subsystem that declares its name, no decider matches command names itself, and the names
are those `schemas.commands` declares, each taken by one of the engine's subsystems."""

from __future__ import annotations

import pytest

from common.term_syntax import parse_term
from engine import fold, subsystems
from schemas import events
from schemas.commands import COMMAND_NAMES, Command
from schemas.terms import Predicate


def _command(text: str, act: str = "INSTRUCT") -> events.CommandUnderstood:
    """A command as the language decider makes it; an undeclared name ("dance") too, as no
    journal can hold one (it does not decode), to show the registry routes it nowhere."""
    term = parse_term(text)
    return events.CommandUnderstood(cause=1, act=act, speaker="human",
                                    command=Command(term.name, term.args if isinstance(term, Predicate) else ()))


def _taker(name: str, commands: tuple[str, ...], calls: list) -> fold.Subsystem:
    def decide(state, seq, time_ns, event):
        calls.append((name, str(event.command)))
        return []

    return fold.Subsystem(name=name, initial=lambda: None, deciders={events.CommandUnderstood: decide},
                          commands=commands)


def test_a_command_reaches_only_the_subsystem_that_declares_its_name():
    calls: list = []
    registry = fold.Registry([_taker("a", ("moveOn", "forget"), calls), _taker("b", ("pursueGoal",), calls)])
    for text in ("forget(object_3)", "moveOn", "pursueGoal(Take_the_Rubble)", "dance(self)"):
        for decide in registry.deciders_for(_command(text)):
            decide(None, 2, 0, _command(text))
    assert calls == [("a", "forget(object_3)"), ("a", "moveOn"), ("b", "pursueGoal(Take_the_Rubble)")]
    assert not registry.decides_on(_command("dance(self)"))
    assert sorted(registry.commands) == ["forget", "moveOn", "pursueGoal"]


def test_a_command_declared_twice_is_refused():
    with pytest.raises(ValueError, match="'forget' is declared by both 'a' and 'b'"):
        fold.Registry([_taker("a", ("forget",), []), _taker("b", ("forget",), [])])


def test_a_command_no_schema_declares_is_refused():
    with pytest.raises(ValueError, match="'dance', which schemas.commands does not name"):
        fold.Registry([_taker("a", ("forget", "dance"), [])])


def test_every_declared_command_is_taken_by_one_of_the_engines_subsystems():
    registry = subsystems.build()
    assert set(registry.commands) == COMMAND_NAMES


def test_a_command_decider_must_declare_its_commands():
    with pytest.raises(ValueError, match="declares no commands"):
        fold.Registry([_taker("a", (), [])])


def test_the_engine_routes_every_declared_command_to_one_taker():
    registry = subsystems.build()
    takers = {sub.name: sub for sub in registry.subsystems}
    for name, act in (("forget", "INSTRUCT"), ("moveOn", "INSTRUCT"), ("pursueGoal", "INSTRUCT"),
                      ("stopActing", "INSTRUCT"), ("askHolding", "QUESTION")):
        (decide,) = registry.deciders_for(_command(f"{name}(x)", act))
        owner = next(sub.name for sub in takers.values() if name in sub.commands)
        assert decide is takers[owner].deciders[events.CommandUnderstood]
