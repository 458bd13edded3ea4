"""The dialogue subsystem: a person's questions answered from the state (`engine.dialogue.answers`).

It takes the questions the language subsystem understood (`command_understood` with act
QUESTION) and says the answer; it keeps no state of its own, so it folds nothing.
"""

from __future__ import annotations

from engine import world
from engine.dialogue import answers
from engine.fold import Subsystem
from schemas import events

NAME = "dialogue"


def initial() -> None:
    return None


def _is_question(event: events.CommandUnderstood) -> bool:
    return event.act == "QUESTION"


def _answer(state, seq: int, time_ns: int, event: events.CommandUnderstood) -> list:
    settings = state.get("settings")
    view = answers.View(state[world.NAME], state["goals"], state["language"], event.speaker,
                        getattr(settings, "robot", "self"), getattr(settings, "robot_name", "Simon"))
    return [events.Said(cause=seq, text=answers.answer(event.command, view), to=event.speaker)]


SUBSYSTEM = Subsystem(name=NAME, initial=initial, deciders={events.CommandUnderstood: _answer},
                      decides_when={events.CommandUnderstood: _is_question}, commands=answers.QUESTIONS)
