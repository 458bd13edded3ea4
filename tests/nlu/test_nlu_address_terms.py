"""The words people call the robot by after a greeting (engine/nlu/address_terms.py): "hello boy",
"hi there my friend", "hello you" are greetings, a command after them is the command, and the same
words elsewhere keep their meaning. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import address_terms, parse
from engine.nlu.lexicon import load

TERMS = sorted(load().settings.vocatives)
GREETINGS = ["hello", "hi", "hey", "hi there", "good morning", "good evening", "howdy"]


def _form(text: str) -> str:
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    return r.text_form


@given(st.sampled_from(GREETINGS), st.sampled_from(TERMS), st.booleans())
def test_a_greeting_with_an_address_term_is_the_greeting(greeting, term, mine):
    said = f"{greeting} {'my ' if mine else ''}{term}"
    assert _form(said) == _form(greeting), said


@given(st.sampled_from(GREETINGS), st.sampled_from(TERMS),
       st.sampled_from(["point at the cup", "find the knife", "look up"]))
def test_a_command_after_a_greeting_and_an_address_term_is_the_command(greeting, term, command):
    assert _form(f"{greeting} {term} {command}") == _form(command)


def test_you_after_a_greeting_is_the_robot_only_when_nothing_follows():
    assert _form("hello you") == _form("hello")
    assert address_terms.without_address_terms("hello you have a cup".split(), frozenset(TERMS)) == \
        "hello you have a cup".split()


@pytest.mark.parametrize("text, word", [("point at the man", "man"), ("hand the cup to my friend", "friend"),
                                        ("point at the robot", "robot")])
def test_an_address_term_that_is_not_after_a_greeting_keeps_its_meaning(text, word):
    kept = address_terms.without_address_terms(text.split(), frozenset(TERMS))
    assert word in kept


def test_a_statement_after_a_greeting_and_a_term_is_the_statement():
    assert _form("hi bot there is a cup on the table") == _form("there is a cup on the table")


@pytest.mark.parametrize("text", ["hey how you doing", "how is it going today", "what's up", "hello mate how are things"])
def test_the_greeting_question_in_the_forms_people_type_is_asked(text):
    assert "howAreYou" in _form(text)


def test_a_word_people_call_the_robot_by_that_is_said_first_as_a_verb_is_the_verb():
    # "machine" and "man" address the robot ("hello machine") and are English verbs: said first and
    # followed by no comma and no verb of ours, they are the command's verb (found by the open-class
    # property, "machine through the doorway", after the address terms landed)
    for said, verb in (("machine along the table", "machine"), ("man the station", "man"),
                       ("machine through the doorway", "machine")):
        result = parse(said, "human")
        assert result.ok and verb in result.inferred_verbs, (said, result.error, result.text_form)
    for said in ("machine, look up", "machine grab the cup", "hello machine, point at the cup"):
        result = parse(said, "human")
        assert result.ok and not result.inferred_verbs, (said, result.text_form)
