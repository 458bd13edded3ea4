"""Asking the robot to remember a thing, as the users of a tabletop arm typed it
(engine/language/remembering.py; docs/language/aalborg.md): the name given is the thing's name in any
later command, a name that is the thing's own kind is agreed with, no name given is said back, and a
memory verb taught as an action stays that action. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import remembering
from schemas import events
from tests.nlu.corpus import Table


def _named(table: Table, since: int) -> list[tuple[str, str]]:
    return [(r.name, r.entity) for r in table.records(events.ThingNamed, since)]


@pytest.mark.parametrize("text, name", [
    ("remember this thing, its called a frobnitz", "frobnitz"),
    ("please save this item as the quux", "quux"),
    ("store it in your memory, we call it a wibble", "wibble"),
    ("this is a blorp please remember it", "blorp"),
    ("learn green gadget", "green gadget"),
    ("ok look this shiny object here is called a zonk got it", "zonk"),
])
def test_a_thing_in_focus_remembered_with_a_name_is_called_by_it_afterwards(text, name):
    table = Table.after("Find the plate.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert _named(table, mark) == [(name, "plate")]
    assert table.said(mark) == [f"I will call the plate '{name}'."]
    mark = len(table.journal.entries)
    assert table.line(f"Grab the {name}.")
    assert table.requested(mark) == [("graspObject", ("plate",))]
    assert table.replays()


def test_what_is_said_of_its_looks_after_the_name_is_left_out_and_said():
    table = Table.after("Find the knife.")
    mark = len(table.journal.entries)
    table.line("remember this new object it is called a fancy tool its colour is green and it is 9cm long")
    assert _named(table, mark) == [("fancy tool", "knife")]
    [said] = table.said(mark)
    assert said.startswith("I will call the knife 'fancy tool'") and "I go by what I see" in said


@pytest.mark.parametrize("text", ["remember this object", "save it to your memory", "memorize this", "save"])
def test_remembering_with_no_name_names_nothing_and_asks_for_the_name(text):
    table = Table.after("Find the cup.")
    mark = len(table.journal.entries)
    table.line(text)
    assert not _named(table, mark) and not table.requested(mark)
    assert table.said(mark) == ["I know the cup already: I see it here. Tell me what to call it and I will use that name."]


@pytest.mark.parametrize("text, reply", [
    ("remember this object, it is a cup", "Yes, that is the cup; I know it already."),
    ("save this object as a plate", "No, that is the cup, not the plate."),
    ("this is a fork, remember it", "I know 'fork' as a word for other things, so I will not call the cup that."),
])
def test_a_name_the_robot_knows_as_a_kind_is_checked_not_taken(text, reply):
    table = Table.after("Find the cup.")
    mark = len(table.journal.entries)
    table.line(text)
    assert not _named(table, mark)
    assert table.said(mark) == [reply]


def test_a_thing_described_by_its_colour_is_the_one_named():
    table = Table()
    mark = len(table.journal.entries)
    table.line("i want you to save in your memory an object that is red and square and it is called a cubey")
    assert _named(table, mark) == [("cubey", "red_block")]


def test_a_memory_verb_taught_as_an_action_is_that_action():
    table = Table.after("I will teach you how to store the knife.", "Grab the knife.", "Release the knife.",
                        "That is how you store the knife.")
    mark = len(table.journal.entries)
    table.line("Store the cup.")
    assert not _named(table, mark)
    assert [name for name, _ in table.requested(mark)] == ["graspObject", "releaseObject"]


@pytest.mark.parametrize("text", ["store the cup on the plate", "store the cup", "save the knife", "remember how to pick up the cup", "keep the cup",
                                  "learn to stack the blocks", "remember the cup is red"])
def test_other_sentences_with_a_memory_verb_are_not_a_naming(text):
    assert remembering.recognise(text) is None


@settings(max_examples=200, deadline=None)
@given(st.text(alphabet="abcdefghijklmnopqrstuvwxyz ,.'’", max_size=60))
def test_recognising_never_raises_and_a_name_is_words_of_the_utterance(text):
    said = remembering.recognise("remember " + text)
    if said is not None:
        assert set(said.name.split()) <= set(remembering.normalised(text).split())
        assert len(said.name.split()) <= remembering.MAX_NAME_WORDS


@pytest.mark.parametrize("text, what", [
    ("Remember the current location as the starting location.", "the current location"),
    ("Remember the answer as the desired drink.", "the answer"),
    ("Please remember the answer as the recipient.", "the answer"),
])
def test_a_description_of_no_thing_here_names_nothing_in_a_lesson(text, what):
    """Rosie's lessons keep places and answers; "the ..." falls to the thing in focus (the cup the
    lesson is about, just grasped) only when it says object, item or thing."""
    table = Table.after("I will teach you how to tidy the cup.", "Grab the cup.")
    mark = len(table.journal.entries)
    table.line(text)
    assert not _named(table, mark)
    assert table.said(mark)[0] == f"Sorry, I cannot tell what to remember: I do not know what you mean by '{what}'."


def test_the_object_said_of_the_thing_in_focus_is_named():
    table = Table.after("Find the cup.")
    mark = len(table.journal.entries)
    table.line("remember the grey object as widget")
    assert _named(table, mark) == [("widget", "cup")]


@pytest.mark.parametrize("text", ["save this object", "robot save the object for future tasks", "save into your hard drive",
                                  "save the new item for later"])
def test_saving_a_thing_said_by_no_kind_or_into_a_store_is_remembering_it(text):
    table = Table.after("Find the plate.")
    mark = len(table.journal.entries)
    assert table.line(text)
    assert table.said(mark) == ["I know the plate already: I see it here. Tell me what to call it and I will use that name."]
