"""Speech acts as the language decider reads them: the names it recognises, the parts of an
instruction, and what a resolved act asks of the robot (a goal, a command, or a reply)."""

from __future__ import annotations

from engine.wording import generate
from engine.wording.said import say
from schemas import events
from schemas.commands import Command
from schemas.terms import Constant, Predicate, Term, conjuncts

LEARNING_GOALS = ("startActionLearning", "endActionLearning")
DIRECTION = "direction"
SUGGESTION = "suggestion"  # a pending "Do you mean pick up the cup?"
PROPOSED = "proposed"  # a pending yes/no proposal: "Do you mean the cup?", "Shall I grasp the cup?"
ALIAS = "alias"  # a pending "I know 'hand' as 'pass'. Shall I learn 'hand' as a new action?"
YES, NO = "acknowledged", "declined"  # the cores of a yes and a no (lexicon.toml)
DROPPED = "dropped"  # "Never mind.", "Forget it.": a pending question dropped (engine/language/yes_no.py)
AGREED = "agreed"  # "It's fine.", "Yes, it does.": a yes said as a sentence (engine/language/replies.py)
PLACEMENT = "placement"  # a pending question for the place of a putObject
WHAT_TO_DO = "whatToDo"  # a pending "What should I do with the red block?" (engine/language/focused.py)
PLACE_ANSWER = "placeAt"  # the core of a placement said alone ("On the plate."; engine/nlu/parser.py)
UNDO_STEP = "undoStep"  # the goal manager's command that takes back the last step taught
UNDO_CLARIFICATION = "undoClarification"  # the task learner's, that takes back the last clarification
CLARIFICATIONS = ("forget", "onlyConsider", "alsoConsider")  # the task learner's commands about a move shown


def instructed(semantics: Term | None) -> Term | None:
    """The first conjunct of an instruction's content: pick(self,X) of INSTRUCT(h,self,pick(self,X) ∧ cup(X))."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return None
    return conjuncts(semantics.args[2])[0]


def core(semantics: Term | None) -> Predicate | None:
    """The action an instruction asks for: pick(self,X) of INSTRUCT(h,self,pick(self,X) ∧ cup(X))."""
    core = instructed(semantics)
    return core if isinstance(core, Predicate) else None


def core_name(semantics: Term | None) -> str:
    """The name of an instruction's core: 'forget' of INSTRUCT(h,self,forget(X) ∧ ...), 'undoStep'."""
    core = instructed(semantics)
    return core.name if isinstance(core, (Predicate, Constant)) else ""


def acts_or_asks(semantics: Term, commands: frozenset[str]) -> bool:
    """A question, or an instruction that becomes a goal (not a task command such as 'forget')."""
    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return False
    if semantics.name == "QUESTION":
        return True
    content = semantics.args[2]
    return semantics.name == "INSTRUCT" and isinstance(content, Predicate) and (
        content.name in LEARNING_GOALS or content.name not in commands)


def is_reply(term: Term) -> bool:
    return isinstance(term, Predicate) and term.name == "REPLY"


def act(seq: int, speaker: str, semantics: Term, commands: frozenset[str], describe=None) -> list:
    """What a resolved speech act asks of the robot: a goal, or a command for a subsystem."""
    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return [say(seq, "Sorry, I did not understand that.", speaker)]
    act, content = semantics.name, semantics.args[2]
    if act == "SOCIAL":
        return [say(seq, generate.social(str(content)), speaker)]
    if act == "QUESTION":
        if not isinstance(content, (Constant, Predicate)) or content.name not in commands:  # no subsystem takes it
            return [say(seq, generate.cannot_answer(), speaker)]
        return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=Command.of(content))]
    if act == "REPLY":
        return [say(seq, generate.nothing_asked(), speaker)]
    if isinstance(content, Constant) and content.name in commands:  # commands without arguments
        return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=Command.of(content))]
    if not isinstance(content, Predicate):
        return [say(seq, "Sorry, I did not understand that.", speaker)]
    if act == "INSTRUCT" and content.name == "dontDo" and content.arity == 1:
        return [say(seq, generate.refuse_negation(content.args[0], describe), speaker)]
    if act == "STATEMENT" and content.name == "will" and content.arity == 1 and isinstance(content.args[0], Predicate):
        return [events.GoalSubmitted(cause=seq, goal=content.args[0], by=speaker, announce="now")]
    if act == "STATEMENT" and content.name not in commands and content.args:  # "Ada hands you the cup": as it is done
        return [events.GoalSubmitted(cause=seq, goal=content, by=speaker, announce="now")]
    if act == "INSTRUCT" and (content.name in LEARNING_GOALS or content.name not in commands):
        return [events.GoalSubmitted(cause=seq, goal=content, by=speaker)]
    if content.name not in commands:  # no subsystem takes it ("I about"): said so, never silence
        return [say(seq, generate.not_understood(content.name), speaker)]
    return [events.CommandUnderstood(cause=seq, act=act, speaker=speaker, command=Command.of(content))]
