"""A house robot's commands said to an arm at one table (issue 27.1/27.4, the house family;
docs/language/words.md section 6): going, following, working a device and a room or a piece of a
house named where a place is said are refused in one sentence that says the command back and why,
nothing done and what is held kept; a run-on location clause modifies the noun phrase before it;
"get me X" hands it over; "check X" looks for it and "check if S" asks whether S; a description of
the place is taken as said."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import house
from engine.nlu import utterances
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table

HAND_OVER_TAUGHT = (
    "I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
    "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.", "@human releaseObject knife",
)


@pytest.mark.parametrize("said, reply", [
    ("Take the cup to the dining room.", "I cannot take the cup to the dining room: I am an arm at this table, "
                                          "not in the dining room."),
    ("please follow me to the table", "I cannot follow you to the table: I am an arm fixed to this table."),
    ("can you turn the shower on", "I cannot turn the shower on: I am an arm at this table, and there is no "
                                   "shower here."),
    ("Switch the lights off.", "I cannot switch the lights off: I am an arm at this table, and there are no "
                               "lights here."),
    ("Follow Ada into the hall.", "I cannot follow Ada into the hall: I am an arm fixed to this table."),
    ("Switch the fan off.", "I cannot switch the fan off: I am an arm at this table, and there is no fan here."),
])
def test_what_cannot_be_done_here_is_said_back_with_its_reason_and_nothing_is_done(said, reply):
    table = Table.after(said)
    assert table.said() == [reply]
    assert table.requested() == []


def test_a_destination_elsewhere_never_becomes_a_grasp_and_what_is_held_stays_held():
    table = Table.after("Grab the cup.")
    mark = len(table.journal.entries)
    table.line("Now bring it to the couch of the bedroom.")
    assert table.requested(mark) == []
    assert table.said(mark) == ["I cannot bring it to the couch of the bedroom: I am an arm at this table, "
                                "not in the bedroom."]
    assert any(f.name == "holding" for f in table.engine.state.world.facts)
    assert table.replays()


@pytest.mark.parametrize("said", ["Point at the plate, the cup and the lamp.", "Turn to your right.",
                                  "Stop the current action.", "Go ahead and find the plate.", "Move the cup forward."])
def test_a_house_word_or_a_verb_of_going_said_otherwise_is_left_to_the_rest(said):
    """A lamp among things pointed at, a look, a stop, an opener, a thing moved: not refused here."""
    assert house.refused(said, "Simon") is None


@pytest.mark.parametrize("said, things", [
    ("grab the cup it is on the table", ["cup"]),
    ("take the red block it's the one next to the plate", ["red_block"]),
    ("find the spoon i think it should be on the table", ["spoon"]),
])
def test_a_run_on_location_picks_the_thing_out_and_moves_nothing_there(said, things):
    table = Table.after(said)
    assert [args[0] for _, args in table.requested()] == things
    assert [name for name, _ in table.requested()] != ["placeObject"]


@pytest.mark.parametrize("said", ["get me my cup", "fetch me my cup it is on the table",
                                  "i need you to get me the cup it's on the table"])
def test_get_me_and_a_run_on_location_hand_the_thing_over(said):
    table = Table.after(*HAND_OVER_TAUGHT)
    mark = len(table.journal.entries)
    table.line(said)
    table.line("@human graspObject cup")  # the person takes it
    assert [name for name, _ in table.requested(mark)] == ["graspObject", "moveObject", "releaseObject"]
    assert table.requested(mark)[0][1][0] == "cup"


@pytest.mark.parametrize("said, primitive", [("check the cup", "findObject"), ("Inspect the plate please.", "findObject"),
                                              ("Have a look at the knife.", "look")])
def test_checking_a_thing_looks_for_it(said, primitive):
    assert [name for name, _ in Table.after(said).requested()] == [primitive]


@pytest.mark.parametrize("said, answer", [("Check if the cup is on the plate.", "No"),
                                          ("check whether the knife is on the table", "Yes"),
                                          ("Can you see if the blue block is red?", "No")])
def test_checking_whether_something_is_so_is_answered_as_the_question(said, answer):
    table = Table.after(said)
    assert table.requested() == []
    assert table.said()[0].startswith(answer)


@pytest.mark.parametrize("said, reply", [
    ("this is a bed room", "I take it that this is a bed room; I know only this table and what is on it."),
    ("you're in my kitchen", "I take it that I am in your kitchen; I know only this table and what is on it."),
])
def test_a_description_of_the_place_is_taken_as_said(said, reply):
    assert Table.after(said).said() == [reply]


VOCABULARY = ("grab", "the", "cup", "it", "is", "on", "table", "plate", "next", "to", "find", "spoon", "they", "are",
              "knife", "i", "think", "should", "be", "that", "one", "in", "kitchen", "and", "lying", "go", "follow",
              "me", "turn", "off", "light", "sink", "couch", ",", "check", "if", "bedroom", "this")


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(VOCABULARY), min_size=0, max_size=12))
def test_the_word_readings_never_fail_and_keep_the_words_they_do_not_change(ws):
    lexicon = load()
    joined = utterances.with_location_joined(list(ws), lexicon)
    assert joined == list(ws) or len(joined) <= len(ws) + 2
    if "it" not in ws and "they" not in ws:
        assert joined == list(ws)
    asked = utterances.as_yes_no_question(list(ws))
    assert sorted(asked) == sorted(ws) or asked[0] in utterances.COPULAS
    said = " ".join(ws)
    refusal = house.refused(said, "Simon")
    assert refusal is None or refusal.startswith("I cannot ")
    description = house.described(said, "Simon")
    assert description is None or description.startswith("I take it that ")
