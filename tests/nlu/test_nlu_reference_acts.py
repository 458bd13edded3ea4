"""Dialogue acts in people's words (issue 27.5/27.6), on the kinematic tabletop: a lesson ended
with no steps shown, a mistake said (and what instead), a thing said not to be needed, "stop ...
and do X instead" while an action runs, the role swap in the third person, and "take the cup to
me" as a hand-over once one is learned. Nothing taught is lost by any of them."""

from __future__ import annotations

import pytest

from schemas import events
from tests.nlu.corpus import Table

HAND_OVER = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
             "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.",
             "@human releaseObject knife")
PICK_UP = ("I will teach you how to pick up the knife.", "Grab the knife.", "Move it up.",
           "That is how you pick up the knife.", "Release the knife.")


def _said(table: Table, line: str) -> tuple[list[str], int]:
    mark = len(table.journal.entries)
    table.line(line)
    return table.said(mark), mark


@pytest.mark.parametrize("closing", ["OK, you're all done!", "Great, we are finished.", "The lesson is over.",
                                     "That's it.", "You got it."])
def test_a_lesson_shown_no_steps_ends_when_the_person_says_so_and_learns_nothing(closing):
    table = Table.after("I will teach you how to tidy the cup.")
    said, mark = _said(table, closing)
    assert said == ["Ok, I will not learn how to tidy: you have not shown me any steps."]
    assert table.engine.state["goals"].learning == ()
    assert [r.name for r in table.records(events.LearningAbandoned, mark)] == ["tidy"]
    assert not table.records(events.ActionLearned)
    assert table.replays()


def test_an_empty_lesson_that_would_replace_an_action_ends_and_keeps_the_action():
    table = Table.after(*PICK_UP, "I will teach you how to pick up the cup.")
    before = table.engine.state["goals"].scripts["pickUp"]
    table.line("We are done.")
    assert table.engine.state["goals"].scripts["pickUp"] == before


def test_a_lesson_with_steps_ended_in_people_words_is_learned():
    table = Table.after("I will teach you how to tidy the cup.", "Grab the cup.")
    said, _ = _said(table, "OK, you're finished!")
    assert [r.name for r in table.records(events.ActionLearned)] == ["tidy"]
    assert table.engine.state["goals"].learning == ()


@pytest.mark.parametrize("mistake", ["You made a mistake, try again.", "You got it wrong.", "That was not what I wanted.",
                                     "You grabbed the wrong one."])
def test_a_mistake_said_asks_what_instead_and_a_description_retargets_the_command(mistake):
    table = Table.after("Grab the red block.")
    said, _ = _said(table, mistake)
    assert said == ["Sorry. What should I do instead?"]
    mark = len(table.journal.entries)
    table.line("The blue one.")
    assert table.requested(mark) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]
    assert table.replays()


def test_a_no_to_what_instead_drops_the_question():
    table = Table.after("Grab the red block.", "You messed up.")
    said, mark = _said(table, "No.")
    assert said == ["Ok, I will leave it."] and not table.requested(mark)
    assert table.engine.state["language"].refs.pending is None


def test_a_mistake_said_while_teaching_takes_back_the_step_just_taught():
    table = Table.after("I will teach you how to tidy the cup.", "Grab the cup.", "Move it up.")
    steps = len(table.engine.state["goals"].learning[-1].steps)
    table.line("That was a mistake.")
    assert len(table.engine.state["goals"].learning[-1].steps) == steps - 1
    assert "moveObject(" in table.records(events.StepRetracted)[-1].step.text()


@pytest.mark.parametrize("line, thing", [("No, that is not needed.", "the cup"),
                                         ("That is not one of the objects needed.", "the cup"),
                                         ("The knife is not required.", "the knife")])
def test_a_thing_said_not_to_be_needed_is_answered_and_nothing_changes(line, thing):
    table = Table.after("Find the cup.")
    goals = len(table.records(events.GoalSubmitted))
    said, _ = _said(table, line)
    assert said == [f"Noted: I am not doing anything with {thing}."]
    assert len(table.records(events.GoalSubmitted)) == goals


def test_stop_and_something_else_instead_stops_the_action_and_keeps_the_lesson():
    table = Table.after(*PICK_UP, "!Grab the cup.")
    scripts = dict(table.engine.state["goals"].scripts)
    mark = len(table.journal.entries)
    table.line("Stop the current task and pick up a block instead.")
    assert table.records(events.GoalStopped, mark)
    assert [name for name, _ in table.requested(mark)][-2:] == ["graspObject", "moveObject"]
    assert table.engine.state["goals"].scripts == scripts
    assert table.replays()


@pytest.mark.parametrize("line", ["Take the cup to me.", "Carry the cup over to me.", "Bring the cup to Ada."])
def test_taking_a_thing_to_a_person_is_the_learned_hand_over(line):
    table = Table.after(*HAND_OVER)
    mark = len(table.journal.entries)
    table.line(line)
    [goal] = table.records(events.GoalSubmitted, mark)
    assert str(goal.goal).startswith("pass(self,human,")


def test_taking_a_thing_to_a_person_before_a_hand_over_is_learned_puts_it_next_to_them():
    table = Table()
    mark = len(table.journal.entries)
    table.line("Take the cup to me.")
    assert [name for name, _ in table.requested(mark)] == ["placeObject"]


@pytest.mark.parametrize("line", ["The human will hand you the cup.", "She is going to give you the cup.",
                                  "The person gives you the cup.", "He will give you the cup."])
def test_the_role_swap_in_the_third_person_is_the_persons_announced_hand_over(line):
    table = Table.after(*HAND_OVER)
    mark = len(table.journal.entries)
    table.line(line)
    [goal] = table.records(events.GoalSubmitted, mark)
    assert str(goal.goal).startswith("pass(human,self,") and goal.announce == "now"


def test_the_places_of_the_agents_are_never_journaled():
    table = Table.after("Point at the block closest to you.")
    memories = [r.memory for r in table.records(events.ReferencesResolved)]
    assert memories and all(m.places == () and m.percepts == () for m in memories)
    assert table.requested()[-1] == ("pointTo", ("red_block",))


@pytest.mark.parametrize("answer, grasped", [("The one closest to you.", "red_block"), ("The one on my left.", "red_block"),
                                             ("The one furthest from you.", "blue_block"),
                                             ("The one nearest to me.", "blue_block"),
                                             ("It is the blue one.", "blue_block"), ("It's the red one.", "red_block"),
                                             ("It's the one closest to me.", "blue_block")])
def test_an_answer_to_which_one_may_say_where_it_is_or_be_said_as_a_claim_about_it(answer, grasped):
    table = Table.after("Grab the block.")
    mark = len(table.journal.entries)
    table.line(answer)
    assert table.requested(mark) == [("graspObject", (grasped,))]


def test_it_is_a_description_said_with_nothing_asked_stays_a_claim():
    table = Table.after("Find the cup.")
    said, mark = _said(table, "It is a cup.")
    assert said == ["Yes, that is the blue cup."] and not table.requested(mark)  # checked against the world
