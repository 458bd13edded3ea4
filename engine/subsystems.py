"""The engine's subsystems, in the order their folds and deciders run (`build`), and their
projections alone, in the same order, for reading a journal (`reading`).

`reading` imports the projection modules only (and `engine.speech`, whose small value and folds
sit beside its deciders, which need nothing heavy): no parser (NLTK), no interpreter, no language
decider, no scipy, and no data file beyond the ontology's node names. Both give the state
`engine.state.State`. The deciders' modules are
imported by `default_subsystems`, when an engine is built, and given the settings they need."""

from __future__ import annotations

from engine import fold, intake, world
from engine.settings import Settings


def core_subsystems() -> list[fold.Subsystem]:
    return [intake.SUBSYSTEM, world.SUBSYSTEM]


def default_subsystems(settings: Settings) -> list[fold.Subsystem]:
    """The engine's subsystems; the deciders that need the settings (the robot's id, its
    timeouts) are given them here."""
    from engine import language, speech
    from engine.contexts import subsystem as contexts
    from engine.dialogue import subsystem as dialogue
    from engine.goals import manager, placing
    from engine.tasks import subsystem as tasks

    takers = [manager.subsystem(settings), speech.SUBSYSTEM, dialogue.subsystem(settings), tasks.subsystem(settings),
              contexts.subsystem(settings)]
    commands = frozenset(c for sub in takers for c in sub.commands)
    return core_subsystems() + [language.subsystem(commands, settings)] + takers + [placing.SUBSYSTEM]


def projections() -> list[fold.Subsystem]:
    """Every subsystem's projection (value, folds, view) without its deciders, in the order of
    `default_subsystems` (speech's value is only what its deciders still owe: the "Ok." of a goal
    not yet ended)."""
    from engine import speech
    from engine.contexts import projection as contexts
    from engine.dialogue import memory
    from engine.goals import projection as goals
    from engine.language import projection as language
    from engine.tasks import view as tasks

    goals_projection = fold.Subsystem(name=goals.NAME, initial=goals.initial, folds=goals.FOLDS, busy=goals.busy,
                                      running=goals.running, state_view=goals.state_view)
    dialogue = fold.Subsystem(name="dialogue", initial=memory.initial, folds=memory.FOLDS, state_view=memory.state_view)
    return ([fold.projection_of(sub) for sub in core_subsystems()]
            + [language.PROJECTION, goals_projection, fold.projection_of(speech.SUBSYSTEM), dialogue]
            + [tasks.PROJECTION, contexts.PROJECTION, goals.PLACEMENTS])


def build(settings: Settings = Settings(), subsystems: list | None = None) -> fold.Registry:
    """The engine's registry, its deciders acting with `settings` (or one of the given subsystems,
    with a state made from them)."""
    if subsystems is not None:
        return fold.Registry(subsystems)
    from engine.state import State

    return fold.Registry(default_subsystems(settings), State)


def reading() -> fold.Registry:
    """The registry of the reading commands (`state`, `explain`, `log`, `plot`, `actions`,
    `replay` without `--check`): folds and views, no decider."""
    from engine.state import State

    return fold.Registry(projections(), State)
