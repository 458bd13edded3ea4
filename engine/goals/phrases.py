"""What the goal manager says when something goes wrong: a reason a person understands."""

from __future__ import annotations

from typing import Callable, Sequence

from common.points import is_point
from engine.goals.projection import PLACE
from engine.wording import generate
from schemas.terms import Predicate, Term

Describe = Callable[[str], str]
LOOK = "look"  # look(self, <direction | thing>): a thing is looked "at"
PUT, TABLE = "putObject", "table"  # putObject(self, X, on, table): the table the things stand on


def verb(name: str) -> str:
    """'graspObject' -> 'grasp', 'pickUp' -> 'pick up': the replies' own verbs (`engine.wording.generate`)."""
    return generate.verb(name)


def verb_phrase(describe: Describe, name: str, args: Sequence[str]) -> str:
    return " ".join([verb(name), *_objects(describe, name, args)])


def gerund_phrase(describe: Describe, name: str, args: Sequence[str]) -> str:
    return " ".join([generate.ing(verb(name)), *_objects(describe, name, args)])


def _objects(describe: Describe, name: str, args: Sequence[str]) -> list[str]:
    """The arguments as said after the verb: placeObject's location is 'on the plate' or 'there'."""
    words = [describe(a) for a in args]
    if name == PLACE and len(args) == 2:  # placeObject <object> <object id (on it) | location atom>
        words[1] = "there" if is_point(args[1]) else f"on {words[1]}"
    if name == LOOK and len(args) == 1 and not generate.is_direction(args[0]):  # look at the cup; look left
        words[0] = f"at {words[0]}"
    if name == PUT and args and args[-1] == TABLE:  # "put the cup on the table"
        words[-1] = "the table"
    return words


unknown_action = generate.unknown_action  # "Sorry, I don't know how to do that."


def unknown_step(name: str) -> str:
    return f"Sorry, I don't know how to {verb(name)}, so I cannot finish."


def cannot_find(description: str) -> str:
    return f"I could not find {description}."


def precondition_failed(describe: Describe, name: str, condition: Term, args: Sequence[str] = ()) -> str:
    """'I cannot move the cup because I am not holding it.' (never the predicate's syntax)"""
    someone_else = out_of_someone_elses_reach(describe, name, condition)
    if someone_else:
        return someone_else
    return f"I cannot {verb_phrase(describe, name, args)} because {generate.condition_unmet(condition, describe)}."


def can_answer(describe: Describe, can: bool, name: str, obj: str, condition: Term) -> str:
    """'Can you reach the spoon?' answered by the check that refuses the grasp, in its words."""
    if can:
        return f"Yes, I can {verb_phrase(describe, name, [obj])}."
    return "No, " + precondition_failed(describe, name, condition, [obj])


def out_of_someone_elses_reach(describe: Describe, name: str, term: Term) -> str:
    """'I cannot wait for you to grasp the spoon: the spoon is out of your reach.' for
    reachable(human,spoon), where the step is the other agent's, not the robot's; "" for any
    other condition."""
    if not (isinstance(term, Predicate) and term.name == "reachable" and term.arity == 2):
        return ""
    who, what = describe(str(term.args[0])), describe(str(term.args[1]))
    if who == "me":
        return ""
    whose, subject = ("your", "you") if who == "the human" else (f"{who}'s", who)
    return f"I cannot wait for {subject} to {verb(name)} {what}: {what} is out of {whose} reach."


def action_failed(describe: Describe, name: str, args: Sequence[str], reason: str = "") -> str:
    """The adapter's reason, when it gave one, in the robot's sentence."""
    if reason.startswith("I "):  # already the robot's own sentence
        return reason
    because = f": {reason.rstrip('.')}" if reason else ""
    return f"I was not able to {verb_phrase(describe, name, args)}{because}."


def step_not_added(learning: str) -> str:
    """Said while `learning` is taught, when what was said did not become one of its steps."""
    return f"I did not add that step to {verb(learning)}."


def one_hand(describe: Describe, held: str, wanted: str) -> str:
    """One goal that would hold two things at once, refused before anything moves (`engine.goals.hands`)."""
    return f"I cannot hold {describe(held)} and {describe(wanted)} at once: I have one hand."


def one_hand_rest(doing: str, wanted: str) -> str:
    """'Grab the knife and the cup.': the first done, the second set aside, said before anything moves."""
    return f"I will {doing}; I cannot hold {wanted} as well: I have one hand."


def stopped(describe: Describe, name: str, args: Sequence[str]) -> str:
    """The goal was cancelled by the teacher."""
    return "Ok, I stopped." if not name else f"Ok, I stopped {gerund_phrase(describe, name, args)}."


def effect_not_observed(describe: Describe, actor: str, name: str, args: Sequence[str], robot: str) -> str:
    if actor == robot:
        return f"I was not able to {verb_phrase(describe, name, args)}."
    return f"I did not see {describe(actor)} {verb_phrase(describe, name, args)}."


def action_timed_out(describe: Describe, name: str, args: Sequence[str]) -> str:
    return f"I took too long to {verb_phrase(describe, name, args)}, so I stopped."


def overall_violated(describe: Describe, name: str, condition: str) -> str:
    return f"I stopped {gerund_phrase(describe, name, [])} because {condition} no longer held."


def adapter_gone(describe: Describe, adapter: str, name: str, args: Sequence[str]) -> str:
    who = "The simulation" if adapter == "sim" else f"The {adapter} adapter"
    return f"{who} went away while I was {gerund_phrase(describe, name, args)}."


# --- teaching and control replies -----------------------------------------------------------------
def will_replace(name: str) -> str:
    return f"I already know how to {verb(name)}; what you show me now will replace it."


def calls_itself(chain: tuple[str, ...]) -> str:
    """Closing a lesson whose action would call itself with no way to stop (pass -> pass)."""
    how = " and then ".join(f"{verb(a)} calls {verb(b)}" for a, b in zip(chain, chain[1:]))
    return (f"I cannot learn how to {verb(chain[0])} like this: {how}, so it would never stop. "
            "Say 'undo that' to take back that step, then show me another.")


def own_action(name: str) -> str:
    """Teaching a verb that names one of the robot's own primitives ('lower' is moving down)."""
    return (f"I will not learn that again: I already {verb(name)} things with one of my own actions. "
            "Teach me a new verb.")


def no_steps(name: str) -> str:
    return f"You have not shown me any steps yet, so I have not learned how to {verb(name)}. Show me a step first."


def nothing_to_stop() -> str:
    return "Ok, I am not doing anything."


def nothing_to_cancel() -> str:
    return "There is nothing to cancel: I am not doing or learning anything."


def abandoned(name: str, shown: bool = True) -> str:
    if not shown:
        return f"Ok, I will not learn how to {verb(name)}: you have not shown me any steps."
    return f"Ok, I will not learn how to {verb(name)}; I forgot the steps you showed me."


def not_learning(what: str) -> str:
    return f"I am not learning anything, so there is nothing to {what}."


def starting_over(name: str) -> str:
    return f"Ok, I forgot the steps so far. Show me again how to {verb(name)}."


def no_step_to_undo(name: str) -> str:
    if not name:
        return "There is no step to undo: I am not learning anything."
    return f"There is no step to undo: you have not shown me a step of how to {verb(name)} yet."


def step_undone(step, name: str, describe: Describe | None = None) -> str:
    """'Ok, I took back the last step (point to the white plate) of how to poke.': the step as it
    was shown when `describe` names its values, else in its learned words ('the location')."""
    args = step.values()[1:]
    said = verb_phrase(describe, step.name, args) if describe else generate.step_words(step.name, args)
    return f"Ok, I took back the last step ({said}) of how to {verb(name)}."


def nothing_to_continue() -> str:
    return "There is nothing to continue: nothing was stopped."


def nothing_to_repeat() -> str:
    return "There is nothing for me to do again yet."


def do_not_know(words: str) -> str:
    """'forget how to wave' when it does not know how."""
    return f"I do not know how to {words}, so there is nothing to forget."


def forgotten(name: str) -> str:
    return f"Ok, I forgot how to {verb(name)}."
