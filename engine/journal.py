"""The journal contract, and an in-memory journal used by tests and by `replay --check`.

A journal holds records in sequence order: accepted inputs and the events decided from them.
The MCAP journal (`replay.mcap_journal`) implements the same contract on disk.
"""

from __future__ import annotations

from typing import Iterator, Protocol

import msgspec

from schemas import codec, events, inputs


class Entry(msgspec.Struct, frozen=True, gc=False):  # a Struct: made per input, 6x cheaper than a NamedTuple
    seq: int
    time_ns: int
    record: inputs.Input | events.Base
    data: bytes  # the record's JSON: an input as it arrived, an event in its deterministic encoding

    @property
    def is_input(self) -> bool:
        return isinstance(self.record, inputs.Input)

    @property
    def topic(self) -> str:
        return topic_of(self.record)


def topic_of(record: inputs.Input | events.Base) -> str:
    if isinstance(record, inputs.Input):
        return f"in/{record.kind}"
    return f"events/{events.kind_of(record)}"


class Journal(Protocol):
    def append(self, entry: Entry) -> None: ...
    def extend(self, entries: list[Entry]) -> None: ...  # `append` each, in order (the list stays the caller's)
    def flush(self) -> None: ...
    def close(self) -> None: ...


class MemoryJournal:
    """Keeps entries in a list; `flush` and `close` do nothing."""

    def __init__(self) -> None:
        self.entries: list[Entry] = []

    def append(self, entry: Entry) -> None:
        self.entries.append(entry)

    def extend(self, entries: list[Entry]) -> None:
        self.entries.extend(entries)

    def flush(self) -> None:
        pass

    def close(self) -> None:
        pass

    def __iter__(self) -> Iterator[Entry]:
        return iter(self.entries)


def entry_for(seq: int, time_ns: int, record: inputs.Input | events.Base) -> Entry:
    return Entry(seq, time_ns, record, codec.encode(record))
