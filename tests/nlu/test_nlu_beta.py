"""The parser's beta-normal form (engine/nlu/beta.py) is NLTK's `simplify`, up to the names of
bound variables: on every derivation of real utterances and on random applications of the
lexicon's own meanings to one another."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from nltk.sem import logic as L

from engine.nlu import beta, parser, semantics
from engine.nlu.lexicon import load

_MEANINGS = sorted({str(t.semantics()) for tokens in load().entries.values() for t in tokens if t.semantics() is not None})


def _nltk_normal_form(e: L.Expression) -> L.Expression | None:
    """NLTK's own reduction, or None when it refuses or never ends (a random application may loop)."""
    try:
        return e.simplify()
    except (ValueError, RecursionError):
        return None


def _term(e: L.Expression):
    """The term the engine reads from a normal form (`semantics.to_term` reduces it again: a no-op)."""
    try:
        return semantics.to_term(e, "human")
    except semantics.SemanticsError:
        return "not a proposition"


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(st.sampled_from(_MEANINGS), st.booleans()), min_size=1, max_size=6))
def test_random_applications_of_the_lexicons_meanings_reduce_as_nltk_reduces_them(steps):
    e = L.Expression.fromstring(steps[0][0])
    for text, applied_to in steps[1:]:
        other = L.Expression.fromstring(text)
        e = L.ApplicationExpression(other, e) if applied_to else L.ApplicationExpression(e, other)
    expected = _nltk_normal_form(e)
    assume(expected is not None)
    ours = beta.normal_form(e)
    assert ours == expected  # NLTK's equality is equality up to the names of bound variables
    assert _term(ours) == _term(expected)


@pytest.mark.parametrize("text", [
    "Pick up the yellow block that is directly to the left of the blue block on the table.",
    "Point at the cup that is next to the plate that is on the left.",
    "Put the knife that you see on the plate next to the cup and then grab the red block.",
    "Look at the block closest to you that is not red.",
    "Is the knife next to the cup that is on the plate?",
    "Which block is on the plate?",
])
def test_every_derivation_of_an_utterance_reduces_as_nltk_reduces_it(monkeypatch, text):
    reduced, normal_form = [], beta.normal_form

    def both(e: L.Expression) -> L.Expression:
        ours, theirs = normal_form(e), e.simplify()
        assert ours == theirs
        reduced.append(e)
        return ours

    monkeypatch.setattr(beta, "normal_form", both)
    parser.clear_cache()
    assert parser.parse(text, "human").ok
    parser.clear_cache()
    assert reduced


def test_a_term_read_from_either_normal_form_is_the_same():
    e = L.Expression.fromstring(r"(\P.exists x.((block(x) & definite(x)) & P(x)))(\y.INSTRUCT(SPEAKER,self,grasp(self,y)))")
    assert _term(beta.normal_form(e)) == _term(e.simplify())
    assert str(_term(beta.normal_form(e))) == "INSTRUCT(human,self,grasp(self,X) ∧ block(X) ∧ definite(X))"


def test_a_lambda_left_unapplied_is_not_a_proposition():
    e = L.Expression.fromstring(r"(\P Q.P(Q))(\x.cup(x))")
    assert _term(beta.normal_form(e)) == "not a proposition"


def test_a_reduction_that_keeps_copying_is_refused():
    double = r"(\Y.(Y & Y))"
    e = L.Expression.fromstring("cup(a)")
    for _ in range(16):
        e = L.ApplicationExpression(L.Expression.fromstring(double), e)
    with pytest.raises(ValueError, match="Refusing to beta-reduce"):
        beta.normal_form(e)
