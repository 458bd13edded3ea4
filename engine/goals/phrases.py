"""What the goal manager says when something goes wrong: a reason a person understands."""

from __future__ import annotations

from typing import Callable, Sequence

from engine.dialogue import generate

Describe = Callable[[str], str]


def verb(name: str) -> str:
    """'graspObject' -> 'grasp', 'pickUp' -> 'pick up': the replies' own verbs (`engine.dialogue.generate`)."""
    return generate.verb(name)


def verb_phrase(describe: Describe, name: str, args: Sequence[str]) -> str:
    words = [verb(name)]
    for a in args:
        words.append(describe(a))
    return " ".join(words)


def gerund_phrase(describe: Describe, name: str, args: Sequence[str]) -> str:
    return " ".join([generate.ing(verb(name))] + [describe(a) for a in args])


def unknown_action(name: str, variant: str = "don't") -> str:
    return f"Sorry, I {variant} know how to do that."


def unknown_step(name: str) -> str:
    return f"Sorry, I don't know how to {verb(name)}, so I cannot finish."


def cannot_find(description: str) -> str:
    return f"I could not find {description}."


def precondition_failed(describe: Describe, name: str, condition: str) -> str:
    return f"I cannot {verb(name)} because {condition} does not hold."


def action_failed(describe: Describe, name: str, args: Sequence[str]) -> str:
    return f"I was not able to {verb_phrase(describe, name, args)}."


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
