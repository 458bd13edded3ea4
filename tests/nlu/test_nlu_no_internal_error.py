"""No utterance of any corpus meets a bug in the parser.

The parser never lets an exception out (the engine keeps running); the robot says the fault is its
own, not the person's words, and keeps what it had. A bug in our own code (a name renamed in one
module and not in the one that calls it) would still lower the share as expected: this test parses
every utterance of our corpus and of people's words for other robots, and fails on any result whose
error is the parser's own.
"""

from __future__ import annotations

from engine import nlu
from engine.nlu import parser
from schemas import events, inputs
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


def test_a_fault_in_the_parser_is_said_as_the_robots_own_and_loses_nothing(monkeypatch):
    table = corpus.Table()
    table.say("Grab the cup.")
    table.settle()
    grasped = table.requested()
    faulty = parser._parse_cached

    def fault_on_one_sentence(text, *args):
        if text.startswith("Wobble"):
            raise KeyError("a bug of ours")
        return faulty(text, *args)

    monkeypatch.setattr(parser, "_parse_cached", fault_on_one_sentence)
    since = len(table.said())
    table.say("Wobble the cup over there.")
    table.settle()
    reply = table.said()[since:]
    assert len(reply) == 1 and "fault of my own" in reply[0] and "KeyError" not in reply[0]
    table.say("Put it down.")
    table.settle()
    assert table.requested()[:len(grasped)] == grasped and len(table.requested()) > len(grasped)


def test_a_fault_in_deciding_is_said_as_the_robots_own_and_the_input_kept(monkeypatch):
    from engine.language import attention

    table = corpus.Table()
    since = len(table.journal.entries)

    def broken(*args):
        raise IndexError("a bug of ours")

    monkeypatch.setattr(attention, "only_called", broken)
    table.say("Grab the cup.")
    table.settle()
    new = table.journal.entries[since:]
    assert corpus.own_fault(new) == "internal decider error: IndexError: a bug of ours"
    said = [e.record.text for e in new if isinstance(e.record, events.Said)]
    assert len(said) == 1 and "fault of my own" in said[0] and "IndexError" not in said[0]
    assert any(isinstance(e.record, inputs.Input) and e.record.body.text == "Grab the cup." for e in new)
    assert not any(isinstance(e.record, events.InputRejected) for e in new)  # taken, and its fault said
