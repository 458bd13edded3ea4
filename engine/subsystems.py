"""The engine's subsystems, in the order their folds and deciders run."""

from __future__ import annotations

from engine import fold, intake, language, speech, world
from engine.contexts import subsystem as contexts
from engine.dialogue import subsystem as dialogue
from engine.goals import manager, placing
from engine.settings import Settings
from engine.transparency import subsystem as tasks


def core_subsystems() -> list[fold.Subsystem]:
    return [intake.SUBSYSTEM, world.SUBSYSTEM]


def default_subsystems() -> list[fold.Subsystem]:
    takers = [manager.SUBSYSTEM, speech.SUBSYSTEM, dialogue.SUBSYSTEM, tasks.SUBSYSTEM, contexts.SUBSYSTEM]
    commands = frozenset(c for sub in takers for c in sub.commands)
    return core_subsystems() + [language.subsystem(commands)] + takers + [placing.SUBSYSTEM]


def build(settings: Settings = Settings(), subsystems: list | None = None) -> fold.Registry:
    return fold.Registry(default_subsystems() if subsystems is None else subsystems, settings)
