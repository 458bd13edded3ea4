"""The robot's own sentences say a thing looked at with "at" and a direction without
("I have not looked the blue cup" was said; NOTE.md)."""

from __future__ import annotations

from hypothesis import given, strategies as st

from engine.goals import phrases
from tests.nlu.corpus import Table

THINGS = {"cup": "the blue cup", "plate": "the white plate", "knife": "the silver knife"}
DIRECTIONS = ("left", "right", "up", "down", "forward", "left_a_bit", "up_a_lot")


@given(st.sampled_from(sorted(THINGS)), st.sampled_from(DIRECTIONS))
def test_a_thing_is_looked_at_and_a_direction_is_not(thing, direction):
    describe = lambda value: THINGS.get(value, value.replace("_", " "))  # noqa: E731
    assert phrases.verb_phrase(describe, "look", [thing]) == f"look at {THINGS[thing]}"
    assert phrases.gerund_phrase(describe, "look", [thing]) == f"looking at {THINGS[thing]}"
    assert phrases.verb_phrase(describe, "look", [direction]) == f"look {direction.replace('_', ' ')}"


def test_what_it_did_and_did_not_look_at_is_said_with_at():
    table = Table.after("Look at the blue cup.", "Look left.")
    mark = len(table.journal.entries)
    for line in ("Did you look at the plate?", "What have you done?", "Why did you look at the cup?"):
        table.line(line)
    assert table.said(mark) == [
        "No, I have not looked at the white plate.",
        "So far I have looked at the blue cup and looked left.",
        "I looked at the blue cup because you asked me to, when you said 'Look at the blue cup'."]
