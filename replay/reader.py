"""Reading a journal back, whole or damaged.

A file whose footer and summary are missing (a crash) is read record by record up to the
last complete one; a record that fails to decode is skipped and reported. Problems are
returned as `Damage` notes, never raised, so `teachbus replay` can explain them plainly.
A journal written with another schema version is refused (`JournalVersionMismatch`): its
records mean something else than this code's.

A record's sequence number is its message's `publish_time` (64 bits; the MCAP `sequence`
field holds only its low 32 bits, see `replay.mcap_journal`).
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

from engine.fold import gc_paused
from engine.journal import Entry
from replay.mcap_journal import METADATA_NAME, SCHEMA_VERSION_KEY, segment_paths
from schemas import SCHEMA_VERSION, codec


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


class JournalVersionMismatch(Exception):
    """Raised when the journal was written with a schema version other than this code's."""

    def __init__(self, path: Path, found: str) -> None:
        super().__init__(f"{path} was written with schema version {found}; this teachbus reads version "
                         f"{SCHEMA_VERSION} (re-record the session, or use the teachbus version that wrote it)")
        self.path, self.found = path, found


def check_schema_version(path: Path, metadata: dict[str, str]) -> None:
    """Refuse a segment whose metadata names another schema version (none named: accepted,
    as a damaged segment may have lost its metadata)."""
    found = metadata.get(SCHEMA_VERSION_KEY)
    if found is not None and found.strip() != str(SCHEMA_VERSION):
        raise JournalVersionMismatch(path, found)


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
    with gc_paused():
        for file in files:
            segment_metadata: dict[str, str] = {}
            _read_segment(file, entries, damage, segment_metadata)
            check_schema_version(path, segment_metadata)
            metadata.update(segment_metadata)
    return JournalRead(entries, damage, metadata)


def check_journal_version(path: Path | str) -> None:
    """Raise `JournalVersionMismatch` if a segment of the journal at `path` was written with
    another schema version; reads only each segment's metadata (before its first message)."""
    path = Path(path)
    for file in segment_paths(path) if path.exists() else []:
        check_schema_version(path, _leading_metadata(file.read_bytes()))


def _leading_metadata(data: bytes) -> dict[str, str]:
    """The `teachbus` metadata of an unchunked segment, if it comes before the first message."""
    pos = len(MAGIC) if data[:len(MAGIC)] == MAGIC else len(data)
    try:
        while pos + 9 <= len(data):
            opcode, length = _RECORD_HEAD.unpack_from(data, pos)
            if opcode in (OP_MESSAGE, OP_CHUNK):
                break
            if opcode == OP_METADATA:
                name, after = _string(data, pos + 9)
                if name == METADATA_NAME:
                    return _string_map(data, after)
            pos += 9 + length
    except (struct.error, UnicodeDecodeError):
        pass  # damaged: `read_journal` says how
    return {}


def iter_raw(path: Path | str) -> Iterator[Message]:
    """Every message of every segment, undecoded (for benchmarks and tools)."""
    for file in segment_paths(Path(path)):
        with open(file, "rb") as f:
            for record in StreamReader(f, skip_magic=False).records:
                if isinstance(record, Message):
                    yield record


MAGIC = b"\x89MCAP0\r\n"
_RECORD_HEAD = struct.Struct("<BQ")
_MESSAGE_HEAD = struct.Struct("<HIQQ")  # channel, sequence (low 32 bits of the seq), log_time, publish_time (the seq)
_U16 = struct.Struct("<H")
_U32 = struct.Struct("<I")  # MCAP's string and map length prefixes
OP_FOOTER, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_METADATA = 0x02, 0x04, 0x05, 0x06, 0x0C


def _read_segment(file: Path, entries: list[Entry], damage: list[Damage], metadata: dict[str, str]) -> None:
    size = os.path.getsize(file)
    if size == 0:
        damage.append(Damage(str(file), "the file is empty (the engine stopped before writing anything)"))
        return
    if not _read_unchunked(file, entries, damage, metadata):
        _read_with_stream_reader(file, entries, damage, metadata)


def _string(data: bytes, pos: int) -> tuple[str, int]:
    (n,) = _U32.unpack_from(data, pos)
    return data[pos + 4:pos + 4 + n].decode(), pos + 4 + n


def _string_map(data: bytes, pos: int) -> dict[str, str]:
    (n,) = _U32.unpack_from(data, pos)
    end, pos = pos + 4 + n, pos + 4
    out: dict[str, str] = {}
    while pos < end:
        key, pos = _string(data, pos)
        out[key], pos = _string(data, pos)
    return out


def _read_unchunked(file: Path, entries: list[Entry], damage: list[Damage], metadata: dict[str, str]) -> bool:
    """Our own journals: unchunked records, read from memory. False for files of other kinds
    (chunked, compressed), which `_read_with_stream_reader` reads instead.

    A damaged stretch in the middle (a record whose head or body does not read) is skipped:
    reading carries on at the next intact message, and the stretch is reported."""
    data = file.read_bytes()
    if data[:8] != MAGIC:
        damage.append(Damage(str(file), "this is not an MCAP file (its first bytes are not the MCAP magic)", len(data)))
        return True
    channels: dict[int, str] = {}
    pos, size, complete = 8, len(data), False
    found: list[Entry] = []
    while pos + 9 <= size:
        opcode, length = _RECORD_HEAD.unpack_from(data, pos)
        start, end = pos + 9, pos + 9 + length
        problem = None
        if opcode not in _OPCODES or (opcode == OP_MESSAGE and length < 22):
            problem = f"a record head at byte {pos} is damaged"
        elif end > size:
            problem = ""  # the file stops inside this record (a crash), unless an intact one follows
        else:
            try:
                if _one_record(file, data, opcode, start, end, channels, metadata, found, damage) == _CHUNKED:
                    return False
                complete = complete or opcode == OP_FOOTER
                pos = end
                continue
            except (struct.error, UnicodeDecodeError, ValueError, IndexError) as err:
                problem = f"the record at byte {pos} is damaged ({err})"
        again = _resync(data, pos + 1, channels)
        if again is None:
            if problem:
                damage.append(Damage(str(file), f"{problem}; nothing readable follows it", size - pos))
                pos = size
            break
        damage.append(Damage(str(file), f"{problem or f'a record at byte {pos} runs past the end of the file'}; "
                                        f"skipped {again - pos} bytes, reading on from byte {again}", again - pos))
        pos = again
    entries.extend(found)
    if not complete:
        dropped = size - pos
        why = "the file ends without its summary (the engine stopped without closing it)"
        if dropped:
            why += f"; its last record is cut short at byte {pos}"
        damage.append(Damage(str(file), why, dropped))
    return True


_OPCODES = frozenset(range(0x01, 0x11))
_CHUNKED = "chunked"


def _resync(data: bytes, pos: int, channels: dict[int, str]) -> int | None:
    """The offset of the next intact message after `pos` (a known channel, a length that ends
    at the end of the file or at another record's opcode), or None."""
    size = len(data)
    while True:
        pos = data.find(b"\x05", pos)
        if pos < 0 or pos + 9 + 22 > size:
            return None
        (length,) = struct.unpack_from("<Q", data, pos + 1)
        end = pos + 9 + length
        if length >= 22 and end <= size and (end == size or data[end] in _OPCODES):
            (channel,) = _U16.unpack_from(data, pos + 9)
            if channel in channels:
                return pos
        pos += 1


def _one_record(file: Path, data: bytes, opcode: int, start: int, end: int, channels: dict[int, str],
                metadata: dict[str, str], found: list[Entry], damage: list[Damage]) -> str | None:
    if opcode == OP_MESSAGE:
        channel, _, log_time, seq = _MESSAGE_HEAD.unpack_from(data, start)
        payload = data[start + 22:end]
        topic = channels.get(channel, "")
        if not topic.startswith(("in/", "events/")):
            return None  # derived channels (the Foxglove scene) are not engine records
        try:
            record = codec.decode_input(payload) if topic.startswith("in/") else codec.decode_event(payload)
        except (msgspec.ValidationError, msgspec.DecodeError) as err:
            damage.append(Damage(str(file), f"record {seq} on {topic or '?'} does not decode ({err}); skipped", len(payload)))
        else:
            found.append(Entry(seq, log_time, record, payload))
    elif opcode == OP_CHANNEL:
        (channel,) = _U16.unpack_from(data, start)
        channels[channel], _ = _string(data, start + 4)
    elif opcode == OP_METADATA:
        name, after = _string(data, start)
        if name == METADATA_NAME:
            metadata.update(_string_map(data, after))
    elif opcode == OP_CHUNK:
        return _CHUNKED
    return None


def _read_with_stream_reader(file: Path, entries: list[Entry], damage: list[Damage], metadata: dict[str, str]) -> None:
    size = os.path.getsize(file)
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
                elif isinstance(record, Metadata) and record.name == METADATA_NAME:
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
    if topic and not topic.startswith(("in/", "events/")):
        return  # not an engine record (e.g. the Foxglove scene channels the writer derives)
    try:
        record = codec.decode_input(message.data) if topic.startswith("in/") else codec.decode_event(message.data)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        damage.append(Damage(str(file), f"record {message.publish_time} on {topic or '?'} does not decode ({err}); skipped", len(message.data)))
        return
    entries.append(Entry(message.publish_time, message.log_time, record, bytes(message.data)))
