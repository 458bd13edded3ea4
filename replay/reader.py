"""Reading a journal back, whole or damaged, and naming every damage by where it is.

A file whose footer and summary are missing (a crash) is read record by record up to the
last complete one: that is a truncation (`Damage.kind == TRUNCATED`), the normal end of a
killed engine's segment, and a resume continues after it. Everything else is damage
(`DAMAGED`), named by segment, byte offset and record sequence number where known, and
never silent:

- a chunk whose records do not match its CRC-32 (a flipped byte anywhere in it: a channel
  id, a seq, a digit of a pose, a message cut out or copied inside it) is skipped whole;
- records whose sequence numbers do not follow one another (a chunk cut out or copied, a
  journal directory that does not start at 1);
- a channel whose topic is no journal topic (`ix/utterance`), a record on a channel the
  segment never defined, a record that does not decode, or decodes to another kind than its
  channel's;
- `teachbus` metadata whose checksum does not match, or whose settings do not decode;
- bad magic, an empty file, a record head that does not read (reading carries on at the
  next intact record, and the stretch skipped is named).

Problems are returned as `Damage` notes, never raised, so `teachbus replay` can explain
them plainly; `JournalRead.damaged` is the list a resume or a check must not pass over. A
journal written with another schema version is refused (`JournalVersionMismatch`): its
records mean something else than this code's.

A record's sequence number is its message's `publish_time` (64 bits; the MCAP `sequence`
field holds only its low 32 bits, see `replay.mcap_journal`).
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path
from typing import Iterator, NamedTuple

import msgspec
from mcap.exceptions import EndOfFile, McapError
from mcap.records import Channel, Footer, Message, Metadata
from mcap.stream_reader import StreamReader

from engine.fold import gc_paused
from engine.journal import Entry
from replay.mcap_journal import CHECKSUM_KEY, METADATA_NAME, SCHEMA_VERSION_KEY, metadata_checksum, segment_paths
from schemas import SCHEMA_VERSION, codec, events, inputs

TRUNCATED = "truncated"  # the file stops (a crash): what was whole before it is all there
DAMAGED = "damaged"  # anything else: records lost or changed in the middle
SETTINGS_KEY = "settings"  # `engine.app.METADATA_SETTINGS`
DERIVED_TOPIC_PREFIX = "foxglove/"  # `replay.foxglove`'s channels: not engine records


class Damage(NamedTuple):
    path: str
    what: str
    dropped_bytes: int = 0
    offset: int | None = None  # the byte of the segment where it starts
    seq: int | None = None  # the first record it concerns, when known
    kind: str = DAMAGED
    entries_before: int = 0  # how many of the journal's records read before it


class JournalRead(NamedTuple):
    entries: list[Entry]
    damage: list[Damage]
    metadata: dict[str, str]
    segments: tuple[tuple[str, int], ...] = ()  # each segment's path and the index of its first record in `entries`

    @property
    def damaged(self) -> list[Damage]:
        """The damage that is not a crash's truncation: records lost or changed in the middle."""
        return [d for d in self.damage if d.kind != TRUNCATED]


class JournalNotFound(FileNotFoundError):
    """Raised when the journal path names nothing: no file, or a directory without segments."""


class JournalVersionMismatch(Exception):
    """Raised when the journal was written with a schema version other than this code's."""

    def __init__(self, path: Path, found: str) -> None:
        super().__init__(f"{path} was written with schema version {found}; this teachbus reads version "
                         f"{SCHEMA_VERSION} (re-record the session, or use the teachbus version that wrote it)")
        self.path, self.found = path, found


class JournalDamaged(Exception):
    """Raised where a journal that does not read to its end cannot be used as it is (a resume)."""


def describe_damage(damage: Damage) -> str:
    """One line: where, what, and how much was dropped."""
    dropped = f" ({damage.dropped_bytes} bytes dropped)" if damage.dropped_bytes else ""
    return f"{damage.path}: {damage.what}{dropped}"


def check_schema_version(path: Path, metadata: dict[str, str]) -> None:
    """Refuse a segment whose metadata names another schema version (none named: accepted,
    as a damaged segment may have lost its metadata)."""
    found = metadata.get(SCHEMA_VERSION_KEY)
    if found is not None and found.strip() != str(SCHEMA_VERSION):
        raise JournalVersionMismatch(path, found)


def _segments_or_not_found(path: Path) -> list[Path]:
    if not path.exists():
        raise JournalNotFound(f"no journal at {path}")
    files = segment_paths(path)
    if not files:
        raise JournalNotFound(f"{path} holds no journal segments (segment-*.mcap)")
    return files


def read_journal(path: Path | str) -> JournalRead:
    path = Path(path)
    files = _segments_or_not_found(path)
    entries: list[Entry] = []
    damage: list[Damage] = []
    metadata: dict[str, str] = {}
    last_seq = 0 if path.is_dir() else None  # a directory's first record is seq 1; a lone segment's anything
    segments: list[tuple[str, int]] = []
    with gc_paused():
        for file in files:
            segments.append((str(file), len(entries)))
            segment = _Segment(file, entries, damage, last_seq)
            segment.read()
            check_schema_version(path, segment.metadata)
            metadata.update(segment.metadata)
            last_seq = segment.last_seq
    return JournalRead(entries, damage, metadata, tuple(segments))


class JournalStream:
    """A journal read record by record: iterate it (once) for its entries, in order, each
    handed out as soon as the top-level record holding it (a chunk) has been read, none kept.
    What `read_journal` returns, less the list of entries, fills in as the reading goes:
    `damage` and `metadata` so far (a segment's metadata precedes its messages, so both are
    there by the time its first entry is), and, once it has ended, `segments`, `count`,
    `first_seq` and `last_seq`. Not-found is raised by `iter_entries`; a segment of another
    schema version is refused (`JournalVersionMismatch`) before any of its entries is handed out."""

    def __init__(self, path: Path, files: list[Path]) -> None:
        self.path, self._files = path, files
        self.damage: list[Damage] = []
        self.metadata: dict[str, str] = {}
        self.segments: tuple[tuple[str, int], ...] = ()
        self.count = 0
        self.first_seq: int | None = None
        self.last_seq: int | None = None
        self._started = False

    @property
    def damaged(self) -> list[Damage]:
        return [d for d in self.damage if d.kind != TRUNCATED]

    def __iter__(self) -> Iterator[Entry]:
        if self._started:
            raise RuntimeError("a JournalStream is read once")
        self._started = True
        last_seq = 0 if self.path.is_dir() else None
        segments: list[tuple[str, int]] = []
        for file in self._files:
            segments.append((str(file), self.count))
            segment = _Segment(file, [], self.damage, last_seq, handed_out=self.count)
            check_schema_version(self.path, _leading_metadata(segment.load()))
            for _ in segment.reading():
                if segment.entries:
                    self.metadata.update(segment.metadata)
                    yield from self._handed_out(segment.hand_out())
            check_schema_version(self.path, segment.metadata)
            self.metadata.update(segment.metadata)
            last_seq = segment.last_seq
            segment.data = b""
        self.segments = tuple(segments)

    def _handed_out(self, batch: list[Entry]) -> list[Entry]:
        if self.first_seq is None:
            self.first_seq = batch[0].seq
        self.last_seq = batch[-1].seq
        self.count += len(batch)
        return batch


def iter_entries(path: Path | str) -> JournalStream:
    """The journal at `path`, read as `read_journal` reads it (the same entries, the same
    damage), without keeping its entries: see `JournalStream`."""
    path = Path(path)
    files = _segments_or_not_found(path)
    return JournalStream(path, files)


def check_journal_version(path: Path | str) -> None:
    """Raise `JournalVersionMismatch` if a segment of the journal at `path` was written with
    another schema version; reads only each segment's metadata (before its first message)."""
    path = Path(path)
    for file in segment_paths(path) if path.exists() else []:
        check_schema_version(path, _leading_metadata(file.read_bytes()))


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
_CHUNK_FIELDS = struct.Struct("<QQQII")  # start time, end time, uncompressed size, crc, compression's length
_U16 = struct.Struct("<H")
_U32 = struct.Struct("<I")  # MCAP's string and map length prefixes
_U64 = struct.Struct("<Q")
OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE, OP_CHUNK, OP_METADATA = 0x02, 0x03, 0x04, 0x05, 0x06, 0x0C
_OPCODES = frozenset(range(0x01, 0x11))
_MESSAGE_FIELDS_BYTES = 22


def _string(data: bytes, pos: int) -> tuple[str, int]:
    (n,) = _U32.unpack_from(data, pos)
    if pos + 4 + n > len(data):
        raise ValueError("a string runs past its record")
    return data[pos + 4:pos + 4 + n].decode(), pos + 4 + n


def _string_map(data: bytes, pos: int) -> dict[str, str]:
    (n,) = _U32.unpack_from(data, pos)
    end, pos = pos + 4 + n, pos + 4
    out: dict[str, str] = {}
    while pos < end:
        key, pos = _string(data, pos)
        out[key], pos = _string(data, pos)
    return out


def _leading_metadata(data: bytes) -> dict[str, str]:
    """The `teachbus` metadata of a segment, if it comes before the first message or chunk."""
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
    except (struct.error, UnicodeDecodeError, ValueError):
        pass  # damaged: `read_journal` says how
    return {}


# What a channel's topic says its messages are: engine inputs of one kind, events of one type,
# derived messages (skipped), or nothing a journal holds.
_INPUT_BODIES = {t.__struct_config__.tag: t for t in inputs.InputBody.__args__}
_EVENTS = {t.__struct_config__.tag: t for t in events.EVENT_TYPES}
_DERIVED = "derived"


def _channel_kind(topic: str):
    """(is_input, expected type), `_DERIVED`, or None for a topic no journal holds."""
    if topic.startswith(DERIVED_TOPIC_PREFIX):
        return _DERIVED
    group, _, kind = topic.partition("/")
    if group == "in" and kind in _INPUT_BODIES:
        return True, _INPUT_BODIES[kind]
    if group == "events" and kind in _EVENTS:
        return False, _EVENTS[kind]
    return None


class _Unreadable(Exception):
    """A record inside a segment that does not read: where, and why."""


class _Segment:
    """One segment read from memory: its records go to `entries`, its damage to `damage`."""

    def __init__(self, file: Path, entries: list[Entry], damage: list[Damage], last_seq: int | None,
                 handed_out: int = 0) -> None:
        self.file, self.name = file, str(file)
        self.entries, self.damage = entries, damage
        self.handed_out = handed_out  # entries of the journal taken out of `entries` already (streaming)
        self.last_seq = last_seq  # of the last engine record taken (None: any first seq will do)
        self.metadata: dict[str, str] = {}
        self.data = b""
        self.kinds: dict[int, object] = {}  # channel id -> `_channel_kind`
        self.topics: dict[int, str] = {}
        self.skipped_on: dict[int, list[int]] = {}  # channel id -> seqs of records skipped on it
        self.first_skipped_at: dict[int, int] = {}  # channel id -> how many records were read before its first
        self.channel_at: dict[int, int] = {}
        self.chunks = 0
        self.checksummed = False
        self.repeats: tuple | None = None  # the stretch of repeated records being named

    def note(self, what: str, offset: int | None, dropped: int = 0, seq: int | None = None, kind: str = DAMAGED,
             entries_before: int | None = None) -> None:
        before = self.entries_read() if entries_before is None else entries_before
        self.damage.append(Damage(self.name, what, dropped, offset, seq, kind, before))

    def entries_read(self) -> int:
        """How many of the journal's records have been read so far, this segment's included."""
        return self.handed_out + len(self.entries)

    def hand_out(self) -> list[Entry]:
        """The entries read since the last call, taken out of `entries` (for `iter_entries`)."""
        batch = self.entries[:]
        self.handed_out += len(batch)
        self.entries.clear()
        return batch

    # -- the file ----------------------------------------------------------------------------

    def read(self) -> None:
        for _ in self.reading():
            pass

    def load(self) -> bytes:
        if not self.data:
            self.data = self.file.read_bytes()
        return self.data

    def reading(self) -> Iterator[None]:
        """Read the segment, pausing after each top-level record (a chunk, or a message
        outside one) so that a caller can take the entries read so far."""
        data = self.load()
        if not data:
            self.note("the file is empty (the engine stopped before writing anything)", 0, kind=TRUNCATED)
            return
        if data[:8] != MAGIC:
            what = "this is not an MCAP file (its first bytes are not the MCAP magic)"
            if len(data) < 8 and MAGIC.startswith(data):
                what = f"the file stops after {len(data)} bytes, inside the MCAP magic"
            self.note(what, 0, len(data))
            return
        if self._has_compressed_chunk():
            yield from self._read_with_stream_reader()
        else:
            yield from self._read_records()
        self._name_skipped_channels()
        if self.chunks and not self.checksummed:
            self.note(f"the segment has no intact `{METADATA_NAME}` metadata with its checksum: its settings "
                      "and schema version cannot be trusted", None)

    def _read_records(self) -> Iterator[None]:
        data, size, pos, complete = self.data, len(self.data), 8, False
        while pos + 9 <= size:
            opcode, length = _RECORD_HEAD.unpack_from(data, pos)
            end = pos + 9 + length
            problem = None
            if opcode not in _OPCODES or (opcode == OP_MESSAGE and length < _MESSAGE_FIELDS_BYTES):
                problem = f"a record head at byte {pos} is damaged"
            elif end > size:
                problem = ""  # the file stops inside this record (a crash), unless an intact one follows
            else:
                try:
                    self._top_record(opcode, pos, end)
                    complete = complete or opcode == OP_FOOTER
                    pos = end
                    yield
                    continue
                except (struct.error, UnicodeDecodeError, ValueError, IndexError) as err:
                    problem = f"the record at byte {pos} is damaged ({err})"
            again = self._resync(pos + 1)
            if again is None:
                if problem:
                    self.note(f"{problem}; nothing readable follows it", pos, size - pos)
                    pos = size
                break
            cut = problem or f"a record at byte {pos} runs past the end of the file"
            self.note(f"{cut}; skipped {again - pos} bytes, reading on from byte {again}", pos, again - pos)
            pos = again
        if not complete:
            self._name_truncation(pos)

    def _name_truncation(self, pos: int) -> None:
        size = len(self.data)
        why = "the file ends without its summary (the engine stopped without closing it)"
        if size > pos:
            opcode = self.data[pos]
            if opcode == OP_CHUNK:
                seqs = self._seqs_in_torn_chunk(pos)
                held = f" (records {seqs[0]} to {seqs[-1]})" if seqs else ""
                why += (f"; its last chunk{held} is cut short at byte {pos}: the engine stopped while writing it, "
                        "before acknowledging anything in it, so it is dropped")
            else:
                why += f"; its last record is cut short at byte {pos}"
        self.note(why, pos, size - pos, kind=TRUNCATED)

    def _resync(self, pos: int) -> int | None:
        """The offset of the next intact record after `pos`: a chunk whose CRC holds, or (in an
        unchunked journal) a message on a known channel whose length ends at another record."""
        if self.chunks or self.data[pos - 1] == OP_CHUNK:
            return self._next_chunk(pos)  # messages inside a torn chunk are no records of their own
        candidates = [c for c in (self._next_chunk(pos), self._next_message(pos)) if c is not None]
        return min(candidates) if candidates else None

    def _next_chunk(self, pos: int) -> int | None:
        data, size = self.data, len(self.data)
        while True:
            pos = data.find(b"\x06", pos)
            if pos < 0 or pos + 9 + _CHUNK_FIELDS.size + 8 > size:
                return None
            try:
                if self._chunk_records(pos, check_crc=True) is not None:
                    return pos
            except (struct.error, ValueError):
                pass
            pos += 1

    def _next_message(self, pos: int) -> int | None:
        data, size = self.data, len(self.data)
        while True:
            pos = data.find(b"\x05", pos)
            if pos < 0 or pos + 9 + _MESSAGE_FIELDS_BYTES > size:
                return None
            (length,) = _U64.unpack_from(data, pos + 1)
            end = pos + 9 + length
            if length >= _MESSAGE_FIELDS_BYTES and end <= size and (end == size or data[end] in _OPCODES):
                (channel,) = _U16.unpack_from(data, pos + 9)
                if channel in self.kinds:
                    return pos
            pos += 1

    # -- records -------------------------------------------------------------------------------

    def _top_record(self, opcode: int, pos: int, end: int) -> None:
        if opcode == OP_CHUNK:
            self._chunk(pos, end)
        elif opcode == OP_MESSAGE:
            self._message(pos + 9, end, pos)
        elif opcode == OP_CHANNEL:
            self._channel(pos + 9, pos)
        elif opcode == OP_METADATA:
            self._metadata(pos + 9, pos)

    def _chunk_records(self, pos: int, check_crc: bool) -> tuple[int, int, int] | None:
        """(records start, records end, crc) of the chunk at `pos`, or None when it is not one
        (or, with `check_crc`, when its records do not match its CRC)."""
        data = self.data
        opcode, length = _RECORD_HEAD.unpack_from(data, pos)
        end = pos + 9 + length
        if opcode != OP_CHUNK or end > len(data):
            return None
        _, _, uncompressed, crc, compression_length = _CHUNK_FIELDS.unpack_from(data, pos + 9)
        if compression_length:
            return None
        start = pos + 9 + _CHUNK_FIELDS.size
        (records_length,) = _U64.unpack_from(data, start)
        start += 8
        if start + records_length != end or records_length != uncompressed:
            return None
        if check_crc and crc and zlib.crc32(memoryview(data)[start:end]) != crc:
            return None
        return start, end, crc

    def _chunk(self, pos: int, end: int) -> None:
        self.chunks += 1
        found = self._chunk_records(pos, check_crc=False)
        if found is None:
            raise ValueError("its chunk fields do not agree with its length")
        start, end, crc = found
        if crc and zlib.crc32(memoryview(self.data)[start:end]) != crc:
            seqs = self._seqs_in(start, end)
            held = f" (records {seqs[0]} to {seqs[-1]}, as far as they read)" if seqs else ""
            self.note(f"the chunk at byte {pos}{held} fails its CRC check (a byte in it changed): "
                      f"its {len(seqs) or 'unknown number of'} records are skipped", pos, end - pos,
                      seqs[0] if seqs else None)
            self._pass_over(seqs)
            return
        inner = start
        try:
            while inner < end:
                opcode, length = _RECORD_HEAD.unpack_from(self.data, inner)
                record_end = inner + 9 + length
                if record_end > end:
                    raise ValueError("a record runs past the end of its chunk")
                if opcode == OP_MESSAGE:
                    self._message(inner + 9, record_end, inner)
                elif opcode == OP_CHANNEL:
                    self._channel(inner + 9, inner)
                inner = record_end
        except (struct.error, UnicodeDecodeError, ValueError, IndexError) as err:
            self.note(f"the chunk at byte {pos} passes its CRC check but its record at byte {inner} does not read "
                      f"({err}); the rest of the chunk is skipped", inner, end - inner)

    def _pass_over(self, seqs: list[int]) -> None:
        """Count the records of a skipped chunk as seen, as far as they follow on, so that they
        are not named again as missing."""
        for seq in seqs:
            if self.last_seq is None or seq != self.last_seq + 1:
                break
            self.last_seq = seq

    def _seqs_in(self, start: int, end: int) -> list[int]:
        """The sequence numbers of the engine records between `start` and `end`, as far as they read."""
        seqs, data, pos = [], self.data, start
        while pos + 9 + _MESSAGE_FIELDS_BYTES <= end:
            opcode, length = _RECORD_HEAD.unpack_from(data, pos)
            if opcode == OP_MESSAGE and length >= _MESSAGE_FIELDS_BYTES:
                channel, _, _, seq = _MESSAGE_HEAD.unpack_from(data, pos + 9)
                if self.kinds.get(channel) is not _DERIVED:
                    seqs.append(seq)
            elif opcode not in _OPCODES:
                break
            pos += 9 + length
        return seqs

    def _seqs_in_torn_chunk(self, pos: int) -> list[int]:
        start = pos + 9 + _CHUNK_FIELDS.size + 8
        return self._seqs_in(start, len(self.data)) if start <= len(self.data) else []

    def _channel(self, start: int, pos: int) -> None:
        (channel,) = _U16.unpack_from(self.data, start)
        topic, _ = _string(self.data, start + 4)
        known = self.topics.get(channel)
        if known is not None:  # the summary repeats every channel
            if known != topic:
                self.note(f"channel {channel} is {known!r} at byte {self.channel_at[channel]} but {topic!r} at byte {pos}",
                          pos)
            return
        self.topics[channel] = topic
        self.kinds[channel] = _channel_kind(topic)
        self.channel_at[channel] = pos

    def _metadata(self, start: int, pos: int) -> None:
        name, after = _string(self.data, start)
        if name != METADATA_NAME:
            return
        found = _string_map(self.data, after)
        checksum = found.pop(CHECKSUM_KEY, None)
        if checksum is not None:
            if checksum != metadata_checksum(found):
                self.note(f"the `{METADATA_NAME}` metadata at byte {pos} is damaged (its checksum does not match): "
                          "its settings and schema version cannot be trusted", pos)
            self.checksummed = True
        bad_settings = _settings_problem(found.get(SETTINGS_KEY))
        if bad_settings:
            self.note(f"the session's settings in the `{METADATA_NAME}` metadata at byte {pos} do not decode "
                      f"({bad_settings}): the journal cannot be replayed with the settings it was made with", pos)
        self.metadata.update(found)

    def _message(self, start: int, end: int, pos: int | str) -> None:
        channel, _, log_time, seq = _MESSAGE_HEAD.unpack_from(self.data, start)
        kind = self.kinds.get(channel)
        if kind is _DERIVED:
            return
        if kind is None:  # a topic no journal holds, or a channel never defined: named once per channel
            self.skipped_on.setdefault(channel, []).append(seq)
            self.first_skipped_at.setdefault(channel, self.entries_read())
            if self.last_seq is not None and seq == self.last_seq + 1:
                self.last_seq = seq  # named with its channel, not again as missing
            return
        payload = self.data[start + _MESSAGE_FIELDS_BYTES:end]
        is_input, expected = kind
        try:
            record = codec.decode_input(payload) if is_input else codec.decode_event(payload)
        except (msgspec.ValidationError, msgspec.DecodeError) as err:
            self.note(f"record {seq} at byte {pos} on {self.topics[channel]} does not decode ({err}); skipped", pos,
                      len(payload), seq)
            return
        if (type(record.body) if is_input else type(record)) is not expected:
            self.note(f"record {seq} at byte {pos} on {self.topics[channel]} holds another kind of record; skipped",
                      pos, len(payload), seq)
            return
        last = self.last_seq
        if last is not None and seq != last + 1:
            if seq <= last:
                self._repeated(seq, pos, len(payload))
                return
            missing = f"record {last + 1}" if seq == last + 2 else f"records {last + 1} to {seq - 1}"
            self.note(f"{missing} missing before byte {pos} (the journal goes on at record {seq})", pos, 0, last + 1)
        self.last_seq = seq
        self.entries.append(Entry(seq, log_time, record, payload))

    def _repeated(self, seq: int, pos, size: int) -> None:
        """A record whose seq does not come after the last one's (a copy): skipped, and named
        with the ones right after it as one stretch."""
        run = self.repeats
        if run is not None and run[1] + 1 == seq and self.damage and self.damage[-1] is run[3]:
            first, _, offset, note, dropped = run
        else:
            first, offset, dropped, note = seq, pos, 0, None
        records = f"record {first}" if first == seq else f"records {first} to {seq}"
        what = (f"{records} at byte {offset} {'comes' if first == seq else 'come'} after record {self.last_seq}: "
                "a copy, or out of order; skipped")
        updated = Damage(self.name, what, dropped + size, offset, first, DAMAGED, self.entries_read())
        if note is None:
            self.damage.append(updated)
        else:
            self.damage[-1] = updated
        self.repeats = (first, seq, offset, updated, dropped + size)

    def _name_skipped_channels(self) -> None:
        for channel, seqs in self.skipped_on.items():
            span = f"record {seqs[0]}" if len(seqs) == 1 else f"{len(seqs)} records ({seqs[0]} to {seqs[-1]})"
            if channel in self.topics:
                what = (f"channel {channel} (defined at byte {self.channel_at[channel]}) has topic "
                        f"{self.topics[channel]!r}, which no journal holds: its {span} skipped")
            else:
                what = f"{span} on channel {channel}, which the segment never defines, skipped"
            self.note(what, self.channel_at.get(channel), seq=seqs[0], entries_before=self.first_skipped_at[channel])

    # -- files of other writers -----------------------------------------------------------------

    def _has_compressed_chunk(self) -> bool:
        """Whether the first chunk is compressed (a file from another writer, read with mcap's reader)."""
        data, pos = self.data, 8
        while pos + 9 <= len(data):
            opcode, length = _RECORD_HEAD.unpack_from(data, pos)
            if opcode == OP_CHUNK:
                return pos + 9 + _CHUNK_FIELDS.size <= len(data) and _CHUNK_FIELDS.unpack_from(data, pos + 9)[4] > 0
            if opcode not in _OPCODES:
                return False
            pos += 9 + length
        return False

    def _read_with_stream_reader(self) -> Iterator[None]:
        size = len(self.data)
        complete = False
        with open(self.file, "rb") as raw:
            counted = _CountingFile(raw)
            last_good = 0
            try:
                for record in StreamReader(counted, skip_magic=False, validate_crcs=True).records:
                    last_good = counted.position
                    if isinstance(record, Channel):
                        self.topics[record.id] = record.topic
                        self.kinds[record.id] = _channel_kind(record.topic)
                    elif isinstance(record, Message):
                        self._stream_message(record)
                        yield
                    elif isinstance(record, Metadata) and record.name == METADATA_NAME:
                        self.metadata.update({k: v for k, v in record.metadata.items() if k != CHECKSUM_KEY})
                    elif isinstance(record, Footer):
                        complete = True
            except EndOfFile:
                pass  # a crash: the last record is cut short, or the file simply stops
            except (McapError, EOFError, ValueError, OSError, IndexError, KeyError, struct.error) as err:
                self.note(f"unreadable from byte {last_good}: {str(err) or type(err).__name__}", last_good, size - last_good)
                return
        if not complete:
            self.note("the file ends without its summary (the engine stopped without closing it)", last_good,
                      size - last_good, kind=TRUNCATED)

    def _stream_message(self, message: Message) -> None:
        head = _MESSAGE_HEAD.pack(message.channel_id, message.sequence, message.log_time, message.publish_time)
        record = _RECORD_HEAD.pack(OP_MESSAGE, len(head) + len(message.data)) + head + bytes(message.data)
        data, self.data = self.data, record
        try:
            self._message(9, len(record), "?")
        finally:
            self.data = data


def _settings_problem(raw: str | None) -> str | None:
    """Why the settings metadata does not decode, or None (none at all is an old journal: fine)."""
    if raw is None:
        return None
    from engine.settings import Settings

    try:
        msgspec.json.decode(raw.encode(), type=Settings)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        return str(err)
    return None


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
