"""Corrections and the role swap in people's words (issue 27.6): the last reference replaced,
a direction corrected, a "no" to the robot's own question, and the other agent's hand-over
announced as people say it."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine import world
from engine.language import free_hand
from schemas import events
from tests.nlu.corpus import Table
from tests.nlu.test_nlu_lessons import HAND_OVER


def _requested(table: Table, line: str) -> list[tuple[str, tuple[str, ...]]]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.requested(mark)


@pytest.mark.parametrize("correction", ["No, I said the blue block.", "Not that one.", "The other one.",
                                        "The blue one instead.", "I wanted the blue one.", "Wrong one.",
                                        "No, grab the blue block.", "That's the wrong one."])
def test_a_correction_replaces_the_last_reference(correction):
    table = Table.after("Grab the red block.")
    assert _requested(table, correction) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]
    assert table.replays()


@pytest.mark.parametrize("correction, kept", [("I meant right.", ("look", ("right",))),
                                              ("No, I said right.", ("look", ("right",))),
                                              ("No, look up.", ("look", ("up",)))])
def test_a_correction_while_teaching_takes_the_wrong_step_back(correction, kept):
    table = Table.after("I will teach you how to nod.", "Look left.")
    assert _requested(table, correction) == [kept]
    table.line("That's all.")
    [step] = table.engine.state["goals"].scripts["nod"].body
    assert (step.name, step.values()[1:]) == (kept[0], kept[1])  # the args as terms (schema 8): their names


def test_no_to_the_robots_own_question_drops_it():
    table = Table.after("Grasp.")
    mark = len(table.journal.entries)
    table.line("No.")
    assert table.said(mark) == ["Ok, I will not grasp anything then."]
    assert table.engine.state["language"].refs.pending is None
    assert not _requested(table, "The knife.")


def _announced(table: Table, line: str) -> list[events.GoalSubmitted]:
    mark = len(table.journal.entries)
    table.line(line)
    return table.records(events.GoalSubmitted, mark)


@pytest.mark.parametrize("line", ["Let me give you the cup.", "Take the cup from me.", "I want to hand you the cup.",
                                  "Allow me to give you the cup.", "Receive the cup from me."])
def test_the_role_swap_in_peoples_words_is_the_persons_announced_hand_over(line):
    table = Table.after(*HAND_OVER)
    [goal] = _announced(table, line)
    assert str(goal.goal).startswith("pass(human,self,") and goal.announce == "now"


def test_here_take_it_is_the_hand_over_of_what_the_speaker_holds():
    table = Table.after(*HAND_OVER, "Point at the plate.", "@human graspObject cup")
    [goal] = _announced(table, "Here, take it.")
    assert str(goal.goal) == "pass(human,self,cup)" and goal.announce == "now"
    for line in ("@human moveObject cup forward", "@human releaseObject cup"):
        table.line(line)
    assert ("graspObject", ("cup",)) in table.requested()
    assert table.replays()


@given(st.sets(st.tuples(st.sampled_from(["holding", "touching", "visible"]), st.sampled_from(["self", "human", "ada"]),
                         st.sampled_from(["cup", "knife", "red_block"]))), st.sampled_from(["self", "human", "ada"]))
def test_what_is_held_read_from_the_facts_text_is_what_the_world_model_says(facts, agent):
    w = world.World(facts={f"{name}({a},{o})": "observed" for name, a, o in facts})
    assert free_hand.held(w, agent) == world.held_by(w, agent)
