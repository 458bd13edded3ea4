"""A participle of a verb of grasping before a noun names what the robot holds ("the held object",
"the grabbed cup"; engine/nlu/lexicon.py `_add_held_participles`), and what the robot says of a
hand is its own or the person's as the robot speaks (engine/nlu/references.py)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from tests.nlu.corpus import Table

PARTICIPLES = ("held", "grabbed", "grasped", "gripped", "seized")


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(PARTICIPLES), st.sampled_from(("object", "cup", "thing")))
def test_a_participle_of_grasping_before_a_noun_is_what_the_robot_holds(participle, noun):
    result = parse(f"point at the {participle} {noun}", "human")
    assert result.ok and "holding(self,X)" in result.text_form, (participle, noun, result.text_form)


def test_the_held_object_is_the_one_in_the_hand():
    table = Table.after("Grab the cup.")
    mark = len(table.journal.entries)
    table.say("Point at the grasped object.")
    assert table.settle()
    assert table.requested(mark) == [("pointTo", ("cup",))]
    mark = len(table.journal.entries)
    table.say("Describe the held object.")
    assert table.settle()
    assert "I am holding it" in table.said(mark)[0], table.said(mark)


def test_the_robot_says_its_own_hand_as_its_own():
    table = Table()
    table.say("Grab the cup in your hand.")
    assert table.settle()
    assert table.said() == ["Sorry, I do not know what you mean: I see no cup in my hand."]
