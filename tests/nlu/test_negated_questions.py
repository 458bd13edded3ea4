"""Yes/no questions with a "not" after the subject ("Is the cup not on the table?", NOTE.md and the
README's limits): asked as the negation, answered from the world as its positive is, the other way
round, and saying what is so."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine import nlu
from tests.nlu.corpus import Table

THINGS = ("cup", "knife", "plate", "spoon", "red block", "blue block")
COLOURS = ("red", "blue", "white", "silver", "green")
PLACES = ("on the plate", "on the table", "in your hand", "next to the cup")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(THINGS), st.sampled_from(COLOURS + PLACES), st.sampled_from(("not", "no longer")))
def test_not_after_the_subject_asks_the_negation_of_the_question(thing, what, negation):
    asked = nlu.parse(f"Is the {thing} {what}?", "human", "Simon", ())
    negated = nlu.parse(f"Is the {thing} {negation} {what}?", "human", "Simon", ())
    assert asked.ok and negated.ok
    positive = str(asked.semantics)
    inner = positive[positive.index("askIf(") + len("askIf("):]
    assert str(negated.semantics) == positive.replace("askIf(" + inner, "askIf(negated(" + inner.replace(")", "))", 1), 1)


@pytest.fixture(scope="module")
def table() -> Table:
    return Table()


def _answer(table: Table, text: str) -> str:
    mark = len(table.journal.entries)
    table.line(text)
    [said] = table.said(mark)
    return said


@pytest.mark.parametrize("thing, what", [(t, w) for t in ("cup", "knife", "red block") for w in ("red", "blue", "on the plate",
                                                                                               "in your hand")])
def test_the_answer_is_the_positive_questions_the_other_way_round(table, thing, what):
    positive = _answer(table, f"Is the {thing} {what}?")
    negated = _answer(table, f"Is the {thing} not {what}?")
    assert positive.split(",")[0] in ("Yes", "No")
    assert negated.split(",")[0] == {"Yes": "No", "No": "Yes"}[positive.split(",")[0]]


def test_what_is_so_is_said(table):
    assert _answer(table, "Is the cup not blue?") == "No, the blue cup is blue."
    assert _answer(table, "Is the knife not on the plate?") == "Yes, the silver knife is not on the white plate."
