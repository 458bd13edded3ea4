"""A goal as people state it (engine/language/goal_phrases.py): every shape of the subject before
the goal's clause is a goal, and a goal said to be kept is reached, the keeping said as left out."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.language import goal_phrases
from tests.nlu.corpus import Table

DETERMINERS = ("the", "my", "our", "its", "the task's", "this lesson's")
SINGLING = ("", "only ", "main ", "one ", "final ", "real ", "only real ")
NOUNS = ("goal", "aim", "objective", "target")
AFTER = ("", " of this task", " of the lesson", " of stowing the cup", " here", " now")
INTRO = ("that ", "for ", "")
CLAUSES = ("the cup is on the plate", "the knife is next to the cup", "you are not holding the cup")


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(DETERMINERS), st.sampled_from(SINGLING), st.sampled_from(NOUNS), st.sampled_from(AFTER),
       st.sampled_from(INTRO), st.sampled_from(CLAUSES), st.sampled_from((".", "", "!")))
def test_every_shape_of_the_goals_subject_gives_the_clause(determiner, singling, noun, after, intro, clause, end):
    said = f"{determiner} {singling}{noun}{after} is {intro}{clause}{end}".capitalize()
    match = goal_phrases.GOAL.match(said)
    assert match is not None and match["goal"] == clause, said


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(("the cup", "the red block")), st.sampled_from(("on the plate", "next to the knife")),
       st.sampled_from(("always {be} {place}", "{be} always {place}", "{be} {place} at all times",
                        "{be} {place} from now on", "stays {place}", "remains {place}")))
def test_a_kept_state_is_the_state_and_the_words_that_keep_it(thing, place, shape):
    clause = f"{thing} {shape.format(be='is', place=place)}"
    state, words = goal_phrases.kept(clause)
    assert state == f"{thing} is {place}", (clause, state)
    assert words and words in clause.lower(), (clause, words)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(CLAUSES))
def test_a_state_not_said_to_be_kept_is_as_said(clause):
    assert goal_phrases.kept(clause) == (clause, "")


def _in_a_lesson(text: str) -> tuple[Table, int]:
    table = Table.after("I will teach you how to stow the cup.")
    mark = len(table.journal.entries)
    table.say(text)
    assert table.settle()
    return table, mark


def test_the_only_goal_of_a_lesson_is_taught_as_its_step():
    table, mark = _in_a_lesson("The only goal is that the cup is on the plate.")
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))]
    assert table.said(mark) == ["Ok, each time I stow, I will see to it that the object is on the white plate."]


def test_a_goal_kept_always_is_reached_and_what_is_left_out_is_said():
    table, mark = _in_a_lesson("The only goal is that the cup is always on the plate.")
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))]
    assert table.said(mark)[0] == ("I will see to it each time I stow, leaving out 'always': "
                                   "I do not keep watching that it stays so.")
    table.line("That is how you stow the cup.")
    mark = len(table.journal.entries)
    table.say("Grab the knife.")
    assert table.settle()
    assert table.requested(mark) == [("graspObject", ("knife",))]  # the lesson closed: not a step of stowing


def test_a_goal_it_cannot_bring_about_is_still_refused_in_these_words():
    table, mark = _in_a_lesson("The main goal is that the cup is purple.")
    assert table.requested(mark) == []
    assert table.said(mark)[0].startswith("Sorry, I cannot make it so that the cup is purple")


def test_it_in_a_goal_under_a_condition_is_what_the_condition_is_about():
    table, mark = _in_a_lesson("If the red block is a block, then the main goal is that it is on the plate.")
    assert table.requested(mark) == [("placeObject", ("red_block", "plate"))]
    assert table.said(mark) == ["Ok, each time I stow, I will put the red block on the white plate when the red block is a block."]
