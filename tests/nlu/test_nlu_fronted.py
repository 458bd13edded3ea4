"""A direction or a place said before its verb (issue 27 item 3; docs/language/clauses.md section 2):
"over to your left turn", "now to your left go", "towards the east move": read as the verb phrase with
the direction after it. Phrasings written for this test (before the code), none taken from a corpus."""

from __future__ import annotations

import pytest

from tests.nlu.forms import form as _form
from engine.nlu.fronted_turns import turn_after
from tests.nlu import corpus


@pytest.mark.parametrize("said, plain", [
    ("over to your left turn", "turn to your left"),
    ("now to your left go", "go to your left"),
    ("towards the east move", "move east"),
    ("okay, to the right move the cup", "move the cup to the right"),
    ("alright to your right look", "look to your right"),
])
def test_a_direction_said_first_is_the_direction_of_the_verb_after_it(said, plain):
    assert _form(said) == _form(plain)


def test_a_fronted_move_of_the_robot_itself_is_refused_in_one_sentence():
    outcome = corpus.run_case(corpus.Case("fronted", "ok to your left move", "refused", (), ()))
    assert outcome.classes == ("refused",), outcome.replies


@pytest.mark.parametrize("text", ["to the left of the cup is the knife", "to your left is the plate",
                                  "to the right turn right"])
def test_words_that_are_no_fronted_direction_are_left_as_said(text):
    assert turn_after(text) == text
