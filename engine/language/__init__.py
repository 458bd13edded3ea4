"""Language as a subsystem: utterance -> parse -> resolved references -> goal or command.

The decider parses and resolves (both pure) and records each step as an event, so the
journal shows how an utterance was understood; the projection is the discourse memory that
`references_resolved` carries, grounded further by `reference_grounded`. Reading a journal
needs no parser: the NLU is imported by the decider only.

The modules: `projection` (the state and its folds), `decider` (the utterance decider),
`context` (one turn's context value, `Turn`, which every function of the turn takes first),
`turn` (one utterance's commands in order), `checks` (before acting), `unknown_words`
(words it could not use as said), `aliases` (a verb said for a known action), `retries`
("you made a mistake", "that is not needed"), `replies` (answers and corrections),
`taking_back` (what a correction takes back first), `corrections`, `acts` (the speech acts
and what they ask) and `known` (what the state says it knows).
"""

from __future__ import annotations

import dataclasses

from engine.fold import Subsystem
from engine.settings import Settings
from engine.language.acts import (CLARIFICATIONS, DIRECTION, LEARNING_GOALS, NO, PLACE_ANSWER, PLACEMENT, SUGGESTION,
                                  UNDO_CLARIFICATION, UNDO_STEP, YES)
from engine.language.projection import (FOLDS, JUDGED_KEPT, NAME, PROJECTION, Language, descriptions, groundings,
                                        initial, state_view)
from schemas import events, inputs

__all__ = ["CLARIFICATIONS", "DIRECTION", "FOLDS", "JUDGED_KEPT", "LEARNING_GOALS", "NAME", "NO", "PLACEMENT",
           "PLACE_ANSWER", "SUGGESTION", "UNDO_CLARIFICATION", "UNDO_STEP", "YES", "Language",
           "descriptions", "groundings", "initial", "state_view", "subsystem"]


def subsystem(commands: frozenset[str], settings: Settings) -> Subsystem:
    """The language subsystem, turning the given dialogue commands into `command_understood`, as
    the robot of `settings` (the decider is imported here: reading a journal imports the package,
    never the decider)."""
    from engine.language.decider import decider

    utterance, sentences_left = decider(commands, settings)
    return dataclasses.replace(PROJECTION, deciders={inputs.Utterance: utterance, events.SentencesLeft: sentences_left})
