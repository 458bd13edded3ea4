"""The grammars of the tenth session's dialogue family (docs/language/dialogue.md, sections 5, 6 and 8):
a judgement of the last deed read by its parts (engine/language/judgements.py), what was meant instead,
a lesson's end as any declarative of completion (closings.py), and the person's hand-over in any person
and tense (giving.py). The wordings here are the mechanisms' own cases; the dialogue around them (what
the robot then does) is in tests/nlu/corpus.toml, groups "corrections s10: ...".
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import closings, correction_words, giving, judgements
from engine.nlu import lexicon, utterances


def said(text: str) -> list[str]:
    return [w for w in correction_words.said_words(text, "Simon") if w not in (".", "!", "?")]


@pytest.mark.parametrize("text, judged, kind", [
    ("that block is the incorrect choice", "thing", ("block",)),
    ("this isn't the block I was hoping for", "thing", ("block",)),
    ("that was never the one i wanted", "thing", ()),
    ("that one's no good", "thing", ()),
    ("you've lifted the wrong block", "thing", ("block",)),
    ("you grabbed the wrong one", "robot", ()),
    ("you misunderstood me", "robot", ()),
    ("you didn't do what I asked", "robot", ()),
    ("this was a blunder", "robot", ()),
    ("your action is incorrect", "robot", ()),
    ("that's the wrong place", "robot", ()),
    ("you got it wrong", "robot", ()),
])
def test_a_judgement_of_the_last_deed_is_read_by_its_parts(text, judged, kind):
    found = judgements.read(said(text))
    assert found is not None and found.length == len(said(text))
    assert (found.judged, found.kind) == (judged, kind)


@pytest.mark.parametrize("text", [
    "that is the cup", "that is right", "you did it", "that's the one", "grab the cup", "it is not on the plate",
    "the red block is on the plate", "that is not the cup", "you did great", "that is not needed", "that's exactly it",
])
def test_a_statement_that_judges_nothing_bad_is_no_judgement(text):
    assert judgements.read(said(text)) is None


def test_a_judgement_ends_where_its_predicate_ends():
    words = said("that's not it grab the cup")
    assert words[judgements.read(words).length:] == ["grab", "the", "cup"]


GOOD_PREDICATES = ["right", "correct", "the one i wanted", "what i asked for", "the block i meant", "it"]
BAD_PREDICATES = ["wrong", "incorrect", "a mistake", "the wrong one", "no good", "a bad choice"]
DEGREES = ["", "definitely ", "really ", "just ", "totally "]


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(["that is", "this was", "it is"]), st.sampled_from(DEGREES),
       st.sampled_from(GOOD_PREDICATES + BAD_PREDICATES))
def test_a_negation_turns_a_judgement(subject, degree, predicate):
    """Said plainly, only the bad predicates judge; negated ("not"), only the good ones do, whatever
    degree word is said beside the negation."""
    plain = judgements.read(said(f"{subject} {degree}{predicate}"))
    negated = judgements.read(said(f"{subject} {degree}not {predicate}"))
    bad = predicate in BAD_PREDICATES
    assert (plain is not None) == bad
    if predicate != "it" and predicate != "no good":
        assert (negated is not None) == (not bad)


@pytest.mark.parametrize("text, rest, polarity, action", [
    ("i would rather have the cup", ["the", "cup"], 1, False),
    ("it should have been the cup", ["the", "cup"], 1, False),
    ("i did not ask for the red block", ["the", "red", "block"], -1, False),
    ("i was hoping for the plate", ["the", "plate"], 1, False),
    ("i wanted you to grab it", ["grab", "it"], 1, True),
    ("you were supposed to grab it", ["grab", "it"], 1, True),
    ("i had in mind the plate", ["the", "plate"], 1, False),
])
def test_what_was_meant_is_read_by_its_parts(text, rest, polarity, action):
    words = said(text)
    found = judgements.meant(words)
    assert found is not None and (words[found.length:], found.polarity, found.action) == (rest, polarity, action)


def test_a_wish_with_a_modal_is_a_new_request_not_said_of_the_last_one():
    assert not judgements.meant(said("i would like my cup now")).back
    assert judgements.meant(said("i wanted my cup")).back


def closing_words(text: str) -> list[str]:
    return utterances.words(text, lexicon.load())


@pytest.mark.parametrize("text", [
    "we're all wrapped up here", "and that finishes the lesson", "you've now seen every step",
    "lesson's finished, well done", "I have nothing else to show you", "that's everything you need to know",
    "the clearing is complete", "okay, our lesson has ended", "that was the final part", "class dismissed",
    "That'll do.", "I guess that's everything.", "End of the demonstration.",
])
def test_a_declarative_of_completion_ends_a_lesson(text):
    assert closings.closes(closing_words(text))


@pytest.mark.parametrize("text", [
    "we are not done", "that is not all", "grab the cup", "that is the cup", "the end of the table",
    "I am done with the cup", "I will teach you how to", "That is how you", "you know the cup", "it is red",
])
def test_what_ends_nothing_is_no_closing(text):
    assert not closings.closes(closing_words(text))


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(["", "ok ", "great, ", "so ", "i think "]),
       st.sampled_from(["we are done", "the task is complete", "that is all", "you have learned it"]),
       st.sampled_from(["", " now", ", thanks", ", well done"]))
def test_openers_and_praise_beside_a_closing_change_nothing(opener, closing, closer):
    assert closings.closes(closing_words(opener + closing + closer))


AGENTS = (("ada", "human"),)


@pytest.mark.parametrize("text, meant", [
    ("i am passing the cup to you now", "i will hand you the cup"),
    ("you will be getting the cup from me", "i will hand you the cup"),
    ("you will receive the cup from ada", "ada will hand you the cup"),
    ("she gives you the cup", "ada will hand you the cup"),
    ("i am about to offer you the cup", "i will hand you the cup"),
    ("the cup is coming to you from me", "i will hand you the cup"),
    ("i will be the one giving you the cup", "i will hand you the cup"),
    ("can i hand the cup over to you", "i will hand you the cup"),
    ("let me pass you the knife", "i will hand you the knife"),
    ("grab the cup from me", "i will hand you the cup"),
])
def test_the_person_as_giver_and_the_robot_as_receiver_is_a_hand_over(text, meant):
    assert giving.reworded(text.split(), AGENTS) == meant


@pytest.mark.parametrize("text", [
    "i will not give you the cup", "you take the cup", "give me the cup", "hand the cup to ada", "the cup is on the plate",
    "i am holding the cup",
])
def test_no_hand_over_to_the_robot_is_read_where_none_is_said(text):
    assert giving.reworded(text.split(), AGENTS) is None
