"""'Can you reach the spoon?' is answered by the check that refuses 'Grab the spoon.': the grasp's
own preconditions, observed by the world now (NOTE.md: it said "I think so" about the spoon out of
reach while the grasp was refused)."""

from __future__ import annotations

from schemas import events
from tests.nlu.corpus import Table


def _said(table: Table, text: str) -> tuple[list[str], list]:
    mark = len(table.journal.entries)
    table.line(text)
    return table.said(mark), table.journal.entries[mark:]


def test_out_of_reach_is_no_for_the_reason_the_grasp_is_refused():
    table = Table()
    asked, entries = _said(table, "Can you reach the spoon?")
    [refusal], _ = _said(table, "Grab the spoon.")
    assert asked == ["No, " + refusal]
    observed = [e.record for e in entries if isinstance(e.record, events.ObservationRequested)]
    assert [str(r.predicate) for r in observed] == ["reachable(self,spoon)"]
    assert not [e for e in entries if isinstance(e.record, events.ActionRequested)]
    assert table.replays()


def test_the_answer_follows_the_world_not_the_object():
    table = Table()
    assert _said(table, "Can you reach the knife?")[0] == ["Yes, I can grasp the knife."]
    table.line("@human placeObject spoon 0.55,0.15")  # the person puts it within the robot's reach
    assert _said(table, "Could you reach the spoon?")[0] == ["Yes, I can grasp the spoon."]
    assert table.said()[-1] != "Ok."  # a question: nothing to acknowledge


def test_the_check_is_not_among_what_the_robot_did():
    table = Table()
    _said(table, "Can you reach the cup?")
    assert _said(table, "What have you done?")[0] == ["I have not done anything yet."]
