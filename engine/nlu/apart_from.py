"""Standing apart from the rest: "the block separated from the rest", "the one isolated from the
other blocks", "far from everything else". Furthest from the rest of what is in sight is the one
whose nearest other thing is furthest away, references.ALONE; so most(far,X,Y) with Y the rest
(other(Y): "the rest", "the others", "the other blocks") is alone(X), and Y no thing of its own.
Furthest from one thing said ("separated from the cup") stays most(far,X,Y)."""

from __future__ import annotations

from schemas.terms import Predicate, Term, Variable, conj, conjuncts

MOST, FAR, OTHER, ALONE = "most", "far", "other", "alone"


def alone_from_the_rest(term: Term) -> Term:
    """`term` with each most(far,X,Y) of Y the rest as alone(X); the same term when there is none."""
    if not isinstance(term, Predicate):
        return term
    parts = conjuncts(term)
    rest = {p.args[2] for p in parts if _far_from(p) and _is_the_rest(parts, p.args[2])}
    if not rest:
        return term
    return conj([Predicate(ALONE, (p.args[1],)) if _far_from(p) and p.args[2] in rest else p for p in parts
                 if not (isinstance(p, Predicate) and p.arity == 1 and p.args[0] in rest)])


def _far_from(p: Term) -> bool:
    return (isinstance(p, Predicate) and p.name == MOST and p.arity == 3 and str(p.args[0]) == FAR
            and isinstance(p.args[2], Variable))


def _is_the_rest(parts: list[Term], var: Term) -> bool:
    return any(isinstance(p, Predicate) and p.arity == 1 and p.args[0] == var and p.name == OTHER for p in parts)
