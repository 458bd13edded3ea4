"""One thing among a group, as crowd-workers describe it for a table of many (docs/language/descriptions.md,
section 5): a group said after it with "of" (engine/nlu/of_a_group.py), a group said with more than the
table holds (references' landmark and looked-for counts), a group's things together, a side of the table
(engine/nlu/table_parts.py) and a dash before a command. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import sentences
from engine.nlu import parse
from engine.nlu.lexicon import load
from engine.nlu.of_a_group import as_among
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState
from tests.nlu.corpus import Table

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.2, 0.0, 0.25)
# Three blue blocks touching in a row across the robot's view, a fourth blue block far off to its left,
# one red block, a cup.
SCENE = [("blue_left", "block", "blue", (0.5, 0.06, 0.025)), ("blue_mid", "block", "blue", (0.5, 0.0, 0.025)),
         ("blue_right", "block", "blue", (0.5, -0.06, 0.025)), ("blue_far", "block", "blue", (0.7, 0.5, 0.025)),
         ("red", "block", "red", (0.35, -0.4, 0.025)), ("cup", "cup", "white", (0.35, 0.3, 0.045))]


def _state() -> ReferenceState:
    return observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)])


def _resolved(text: str):
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    state, res = resolve(_state(), r.semantics, "human")
    return state, res


def _picked(text: str) -> str:
    state, res = _resolved(text)
    assert res.status == "resolved", f"{text!r}: {res.status} {res.question} {res.reason}"
    first = str(res.semantics.args[2].args[1])
    return next(e.percept for e in state.entities if e.ref_id == first)


@pytest.mark.parametrize("said, read", [
    ("grab the middle one of the three blue blocks", "grab the middle one among the three blue blocks"),
    ("grab the block of those two that is closest to you", "grab the block among those that is closest to you"),
    ("pick up the middle of the three.", "pick up the middle one among them."),
    ("grab the closest of the cups", "grab the closest one among the cups"),
    ("Of the three blue blocks, pick the middle one of the three.", "Of the three blue blocks, pick the middle one."),
    ("grab the blue block that is the closest to you of the three blue blocks",
     "grab the blue block that is the closest to you among the three blue blocks"),
    ("pick the block in the middle of the five blue block cluster", "pick the block in the middle of the cluster of five blue blocks"),
    ("take the leftmost block of the two block group", "take the leftmost block among the group of two blocks"),
])
def test_a_group_said_after_with_of_is_read_as_among(said, read):
    assert as_among(load(), said) == read


@pytest.mark.parametrize("said", ["grab one of the blocks", "take the rest of the blocks", "grab the pile of red blocks",
                                  "grab the one in the middle of the three blue blocks", "move it to the left of the two blocks",
                                  "grab both of the cups", "grab the block on the left side of the blocks",
                                  "point at the end of the table", "put the cup in front of the blocks"])
def test_of_that_names_a_part_a_quantity_or_a_place_is_left_as_said(said):
    assert as_among(load(), said) == said


_WORDS = st.sampled_from(["grab", "the", "of", "one", "middle", "blue", "blocks", "three", "those", "2", "cup", "closest",
                          "rest", "side", "all", "to", "you", "in", "that", "is", ",", "cups", "table", "leftmost"])


@settings(max_examples=200, deadline=None)
@given(st.lists(_WORDS, min_size=1, max_size=12))
def test_the_reading_keeps_every_other_word_and_is_settled(ws):
    text = " ".join(ws)
    once = as_among(load(), text)
    assert as_among(load(), once) == once  # nothing left to read
    kept = [w for w in once.split() if w not in ("among", "one", "them")]
    assert all(w in ws for w in kept)  # only "of" and a group's number are ever replaced
    if " of " not in f" {text} ":
        assert once == text


def test_the_middle_one_of_a_group_is_the_middle_of_that_group():
    assert _picked("grab the middle one of the three touching blue blocks") == "blue_mid"
    assert _picked("grab the leftmost of the touching blue blocks") == "blue_left"


def test_one_picked_among_a_group_is_of_the_group_s_kind():
    assert _picked("grab the nearest one of the blue blocks") in {"blue_left", "blue_mid", "blue_right"}


def test_a_group_s_things_together_leave_out_one_standing_apart():
    assert _picked("grab the leftmost of the blue blocks") == "blue_far"
    assert _picked("of the three touching blue blocks, grab the left one") == "blue_left"


def test_a_thing_placed_by_a_group_said_with_more_than_there_are_is_taken_and_the_count_said():
    state, res = _resolved("grab the cup next to the two red blocks")
    assert res.status == "resolved"
    assert "only one red block, not two" in res.reason


def test_a_side_of_the_table_is_its_part():
    assert _picked("grab the block on the right hand side of the table") in {"red", "blue_right"}
    assert _picked("grab the cup on the left side of the table") == "cup"
    r = parse("put the cup on the left side of the plate", "human")
    assert "left_of" in str(r.semantics)  # beside a thing, not a part of it


def test_a_dash_before_a_command_ends_a_sentence():
    assert len(sentences.split("There are two cups on the left - grab the nearer one.")) == 2
    assert sentences.split("All blocks are the same colour - red") == ("All blocks are the same colour - red",)


def _session(*lines: str) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    t = Table()
    for line in lines[:-1]:
        t.say(line)
        t.settle()
    said, done = len(t.said()), len(t.requested())
    t.say(lines[-1])
    assert t.settle()
    return t.said()[said:], t.requested()[done:]


def test_a_group_presented_with_more_than_is_seen_is_looked_for_and_its_one_taken():
    replies, done = _session("There are three blue blocks on your left. Grab the middle one.")
    assert [name for name, _ in done] == ["findObject", "graspObject"]
    assert done[-1][1][0] == "blue_block"
    assert "only one blue block, not three" in replies[0]


def test_a_find_alone_with_a_wrong_count_is_refused_with_what_is_seen_and_nothing_done():
    replies, done = _session("Find the four spoons.")
    assert done == [] and replies == ["I cannot do that: I see only one spoon, not four."]


def test_the_grasp_by_a_miscounted_landmark_says_what_it_did_and_why():
    replies, done = _session("Grab the blue block behind the two red blocks.")
    assert done == [("graspObject", ("blue_block",))]
    assert replies[0].startswith("I will grasp the blue block") and "only one red block, not two" in replies[0]


def test_none_of_a_group_together_is_said():
    replies, done = _session("Point at the blocks that are touching each other.")
    assert done == [] and "no blocks together" in replies[0]


def test_related_to_both_of_two_things_is_one_thing_related_to_each():
    r = parse("grab the cup near both the knife and the plate", "human")
    assert r.ok and not r.parts  # one command, not a grasp of each
    assert str(r.semantics).count("graspObject") == 1
    assert _picked("grab the cup near both the red block and the blue block on the left") == "cup"
    both = parse("point at both the cup and the knife", "human")  # "both" of the objects themselves: each
    assert len(both.parts) == 2 and "knife" in str(both.parts[1])
