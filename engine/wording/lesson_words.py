"""What the robot says about the steps people teach as goals, conditions and quoted speech
(engine/language/lesson_steps.py), and conditions in words (a taught one, or one learned)."""

from __future__ import annotations

from typing import Callable

from engine.wording import generate
from schemas.terms import Predicate, Term

Describe = Callable[[str], str]

RELATION_WORDS = {"on": "on", "next_to": "next to", "left_of": "to the left of", "right_of": "to the right of",
                  "in_front_of": "in front of", "behind": "behind"}


def condition(term: Term, describe: Describe) -> str:
    """A condition in words: related(on,cup,plate) -> 'the cup is on the plate'; not(...) says 'not'."""
    negated = isinstance(term, Predicate) and term.name == "not" and term.arity == 1
    inner = term.args[0] if negated else term
    if not isinstance(inner, Predicate):
        return str(term)
    subject, be, rest = _clause(inner, describe)
    return f"{subject} {be}{' not' if negated else ''} {rest}"


def _clause(term: Predicate, describe: Describe) -> tuple[str, str, str]:
    args = [str(a) for a in term.args]
    if term.name == "related" and len(args) == 3:
        where = "the table" if args[2] == "table" else describe(args[2])  # the table the things stand on
        return _subject(args[1], describe) + (f"{RELATION_WORDS.get(args[0], args[0].replace('_', ' '))} {where}",)
    if term.name == "hasProperty" and len(args) == 2:
        return _subject(args[0], describe) + (args[1].replace("_", " "),)
    if term.name == "isA" and len(args) == 2:
        return _subject(args[0], describe) + (generate.indefinite(tuple(args[1].split("_"))),)
    if term.name == "holding" and len(args) == 2:
        return _subject(args[0], describe) + (f"holding {describe(args[1])}",)
    return "it", "is", f"so that {term.name} of {' and '.join(describe(a) for a in args)}"


def _subject(value: str, describe: Describe) -> tuple[str, str]:
    said = describe(value)
    if value in ("self", "?actor") or said == "me":
        return "I", "am"
    if said == "you":
        return "you", "are"
    return said, "is"


def _capital(words: str) -> str:
    return words[:1].upper() + words[1:]


def learned_value(value: str) -> str:
    """A learned condition's value in words: '?object' -> 'the object', 'the_white_plate' -> 'the white plate'."""
    if value == "?actor":
        return "me"
    if value.startswith("?"):
        return "the " + value[1:].rstrip("0123456789").strip("_").replace("_", " ")
    return value.replace("_", " ")


def step_taught(kind: str, done: bool, learned: Term, verb_words: str, step_words: str) -> str:
    """Said back when a step taught under a goal or a condition is learned: the goal or the
    condition as learned ('the object is on the white plate'), and whether it was done now."""
    words = condition(learned, learned_value)
    if kind == "goal":
        if not done:
            return f"Ok, {_already(words)}; each time I {verb_words}, I will see to it that {words}."
        return f"Ok, each time I {verb_words}, I will see to it that {words}."
    if done:
        return f"Ok, each time I {verb_words}, I will {step_words} when {words}."
    return f"Ok, each time I {verb_words}, I will {step_words} when {words}; that is not so now, so I did not do it now."


def wait_taught(learned: Term, verb_words: str) -> str:
    """A waiting step learned in a lesson ("wait until the cup is on the plate"), not waited for now."""
    return f"Ok, each time I {verb_words}, I will wait until {condition(learned, learned_value)} before I go on."


def say_taught(words: str, verb_words: str) -> str:
    """A quoted say step, learned in a lesson (not spoken now)."""
    end = "" if words[-1:] in (".", "?", "!") else "."
    return f'Ok, each time I {verb_words}, I will say "{words}{end}"'


def _already(words: str) -> str:
    for be in (" is ", " am ", " are "):
        if be in words:
            head, _, rest = words.partition(be)
            return f"{head}{be}already {rest}"
    return words


def goal_met(goal_words: str) -> str:
    return f"{_capital(_already(goal_words))}."


def cannot_bring_about(goal_words: str) -> str:
    """A part of a goal the robot cannot make true (a colour, a kind, someone else's hand)."""
    return f"Sorry, I cannot make it so that {goal_words}: I can only move things, hold them and let them go."


def left_out_of_goal(goal_words: str) -> str:
    return f"I cannot make it so that {goal_words}, so I left that out of the goal."


def if_not_done(unmet_words: str, step_words: str) -> str:
    """'If the cup is on the plate, pick it up.' outside a lesson, the condition not holding."""
    return f"{_capital(unmet_words)}, so I did not {step_words}."


def nested_condition(words: str) -> str:
    return f"Sorry, I cannot take a condition inside another yet; tell me what to do if {words} as one step."


def cannot_check(words: str) -> str:
    """A condition the robot cannot check (it says which part)."""
    return f"Sorry, I cannot check whether {words}, so I cannot take a step that depends on it."


def say_unquoted(what: str) -> str:
    return f"Sorry, I cannot say {what}: I do not know what it is. Tell me the words to say in quotes."


def say_to_unknown(who: str) -> str:
    return f"Sorry, I cannot say that to {who}: I do not know who that is."


def cannot_ask() -> str:
    return "Sorry, I cannot ask a question as a step yet: I could not wait for the answer or use it."


def cannot_wait_until(words: str) -> str:
    return f"Sorry, I cannot wait until {words}: I cannot check that."


def cannot_wait_for(what: str, as_a_step: bool) -> str:
    return f"Sorry, I cannot wait {what}{' as a step' if as_a_step else ''} yet: I cannot watch for it to happen."


def waiting_not_learnable(words: str) -> str:
    return f"Sorry, I cannot wait until {words} now: I wait for that only as a step of an action you teach me."


def following_tasks(verb_words: str | None) -> str:
    where = f" as steps of how to {verb_words}" if verb_words else ""
    return f"Ok, tell me the tasks one at a time{where}."


def cannot_repeat() -> str:
    return "Sorry, I cannot repeat steps yet: I do each step once, so tell me each one."


def cannot_interrupt(what: str) -> str:
    return f"Sorry, I cannot interrupt '{what}': I am not doing it."


def lesson_in_progress(verb_words: str, steps: int) -> str:
    """A bare 'Yes.' or 'No.' while a lesson is open and nothing was asked: what is being learned."""
    so_far = f"you have shown me {steps} step{'s' if steps != 1 else ''}" if steps else "you have shown me no steps yet"
    return (f"I am learning how to {verb_words} and {so_far}: show me the next step, "
            f"or say 'that is all' when you have shown me every step.")


def not_looked_for(verbs: str, thing: str) -> str:
    """'If you see the cup, then throw it away.' with an action the robot has not got: neither done."""
    return f"I do not know how to {verbs} yet, so I did not look for {thing}."
