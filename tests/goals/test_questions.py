"""Questions answered from the state in words (issue 17, point 1): who holds a thing, whether the
robot holds it, whether a thing of a kind is in sight ('is there a spoon?', an indefinite that
no reference stands for yet), never an id or a predicate."""

from __future__ import annotations

import re

from engine import app
from engine.settings import Settings
from replay.check import check
from schemas import events
from tests.nlu.corpus import Table


def _answers(table: Table, *questions: str) -> list[str]:
    out = []
    for question in questions:
        mark = len(table.journal.entries)
        table.line(question)
        said = [e.record.text for e in table.journal.entries[mark:] if isinstance(e.record, events.Said)]
        assert len(said) == 1, (question, said)
        out += said
    return out


def test_who_holds_a_thing_and_whether_the_robot_does():
    table = Table()
    table.line("Grab the cup.")
    assert _answers(table, "Who is holding the cup?", "Who has the knife?", "Are you holding the cup?",
                    "Do you have the knife?") == [
        "I am holding the blue cup.", "Nobody is holding the silver knife.", "Yes, I am holding the blue cup.",
        "No, I am not holding the silver knife."]
    assert check(table.journal.entries, app.settings_metadata(Settings())).divergence is None


def test_a_thing_asked_about_with_a_or_an_is_looked_for_by_its_words():
    table = Table()
    answers = _answers(table, "Is there a spoon?", "Is there a block?", "Tell me about a block.", "Is there a red cup?")
    assert answers[0] == "Yes, I see the silver spoon, on your side of the table, on my left."
    assert answers[1] == "Yes, I see the blue block and the red block."
    assert answers[2].startswith("The blue block is") and "The red block is" in answers[2]
    assert answers[3] == "I do not see a red cup, but I see a blue cup."
    for answer in answers:
        assert not re.search(r"object[ _]\d|\w\(", answer), answer


def test_a_learned_step_is_told_in_words_a_person_says():
    from engine.wording.generate import step_words

    assert step_words("look", ("?location",)) == "look at the thing"
    assert step_words("look", ("up",)) == "look up"
    assert step_words("look", ("the_blue_cup",)) == "look at the blue cup"
    assert step_words("moveObject", ("?object", "?direction")) == "move the object the way you say"
    assert step_words("graspObject", ("?var_0",)) == "grasp the thing"
