"""A command said for a later time (engine/language/later.py): nothing is done, the robot says it
keeps no clock and proposes to do it now; a yes does it, a no leaves it; a place or a degree said
with "in" is no time."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.language import later
from tests.nlu.corpus import Table

TIMES = ("at 8:15", "at 5 pm", "at noon", "at midnight", "at six o'clock", "in five minutes", "after ten seconds",
         "in an hour", "in a while", "tomorrow", "tonight", "this afternoon", "on Monday", "next week", "later on")
COMMANDS = ("grab the cup", "point at the knife", "put the knife on the plate", "look at the red block")
NOT_TIMES = ("put the cup in the middle of the table", "move the knife a bit to the left", "put the knife in the cup",
             "grab the cup in front of you", "point at the block on the left", "move the cup in a bit")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(TIMES), st.sampled_from(COMMANDS), st.booleans())
def test_a_time_said_first_or_last_is_found_and_the_command_kept(time, command, first):
    said = f"{time.capitalize()}, {command}." if first else f"{command.capitalize()} {time}."
    assert later.said_for_later(said) is not None, said
    found_time, rest = later.said_for_later(said)
    assert found_time.lower() == time.lower() and command in rest.lower(), (said, found_time, rest)


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(NOT_TIMES))
def test_a_place_or_a_degree_is_no_time(command):
    assert later.said_for_later(f"{command.capitalize()}.") is None, command


def test_nothing_is_done_and_doing_it_now_is_proposed():
    table = Table()
    table.say("At 8:15, move the cup onto the plate.")
    assert table.settle()
    assert table.requested() == []
    assert table.said() == ["I cannot do that at 8:15: I keep no clock to act by. Shall I put the cup on the plate now?"]
    mark = len(table.journal.entries)
    table.say("Yes.")
    assert table.settle()
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))]
    assert table.replays()


def test_a_no_to_the_proposal_leaves_the_table_as_it_is():
    table = Table.after("Grab the red block tomorrow.")
    mark = len(table.journal.entries)
    table.say("No.")
    assert table.settle()
    assert table.requested(mark) == []


def test_an_action_it_has_not_got_is_refused_as_before_the_time():
    table = Table()
    table.say("After ten minutes, open the plate.")
    assert table.settle()
    assert table.requested() == [] and not table.said()[0].endswith("now?"), table.said()
