"""A degree said after the particle "over" (issue 27 item 3; docs/language/clauses.md section 5): "move it
over a smidge to the right" is "move it a bit to the right". Phrasings written for this test (before the
code), none taken from a corpus."""

from __future__ import annotations

import pytest

from tests.nlu.forms import form as _form


@pytest.mark.parametrize("said, plain", [
    ("move it over a touch to the right", "move it a bit to the right"),
    ("push the cup over a tad to the left", "push the cup a bit to the left"),
    ("slide it over just a hair to the right", "slide it a bit to the right"),
    ("move the plate over a smidge towards me", "move the plate a bit towards me"),
    ("shift it over slightly to the left", "shift it a bit to the left"),
])
def test_over_before_a_degree_and_a_direction_is_the_move_by_that_degree(said, plain):
    assert _form(said) == _form(plain)
