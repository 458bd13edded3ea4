"""Between the members of one group: "the block between two red blocks", "the one in between the
blue blocks", "right between the cluster of blue blocks". One noun phrase after "between" that
names several things is the two ends at once: around(between,X,G), X between some two of G
(references.Fits); two noun phrases stay related(between,X,Y) & related(between,X,Z).

The parser also reads "between two red blocks" as two phrases, the number alone ("two", as in
"with two in front of it") and "red blocks"; `regrouped` takes that reading as the group it is
(the number the group's), so that no bare number is ever taken for a thing of its own."""

from __future__ import annotations

from schemas.terms import Predicate, Term, Variable, conj, conjuncts

BETWEEN, RELATED, AROUND = "between", "related", "around"
_COUNT = "count_"
_HOW_GIVEN = frozenset({"every", "indefinite", "definite", "anyOf", "plural"})


def regrouped(term: Term) -> Term:
    """`term` with each "between" of a bare number and a plural (Y, then Z) as around(between,X,Z),
    Z counted as the number said; the same term when there is none."""
    if not isinstance(term, Predicate):
        return term
    parts = conjuncts(term)
    pairs = [p for p in parts if _is_between(p)]
    changed = False
    for first, second in zip(pairs[::2], pairs[1::2]):
        number, group = first.args[2], second.args[2]
        count = _bare_number(parts, number)
        if first.args[1] != second.args[1] or count is None or not _plural(parts, group):
            continue
        parts = [p for p in parts if p is not first and not _describes(p, number)]
        counted = [] if any(_describes(p, group) and p.name.startswith(_COUNT) for p in parts) else [
            Predicate(f"{_COUNT}{count}", (group,))]
        parts = [Predicate(AROUND, (second.args[0], second.args[1], group)) if p is second else p for p in parts]
        parts += counted
        changed = True
    return conj(parts) if changed else term


def _is_between(p: Term) -> bool:
    return (isinstance(p, Predicate) and p.name == RELATED and p.arity == 3 and str(p.args[0]) == BETWEEN
            and isinstance(p.args[2], Variable))


def _describes(p: Term, var: Term) -> bool:
    return isinstance(p, Predicate) and p.arity == 1 and p.args[0] == var


def _bare_number(parts: list[Term], var: Term) -> int | None:
    """The number of a phrase that is a number and nothing else ("two"), or None."""
    said = [p.name for p in parts if _describes(p, var)]
    counts = [n for n in said if n.startswith(_COUNT) and n[len(_COUNT):].isdigit()]
    if len(counts) != 1 or any(n not in _HOW_GIVEN and n not in counts for n in said):
        return None
    return int(counts[0][len(_COUNT):])


def _plural(parts: list[Term], var: Term) -> bool:
    return any(_describes(p, var) and p.name == "plural" for p in parts)
