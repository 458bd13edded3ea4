"""The beta-normal form of a derivation's lambda semantics, by evaluation (normalisation by evaluation).

NLTK's `Expression.simplify` reduces by substitution: every beta step copies the body, checks
free variables for capture and counts the result's size, which made simplifying a long
description (several relative clauses, each a lambda over a lambda) the largest cost of a parse.
Here an expression is evaluated once in an environment (a lambda becomes a closure, applied
without copying), then read back as an NLTK expression, every binder under a fresh name, so no
substitution can capture a variable. The normal form is the same (it is unique up to the names of
bound variables, which `semantics.to_term` does not read); tests/nlu/test_beta.py checks it against
NLTK's on every corpus's derivations and on random ones.
"""

from __future__ import annotations

import functools

from nltk.sem import logic as L

#: The most subexpressions a normal form may have, NLTK's own bound on one reduction's result: a
#: lambda that copies its argument, applied again and again, grows exponentially.
MAX_NODES = L.MAX_SIMPLIFY_SIZE


class _Closure:
    """A lambda evaluated in an environment: applied by evaluating its body with the argument bound."""

    __slots__ = ("variable", "body", "env")

    def __init__(self, variable: L.Variable, body: L.Expression, env: dict) -> None:
        self.variable, self.body, self.env = variable, body, env


class _Normaliser:
    def __init__(self) -> None:
        self.named = 0  # fresh names given so far
        self.sizes: dict[int, int] = {}  # id of an expression made here -> its subexpressions, as a tree

    def evaluate(self, e: L.Expression, env: dict):
        """`e`'s value: a closure for a lambda, else an expression in normal form."""
        if isinstance(e, L.ApplicationExpression):
            function = self.evaluate(e.function, env)
            argument = self.evaluate(e.argument, env)
            if isinstance(function, _Closure):
                return self.evaluate(function.body, {**function.env, function.variable: argument})
            return self._node(L.ApplicationExpression(function, self.read_back(argument)))
        if isinstance(e, L.AbstractVariableExpression):
            return env.get(e.variable, e)
        if isinstance(e, L.LambdaExpression):
            return _Closure(e.variable, e.term, env)
        if isinstance(e, L.VariableBinderExpression):  # exists, all: under a fresh name
            fresh = self._fresh(e.variable)
            made = e.__class__(fresh.variable, self.read_back(self.evaluate(e.term, {**env, e.variable: fresh})))
            return self._node(made)
        if isinstance(e, L.BinaryExpression):  # and, or, ->, <->, =
            return self._node(e.__class__(self.read_back(self.evaluate(e.first, env)),
                                          self.read_back(self.evaluate(e.second, env))))
        if isinstance(e, L.NegatedExpression):
            return self._node(L.NegatedExpression(self.read_back(self.evaluate(e.term, env))))
        return e.simplify()  # a form the lexicon does not use: NLTK's own reduction

    def read_back(self, value) -> L.Expression:
        """A value as an expression: a closure becomes a lambda over a fresh variable."""
        if not isinstance(value, _Closure):
            return value
        fresh = self._fresh(value.variable)
        body = self.read_back(self.evaluate(value.body, {**value.env, value.variable: fresh}))
        return self._node(L.LambdaExpression(fresh.variable, body))

    def _fresh(self, variable: L.Variable) -> L.AbstractVariableExpression:
        """A variable of the same kind as `variable` (individual, function, event) that no input uses."""
        self.named += 1
        kind, prefix = _kind(variable.name)
        fresh = kind(L.Variable(f"{prefix}{900000 + self.named}"))
        self.sizes[id(fresh)] = 1  # made here: never counted with the size of one gone before it
        return fresh

    def _node(self, e: L.Expression) -> L.Expression:
        """`e`, made here, counted as the tree it stands for (values are shared, so a lambda that
        copies its argument makes a small graph of an exponentially large term)."""
        size = 1 + sum(self.sizes.get(id(child), 1) for child in _children(e))
        if size > MAX_NODES:
            raise ValueError(f"Refusing to beta-reduce: result exceeds {MAX_NODES} subexpressions")
        self.sizes[id(e)] = size
        return e


def _children(e: L.Expression) -> tuple[L.Expression, ...]:
    if isinstance(e, L.ApplicationExpression):
        return e.function, e.argument
    if isinstance(e, L.BinaryExpression):
        return e.first, e.second
    if isinstance(e, (L.VariableBinderExpression, L.NegatedExpression)):
        return (e.term,)
    return ()


@functools.lru_cache(maxsize=4096)
def _kind(name: str) -> tuple[type, str]:
    """The class of a variable named `name` and a prefix that names one of that class."""
    kind = L.VariableExpression(L.Variable(name)).__class__
    return kind, {L.IndividualVariableExpression: "z", L.FunctionVariableExpression: "P",
                  L.EventVariableExpression: "e"}.get(kind, "_nf")


def normal_form(e: L.Expression) -> L.Expression:
    """`e` beta-reduced throughout (under binders too), as `e.simplify()` but without its copies."""
    normaliser = _Normaliser()
    return normaliser.read_back(normaliser.evaluate(e, {}))
