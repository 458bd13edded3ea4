"""Replay: rebuild the projections, and check that the deciders decide the same again.

`check` feeds the journal's inputs, and only those, to a fresh engine, and compares every
record it journals with the original, byte for byte. Rejections made at acceptance (of
payloads that never became inputs) are carried over as they are, since no decider made them.

The first difference is a `Divergence`: the record's sequence number and topic in the
journal and today, and, when both are the same kind of record, the fields that differ
(`describe` says it in a few lines; `Divergence._asdict()` is its JSON form).
"""

from __future__ import annotations

import json
from typing import Any, Iterator, NamedTuple

from engine import app
from engine.journal import Entry, MemoryJournal
from schemas import events

MAX_FIELDS_SHOWN = 8
MAX_VALUE_CHARS = 80
ABSENT = object()  # a field one of the two records does not have


class Divergence(NamedTuple):
    seq: int  # the journal's record there (today's, if the journal has none)
    original: str  # the journal's record, as JSON ("" if the journal ends before)
    replayed: str  # today's record, as JSON ("" if today decides nothing there)
    journal_topic: str = ""  # e.g. events/said
    replayed_topic: str = ""
    replayed_seq: int | None = None
    # {"path": "active.stack[0].phase", "journal": old, "replayed": new}; a side without the field has no key
    fields: tuple[dict, ...] = ()


class CheckResult(NamedTuple):
    records: int
    inputs: int
    divergence: Divergence | None


def _is_acceptance_rejection(entry: Entry) -> bool:
    return isinstance(entry.record, events.InputRejected) and entry.record.cause == 0


def check(entries: list[Entry], metadata: dict[str, str]) -> CheckResult:
    settings = app.settings_from_metadata(metadata)
    journal = MemoryJournal()
    engine = app.fresh_engine(settings, journal)
    fed = 0
    for entry in entries:
        if entry.is_input:
            engine.accept_input(entry.record, payload=entry.data)
            fed += 1
        elif _is_acceptance_rejection(entry):
            engine.replay_entry(entry)
    replayed = journal.entries
    for i, original in enumerate(entries):
        mine = replayed[i] if i < len(replayed) else None
        if mine is None or mine.seq != original.seq or mine.data != original.data:
            return CheckResult(len(entries), fed, divergence(original, mine))
    if len(replayed) > len(entries):
        return CheckResult(len(entries), fed, divergence(None, replayed[len(entries)]))
    return CheckResult(len(entries), fed, None)


# -- what differs ---------------------------------------------------------------------------


def divergence(original: Entry | None, mine: Entry | None) -> Divergence:
    """The difference between the journal's record and today's at the same place (one may be None)."""
    fields: tuple[dict, ...] = ()
    if original is not None and mine is not None and original.topic == mine.topic:
        fields = tuple(_field(path, old, new) for path, old, new in field_differences(_decoded(original), _decoded(mine)))
    return Divergence(
        seq=original.seq if original is not None else mine.seq,
        original=_text(original),
        replayed=_text(mine),
        journal_topic=original.topic if original is not None else "",
        replayed_topic=mine.topic if mine is not None else "",
        replayed_seq=mine.seq if mine is not None else None,
        fields=fields,
    )


def _field(path: str, old: Any, new: Any) -> dict:
    field = {"path": path, "journal": old, "replayed": new}
    return {k: v for k, v in field.items() if v is not ABSENT}


def _text(entry: Entry | None) -> str:
    return "" if entry is None else entry.data.decode(errors="replace")


def _decoded(entry: Entry) -> Any:
    """The record as JSON values, from its bytes as journaled (or as journaled today)."""
    try:
        return json.loads(entry.data)
    except ValueError:
        return entry.data.decode(errors="replace")


def field_differences(old: Any, new: Any, path: str = "") -> Iterator[tuple[str, Any, Any]]:
    """(path, old value, new value) of every leaf that differs; a missing field is `ABSENT`."""
    if isinstance(old, dict) and isinstance(new, dict):
        for key in [*old, *(k for k in new if k not in old)]:
            yield from field_differences(old.get(key, ABSENT), new.get(key, ABSENT), f"{path}.{key}" if path else key)
    elif isinstance(old, list) and isinstance(new, list):
        for i in range(max(len(old), len(new))):
            yield from field_differences(old[i] if i < len(old) else ABSENT, new[i] if i < len(new) else ABSENT,
                                         f"{path}[{i}]")
    elif type(old) is not type(new) or old != new:
        yield path or "(the whole record)", old, new


# -- saying it --------------------------------------------------------------------------------


def describe(d: Divergence) -> str:
    """A few lines for `teachbus replay --check`: which record, and what differs in it."""
    if not d.original:
        return f"check: diverged: after the journal's last record, today decides {d.replayed_topic} ({d.replayed_seq})"
    if not d.replayed:
        return f"check: diverged at sequence number {d.seq}: the journal has {d.journal_topic}; today decides nothing there"
    where = f"check: diverged at sequence number {d.seq}"
    if d.replayed_topic != d.journal_topic:
        return f"{where}: the journal has {d.journal_topic}, today decides {d.replayed_topic}"
    lines = [f"{where} ({d.journal_topic})"]
    if d.replayed_seq != d.seq:
        lines.append(f"  today this record has sequence number {d.replayed_seq}")
    for field in d.fields[:MAX_FIELDS_SHOWN]:
        lines.append(f"  {field['path']}: journal {_shown(field, 'journal')}, today {_shown(field, 'replayed')}")
    if len(d.fields) > MAX_FIELDS_SHOWN:
        lines.append(f"  ... and {len(d.fields) - MAX_FIELDS_SHOWN} more fields differ")
    if not d.fields and d.replayed_seq == d.seq:
        lines.append("  the same values, written differently:")
        lines.append(f"  journal: {_clipped(d.original)}")
        lines.append(f"  today:   {_clipped(d.replayed)}")
    return "\n".join(lines)


def _shown(field: dict, side: str) -> str:
    return _clipped(json.dumps(field[side], ensure_ascii=False)) if side in field else "(absent)"


def _clipped(text: str) -> str:
    return text if len(text) <= MAX_VALUE_CHARS else text[:MAX_VALUE_CHARS - 3] + "..."
