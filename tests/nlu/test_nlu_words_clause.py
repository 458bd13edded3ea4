"""The imperative clause as people give it (issue 27.1/27.3/27.4, sixth session; docs/language/words.md):
its empty edges (tags, closers, openers before a comma, the emphatic "do", asking for it now), manners
joined by "and", the goal of "to" decided by the goal's size, a thing taken off another, an unknown
noun among known ones set aside and said, one reply for "find me X" and "find X", and yes/no
questions of where a thing is, with an indefinite subject, or negated."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import destinations
from engine.nlu import parse, periphery
from tests.nlu.corpus import Table

COMMANDS = ("grab the knife", "point at the red block", "look at the cup", "find the plate", "look left",
            "put the cup on the plate")
EDGES = [f"{{}}, {' '.join(t)}" for t in periphery.TAGS] + [f"{{}} {' '.join(c)}" for c in periphery.CLOSERS] + \
    [f"{{}} {' '.join(n)}" for n in periphery.IMMEDIATELY] + \
    [f"{o}, {{}}" for o in sorted(periphery.COMMA_OPENERS)] + ["do {}", "please do {}"]


def _meaning(text: str):
    r = parse(text, "human")
    assert r.ok, (text, r.error)
    return r.parts or [r.semantics]


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(EDGES), st.sampled_from(COMMANDS))
def test_an_empty_edge_of_the_clause_leaves_the_command_it_frames(edge, command):
    said = parse(edge.format(command), "human")
    assert said.ok and (said.parts or [said.semantics]) == _meaning(command)
    assert said.ignored_words == []  # nothing said back as left out


@pytest.mark.parametrize("said", ["yes, it did", "no, the cup", "look right", "turn right", "right of the cup",
                                  "do not grab the knife", "do you see the plate"])
def test_words_that_mean_something_are_no_edge(said):
    assert periphery.without_edges(said.split(), lambda w: w in ("grab", "look", "turn")) == said.split()


@pytest.mark.parametrize("question, plain", [("isn't the cup blue", "is the cup blue"),
                                             ("aren't you holding the cup", "are you holding the cup"),
                                             ("wasn't the knife on the table", "was the knife on the table")])
def test_a_negative_yes_no_question_asks_what_the_plain_one_asks(question, plain):
    assert _meaning(question) == _meaning(plain)


@pytest.mark.parametrize("manners", ["slowly and carefully", "quickly but carefully", "very gently", "really slowly"])
def test_manners_joined_or_intensified_are_one_manner_left_out(manners):
    r = parse(f"point at the plate {manners}", "human")
    assert r.ok and r.ignored_words == [manners]


@pytest.mark.parametrize("support, thing, on", [((0.2, 0.2, 0.02), (0.05, 0.05, 0.05), True),
                                                ((0.08, 0.08, 0.09), (0.05, 0.05, 0.05), False),  # a cup: not flat
                                                ((0.04, 0.04, 0.01), (0.2, 0.02, 0.01), True),  # a knife across it
                                                ((0.03, 0.03, 0.01), (0.05, 0.05, 0.05), False)])  # too small
def test_a_thing_holds_another_up_when_it_is_flat_and_wide_enough(support, thing, on):
    assert destinations.holds_up(support, thing) is on


def _placed(said: str, *before: str):
    table = Table.after(*before)
    mark = len(table.journal.entries)
    table.line(said)
    return table.requested(mark), table.said(mark)


def test_to_a_plate_is_on_it_and_to_a_cup_is_next_to_it():
    assert _placed("Move the red block to the plate.")[0] == [("placeObject", ("red_block", "plate"))]
    assert _placed("Bring the knife over to the plate.")[0] == [("placeObject", ("knife", "plate"))]
    (name, (obj, where)), = _placed("Move the red block to the cup.")[0]
    assert (name, obj) == ("placeObject", "red_block") and where.startswith("xyz_")  # a point beside the cup


@pytest.mark.parametrize("said", ["Take the red block off the plate.", "Get the red block from the plate.",
                                  "Grab the red block off the plate.", "Snatch the red block from the plate."])
def test_a_thing_taken_off_another_is_grasped(said):
    assert _placed(said, "Put the red block on the plate.")[0] == [("graspObject", ("red_block",))]


def test_taken_from_a_person_it_stays_a_hand_over():
    assert destinations.taken_from(parse("take the cup from me", "human").semantics) == \
        parse("take the cup from me", "human").semantics


def test_an_unknown_noun_among_known_ones_is_set_aside_and_said_with_what_is_done():
    requested, said = _placed("Grab the stapler and the cup.")
    assert requested == [("graspObject", ("cup",))]
    assert said[0] == "I will grasp the cup, leaving out the stapler: I do not know what a stapler is."


@pytest.mark.parametrize("one, other", [("Find me the corkscrew.", "Find the corkscrew."),
                                        ("Find the corkscrew for me.", "Find the corkscrew."),
                                        ("Find me the knife.", "Find the knife.")])
def test_two_phrasings_of_one_request_get_one_reply(one, other):
    assert _placed(one) == _placed(other)


@pytest.mark.parametrize("asked, before, reply", [
    ("Is the cup on the table?", (), "Yes, the blue cup is in the middle of the table, straight in front of me."),
    ("Is the cup on the table?", ("Grab the cup.",), "No, I am holding it."),
    ("Is a block on the plate?", (), "No, I do not see a block on the white plate."),
    ("Is a block on the plate?", ("Put the red block on the plate.",), "Yes, the red block is on the white plate."),
    ("Is anything in your hand?", ("Grab the cup.",), "Yes, the blue cup is in my hand."),
])
def test_yes_no_questions_of_where_things_are_are_answered_from_the_world(asked, before, reply):
    assert _placed(asked, *before)[1] == [reply]
