"""A line that tells, then commands, with no stop between ("the cup is dirty put it on the plate"), or
commands, then says why ("grab the knife it is sharp") (issue 27 item 3; docs/language/clauses.md section
6): the command is done on what the telling named, the telling its reason, in one reply. Phrasings written
for this test (before the code), none taken from a corpus."""

from __future__ import annotations

import pytest

from engine.nlu.run_on_statements import marked
from tests.nlu import corpus


@pytest.mark.parametrize("text, primitive", [
    ("the knife is sharp put it on the plate", "placeObject:knife:plate"),
    ("the spoon is dirty point at it", "pointTo:spoon"),
    ("this cup looks empty grab it", "graspObject:cup"),
    ("point at the plate it is clean", "pointTo:plate"),
    ("grab the red block it is mine", "graspObject:red_block"),
])
def test_a_telling_run_into_a_command_is_the_command_done_in_one_reply(text, primitive):
    outcome = corpus.run_case(corpus.Case("run-on", text, "understood", (primitive,), ()))
    assert outcome.as_expected, (outcome.classes, outcome.replies, outcome.primitives)


@pytest.mark.parametrize("text", ["the cup is on the plate", "the block is to be put on the plate",
                                  "grab the cup that is red", "is it red", "the cup is put on the plate",
                                  "put it where it is"])
def test_a_line_that_is_no_run_on_is_left_as_said(text):
    assert marked(text) == text
