"""Reading a journal back, whole or damaged.

A file whose footer and summary are missing (a crash) is read record by record up to the
last complete one; a record that fails to decode is skipped and reported. Problems are
returned as `Damage` notes, never raised, so `teachbus replay` can explain them plainly.
"""

from __future__ import annotations

import os
import struct
from pathlib import Path
from typing import Iterator, NamedTuple

import msgspec
from mcap.exceptions import EndOfFile, McapError
from mcap.records import Channel, Footer, Message, Metadata
from mcap.stream_reader import StreamReader

from engine.journal import Entry
from replay.mcap_journal import segment_paths
from schemas import codec


class Damage(NamedTuple):
    path: str
    what: str
    dropped_bytes: int = 0


class JournalRead(NamedTuple):
    entries: list[Entry]
    damage: list[Damage]
    metadata: dict[str, str]


class JournalNotFound(FileNotFoundError):
    """Raised when the journal path names nothing: no file, or a directory without segments."""


class _CountingFile:
    """A read-only file wrapper that remembers how far the reader got."""

    def __init__(self, f) -> None:
        self._f = f
        self.position = 0

    def read(self, n: int = -1) -> bytes:
        data = self._f.read(n)
        self.position += len(data)
        return data

    def readable(self) -> bool:
        return True


def read_journal(path: Path | str) -> JournalRead:
    path = Path(path)
    if not path.exists():
        raise JournalNotFound(f"no journal at {path}")
    files = segment_paths(path)
    if not files:
        raise JournalNotFound(f"{path} holds no journal segments (segment-*.mcap)")
    entries: list[Entry] = []
    damage: list[Damage] = []
    metadata: dict[str, str] = {}
    for file in files:
        _read_segment(file, entries, damage, metadata)
    return JournalRead(entries, damage, metadata)


def iter_raw(path: Path | str) -> Iterator[Message]:
    """Every message of every segment, undecoded (for benchmarks and tools)."""
    for file in segment_paths(Path(path)):
        with open(file, "rb") as f:
            for record in StreamReader(f, skip_magic=False).records:
                if isinstance(record, Message):
                    yield record


def _read_segment(file: Path, entries: list[Entry], damage: list[Damage], metadata: dict[str, str]) -> None:
    size = os.path.getsize(file)
    if size == 0:
        damage.append(Damage(str(file), "the file is empty (the engine stopped before writing anything)"))
        return
    channels: dict[int, str] = {}
    complete = False
    with open(file, "rb") as raw:
        counted = _CountingFile(raw)
        last_good = 0
        try:
            for record in StreamReader(counted, skip_magic=False).records:
                last_good = counted.position
                if isinstance(record, Channel):
                    channels[record.id] = record.topic
                elif isinstance(record, Message):
                    _add_message(file, record, channels, entries, damage)
                elif isinstance(record, Metadata) and record.name == "teachbus":
                    metadata.update(record.metadata)
                elif isinstance(record, Footer):
                    complete = True
        except EndOfFile:
            pass  # a crash: the last record is cut short, or the file simply stops
        except (McapError, EOFError, ValueError, OSError, IndexError, KeyError, struct.error) as err:
            damage.append(Damage(str(file), f"unreadable from byte {last_good}: {str(err) or type(err).__name__}", size - last_good))
            return
    if not complete:
        damage.append(Damage(str(file), "the file ends without its summary (the engine stopped without closing it)", size - last_good))


def _add_message(file: Path, message: Message, channels: dict[int, str], entries: list[Entry], damage: list[Damage]) -> None:
    topic = channels.get(message.channel_id, "")
    try:
        record = codec.decode_input(message.data) if topic.startswith("in/") else codec.decode_event(message.data)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        damage.append(Damage(str(file), f"record {message.sequence} on {topic or '?'} does not decode ({err}); skipped", len(message.data)))
        return
    entries.append(Entry(message.sequence, message.log_time, record, bytes(message.data)))
