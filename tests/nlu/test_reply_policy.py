"""The reply policy (docs/language/reply_policy.md): a request said as a statement or a check is done, a request
that fails on what there is says it cannot in one sentence (never an answer to a question nobody asked), a
thing asked for once is done once, and a yes/no question about several things gets one answer. Phrasings written for this test, before the code, in words not used elsewhere."""

from __future__ import annotations

import pytest

from tests.nlu import corpus
from tests.nlu.corpus import Table

PASS_TAUGHT = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
               "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.",
               "@human releaseObject knife")


def _said(before: tuple[str, ...], text: str):
    table = Table()
    for line in before:
        assert table.line(line)
    mark = len(table.journal.entries)
    table.say(text)
    assert table.settle()
    return table.said(mark), table.requested(mark)


# --- a thing asked for once is done once ------------------------------------------------------------
@pytest.mark.parametrize("text, thing", [
    ("grab the cup and give it to me", "cup"),
    ("get the blue block and then hand it to me", "blue_block"),
    ("grasp the red block, then give it to me", "red_block"),
    ("take hold of the cup and pass it to me", "cup"),
    ("grab the knife and bring it to me", "knife"),
])
def test_a_grasp_before_a_learned_action_that_grasps_the_same_thing_is_done_once(text, thing):
    said, done = _said(PASS_TAUGHT, text)
    grasps = [args for name, args in done if name == "graspObject"]
    assert grasps == [(thing,)], (said, done)


@pytest.mark.parametrize("text", [
    "Put the cup on the plate. The cup should be on the plate.",
    "Place the red block on the plate, the red block should be on the plate.",
    "grab the cup. grab the cup.",
    "Point at the knife and point at the knife.",
    "Put the blue block on the plate. I want the blue block on the plate.",
])
def test_a_request_said_again_in_the_same_utterance_is_done_once(text):
    said, done = _said((), text)
    acted = [d for d in done if d[0] != "findObject"]
    assert len(acted) == 1, (said, done)


def test_a_move_asked_twice_with_again_is_done_twice():
    said, done = _said(("Grab the cup.",), "Move it up, then move it up again.")
    assert [name for name, _ in done].count("moveObject") == 2, (said, done)


# --- a request said as a wanted state is done, not checked ---------------------------------------------
@pytest.mark.parametrize("text, thing", [
    ("make sure the cup is on the plate", "cup"),
    ("Make sure that the red block is on the plate.", "red_block"),
    ("be sure the blue block ends up on the plate", "blue_block"),
    ("please make sure the knife is on the plate", "knife"),
    ("be certain that the cup sits on the plate", "cup"),
])
def test_make_sure_of_a_place_is_done(text, thing):
    said, done = _said((), text)
    assert ("placeObject", (thing, "plate")) in [(n, a[:2]) for n, a in done], (said, done)
    assert not any(s.startswith(("Yes", "No")) for s in said)


# --- a request that fails on what there is says it cannot ------------------------------------------------
@pytest.mark.parametrize("before, text", [
    ((), "Find the four spoons."),
    ((), "point at the three cups"),
    ((), "point at the blocks on the plate"),
    ((), "touch the two plates"),
    (("Find the cup.",), "grab the other cup"),
])
def test_a_request_that_fails_on_what_there_is_is_refused_in_one_sentence(before, text):
    said, done = _said(before, text)
    assert done == [] and len(said) == 1, said
    assert corpus.reply_class(said[0]) == "refused", said
    assert "I see" in said[0]  # what it sees, said as the reason


@pytest.mark.parametrize("text", ["Are there four spoons?", "Is there a spoon on the plate?"])
def test_a_question_that_fails_on_what_there_is_is_still_answered(text):
    said, _ = _said((), text)
    assert len(said) == 1 and corpus.reply_class(said[0]) == "answer", said


# --- a yes/no question about several things gets one answer ---------------------------------------------
@pytest.mark.parametrize("before, text, first", [
    ((), "are all the blocks blue?", "No"),
    ((), "are both blocks on the table?", "Yes"),
    (("Look at the blocks.",), "are they red?", "No"),
    ((), "is every block red?", "No"),
    ((), "are the blocks next to the plate?", "No"),
])
def test_a_yes_no_question_about_several_things_is_answered_once(before, text, first):
    said, done = _said(before, text)
    assert len(said) == 1 and said[0].startswith(first), said
    assert " it " not in f" {said[0]} ", said  # each thing named, not "it"


def test_the_one_answer_names_what_makes_it_no():
    said, _ = _said((), "are all the blocks blue?")
    assert "red block" in said[0], said


# --- a label of a kind not on the table is a claim, not a name ------------------------------------------
@pytest.mark.parametrize("text", [
    "Shelf C is the top left one",
    "drawer 4 is the bottom one",
    "bin x is the one on the right",
    "Cabinet D is the middle one",
    "tray 7 is the top right one",
])
def test_a_kinds_label_given_by_a_description_names_nothing_on_the_table(text):
    said, done = _said((), text)
    assert done == [] and len(said) == 1 and not said[0].startswith("I will call"), said


def test_a_name_given_by_a_description_still_names_the_thing():
    said, _ = _said((), "Rocky is the top right one")
    assert said[0].startswith("I will call the") and "'rocky'" in said[0], said
