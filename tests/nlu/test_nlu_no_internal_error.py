"""No utterance of any corpus meets a bug in the parser.

The parser never lets an exception out (the engine keeps running), and the robot then says only
"Sorry, I did not understand that." A bug in our own code (a name renamed in one module and not in
the one that calls it) is thus heard as a sentence not understood; the share as expected falls,
but nothing says why. This test parses every utterance of our corpus and of people's words for
other robots, and fails on any result whose error is the parser's own.
"""

from __future__ import annotations

from engine import nlu
from tests.nlu import corpus
from tests.nlu.external import harness


def _every_utterance() -> list[str]:
    own = [c.text for c in corpus.load()]
    theirs = [c.said for c in harness.load()]
    return sorted(set(own) | set(theirs))


def test_no_utterance_of_any_corpus_meets_an_internal_parser_error():
    failed = [(text, r.error) for text in _every_utterance()
              if not (r := nlu.parse(text, "human")).ok and r.error.startswith("internal parser error")]
    assert not failed, "\n".join(f"{text!r}: {error}" for text, error in failed[:20])
