"""A particle or a side is not a thing (engine/nlu/noun_phrases.py): "hand over the knife" is not
handing "the things above the knife", and "move the cup over to the left" is not a move next to
"the left one" (which was the cup itself: "I cannot put something next to itself")."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from tests.nlu.corpus import Table

VERBS = ("hand", "turn", "knock", "bring", "pass", "move", "push", "slide", "tip")
THINGS = ("the knife", "the cup", "the red block", "it", "the blocks", "the plate next to the cup")


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(THINGS))
def test_over_right_after_a_verb_is_its_particle_never_a_place_of_things(verb, thing):
    result = parse(f"{verb} over {thing}", "human")
    assert "related(above" not in (result.text_form or ""), (verb, thing, result.text_form)


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(("move", "push", "slide", "put")), st.sampled_from(THINGS[:4]),
       st.sampled_from(("over to the left", "over to the right", "to the left", "on the right", "in the middle")))
def test_a_side_after_a_preposition_is_a_place_never_a_thing(verb, thing, place):
    result = parse(f"{verb} {thing} {place}", "human")
    side = place.split()[-1]
    assert f"{side}(Y)" not in (result.text_form or ""), (verb, thing, place, result.text_form)


def test_the_robot_never_says_it_would_put_a_thing_by_itself_or_above_the_knife():
    for said, wrong in (("Move the cup over to the left.", "itself"), ("Move the plate over to the left.", "itself"),
                        ("Push the cup over to the right.", "itself"), ("Hand over the knife.", "above")):
        table = Table()
        table.say(said)
        assert table.settle()
        assert not any(wrong in s for s in table.said()), (said, table.said())


def test_a_colour_alone_is_still_the_thing_of_that_colour():
    table = Table()
    table.say("Take the red.")
    assert table.settle()
    assert table.requested() == [("graspObject", ("red_block",))]

