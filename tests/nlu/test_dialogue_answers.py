"""Answers about the world and the robot's own past (issue 27.3, the dialogue side), through the
dialogue subsystem's decider with the forms the parser writes (docs in /work/wt/NEWS-grammar.md):
statements agreed, corrected or taken as beliefs; yes/no and wh-questions judged by the models
a placement uses; "what have you done" and "why did you ..." from the recorded provenance."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from common.term_syntax import parse_term
from engine import world
from engine.dialogue import answers, memory, past, subsystem
from engine.goals import placing
from schemas import events
from schemas.commands import Command
from tests.nlu.corpus import Table

OBJECTS = ("blue_block", "cup", "knife", "plate", "red_block", "spoon")


def _ask(table: Table, command: str, act: str = "QUESTION") -> list:
    """What the dialogue subsystem decides for a command the language subsystem understood."""
    event = events.CommandUnderstood(cause=0, act=act, speaker="human", command=Command.of(parse_term(command)))
    return subsystem._answer(table.settings, table.engine.state, len(table.journal.entries), 0, event)


def _said(table: Table, command: str, act: str = "QUESTION") -> str:
    [said] = [e.text for e in _ask(table, command, act) if isinstance(e, events.Said)]
    return said


@pytest.fixture(scope="module")
def table() -> Table:
    return Table()


def _bodies(table: Table):
    w = table.engine.state[world.NAME]
    return placing.bodies(w.objects, w.agents, "self")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(OBJECTS), st.sampled_from(OBJECTS), st.sampled_from(placing.RELATIONS))
def test_a_yes_no_question_about_a_relation_says_what_the_placement_models_say(table, a, b, relation):
    if a == b:
        return
    holds = placing.holds(a, relation, b, _bodies(table), "human")
    said = _said(table, f"askIf(related({relation},{a},{b}))")
    assert said.startswith("Yes") == holds and said.startswith("No") == (not holds), said


@pytest.mark.parametrize("relation", placing.RELATIONS)
@pytest.mark.parametrize("reference", ["knife", "plate", "cup"])
def test_what_is_related_to_a_thing_names_exactly_the_things_the_relation_holds_for(table, relation, reference):
    said = _said(table, f"askRelated({relation},{reference})")
    w = table.engine.state[world.NAME]
    for oid in OBJECTS:
        if oid == reference:
            continue
        named = answers.View(w, table.engine.state["goals"], table.engine.state["language"], "human", "self",
                             "Simon").name(oid)
        assert (named in said.lower().split(" is ")[0].split(" are ")[0]) == placing.holds(oid, relation, reference,
                                                                                   _bodies(table), "human"), said


def test_statements_are_agreed_corrected_or_taken_as_beliefs_and_said_so(table):
    judged = {}
    for claim in ("hasProperty(cup,blue)", "hasProperty(cup,red)", "hasProperty(cup,clean)",
                  "related(left_of,cup,knife)", "related(on,cup,plate)", "holding(self,knife)"):
        [judgement, said] = _ask(table, f"claim({claim})", act="STATEMENT")
        judged[claim] = (judgement.judged, said.text)
    assert judged["hasProperty(cup,blue)"] == ("agreed", "Yes, the blue cup is blue.")
    assert judged["hasProperty(cup,red)"] == ("corrected", "No, it is blue.")
    assert judged["hasProperty(cup,clean)"] == (
        "believed", "I take your word for it that the blue cup is clean: I cannot see that for myself.")
    assert judged["related(left_of,cup,knife)"][0] == "agreed"
    assert judged["related(on,cup,plate)"] == (
        "corrected", "No, it is to the right of and in front of the white plate, as you see it.")
    assert judged["holding(self,knife)"] == ("corrected", "No, nobody is holding the silver knife.")


def test_a_claim_taken_as_a_belief_is_kept_and_answers_a_later_question(table):
    [judgement, _] = _ask(table, "claim(hasProperty(cup,clean))", act="STATEMENT")
    mem = memory.FOLDS[events.ClaimJudged](memory.initial(), 1, 0, judgement)
    state = table.engine.state
    view = answers.View(state[world.NAME], state["goals"], state["language"], "human", "self", "Simon", mem)
    assert answers.answer(parse_term("askIf(hasProperty(cup,clean))"), view) == (
        "You told me that the blue cup is clean; I cannot see it for myself.")
    assert answers.answer(parse_term("askIf(hasProperty(plate,clean))"), answers.View(
        state[world.NAME], state["goals"], state["language"], "human", "self", "Simon", mem)).startswith(
        "I cannot tell whether")


def test_counting_names_what_it_counts(table):
    assert _said(table, "askCount(block)") == "I see two blocks: the blue block and the red block."
    assert _said(table, "askCount(fork)") == "I see no forks."


@pytest.mark.parametrize("verb, expected", [("grasp the cup", "grasped the cup"), ("find it", "found it"),
                                            ("move it up", "moved it up"), ("grab it", "grabbed it"),
                                            ("carry it", "carried it"), ("release it", "released it"),
                                            ("pick up the cup", "picked up the cup"), ("look up", "looked up")])
def test_the_past_of_a_verb_phrase(verb, expected):
    assert past.past(verb) == expected


HAND_OVER_TAUGHT = ("I will teach you how to pass me the knife.", "Pick up the knife.",
                    "I will teach you how to pick up the knife.", "First, find it.", "Grasp the knife.", "Move it up.",
                    "That is how you pick up the knife.", "Look up.", "That's all.", "Release the knife.",
                    "Pass me the knife.")


def test_why_a_step_was_done_names_the_learned_actions_it_belongs_to_and_the_words_that_asked():
    table = Table.after(*HAND_OVER_TAUGHT)
    said = _said(table, "askWhy(graspObject(self,knife))")
    assert said == ("I grasped the silver knife as a step of how I pick up, as you taught me, which is a step of "
                    "how I pass; you asked me to pass you the silver knife, when you said 'Pass me the knife'.")
    assert _said(table, "askWhy(last)").startswith("I looked up as a step of how I pass")


def test_why_a_thing_was_put_down_says_it_was_to_free_the_hand():
    table = Table.after("Grab the knife.", "Grab the cup.")
    assert _said(table, "askWhy(releaseObject(self,knife))") == (
        "I released the silver knife to have my hand free: you asked me to take something else, and I have one hand.")
    assert _said(table, "askWhy(graspObject(self,cup))") == (
        "I grasped the blue cup because you asked me to, when you said 'Grab the cup'.")


def test_why_something_never_done_is_said_not_to_be_remembered(table):
    assert _said(table, "askWhy(pointTo(self,plate))") == "I do not remember that I pointed to the white plate."


def test_what_it_has_done_lists_its_goals_and_what_came_of_them():
    table = Table.after("Grab the spoon.", "Grab the knife.", "Move it up.")
    assert _said(table, "askDone") == (
        "So far I have tried to grasp the silver spoon, but could not, grasped the silver knife and moved the "
        "silver knife up.")
    assert _said(Table(), "askDone") == "I have not done anything yet."
