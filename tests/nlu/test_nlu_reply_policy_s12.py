"""Reply policies mended in the twelfth session (issue 27.7; docs/language/reply_policy.md). The
phrasings were written before the code, in words used nowhere in the corpus.

- A command understood without the words that describe its thing ("lift the cup in one swift go")
  is said as done only when the robot knows the action: an action it lacks gets the seed's one
  refusal, which it can then be taught from, not "I will pick up the cup ..." and then the refusal.
- A move of a thing the robot will not hold when the move starts gets the goal manager's one
  refusal, with no "I will move the cup down, taking 'beaker' to mean 'cup'." before it.
- The question about several commands, one part not followed, names what the robot would do in
  its own words ("Shall I grasp the blue block and put it?"), not the person's verbs.
- An answer to its own proposal that only points back ("yeah, that one") is a yes to it.
"""

from __future__ import annotations

import pytest

from schemas import events
from tests.nlu.corpus import Table, _NOTE, reply_class

# An untaught action with a description it does not follow: one refusal, the seed's.
UNKNOWN_ACTION_SET_ASIDE = [
    "lift the knife in one nimble swoop",
    "pick up the plate with the deftness of a surgeon",
    "lift the spoon in a single fluid motion",
    "pick up the red block in one brisk scoop",
    "lift the cup with the poise of a waiter",
    "lift the knife in one graceful sweep",
]
# A move or a release of a thing not in hand, with a word taken as another: one refusal.
NOT_IN_HAND = ["lower beaker", "lower teacup", "lower cleaver", "lower tablespoon", "release the teacup",
               "relinquish the knife"]
# After "Grab the mug." ("I do not see a mug. Do you mean the cup?"): answers that point back.
POINTED_BACK = ["Aye, that one.", "Yup, this one.", "Yep, that one please.", "Mm, this one.", "Exactly that one."]
# Several commands and a part not followed: (line, the robot's verb that must be asked, the person's
# verb that must not be).
SEVERAL_ASKED = [
    ("seize the knife and put it down blorptastic wumble", "grasp the", "seize"),
    ("take the red block and point at the plate gobbledy frumple", "grasp the", "take"),
    ("seize the spoon and look at the cup zibbly quonkus", "grasp the", "seize"),
    ("grip the blue block and put it down vorpishly glunk", "grasp the", "grip"),
    ("grip the plate and point at the spoon framble dorp", "grasp the", "grip"),
]


def _said(line: str, *before: str) -> tuple[list[str], list[str]]:
    table = Table.after(*before)
    mark = len(table.journal.entries)
    table.line(line)
    said = [e.record.text for e in table.journal.entries[mark:] if isinstance(e.record, events.Said)]
    return said, [reply_class(s) for s in said if not _NOTE.match(s)]


@pytest.mark.parametrize("line", UNKNOWN_ACTION_SET_ASIDE)
def test_an_action_it_lacks_with_words_set_aside_gets_the_one_refusal(line):
    said, classes = _said(line)
    assert classes == ["refused"], said
    assert not any(s.startswith("I will") for s in said), said


def test_a_known_action_with_words_set_aside_is_still_done_and_said():
    said, classes = _said("grasp the knife with tremendous finesse")
    assert set(classes) == {"understood"} and "leaving out" in said[0], said


@pytest.mark.parametrize("line, robot_words, person_verb", SEVERAL_ASKED)
def test_the_question_for_several_commands_is_in_the_robots_words(line, robot_words, person_verb):
    said, classes = _said(line)
    assert classes == ["question"], said
    shall = said[0].split("Shall I", 1)[-1]
    assert robot_words in shall and person_verb not in shall.split(), said


@pytest.mark.parametrize("line", NOT_IN_HAND)
def test_a_move_of_a_thing_not_in_hand_gets_the_one_refusal(line):
    said, classes = _said(line)
    assert classes == ["refused"] and "not holding" in said[0], said


def test_a_move_of_a_thing_taken_in_hand_first_is_still_said():
    said, classes = _said("grab the cup and lower the beaker")
    assert any("taking 'beaker' to mean 'cup'" in s for s in said), said


@pytest.mark.parametrize("line", POINTED_BACK)
def test_an_answer_pointing_back_is_a_yes_to_the_proposal(line):
    table = Table.after("Grab the mug.")
    mark = len(table.journal.entries)
    table.line(line)
    new = table.journal.entries[mark:]
    said = [e.record.text for e in new if isinstance(e.record, events.Said)]
    done = [(e.record.name, e.record.args) for e in new if isinstance(e.record, events.ActionRequested)]
    assert done == [("graspObject", ("cup",))] and {reply_class(s) for s in said} == {"understood"}, said


def test_an_answer_naming_another_thing_is_still_that_thing():
    table = Table.after("Grab the mug.")
    mark = len(table.journal.entries)
    table.line("No, the plate.")
    done = [e.record.args for e in table.journal.entries[mark:] if isinstance(e.record, events.ActionRequested)]
    assert done == [("plate",)]
