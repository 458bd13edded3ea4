"""A side of the table is a part of it (docs/language/descriptions.md, section 2): "the blue block on
the left side of the table", "the block on the right hand side of the table". The lexicon reads "on
the left side of" as the relation of a thing beside another ("the cup on the left side of the
plate": left of it); said of the table, which everything stands on and nothing is beside, it is the
table's left part, part(left,x,table), as "on the left half of the table" is."""

from __future__ import annotations

from schemas.terms import Constant, Predicate, Term, conj, conjuncts

TABLE = "table"
_SIDES = {"left_of": "left", "right_of": "right"}


def sides_as_parts(content: Term) -> Term:
    """related(left_of,X,T) ∧ table(T) -> part(left,X,T) ∧ table(T); `content` as it was otherwise."""
    said = conjuncts(content)
    tables = {c.args[0] for c in said if isinstance(c, Predicate) and c.name == TABLE and c.arity == 1}
    if not tables:
        return content
    out = [Predicate("part", (Constant(_SIDES[str(c.args[0])]), c.args[1], c.args[2]))
           if isinstance(c, Predicate) and c.name == "related" and c.arity == 3 and str(c.args[0]) in _SIDES
           and c.args[2] in tables else c for c in said]
    return conj(out) if out != said else content
