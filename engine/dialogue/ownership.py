"""Whose things are, as people tell the robot ("the blue cup is mine", "I own both blocks", "the
knife belongs to me"): it cannot check it, so it keeps it as told (`events.OwnerTold`), answers
from it ("is the cup mine?") and uses it ("give me my cup": of two cups, the one that is theirs).

The claim, as the parser writes it: owns(<owner>,X) (the speaker's id, or `self` for "yours").
"""

from __future__ import annotations

from engine.dialogue import memory as memory_
from schemas import events
from schemas.terms import Predicate, Term

OWNS = "owns"
POSSESSIVES = {"my": "speaker", "our": "speaker", "mine": "speaker", "your": "self", "yours": "self"}


def is_ownership(claim: Term) -> bool:
    return isinstance(claim, Predicate) and claim.name == OWNS and claim.arity == 2


def whose(view, owner: str) -> str:
    """'yours', 'mine', "Ada's"."""
    if owner == view.speaker:
        return "yours"
    if owner == view.robot:
        return "mine"
    return f"{view.name(owner)}'s"


def told(view, seq: int, claim: Predicate) -> list:
    """The events of 'the blue cup is mine': the owner kept, and said back."""
    from engine.wording.said import say

    owner, value = str(claim.args[0]), str(claim.args[1])
    owner = view.robot if owner == "self" else owner
    oid = view.entity(value)
    if oid is None:
        return [say(seq, f"I do not see {view.name(value)}, so I cannot keep whose it is.", view.speaker)]
    return [events.OwnerTold(cause=seq, speaker=view.speaker, owner=owner, objects=(oid,)),
            say(seq, f"Ok, {view.name(oid)} is {whose(view, owner)}.", view.speaker)]


def judged(view, claim: Predicate):
    """'Is the cup mine?': from what was told (None: the form is not an ownership claim)."""
    from engine.dialogue.world_answers import Judgement

    owner, value = str(claim.args[0]), str(claim.args[1])
    owner = view.robot if owner == "self" else owner
    oid = view.entity(value)
    if oid is None:
        return None
    said = f"{view.name(oid)} is {whose(view, owner)}"
    known = memory_.owner_of(view.memory, oid)
    if known is None:
        return Judgement(None, said)
    return Judgement(known == owner, said, f"it is {whose(view, known)}")


def untold(view, claim: Predicate) -> str:
    """'Is the blue block mine?' asked of a thing nobody said whose it is."""
    return f"Nobody told me whose {view.name(str(claim.args[1]))} is."


def owned_candidate(memory, candidates: tuple[str, ...], owner: str) -> str | None:
    """Of the candidates of a question 'which one', the one object the owner owns, if one is."""
    owned = [c for c in candidates if memory_.owner_of(memory, c) == owner]
    return owned[0] if len(owned) == 1 else None


def possessor(text: str, speaker: str, robot: str) -> str | None:
    """Whose thing an utterance names with a possessive ('my cup': the speaker), if it does."""
    words = text.casefold().replace(",", " ").replace(".", " ").split()
    for word in words:
        if word in POSSESSIVES:
            return speaker if POSSESSIVES[word] == "speaker" else robot
    return None
