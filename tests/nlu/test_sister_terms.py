"""A thing it lacks is asked about as one in sight only when the word may name it: a WordNet
sister term (another thing of one kind: "fork" and "spoon", both cutlery) is not the thing meant
("Find the fork." asked "Do you mean the spoon?"; NOTE.md), a near-synonym or a kind of it is."""

from __future__ import annotations

import pytest

from engine.language import meant_thing
from engine.nlu import wordnet
from tests.nlu.corpus import Table

KINDS = ("block", "cup", "knife", "plate", "spoon")


@pytest.mark.parametrize("noun, kind", [("fork", "spoon"), ("sword", "knife"), ("glass", "cup"), ("platter", "plate"),
                                        ("box", "cup"), ("bowl", "cup")])
def test_sister_terms_are_other_things_of_one_kind(noun, kind):
    assert wordnet.sister_terms(noun, kind)
    assert meant_thing.closest_kind(noun, KINDS) is None


@pytest.mark.parametrize("noun, kind", [("mug", "cup"), ("beaker", "cup"), ("teacup", "cup"), ("ladle", "spoon"),
                                        ("dagger", "knife"), ("dish", "plate")])
def test_a_near_synonym_or_a_kind_of_it_is_no_sister(noun, kind):
    assert not wordnet.sister_terms(noun, kind)
    assert meant_thing.closest_kind(noun, KINDS) == kind


def test_a_quantity_sense_makes_no_sisters():
    """'mugful' and 'cupful' are both containerfuls: only things made are compared."""
    assert not wordnet.sister_terms("mug", "cup")


def test_find_the_fork_says_it_sees_none_and_asks_nothing():
    table = Table()
    mark = len(table.journal.entries)
    table.line("Find the fork.")
    assert table.said(mark) == ["I could not find a fork."]
    assert table.line("Yes.")  # no question was pending: a yes does nothing with the spoon
    assert not [r for r in table.requested(mark) if "spoon" in r[1]]
