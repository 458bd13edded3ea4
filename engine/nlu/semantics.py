"""From NLTK logic expressions to `schemas.terms`, in the canonical form of parsed semantics.

Canonical form: ``ACT(speaker, self, core ∧ r1 ∧ r2 ...)`` where ``core`` is the single
first conjunct (the action, command or answer) and ``r1 ...`` are the reference
conjuncts: unary predicates over reference variables X, Y, Z, X2 ... (one per referring
expression, numbered in order of appearance) giving the referent's properties and one
givenness marker (inFocus, activated, familiar, definite, indefinite). Agents (I, me,
you) are not referring expressions here: they are the speaker's id and ``self``.
"""

from __future__ import annotations

from nltk.sem import logic as L

from engine.nlu import apart_from, beta, between_groups, partitives
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

SPEAKER = "SPEAKER"
ACTS = ("INSTRUCT", "STATEMENT", "REPLY", "QUESTION", "SOCIAL")
GIVENNESS = ("inFocus", "activated", "familiar", "definite", "indefinite")
_LETTERS = "XYZ"


class SemanticsError(ValueError):
    """The expression is not a complete proposition (an unapplied lambda, a stray variable)."""


def reference_variable(index: int) -> str:
    """The index-th reference variable name: X, Y, Z, X2, Y2, Z2, X3 ..."""
    letter, round_ = _LETTERS[index % 3], index // 3
    return letter if round_ == 0 else f"{letter}{round_ + 1}"


class _Converter:
    def __init__(self, speaker: str, vacuous: tuple[str, ...]) -> None:
        self.speaker = speaker
        self.vacuous = vacuous
        self.env: dict[str, str] = {}
        self.named = 0  # reference variables named so far (one bound name may stand for several, nested)
        self.refs: list[Term] = []

    def term(self, e: L.Expression) -> Term:
        if isinstance(e, L.ExistsExpression):
            name, outer = reference_variable(self.named), self.env.get(e.variable.name)
            self.named += 1
            self.env[e.variable.name] = name
            try:
                return self._exists_body(e.term)
            finally:
                if outer is not None:  # "of the blocks, grab the one ...": a group around the command
                    self.env[e.variable.name] = outer
        if isinstance(e, L.AndExpression):
            return conj([self.term(c) for c in _flatten(e)])
        if isinstance(e, L.ApplicationExpression):
            fn, args = e.uncurry()
            if not isinstance(fn, L.ConstantExpression):
                raise SemanticsError(f"'{e}' applies a variable, not a predicate")
            return Predicate(fn.variable.name, tuple(self.term(a) for a in args))
        if isinstance(e, L.AbstractVariableExpression):
            name = e.variable.name
            if name in self.env:
                return Variable(self.env[name])
            if isinstance(e, L.ConstantExpression):
                return Constant(self.speaker if name == SPEAKER else name)
            raise SemanticsError(f"'{name}' is left unbound in '{e}'")
        if isinstance(e, L.LambdaExpression):
            raise SemanticsError(f"'{e}' still expects an argument")
        raise SemanticsError(f"'{e}' is not a form the engine uses")

    def _exists_body(self, body: L.Expression) -> Term:
        if isinstance(body, L.AndExpression):
            for c in _flatten(body.first):
                ref = self.term(c)
                if not (isinstance(ref, Predicate) and ref.name in self.vacuous):
                    self.refs.append(ref)
            return self.term(body.second)
        return self.term(body)


def _flatten(e: L.Expression) -> list[L.Expression]:
    if isinstance(e, L.AndExpression):
        return _flatten(e.first) + _flatten(e.second)
    return [e]


def to_term(expr: L.Expression, speaker: str, vacuous: tuple[str, ...] = ()) -> Term:
    """Convert a sentence's NLTK semantics to a term with reference conjuncts after the core."""
    term = _with_references(expr, speaker, vacuous)
    if isinstance(term, Predicate) and term.name in ACTS and term.arity == 3:
        content = _groups_said(term.args[2])
        return term if content is term.args[2] else Predicate(term.name, (term.args[0], term.args[1], content))
    return _groups_said(term)


def _groups_said(content: Term) -> Term:
    """A noun's modifiers that name a group as people say them: "between two red blocks" (one group),
    "separated from the rest" (standing alone)."""
    return apart_from.alone_from_the_rest(between_groups.regrouped(content))


def _with_references(expr: L.Expression, speaker: str, vacuous: tuple[str, ...]) -> Term:
    c = _Converter(speaker, vacuous)
    top = c.term(beta.normal_form(expr))
    grouped = partitives.attached(top, c.refs)  # "Of the two cups nearest me, grab the one on the left."
    if grouped is not None:
        return grouped
    if isinstance(top, Predicate) and top.name in ACTS and top.arity == 3:
        return Predicate(top.name, (top.args[0], top.args[1], conj([top.args[2], *c.refs])))
    if c.refs:
        return conj([top, *c.refs])
    return top


#: Conjuncts that a noun's modifiers put on its referent: related(REL,X,Y) ("the spoon beside
#: the cup") and holding(AGENT,X) ("the one in your hand"); most(MEASURE,X,REF) ("the block
#: closest to you") and anchor(from,X,REF) ("the nearest cup to me"); part(SIDE,X,GROUP) ("the block
#: in the left half of the group") and around(REL,X,Y) ("the block that has two cups in front of it");
#: than(WORD,X,Y) ("taller than the cup"), row(WHICH,X,VIEWER) ("in the first row"), did(ACTION(AGENT,X))
#: ("the cup that you moved") and negated(C) ("not on the plate", "not red"): they pick
#: the referent, then go.
CONSTRAINTS = ("related", "holding", "most", "anchor", "part", "around", "than", "row")


def split_content(content: Term) -> tuple[Term, list[Predicate]]:
    """The core of an act's content and its reference conjuncts (constraints left out: `constraints`)."""
    parts = conjuncts(content)
    core, refs = parts[0], []
    rest: list[Term] = []
    for p in parts[1:]:
        if isinstance(p, Predicate) and p.arity == 1 and isinstance(p.args[0], Variable):
            refs.append(p)
        elif _property_said(p):  # "the ones that are blue": blue(X), as "the blue ones"
            refs.append(Predicate(str(p.args[1]), (p.args[0],)))
        elif not is_constraint(p):
            rest.append(p)
    return (conj([core, *rest]) if rest else core), refs


def _property_said(p: Term) -> bool:
    """hasProperty(X,blue) among a noun's conjuncts: a relative clause's property of the referent."""
    return (isinstance(p, Predicate) and p.name == "hasProperty" and p.arity == 2 and isinstance(p.args[0], Variable)
            and isinstance(p.args[1], Constant))


def is_constraint(p: Term) -> bool:
    if isinstance(p, Predicate) and p.name in ("negated", "did") and p.arity == 1:
        inner = p.args[0]
        return isinstance(inner, Predicate) and any(isinstance(a, Variable) for a in inner.args)
    return isinstance(p, Predicate) and p.name in CONSTRAINTS and any(isinstance(a, Variable) for a in p.args)


def constraints(content: Term) -> list[Predicate]:
    """The constraints among an act's reference conjuncts, in order."""
    return [p for p in conjuncts(content)[1:] if is_constraint(p)]  # type: ignore[misc]
