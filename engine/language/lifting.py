""""Lift it up" said of a thing the hand will not hold: picking it up, not a move of what is held.

The lexicon reads "lift X up" (a direction said) as a move of the held thing ("lift it up a bit"
with the cup in hand) and "lift X" alone as picking it up. People say the particle either way
("find the apple and lift it up", "lift the knife up"): when the thing is not what the hand holds
as the goal starts (after what runs, waits, and the turn's own goals before it), they mean to pick
it up, which grasps it first and raises it; what the hand holds is moved as before."""

from __future__ import annotations

import re

from engine.language import acts
from schemas.terms import Constant, Predicate, Term, conj, conjuncts

PICK_UP = "pickUp"
MOVE = "moveObject"
_LIFTING = re.compile(r"\b(?:lift|lifts|lifting|raise|raises|raising)\b", re.I)


def as_picked_up(semantics: Term, text: str, held_then, entity) -> Term:
    """INSTRUCT(h,self,moveObject(self,X,up) ∧ ...) said with "lift" of a thing `held_then()` (what
    the hand holds as the goal starts) does not hold -> INSTRUCT(h,self,pickUp(self,X) ∧ ...), and
    "lift X" (pickUp) of the thing it holds -> its move up ("grab the cup and lift it": not grasped
    twice); anything else as it is. `entity`: a reference id -> its object id."""
    core = acts.core(semantics)
    up = isinstance(core, Predicate) and core.name == MOVE and core.arity == 3 and core.args[2] == Constant("up")
    picked = isinstance(core, Predicate) and core.name == PICK_UP and core.arity == 2
    if not (up or picked) or _LIFTING.search(text) is None or (entity(str(core.args[1])) in held_then()) != picked:
        return semantics
    lifted = Predicate(MOVE, core.args[:2] + (Constant("up"),)) if picked else Predicate(PICK_UP, core.args[:2])
    _, *said = conjuncts(semantics.args[2])
    return Predicate(semantics.name, semantics.args[:2] + (conj([lifted, *said]),))
