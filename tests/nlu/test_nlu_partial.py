"""Partial understanding (issue 27.4, the dialogue side): what is set aside without changing what
is done (a manner, an instrument phrase) is done without, and said; politeness is not said; a
quantified reference ("every block") is done for each."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from common.term_syntax import parse_term
from engine.language import quantified
from engine.wording import generate
from schemas import events
from tests.nlu.corpus import Table


@pytest.mark.parametrize("text, left_out", [("Please grab the knife gently.", "'gently'"),
                                            ("Kindly grab the knife slowly, please.", "'slowly'")])
def test_a_manner_is_left_out_and_said_and_politeness_is_not(text, left_out):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    said = table.said(mark)
    assert said[0] == f"I will grasp the knife, leaving out {left_out}: I don't know how to do it {left_out[1:-1]}."
    assert not any("please" in s.lower() or "kindly" in s.lower() for s in said)
    assert [r.name for r in table.records(events.ActionRequested, mark)] == ["graspObject"]


@pytest.mark.parametrize("phrase", ["with your left hand", "use your right arm to", "by closing your fingers"])
def test_a_phrase_set_aside_is_said_to_be_a_way_the_robot_does_not_know(phrase):
    said = generate.leaving_out("grasp the cup", "grasp", [], [], [phrase])
    assert said == f"I will grasp the cup, leaving out '{phrase}': I don't know how to do it that way."
    both = generate.leaving_out("grasp the cup", "grasp", [], ["gently"], [phrase])
    assert both.endswith("I don't know how to do it gently; I don't know how to do it that way.")


class _Resolution:
    def __init__(self, semantics, bindings, each):
        self.semantics, self.bindings, self.each = semantics, bindings, each


@given(st.lists(st.sampled_from(["object_0", "object_1", "object_2", "object_3"]), min_size=1, max_size=4, unique=True))
def test_a_quantified_command_is_done_once_for_each_referent_in_order(referents):
    semantics = parse_term(f"INSTRUCT(human,self,pointTo(self,{referents[0]}))")
    commands = quantified.for_each(_Resolution(semantics, {"X": referents[0]}, {"X": tuple(referents)}))
    assert [str(c) for c in commands] == [f"INSTRUCT(human,self,pointTo(self,{r}))" for r in referents]
    assert quantified.for_each(_Resolution(semantics, {"X": referents[0]}, {})) == [semantics]
