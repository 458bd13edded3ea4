"""A stack of things named one by one: "stack the red block and the blue block", "pile up the plate,
the cup and the knife" (SHRDLU's "stack up both of the red blocks and ..."). The grammar reads a list
of objects of a collective verb as that verb once for each ("stack the red block", "stack the blue
block"), and stacking one thing alone asks where it goes. Said of several things named in turn, the
stack is built from the first named up: each thing after the first goes on the one named before it,
as "stack the blocks" puts each on the last one put (engine/language/quantified.py).
"""

from __future__ import annotations

from engine.goals import placing
from engine.language import acts
from engine.nlu import quantities
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts, substitute

_GROUP_MARKS = frozenset({"plural", "every", "anyOf", "group"})  # a part that is already a group: not one thing
_BELOW = "Y"  # the variable of the thing below, in the placement built


def stacked(parts: tuple[Term, ...]) -> tuple[Term, ...]:
    """Parts that each stack one thing named on its own ('stack the red block', 'stack the blue
    block', ...) as placements of each on the one before; any other parts as they are."""
    if len(parts) < 2 or not all(_one_thing_stacked(p) for p in parts):
        return parts
    return tuple(_on(above, below) for below, above in zip(parts, parts[1:]))


def _one_thing_stacked(part: Term) -> bool:
    core = acts.core(part)
    if core is None or core.name != placing.PUT or core.arity != 4 or core.args[2] != Constant(placing.ON) \
            or core.args[3] != Constant(quantities.EACH_OTHER) or not isinstance(core.args[1], Variable):
        return False
    said = conjuncts(part.args[2])[1:]
    return not any(isinstance(t, Predicate) and t.name in _GROUP_MARKS for t in said)


def _on(above: Predicate, below: Predicate) -> Term:
    """INSTRUCT(h,self,putObject(self,X,on,Y) ∧ <above's words of X> ∧ <below's words, of Y>)."""
    thing = acts.core(above).args[1]
    under = acts.core(below).args[1]
    placed = Predicate(placing.PUT, (Constant("self"), thing, Constant(placing.ON), Variable(_BELOW)))
    said_below = [substitute(t, {under.name: Variable(_BELOW)}) for t in conjuncts(below.args[2])[1:]]
    return Predicate(above.name, above.args[:2] + (conj([placed, *conjuncts(above.args[2])[1:], *said_below]),))
