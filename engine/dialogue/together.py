"""One answer to a yes/no question asked of several things (docs/language/reply_policy.md, section 3): "are the
blocks red?" is asked of each block (engine/language/quantified.py `asked_together`) and answered once, each
thing named where its own answer said "it": "No: the blue block is blue; the red block is red.", "Yes: the blue
block is in the middle of the table; the red block is close to me." It is yes only when it is yes of every one."""

from __future__ import annotations

from typing import Callable

from schemas.terms import Predicate, Term

ASKED = "askEach"  # askEach(askIf(claim), ...): one yes/no question of several things
_SUBJECT_AT = {"related": 1, "holding": 1, "hasProperty": 0, "seen": 0}  # a claim's subject among its arguments


def answered_once(asked: tuple[Term, ...], answer: Callable[[Term], str], name: Callable[[str], str]) -> str:
    """The one reply to the yes/no questions `asked` (askIf(claim) each), from `answer`'s reply to each; their
    replies one after the other where one is no plain yes or no."""
    replies = [answer(q) for q in asked]
    verdicts = [r.split(",", 1)[0] for r in replies]
    if not all(v in ("Yes", "No") and "," in r for v, r in zip(verdicts, replies)):
        return " ".join(replies)
    bodies = [_named(r.split(",", 1)[1].strip().rstrip("."), q, name) for r, q in zip(replies, asked)]
    verdict = "Yes" if all(v == "Yes" for v in verdicts) else "No"
    return f"{verdict}: {'; '.join(bodies)}."


def _named(body: str, question: Term, name: Callable[[str], str]) -> str:
    """'it is blue' as 'the blue block is blue': the thing asked about named where its answer said 'it'."""
    claim = question.args[0] if isinstance(question, Predicate) and question.arity == 1 else None
    at = _SUBJECT_AT.get(claim.name) if isinstance(claim, Predicate) else None
    if at is None or claim.arity <= at or not body.startswith("it "):
        return body
    return f"{name(str(claim.args[at]))} {body[3:]}"
