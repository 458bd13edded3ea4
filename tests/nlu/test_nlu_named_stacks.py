"""A stack of things named one by one (engine/language/named_stacks.py): "stack the red block and the
blue block" builds the stack from the first named up, each thing on the one named before it; one thing
stacked alone still asks where, and a group ("the two blocks") is stacked as before."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from tests.nlu.corpus import Table

THINGS = {"the red block": "red_block", "the blue block": "blue_block", "the plate": "plate"}


def _said(text: str) -> Table:
    table = Table()
    table.line(text)
    return table


@settings(max_examples=12, deadline=None)
@given(st.permutations(sorted(THINGS)), st.sampled_from([2, 3]), st.sampled_from(["Stack", "Stack up", "Please stack"]))
def test_each_thing_named_goes_on_the_one_named_before_it(order, n, verb):
    named = order[:n]
    listed = f"{named[0]} and {named[1]}" if n == 2 else f"{named[0]}, {named[1]} and {named[2]}"
    table = _said(f"{verb} {listed}.")
    ids = [THINGS[t] for t in named]
    assert table.requested() == [("placeObject", (above, below)) for below, above in zip(ids, ids[1:])], table.said()


def test_one_thing_stacked_alone_asks_where():
    table = _said("Stack the red block.")
    assert table.requested() == [] and table.said() == ["Where should I put the red block?"]


def test_a_group_is_stacked_as_a_group():
    assert _said("Stack the two blocks.").requested() == [("placeObject", ("red_block", "blue_block"))]
