"""Stopping in people's words (issue 27 item 3; docs/language/clauses.md section 4): "stop current task
and reset", "halt everything", "cease what you are doing": one reply, the stop;
a reset after a stop is the stop itself, not a verb to teach. Phrasings written for this test (before
the code), none taken from a corpus."""

from __future__ import annotations

import pytest

from tests.nlu import corpus

BUSY = ("!Grab the cup.",)


@pytest.mark.parametrize("text", [
    "stop what you are doing and reset",
    "halt everything",
    "cease what you are doing",
    "cancel the task and reset yourself",
])
def test_a_stop_in_a_persons_words_stops_the_robot_in_one_reply(text):
    outcome = corpus.run_case(corpus.Case("control", text, "understood", (), BUSY))
    assert outcome.classes == ("understood",), outcome.replies
    assert outcome.replies[-1].startswith("Ok, I stopped"), outcome.replies


def test_abort_then_try_again_stops_and_does_the_stopped_action_again():
    outcome = corpus.run_case(corpus.Case("control", "abort, try again", "understood", (), BUSY))
    assert set(outcome.classes) == {"understood"} and outcome.replies[0].startswith("Ok, I stopped"), outcome.replies
    assert outcome.primitives[-1:] == ("graspObject",)
