"""`teachbus replay --check` says where today's decisions differ from the journal's: which
record, which field, the journal's value and today's; `--json` says the same as data."""

from __future__ import annotations

import importlib
import json

import msgspec

from engine.journal import Entry, entry_for
from replay.check import ABSENT, check, describe, field_differences
from schemas import events
from tests.replay.journals import decided_entries, write_journal

cli = importlib.import_module("engine.cli.main")


def _altered(entries: list[Entry], event_type: type, **changes) -> tuple[list[Entry], int]:
    """`entries` with the first `event_type` event changed; and its sequence number."""
    i = next(i for i, e in enumerate(entries) if type(e.record) is event_type)
    out = list(entries)
    out[i] = entry_for(entries[i].seq, entries[i].time_ns, msgspec.structs.replace(entries[i].record, **changes))
    return out, entries[i].seq


def test_nested_fields_are_named_by_their_path():
    old = {"active": {"stack": [{"phase": "run", "step": 2}]}, "gone": 1}
    new = {"active": {"stack": [{"phase": "done", "step": 2}, {"phase": "run"}]}, "new": True}
    assert list(field_differences(old, new)) == [
        ("active.stack[0].phase", "run", "done"), ("active.stack[1]", ABSENT, {"phase": "run"}),
        ("gone", 1, ABSENT), ("new", ABSENT, True)]
    assert list(field_differences({"n": 1}, {"n": True})) == [("n", 1, True)]


def test_a_changed_field_is_named_with_both_values():
    entries, seq = _altered(decided_entries(), events.ReferencesResolved, bindings={"X": "object_9"})
    d = check(entries, {}).divergence
    assert d.seq == seq and d.journal_topic == d.replayed_topic == "events/references_resolved"
    assert d.fields == ({"path": "bindings.X", "journal": "object_9", "replayed": "object_0"},)
    text = describe(d)
    assert text.splitlines() == [f"check: diverged at sequence number {seq} (events/references_resolved)",
                                 '  bindings.X: journal "object_9", today "object_0"']


def test_a_record_of_another_kind_is_said_so():
    entries = decided_entries()
    said = next(i for i, e in enumerate(entries) if type(e.record) is events.Said)
    failed = next(e for e in entries if type(e.record) is events.GoalFailed)
    entries[said] = entry_for(entries[said].seq, entries[said].time_ns, failed.record)
    text = describe(check(entries, {}).divergence)
    assert text == (f"check: diverged at sequence number {entries[said].seq}: "
                    "the journal has events/goal_failed, today decides events/said")


def test_a_journal_that_stops_early_or_goes_on_is_said_so():
    entries = decided_entries()
    assert "today decides events/said" in describe(check(entries[:-1], {}).divergence)
    extra = entry_for(entries[-1].seq + 1, entries[-1].time_ns, events.Said(cause=0, text="more", to="human"))
    assert "the journal has events/said; today decides nothing there" in describe(check(entries + [extra], {}).divergence)


def test_many_changed_fields_are_shown_in_a_few_lines():
    entries, _ = _altered(decided_entries(), events.ReferencesResolved,
                          bindings={f"V{i}": f"object_{i}" for i in range(30)})
    lines = describe(check(entries, {}).divergence).splitlines()
    assert len(lines) <= 10 and lines[-1].startswith("  ... and ") and lines[-1].endswith("more fields differ")


def test_the_command_prints_the_field_and_json_stays_data(tmp_path, capsys):
    entries, seq = _altered(decided_entries(), events.Said, text="Sure, here it is.")
    log = write_journal(tmp_path / "altered", entries)
    assert cli.main(["replay", str(log), "--check"]) == 1
    out = capsys.readouterr().out
    assert f"check: diverged at sequence number {seq} (events/said)" in out
    assert "  text: journal \"Sure, here it is.\", today \"Sorry, I don't know how to do that.\"" in out
    assert '{"kind"' not in out  # no raw JSON
    assert cli.main(["replay", str(log), "--check", "--json"]) == 1
    report = json.loads(capsys.readouterr().out)
    assert report["check"] == "diverged"
    divergence = report["divergence"]
    assert divergence["seq"] == seq and divergence["journal_topic"] == "events/said"
    assert divergence["fields"] == [{"path": "text", "journal": "Sure, here it is.",
                                     "replayed": "Sorry, I don't know how to do that."}]
    assert json.loads(divergence["original"])["text"] == "Sure, here it is."
