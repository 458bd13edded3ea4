"""Dialogue commands: what a `command_understood` asks of one subsystem, by a name it declares.

Each subsystem that takes commands declares its names here, as a `Literal` (its `commands` in
`engine.fold.Subsystem` are the Literal's values); `CommandName` is every one of them, so a
journaled command names one a subsystem of its time took, and the registry routes it by that
name (`engine.fold.Registry`, which refuses a subsystem declaring a name not here). A command's
arguments are terms (`schemas.terms`): objects, relations, a goal, the question's content.
"""

from __future__ import annotations

from typing import Literal, get_args

import msgspec

from schemas.terms import Constant, Predicate, Term

# the goal manager (engine/goals/manager.py): stop, cancel, start over, undo, continue, again, forget how to,
# and the teacher's answer to which object a step means
GoalCommandName = Literal["stopActing", "cancelActing", "restartLearning", "undoStep", "resumeActing", "doAgain",
                          "forgetAction", "answerStep"]
# the task learner of seed 002 (engine/tasks/subsystem.py): the teaching dialogue of its table 1
TaskCommandName = Literal["startTaskLearning", "beginAction", "endAction", "endTaskLearning", "repeatDemonstration",
                          "performTask", "moveOn", "forget", "alsoConsider", "onlyConsider", "undoClarification"]
# the contexts of seed 001 (engine/contexts/subsystem.py): a learned goal asked for
ContextCommandName = Literal["pursueGoal"]
# the dialogue (engine/dialogue/answers.py): questions about an object, plain ones, over the world and the past
QuestionName = Literal["askAbout", "askColour", "askHolder", "askHoldingThis", "askKnowHow", "askSeeing", "askWhere",
                       "askAbilities", "askDoing", "askDone", "askHolding", "askLearned", "askName", "askSeen",
                       "askSpeaker", "askWhereSelf", "askWhereSpeaker",
                       "askCan", "askCount", "askDid", "askExists", "askHow", "askIf", "askRelated", "askWhat",
                       "askWhen", "askWhy",
                       "askEach"]  # one yes/no question of several things (engine/dialogue/together.py)
# the dialogue (engine/dialogue/world_answers.py): a person's statement about the world
StatementName = Literal["claim"]

CommandName = Literal[GoalCommandName, TaskCommandName, ContextCommandName, QuestionName, StatementName]
COMMAND_NAMES: frozenset[str] = frozenset(get_args(CommandName))


class Command(msgspec.Struct, frozen=True, forbid_unknown_fields=True, omit_defaults=True, gc=False):
    """A command: `forget(object_3)` is name "forget", args (object_3,); `moveOn` has no arguments."""

    name: CommandName
    args: tuple[Term, ...] = ()

    @classmethod
    def of(cls, term: Term) -> "Command":
        """The command a term says (`forget(object_3)`, `moveOn`); ValueError when no subsystem
        declares its name (msgspec checks the name only when a journal is read)."""
        if not isinstance(term, (Constant, Predicate)) or term.name not in COMMAND_NAMES:
            raise ValueError(f"{term} is no declared command")
        return cls(term.name, term.args if isinstance(term, Predicate) else ())

    @property
    def term(self) -> Term:
        """The command as a term: a constant without arguments, else a predicate."""
        return Predicate(self.name, self.args) if self.args else Constant(self.name)

    @property
    def arity(self) -> int:
        return len(self.args)

    def __str__(self) -> str:
        return str(self.term)
