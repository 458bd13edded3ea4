"""The dialogue subsystem: a person's questions answered from the state (`engine.dialogue.answers`),
and their statements about the world judged (`engine.dialogue.world_answers`).

It takes the questions and statements the language subsystem understood (`command_understood`
with act QUESTION, or STATEMENT claim(...)) and says the answer; its own state is the dialogue's
memory (`engine.dialogue.memory`): what was said, what the robot did, what it was told.
"""

from __future__ import annotations

import functools

from engine.dialogue import answers, memory, past, world_answers
from engine.fold import Subsystem
from engine.settings import Settings
from engine.wording import generate
from engine.wording.said import say
from schemas import events

NAME = "dialogue"


def _is_question(event: events.CommandUnderstood) -> bool:
    """A question, a statement's claim, or "claim" said as a verb the robot does not know (routed
    here by its name: never silence)."""
    return event.act == "QUESTION" or event.command.name == world_answers.CLAIM


def _answer(settings: Settings, state, seq: int, time_ns: int, event: events.CommandUnderstood) -> list:
    view = answers.View(state.world, state.goals, state.language, event.speaker,
                        settings.robot, settings.robot_name, state.dialogue, time_ns)
    if event.act == "STATEMENT":
        return world_answers.claim_judged(view, seq, event.command)
    if event.act != "QUESTION":  # "Claim the cup.": a verb it was never taught
        return [say(seq, generate.unknown_action(), event.speaker)]
    check = answers.world_check(event.command, view)
    if check is not None:  # asked of the world, answered by the goal manager when it replies
        return [events.GoalSubmitted(cause=seq, goal=check, by=past.ENGINE, announce="never", requester=NAME)]
    return [say(seq, answers.answer(event.command.term, view), event.speaker)]


def subsystem(settings: Settings) -> Subsystem:
    """The dialogue's memory with its decider, which answers as `settings.robot` named `settings.robot_name`."""
    return Subsystem(name=NAME, initial=memory.initial, folds=memory.FOLDS,
                     deciders={events.CommandUnderstood: functools.partial(_answer, settings)},
                     decides_when={events.CommandUnderstood: _is_question},
                     commands=answers.QUESTIONS + (world_answers.CLAIM,), state_view=memory.state_view)
