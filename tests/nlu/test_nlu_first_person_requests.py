"""A thing asked for in the first person, as the users of a tabletop arm typed it ("can i get an apple",
"may i have the knife"; engine/nlu/utterances.py `as_asked_for`): handed over once handing over was
taught, as "give me the cup" is. Phrasings written for this test."""

from __future__ import annotations

import pytest

from tests.nlu.corpus import Table

TAUGHT = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
          "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.",
          "@human releaseObject knife")


@pytest.mark.parametrize("text", ["can i get the cup", "May I have the cup?", "could i have the cup please",
                                  "hi, can we get the cup"])
def test_a_thing_asked_for_in_the_first_person_is_handed_over(text):
    table = Table.after(*TAUGHT)
    mark = len(table.journal.entries)
    table.line(text)
    table.line("@human graspObject cup")
    assert [name for name, args in table.requested(mark) if args[:1] == ("cup",)] == \
        ["graspObject", "moveObject", "releaseObject"]


def test_can_i_have_a_look_hands_nothing_over():
    table = Table.after(*TAUGHT)
    mark = len(table.journal.entries)
    table.line("can i have a look")
    assert not table.requested(mark)


def test_can_i_have_a_thing_before_handing_over_is_taught_offers_the_grasp():
    table = Table()
    mark = len(table.journal.entries)
    assert table.line("can i have the knife")
    assert table.said(mark) == ["I have not learned to bring things to you yet. Shall I grasp the knife?"]
    assert table.requested(mark) == []
