"""One utterance that asks for several things says it will do all of them, in the order done
("Point at the blocks and the cup." announced only the blocks; NOTE.md)."""

from __future__ import annotations

import pytest

from tests.nlu.corpus import Table


def _heard(text: str) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    return table.said(mark), table.requested(mark)


@pytest.mark.parametrize("text, plan", [
    ("Point at the blocks and the cup.",
     "I will point to the blue block, then point to the red block, then point to the cup."),
    ("Point at the cup and the blocks.",
     "I will point to the cup, then point to the blue block, then point to the red block."),
    ("Find the blocks, then look at the plate.",
     "I will find the blue block, then find the red block, then look at the plate."),
])
def test_the_plan_names_every_goal_in_the_order_done(text, plan):
    said, requested = _heard(text)
    assert said[0] == plan and said.count(plan) == 1
    done = [args[0] for _, args in requested]
    named = [w for w in ("cup", "blue block", "red block", "plate") if w in plan]
    assert sorted(named, key=plan.index) == [w for w in (d.replace("_", " ") for d in done) if w in named]


def test_a_group_alone_keeps_its_own_plan():
    said, _ = _heard("Point at the blocks.")
    assert said[0] == "I will point to the blue block, then point to the red block."
