"""Replay: rebuild the projections, and check that the deciders decide the same again.

`check` feeds the journal's inputs, and only those, to a fresh engine, and compares every
record it journals with the original, byte for byte. Rejections made at acceptance (of
payloads that never became inputs) are carried over as they are, since no decider made them.
"""

from __future__ import annotations

from typing import NamedTuple

from engine import app
from engine.journal import Entry, MemoryJournal
from schemas import events


class Divergence(NamedTuple):
    seq: int
    original: str
    replayed: str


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
            return CheckResult(len(entries), fed, Divergence(original.seq, original.data.decode(errors="replace"),
                                                              "" if mine is None else f"{mine.seq}: {mine.data.decode(errors='replace')}"))
    if len(replayed) > len(entries):
        extra = replayed[len(entries)]
        return CheckResult(len(entries), fed, Divergence(extra.seq, "", extra.data.decode(errors="replace")))
    return CheckResult(len(entries), fed, None)
