"""The questions family of issue 27.3, fourth session: yes/no questions of the robot's past from
the journal ("did you ...?", "when did you ...?"), whether anything fits ("is there anything on the
plate?"), the table's parts as places, a question whose description fits nothing answered no, and
a person's narration or state answered in one sentence that says what was taken from it."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.dialogue import remarks, table_parts
from engine.nlu import parse
from tests.nlu.corpus import Table, reply_class

OBJECTS = {"blue block": "blue_block", "cup": "cup", "knife": "knife", "plate": "plate", "red block": "red_block",
           "spoon": "spoon"}
PARTS = {"in the middle of": "middle", "on the left side of": "left", "on the right side of": "right",
         "in the centre of": "middle"}


def _reply(table: Table, text: str) -> str:
    mark = len(table.journal.entries)
    table.line(text)
    [said] = table.said(mark)
    return said


@pytest.fixture(scope="module")
def grabbed() -> Table:
    return Table.after("Point at the plate.", "Grab the red block.")


@pytest.fixture(scope="module")
def table() -> Table:
    return Table()


def test_did_you_is_answered_from_what_was_done_and_the_words_it_was_asked_in(grabbed):
    assert _reply(grabbed, "Did you grab the red block?") == (
        "Yes, I grasped the red block, when you said 'Grab the red block'.")
    assert _reply(grabbed, "Have you pointed at the plate?").startswith("Yes, I pointed to the white plate")
    assert _reply(grabbed, "Did you grab the blue block?") == "No, I have not grasped the blue block."


def test_a_thing_done_otherwise_is_said_with_what_was_done_with_it(grabbed):
    said = _reply(grabbed, "Have you put the red block on the plate?")
    assert said.startswith("No, I have not put the red block on the white plate; I grasped the red block")


def test_a_failed_try_is_said_as_one():
    table = Table.after("Grab the spoon.")  # out of reach
    assert _reply(table, "Did you grab the spoon?").endswith(", but could not.")


def test_when_is_said_from_the_journal_time_and_the_words(grabbed):
    said = _reply(grabbed, "When did you point at the plate?")
    assert said.startswith("I pointed to the white plate ") and said.endswith("when you said 'Point at the plate'.")


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(sorted(PARTS)), st.sampled_from(sorted(OBJECTS)))
def test_a_part_of_the_table_is_judged_where_the_robot_says_the_thing_is(table, phrase, name):
    said = _reply(table, f"Is the {name} {phrase} the table?")
    view = _view(table)
    holds = table_parts.holds(view, PARTS[phrase], OBJECTS[name])
    assert said.startswith("Yes, " if holds else "No, "), said
    assert "table" not in said.split(",")[0] or holds  # never "I do not see a table"


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(sorted(PARTS)))
def test_what_is_in_a_part_of_the_table_names_exactly_the_things_there(table, phrase):
    said = _reply(table, f"What is {phrase} the table?")
    view = _view(table)
    for name, oid in OBJECTS.items():
        assert (view.name(oid) in said.lower()) == bool(table_parts.holds(view, PARTS[phrase], oid)), said


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(PARTS) + ["next to", "to the left of", "to the right of"]), st.sampled_from(sorted(OBJECTS)))
def test_the_table_as_a_landmark_is_rewritten_once_and_leaves_no_table_to_find(phrase, name):
    parsed = parse(f"is the {name} {phrase} the table", "human")
    assert parsed.ok
    placed = table_parts.as_place(parsed.semantics)
    assert "table(" not in str(placed)
    assert table_parts.as_place(placed) == placed


def test_is_there_anything_says_what_fits_or_no():
    table = Table.after("Put the blue block on the plate.")
    assert _reply(table, "Is there anything on the plate?") == "Yes, the blue block is on the white plate."
    assert _reply(table, "Is there something in your hand?").startswith("No, ")
    assert _reply(table, "Is there a spoon on the plate?") == "No, I see no spoon on the plate."


@pytest.mark.parametrize("text", ["Are there two red blocks?", "Is there a fork on the plate?",
                                  "Is there a green spoon next to the knife?"])
def test_a_question_whose_words_fit_nothing_is_answered_not_misunderstood(table, text):
    said = _reply(table, text)
    assert said.startswith("No, I see ") and reply_class(said) == "answer", said


def test_that_is_says_what_the_thing_in_focus_is():
    table = Table.after("Find the plate.")
    assert _reply(table, "That is white.") == "Yes, the white plate is white."
    assert _reply(table, "That's a spoon.") == "No, that is the white plate."


@pytest.mark.parametrize("text", ["Nice job.", "That looks good.", "You did a great job!", "It went well.",
                                  "Great effort.", "That was perfect."])
def test_praise_in_peoples_words_is_thanked(table, text):
    assert _reply(table, text) == "Thank you!"


SUBJECTS = ("I", "We", "My sister", "She", "Our neighbour", "They")
VERBS = ("painted", "visited", "forgot", "cleaned", "sold", "liked")
THINGS = ("the old fence", "a museum in Oslo", "the garden shed", "her umbrella", "that bicycle")


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(SUBJECTS), st.sampled_from(VERBS), st.sampled_from(THINGS), st.sampled_from(("", "Well, ", "So ")))
def test_narration_is_said_back_from_the_robots_side_never_as_words_not_understood(subject, verb, thing, opener):
    said = remarks.reply(f"{opener}{subject} {verb} {thing}.")
    assert said is not None and said.startswith("I take it that ") and f"{verb} {thing}" in said
    mine = {"I": "you", "We": "you", "My sister": "your sister", "Our neighbour": "your neighbour"}
    assert said.startswith(f"I take it that {mine.get(subject, subject.lower())} {verb}")


@pytest.mark.parametrize("text", ["I want you to frobnicate the cup.", "We need to zorb the plate.",
                                  "I will show you how to wibble.", "Grab the cup.", "That's y. But put it there."])
def test_a_request_or_a_command_is_no_remark(text):
    assert remarks.reply(text) is None


@pytest.mark.parametrize("text, said", [
    ("well I didn't see a whole lot of the house", "I take it that you did not see a whole lot of the house"),
    ("I am exhausted", "I take it that you are exhausted"),
    ("My friend made this plate for me", "I take it that your friend made this plate for you")])
def test_a_remark_gets_one_sentence_through_the_engine(table, text, said):
    reply = _reply(table, text)
    assert reply.startswith(said) and reply_class(reply) == "answer"


def _view(table: Table):
    from engine.dialogue import answers

    s = table.engine.state
    return answers.View(s.world, s.goals, s.language, "human", "self", "Simon")
