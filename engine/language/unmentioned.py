"""A statement about "it", "they" or "that" with nothing said before for it to refer to ("they are on
the panel next to the cabinet", "it is the cabinet with brown doors": HuRDL's Commanders go on with
a topic the robot was never told of): a remark about a thing the robot does not know, taken as said
("I take it that they are on the panel ...; there is nothing for me to do."), not "Sorry, I do not
know what you mean". A command or a question with such a pronoun is still asked about as before:
there the robot needs the thing to act or to answer."""

from __future__ import annotations

from engine.dialogue import remarks
from engine.language.context import Turn
from schemas.references import ReferenceState
from schemas.terms import Predicate, conjuncts

CLAIM = "claim"  # the grammar's claim(...) of a copula statement

_NOTHING_FOR = ("nothing is in focus for", "nothing has been mentioned for 'them'",
                "nothing has been mentioned for 'this' or 'that'")


def taken_as_a_remark(turn: Turn, before: ReferenceState, semantics, resolution) -> bool:
    """Say the remark when `semantics` is a statement whose resolution failed only for a pronoun
    with nothing to refer to; False (nothing said) otherwise."""
    if resolution.status != "failed" or not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT"
                                             and semantics.arity == 3):
        return False
    if not resolution.reason.startswith(_NOTHING_FOR) or turn.heard.parts != 1 or before.pending is not None:
        return False  # "Which block?" "No, it is not pink.": about the thing asked of, which is no remark
    if not any(isinstance(p, Predicate) and p.name == CLAIM for p in conjuncts(semantics.args[2])):
        return False  # "let's go to that doorway": no claim of what a thing is or where
    said = remarks.reply(turn.heard.text)
    if said is None:
        return False
    turn.record(before, turn.nlu.Resolution("resolved", semantics=semantics, reason="a remark about a thing not mentioned"))
    turn.say(said)
    return True
