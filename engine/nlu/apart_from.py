"""Standing apart from the rest: "the block separated from the rest", "the one isolated from the
other blocks", "far from everything else". Furthest from the rest of what is in sight is the one
whose nearest other thing is furthest away, references.ALONE; so most(far,X,Y) with Y the rest
(other(Y): "the rest", "the others", "the other blocks") is alone(X), and Y no thing of its own.
Furthest from one thing said ("separated from the cup") stays most(far,X,Y)."""

from __future__ import annotations

from schemas.terms import Predicate, Term, Variable, conj, conjuncts

MOST, FAR, OTHER, ALONE = "most", "far", "other", "alone"
NEGATED, RELATED, NEAR = "negated", "related", "next_to"


def alone_from_the_rest(term: Term) -> Term:
    """`term` with each most(far,X,Y) of Y the rest as alone(X), and each negated(related(next_to,X,Y))
    of Y the rest ("the block that is not near any other blocks", "not beside the other ones") as
    alone(X) too: near none of the others is furthest from them; the same term when there is none."""
    if not isinstance(term, Predicate):
        return term
    parts = conjuncts(term)
    rest = {p.args[2] for p in map(_far_from, parts) if p is not None and _is_the_rest(parts, p.args[2])}
    if not rest:
        return term
    return conj([Predicate(ALONE, (far.args[1],)) if (far := _far_from(p)) is not None and far.args[2] in rest else p
                 for p in parts if not (isinstance(p, Predicate) and p.arity == 1 and p.args[0] in rest)])


def _far_from(p: Term) -> Predicate | None:
    """most(far,X,Y) or negated(related(next_to,X,Y)), Y a variable: X apart from Y (that term), else None."""
    if isinstance(p, Predicate) and p.name == NEGATED and p.arity == 1 and isinstance(p.args[0], Predicate):
        near = p.args[0]
        return near if (near.name == RELATED and near.arity == 3 and str(near.args[0]) == NEAR
                        and isinstance(near.args[2], Variable)) else None
    return p if (isinstance(p, Predicate) and p.name == MOST and p.arity == 3 and str(p.args[0]) == FAR
                 and isinstance(p.args[2], Variable)) else None


def _is_the_rest(parts: list[Term], var: Term) -> bool:
    return any(isinstance(p, Predicate) and p.arity == 1 and p.args[0] == var and p.name == OTHER for p in parts)
