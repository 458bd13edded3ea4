"""A number said alone with nothing asked ("four", "Two.", a Commander's "about four" going on with a
command the robot never heard): a count of no kind of thing, so the robot asks what is counted ("Four
of what?") rather than taking it for some thing in sight and asking what to do with it."""

from __future__ import annotations

import re

from schemas.terms import Predicate, Variable, conjuncts

_COUNT = re.compile(r"count_\d+$")
_OF_A_COUNT = frozenset({"every", "indefinite", "definite", "plural"})  # what a count alone carries besides it


def counts_nothing(content) -> bool:
    """A reply's content that is a count and nothing else: X ∧ every(X) ∧ count_4(X) ∧ indefinite(X)."""
    core, *said = conjuncts(content)
    if not isinstance(core, Variable) or not said:
        return False
    if not all(isinstance(p, Predicate) and p.arity == 1 and p.args[0] == core for p in said):
        return False
    names = [p.name for p in said]
    return any(_COUNT.match(n) for n in names) and all(_COUNT.match(n) or n in _OF_A_COUNT for n in names)


def of_what(text: str) -> str:
    """'four' -> 'Four of what?'"""
    said = text.strip().rstrip(".!?").strip()
    return f"{said[:1].upper()}{said[1:]} of what?"
