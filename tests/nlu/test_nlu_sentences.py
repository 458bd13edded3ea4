"""Several sentences in one utterance (issue 27.1, the commands family): where one ends, and each
decided as its own turn in order (engine/language/sentences.py, engine/language/decider.py)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import sentences
from schemas import events
from tests.nlu import corpus


@pytest.mark.parametrize("text, said", [
    ("Grab the knife. Put it on the plate.", ("Grab the knife.", "Put it on the plate.")),
    ("Look up! look down?", ("Look up!", "look down?")),
    ("find the cup; point at it", ("find the cup;", "point at it")),
    ("Grab the cup.\nLook left", ("Grab the cup.", "Look left")),
    ('Say "There is a fire." to the person. Then look up.', ('Say "There is a fire." to the person.', "Then look up.")),
    ("Ask Mr. Smith for the cup.", ("Ask Mr. Smith for the cup.",)),
    ("Move it 0.5 metres.", ("Move it 0.5 metres.",)),
    ("Grab the knife...", ("Grab the knife...",)),
    ("Grab the knife. . .", ("Grab the knife. . .",)),
    ("grab the knife and put it down", ("grab the knife and put it down",)),
])
def test_sentences_end_where_a_person_ends_them(text, said):
    assert sentences.split(text) == said


_WORD = st.text(alphabet="abcdefghij", min_size=1, max_size=6)
_SENTENCE = st.lists(_WORD, min_size=1, max_size=5).map(" ".join)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(_SENTENCE, st.sampled_from(".!?;")), min_size=1, max_size=sentences.MOST))
def test_sentences_split_are_the_sentences_said(said):
    text = " ".join(s + end for s, end in said)
    assert sentences.split(text) == tuple(s + end for s, end in said)


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=80))
def test_splitting_loses_no_word(text):
    """Whatever is typed, the sentences hold every word of it, in order, and never more than MOST."""
    out = sentences.split(text)
    assert " ".join(out).split() == text.split() or out == (text,)
    assert 1 <= len(out) <= sentences.MOST


@pytest.mark.parametrize("sentence, search", [
    ("There is a knife next to the plate.", "find a knife next to the plate"),
    ("there's a red block on the table", "find a red block on the table"),
    ("So there are two cups on the left!", "find two cups on the left"),
    ("The knife is on the plate.", None),
    ("Is there a knife?", None),
])
def test_a_sentence_that_presents_a_thing_looks_for_it(sentence, search):
    assert sentences.presented(sentence) == search


def test_a_statement_then_a_question_are_two_turns_each_answered():
    table = corpus.Table()
    mark = len(table.journal.entries)
    table.say("The knife is silver. Is the cup on the plate?")
    assert table.settle()
    parsed = [r.text for r in table.records(events.UtteranceParsed, mark)]
    assert parsed == ["The knife is silver.", "Is the cup on the plate?"]
    said = table.said(mark)
    assert len(said) == 2 and said[0].startswith("Yes") and said[1].startswith("No")
    assert table.replays()


def test_a_lesson_said_in_one_utterance_is_learned():
    table = corpus.Table()
    table.say("I will teach you how to raise the knife. Grab the knife. Move it up. That is how you raise the knife.")
    assert table.settle()
    learned = table.records(events.ActionLearned)
    assert [a.name for a in learned] == ["raise"]
    assert [s.definition.name for s in table.records(events.StepLearned)] == ["graspObject", "moveObject"]
    assert table.replays()


def test_commands_in_sentences_wait_for_the_answer_to_the_first():
    table = corpus.Table.after("Grab the block. Put it on the plate.")
    assert table.requested() == []
    mark = len(table.journal.entries)
    table.say("The blue one.")
    assert table.settle()
    assert [(n, a[0]) for n, a in table.requested(mark)] == [("graspObject", "blue_block"), ("placeObject", "blue_block")]


# --- places it is not in (engine/language/places.py) -------------------------------------------
@pytest.mark.parametrize("word, place", [
    ("kitchen", True), ("garage", True), ("hallway", True), ("office", True), ("city", True),
    ("drawer", False), ("door", False), ("shelf", False), ("lot", False), ("table", False), ("screen", False),
])
def test_a_place_is_a_room_a_building_a_passage_or_a_location(word, place):
    from engine.language import places

    assert places.is_place(word) is place


def test_a_place_named_keeps_the_words_before_it_that_name_it():
    from engine.language import places

    said = "Turn off the lights in the conference room."
    assert places.place_named(said, ["lights", "conference", "room"], "Simon") == "conference room"
    assert places.place_named(said, ["lights"], "Simon") is None
