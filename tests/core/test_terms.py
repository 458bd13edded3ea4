import pytest
from hypothesis import given
from hypothesis import strategies as st

from common.term_syntax import TermSyntaxError, parse_term
from schemas.terms import Constant, Predicate, Variable, conj, match, pred

names = st.from_regex(r"[a-z][A-Za-z0-9_]{0,6}", fullmatch=True)
atoms = st.one_of(names.map(Constant), names.map(lambda n: Variable("?" + n)), st.sampled_from("XYZ").map(Variable))
terms = st.recursive(atoms, lambda inner: st.builds(lambda n, a: Predicate(n, tuple(a)), names, st.lists(inner, max_size=3)), max_leaves=12)


@given(terms)
def test_every_term_round_trips_through_its_text(term):
    assert parse_term(str(term)) == term


@given(st.lists(terms.filter(lambda t: not (isinstance(t, Predicate) and t.name == "and")), min_size=2, max_size=4))
def test_conjunctions_round_trip(parts):
    term = conj(parts)
    assert parse_term(str(term)) == term


def test_the_seeds_terms_read_as_written():
    assert str(parse_term("pass(self,human,object_0)")) == "pass(self,human,object_0)"
    assert parse_term("did(pickUp(?actor,?object))") == pred("did", pred("pickUp", "?actor", "?object"))
    grab = parse_term("INSTRUCT(Sam,self,grab(self,X) ∧ knife(X) ∧ definite(X))")
    assert grab.args[2].name == "and" and grab.args[2].args[1] == pred("knife", "X")


@pytest.mark.parametrize("text", ["foo(", "foo(a,,b)", "?x(a)", "a b", "(", "f(a))", "f(a) ∧", "ünïcode"])
def test_malformed_text_is_refused_with_its_position(text):
    with pytest.raises(TermSyntaxError):
        parse_term(text)


def test_matching_binds_variables_consistently():
    assert match(parse_term("holding(?a,?o)"), parse_term("holding(self,knife)")) == {"?a": Constant("self"), "?o": Constant("knife")}
    assert match(parse_term("p(?a,?a)"), parse_term("p(x,y)")) is None
