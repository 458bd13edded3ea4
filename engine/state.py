"""The engine's state: one typed field per subsystem, in the order they run (`engine.subsystems`),
and, in the state a decider gets, `next_seq` (from `fold.State`).

A decider reads another subsystem's value as a field (`state.goals.records`). The values are the
projections' own types; each subsystem's folds are the only way a field changes. The settings
(the robot's id and name, the timeouts) are no part of the state: a journal's events are its
state, and the deciders that need the settings are given them when the engine is built
(`engine.subsystems.default_subsystems(settings)`).
"""

from __future__ import annotations

from engine import fold
from engine.contexts.projection import Contexts
from engine.dialogue.memory import Memory
from engine.goals.projection import Goals, Placements
from engine.intake import Intake
from engine.language.projection import Language
from engine.speech import Acknowledgements
from engine.tasks.projection import Tasks
from engine.world import World


class State(fold.State, frozen=True, gc=False):
    intake: Intake
    world: World
    language: Language
    goals: Goals
    speech: Acknowledgements
    dialogue: Memory
    tasks: Tasks
    contexts: Contexts
    placing: Placements
