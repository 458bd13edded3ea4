"""Colloquial spellings of a verb and a pronoun (issue 27 item 3; docs/language/clauses.md section 3):
"gimme", "gimmie", "lemme", "ya", "wanna", "gotta" are the words they stand for. Phrasings written for
this test (before the code), none taken from a corpus."""

from __future__ import annotations

import pytest

from engine.nlu import parse
from tests.nlu.forms import form as _form


@pytest.mark.parametrize("said, plain", [
    ("gimme the spoon", "give me the spoon"),
    ("gimmie the cup", "give me the cup"),
    ("could ya pass me the plate", "could you pass me the plate"),
    ("can ya grab the cup", "can you grab the cup"),
    ("i wanna grab the knife", "i want to grab the knife"),
    ("ya gotta point at the bowl", "you have to point at the bowl"),
])
def test_a_colloquial_spelling_is_the_words_it_stands_for(said, plain):
    assert _form(said) == _form(plain)


def test_gimme_hands_the_thing_over_once_handing_over_is_known():
    r = parse("gimme that red block", "human")
    assert r.ok and "pass(self,human,X)" in r.text_form and not r.inferred_verbs
