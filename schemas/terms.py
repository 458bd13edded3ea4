"""Logic terms: constants, variables and predicates, with a text form that round-trips.

Text form:
    pass(self,human,object_0)        a predicate over constants
    did(pickUp(?actor,?object))      nested predicates, script variables start with '?'
    grab(self,X) ∧ knife(X)          a conjunction; single capitals (X, Y2) are reference variables

`common.term_syntax.parse_term(str(t)) == t` for every term `t`. Conjunctions are predicates
named `and` printed infix with ` ∧ ` (the ASCII `&` is accepted when parsing).

Encoded (the journal, the bus) as arrays, the tag first: `["p","holding",[["c","self"],["c","cup"]]]`,
`["v","?actor"]`. As objects with named fields (how versions 3 and 4 wrote the few terms they held;
replay/upcast.py reads those) version 5's terms made a journal up to 4 % larger than version 4's
text; as arrays, within 1 %.
"""

from __future__ import annotations

import re
from typing import Annotated, Iterable, Iterator, Mapping, Union

import msgspec

AND = "and"
# Bounds every term holds, so that an input carrying terms (an adapter's advert) is bounded as every
# input is (tests/reliability/test_bounds.py): far above any term the engine writes.
Name = Annotated[str, msgspec.Meta(max_length=4096)]


class Constant(msgspec.Struct, frozen=True, array_like=True, tag="c"):
    name: Name

    def __str__(self) -> str:
        return self.name


class Variable(msgspec.Struct, frozen=True, array_like=True, tag="v"):
    """A variable; `name` keeps its written form: '?actor' or 'X'."""

    name: Name

    def __str__(self) -> str:
        return self.name


class Predicate(msgspec.Struct, frozen=True, array_like=True, omit_defaults=True, tag="p"):
    name: Name
    args: Annotated[tuple["Term", ...], msgspec.Meta(max_length=4096)] = ()

    def __str__(self) -> str:
        if self.name == AND:
            return " ∧ ".join(_arg_text(a) for a in self.args)
        return f"{self.name}({','.join(str(a) for a in self.args)})"

    @property
    def arity(self) -> int:
        return len(self.args)


Term = Union[Constant, Variable, Predicate]


def _arg_text(term: Term) -> str:
    return str(term)


_REFERENCE_VARIABLE = re.compile(r"^[A-Z][0-9]*$")


def is_variable_name(name: str) -> bool:
    return name.startswith("?") or bool(_REFERENCE_VARIABLE.match(name))


def atom(name: str) -> Term:
    """A constant or a variable, by the written form of its name."""
    return Variable(name) if is_variable_name(name) else Constant(name)


def pred(name: str, *args: Term | str) -> Predicate:
    """Build a predicate; string arguments become atoms."""
    return Predicate(name, tuple(atom(a) if isinstance(a, str) else a for a in args))


def fact(name: str, *names: str) -> Predicate:
    """A predicate over constants named exactly as written (words, numbers, ""), none taken for a
    variable: a person's claim as the robot records it, sees(human,2,red_block)."""
    return Predicate(name, tuple(Constant(n) for n in names))


def conj(terms: Iterable[Term]) -> Term:
    """The conjunction of terms, flattened; one term stands alone."""
    flat: list[Term] = []
    for t in terms:
        flat.extend(conjuncts(t))
    return flat[0] if len(flat) == 1 else Predicate(AND, tuple(flat))


def conjuncts(term: Term) -> tuple[Term, ...]:
    if isinstance(term, Predicate) and term.name == AND:
        return term.args
    return (term,)


def substitute(term: Term, bindings: Mapping[str, Term]) -> Term:
    """Replace variables (by name) and constants (by name) found in `bindings`."""
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(substitute(a, bindings) for a in term.args))
    return bindings.get(term.name, term)


def atoms(term: Term) -> Iterator[Term]:
    """Constants and variables of a term, left to right, with repeats."""
    if isinstance(term, Predicate):
        for a in term.args:
            yield from atoms(a)
    else:
        yield term


def variables(term: Term) -> list[Variable]:
    """Distinct variables in order of first appearance."""
    seen: dict[str, Variable] = {}
    for a in atoms(term):
        if isinstance(a, Variable) and a.name not in seen:
            seen[a.name] = a
    return list(seen.values())


def match(pattern: Term, term: Term, bindings: Mapping[str, Term] | None = None) -> dict[str, Term] | None:
    """One-way unification: bind the pattern's variables so it equals `term`, or None."""
    out = dict(bindings or {})
    if isinstance(pattern, Variable):
        bound = out.get(pattern.name)
        if bound is None:
            out[pattern.name] = term
            return out
        return out if bound == term else None
    if isinstance(pattern, Constant):
        return out if pattern == term else None
    if not isinstance(term, Predicate) or term.name != pattern.name or term.arity != pattern.arity:
        return None
    for p, t in zip(pattern.args, term.args):
        result = match(p, t, out)
        if result is None:
            return None
        out = result
    return out
