"""The engine's subsystems, in the order their folds and deciders run."""

from __future__ import annotations

from engine import fold, intake, language, speech, world
from engine.contexts import subsystem as contexts
from engine.goals import manager
from engine.transparency import subsystem as tasks
from engine.settings import Settings


def core_subsystems() -> list:
    return [intake, world]


def default_subsystems() -> list:
    return core_subsystems() + [language, manager, speech, tasks, contexts]


def build(settings: Settings = Settings(), subsystems: list | None = None) -> fold.Registry:
    return fold.Registry(default_subsystems() if subsystems is None else subsystems, settings)
