"""Reading a journal back, whole or damaged, and naming every damage by where it is.

One read path, on the mcap library's reader API: mcap's `StreamReader` walks the records
(`replay.mcap_walk`), each chunk is decompressed (zstd, lz4, or none) and CRC-checked by mcap;
what is ours is checking each record's head before mcap reads it, starting a new walk after a
damaged stretch (so that it can be named and stepped over: `StreamReader` stops at the first),
and unpacking the message records of an intact chunk (`replay.mcap_walk.chunk_records`).

A file whose footer and summary are missing (a crash) is read record by record up to the
last complete one, and then its pending file (the records flushed before their chunk was
written, `replay.mcap_journal`): that is a truncation (`Damage.kind == TRUNCATED`), the normal
end of a killed engine's segment, and a resume continues after it — unless the journal's
`acked` file says that records after the last one read were acknowledged: then it is damage
(a cut tail loses acknowledged records, and is never silent). Everything else is damage
(`DAMAGED`), named by segment, byte offset and record sequence number where known:

- a chunk whose records do not match its CRC-32 (a flipped byte anywhere in it: a channel
  id, a seq, a digit of a pose, a message cut out or copied inside it) is skipped whole; so is
  a chunk with no CRC in a segment teachbus wrote (its writer always writes one);
- records whose sequence numbers do not follow one another (a chunk cut out or copied, a
  journal directory that does not start at 1);
- a channel whose topic is no journal topic (`ix/utterance`), a record on a channel the
  segment never defined, a record that does not decode, or decodes to another kind than its
  channel's;
- `teachbus` metadata whose checksum does not match, or whose settings do not decode;
- bad magic, an empty file, a record head that does not read (reading carries on at the
  next intact record, and the stretch skipped is named).

Damage after the records (summary, chunk index, statistics, footer, closing magic) is
`SUMMARY`: every record is there, but an indexed reader (Foxglove's) cannot open the
segment; `replay.repair` writes it again.

Problems are returned as `Damage` notes, never raised, so `teachbus replay` can explain
them plainly; `JournalRead.damaged` is the list a resume or a check must not pass over. A
journal written with another schema version is refused (`JournalVersionMismatch`): its
records mean something else than this code's, unless it is the version before, whose records
`replay.upcast` turns into today's (each segment by its own metadata, so a journal of the
version before resumed today reads too); so is one with an input record of another version
inside (`JournalRecordVersionMismatch`, naming the first).

A record's sequence number is its message's `publish_time` (64 bits; the MCAP `sequence`
field holds only its low 32 bits, see `replay.mcap_journal`).
"""

from __future__ import annotations

import struct
import zlib
from pathlib import Path
from typing import Iterator, NamedTuple

import msgspec
from mcap.opcode import Opcode
from mcap.records import (AttachmentIndex, Channel, Chunk, ChunkIndex, DataEnd, Header, McapRecord, Message, Metadata,
                          MetadataIndex, Schema, Statistics, SummaryOffset)
from mcap.stream_reader import CRCValidationError, StreamReader, breakup_chunk, get_chunk_data_stream

from engine.fold import gc_paused
from engine.journal import Entry
from replay.decoding import RepeatedBodies
from replay.mcap_walk import (MAGIC, MESSAGE_FIELDS_BYTES, OPCODES, RECORD_HEAD, UNREADABLE, Unread, as_message,
                              channel_id_at, chunk_records, leading_metadata, record_at, records_as_far_as_they_read,
                              walk)
from replay.mcap_journal import (CHECKSUM_KEY, LIBRARY, METADATA_NAME, SCHEMA_VERSION_KEY, acknowledged_path,
                                 metadata_checksum, pending_path, read_acknowledged, segment_paths)
from replay import upcast
from schemas import SCHEMA_VERSION, codec, events, inputs

TRUNCATED = "truncated"  # the file stops (a crash): what was whole before it is all there
DAMAGED = "damaged"  # anything else: records lost or changed in the middle, or acknowledged and not there
SUMMARY = "summary"  # what follows the records (summary, index, footer) is damaged: no record lost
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
    acknowledged: int | None = None  # the highest seq the journal acknowledged (its `acked` file), if known

    @property
    def damaged(self) -> list[Damage]:
        """The damage that is not a crash's truncation: records lost or changed in the middle."""
        return _records_damaged(self.damage)


def _records_damaged(damage: list[Damage]) -> list[Damage]:
    return [d for d in damage if d.kind == DAMAGED]


class JournalNotFound(FileNotFoundError):
    """Raised when the journal path names nothing: no file, or a directory without segments."""


class JournalVersionMismatch(Exception):
    """Raised when the journal was written with a schema version other than this code's."""

    def __init__(self, path: Path, found: str) -> None:
        super().__init__(f"{path} was written with schema version {found}; this teachbus reads version "
                         f"{SCHEMA_VERSION} and versions {upcast.OLDEST} to {SCHEMA_VERSION - 1} (re-record the session, or "
                         "use the teachbus version that wrote it)")
        self.path, self.found = path, found


class JournalRecordVersionMismatch(JournalVersionMismatch):
    """Raised when a record inside the journal was written with another schema version than
    the journal's own: a mixed journal, refused by every reader."""

    def __init__(self, segment: Path, seq: int, where: str, found: int) -> None:
        Exception.__init__(self, f"{segment}: record {seq} ({where}) was written with schema version {found}, inside a "
                                 f"journal of version {SCHEMA_VERSION}: a journal of mixed versions is not read")
        self.path, self.found, self.seq = segment, str(found), seq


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
    if found is not None and found.strip() not in _READABLE:
        raise JournalVersionMismatch(path, found)


_READABLE = frozenset(str(v) for v in upcast.READABLE)
_UPCAST = {str(v): v for v in upcast.UPCAST}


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
    upcaster = upcast.Upcaster()
    with gc_paused():
        for file in files:
            segments.append((str(file), len(entries)))
            segment = _Segment(file, entries, damage, last_seq, upcaster=upcaster)
            segment.read()
            check_schema_version(path, segment.metadata)
            metadata.update(segment.metadata)
            last_seq = segment.last_seq
    acknowledged = _check_acknowledged(path, files, last_seq, len(entries), damage)
    return JournalRead(entries, damage, metadata, tuple(segments), acknowledged)


def _check_acknowledged(path: Path, files: list[Path], last_seq: int | None, read: int,
                        damage: list[Damage]) -> int | None:
    """Name as damage acknowledged records the journal does not hold (its records end before the
    seq its `acked` file names: a cut tail); the acknowledged seq, if known."""
    acknowledged, why = read_acknowledged(path)
    if why:
        damage.append(Damage(str(acknowledged_path(path)), f"{why}: how far the journal was acknowledged is not known",
                             kind=TRUNCATED, entries_before=read))
    if acknowledged is None or (last_seq or 0) >= acknowledged:
        return acknowledged
    last = last_seq or 0
    segment = str(files[-1])
    cut = next((d for d in reversed(damage) if d.kind == TRUNCATED and d.path == segment), None)
    where = f": {Path(segment).name} stops at byte {cut.offset}" if cut is not None and cut.offset is not None else ""
    missing = f"record {acknowledged}" if acknowledged == last + 1 else f"records {last + 1} to {acknowledged}"
    damage.append(Damage(segment, f"{missing} ({acknowledged - last} acknowledged records) are not in the journal: its "
                                  f"records end at record {last}, yet its `{acknowledged_path(path).name}` file says "
                                  f"they were acknowledged; the journal was cut{where}",
                         0, cut.offset if cut is not None else None, last + 1, DAMAGED, read))
    return acknowledged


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
        self.acknowledged: int | None = None
        self._started = False

    @property
    def damaged(self) -> list[Damage]:
        return _records_damaged(self.damage)

    def __iter__(self) -> Iterator[Entry]:
        if self._started:
            raise RuntimeError("a JournalStream is read once")
        self._started = True
        last_seq = 0 if self.path.is_dir() else None
        segments: list[tuple[str, int]] = []
        upcaster = upcast.Upcaster()
        for file in self._files:
            segments.append((str(file), self.count))
            segment = _Segment(file, [], self.damage, last_seq, handed_out=self.count, upcaster=upcaster)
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
        self.acknowledged = _check_acknowledged(self.path, self._files, last_seq, self.count, self.damage)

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


def read_segment(file: Path) -> "_Segment":
    """One segment read on its own (for `replay.repair`): its records, damage, and where its
    data section ends."""
    segment = _Segment(Path(file), [], [], None)
    segment.read()
    return segment


def iter_raw(path: Path | str) -> Iterator[Message]:
    """Every message of every segment, undecoded (for benchmarks and tools)."""
    for file in segment_paths(Path(path)):
        with open(file, "rb") as f:
            for record in StreamReader(f, skip_magic=False).records:
                if isinstance(record, Message):
                    yield record


_FRAME_HEAD = struct.Struct("<II")  # a pending frame's length and CRC-32 (`replay.mcap_journal.frame`)
_FOOTER_BYTES = 9 + 8 + 8 + 4
_FOOTER_HEAD = RECORD_HEAD.pack(Opcode.FOOTER, _FOOTER_BYTES - 9)
_SUMMARY_TYPES = (Schema, Channel, Statistics, ChunkIndex, AttachmentIndex, MetadataIndex, SummaryOffset)


def _leading_metadata(data: bytes) -> dict[str, str]:
    """The `teachbus` metadata of a segment, if it comes before the first message or chunk."""
    return leading_metadata(data, METADATA_NAME)


def _problem(stop: Unread) -> str:
    """What a data section's record that does not read is ("": the file stops inside it)."""
    if stop.head_damaged:
        return f"a record head at byte {stop.pos} is damaged"
    if stop.cut:
        return ""  # the file stops inside this record (a crash), unless an intact one follows
    return f"the record at byte {stop.pos} is damaged ({stop.reason()})"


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


class _Segment:
    """One segment read from memory, record by record with mcap's record readers and its
    chunks' decompression, then its pending file: its records go to `entries`, its damage to
    `damage`."""

    def __init__(self, file: Path, entries: list[Entry], damage: list[Damage], last_seq: int | None,
                 handed_out: int = 0, upcaster: upcast.Upcaster | None = None) -> None:
        self.file, self.name = file, str(file)
        self.upcaster = upcaster or upcast.Upcaster()
        # how its records decode: today's codec, or (a segment of the version before) upcast
        self.decode_input, self.decode_event = codec.decode_input, codec.decode_event
        self.recode = None  # None: a record's bytes are the journal's; else what makes today's of it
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
        self.chunks: list[int] = []  # each chunk's offset, for the summary's check
        self.messages = 0  # messages read, derived ones too (the summary's statistics count them)
        self.checksummed = False
        self.ours = False  # written by teachbus (its header or metadata says so): every chunk has a CRC
        self.data_end: int | None = None  # where the data section ends (its DataEnd record), once read
        self.records_end = 8  # the byte after the last intact record of the data section (DataEnd not counted)
        self.pending: list[Message] = []  # the pending file's messages that no chunk holds (derived ones too)
        self.repeats: tuple | None = None  # the stretch of repeated records being named
        self.repeated = RepeatedBodies()  # inputs decoded, a body that repeats the last one's decoded once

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
            yield from self._read_pending()
            return
        if data[:8] != MAGIC:
            what = "this is not an MCAP file (its first bytes are not the MCAP magic)"
            if len(data) < 8 and MAGIC.startswith(data):
                what = f"the file stops after {len(data)} bytes, inside the MCAP magic"
            self.note(what, 0, len(data))
            return
        yield from self._read_records()
        if self.data_end is None:
            yield from self._read_pending()
        else:
            self._check_summary()
        self._name_skipped_channels()
        if self.chunks and not self.checksummed:
            self.note(f"the segment has no intact `{METADATA_NAME}` metadata with its checksum: its settings "
                      "and schema version cannot be trusted", None)

    def _read_records(self) -> Iterator[None]:
        """The data section, to its DataEnd record (or to where the file stops: a crash): mcap
        reads it (`replay.mcap_walk.walk`); where a record does not read, the damage is named and
        a new walk starts at the next intact record."""
        data, size, pos = self.data, len(self.data), len(MAGIC)
        while True:
            try:
                for start, end, record in walk(data, pos, size):
                    pos = start
                    if type(record) is DataEnd:
                        self.data_end = end
                        return
                    if record is not None:
                        self._top_record(record, start)
                    pos = self.records_end = end
                    if record is not None:
                        yield
                break
            except Unread as stop:
                problem = _problem(stop)
            except UNREADABLE as err:  # a record mcap read that does not hold what it should
                problem = f"the record at byte {pos} is damaged ({str(err) or type(err).__name__})"
            again = self._resync(pos + 1)
            if again is None:
                if problem:
                    self.note(f"{problem}; nothing readable follows it", pos, size - pos)
                    pos = size
                break
            cut = problem or f"a record at byte {pos} runs past the end of the file"
            self.note(f"{cut}; skipped {again - pos} bytes, reading on from byte {again}", pos, again - pos)
            pos = again
        self._name_truncation(pos)

    def _name_truncation(self, pos: int) -> None:
        size = len(self.data)
        why = "the file ends without its summary (the engine stopped without closing it)"
        if size > pos:
            what = "chunk" if self.data[pos] == Opcode.CHUNK else "record"
            why += f"; its last {what} is cut short at byte {pos}"
        self.note(why, pos, size - pos, kind=TRUNCATED)

    def _resync(self, pos: int) -> int | None:
        """The offset of the next intact record after `pos`: a chunk whose CRC holds, or (in an
        unchunked journal) a message on a known channel whose length ends at another record."""
        if self.chunks or self.data[pos - 1] == Opcode.CHUNK:
            return self._next_chunk(pos)  # messages inside a torn chunk are no records of their own
        candidates = [c for c in (self._next_chunk(pos), self._next_message(pos)) if c is not None]
        return min(candidates) if candidates else None

    def _intact_chunk_at(self, pos: int) -> bool:
        if self.data[pos] != Opcode.CHUNK:
            return False
        try:
            chunk = record_at(self.data, pos)
            if chunk.uncompressed_crc == 0:
                return False  # nothing says it is a chunk rather than bytes that look like one
            get_chunk_data_stream(chunk, validate_crc=True)
        except (Unread, *UNREADABLE):
            return False
        return True

    def _next_chunk(self, pos: int) -> int | None:
        data, size = self.data, len(self.data)
        while True:
            pos = data.find(b"\x06", pos)
            if pos < 0 or pos + 9 + 40 > size:
                return None
            if self._intact_chunk_at(pos):
                return pos
            pos += 1

    def _next_message(self, pos: int) -> int | None:
        data, size = self.data, len(self.data)
        while True:
            pos = data.find(b"\x05", pos)
            if pos < 0 or pos + 9 + MESSAGE_FIELDS_BYTES > size:
                return None
            _, length = RECORD_HEAD.unpack_from(data, pos)
            end = pos + 9 + length
            if length >= MESSAGE_FIELDS_BYTES and end <= size and (end == size or data[end] in OPCODES):
                if channel_id_at(data, pos) in self.kinds:
                    return pos
            pos += 1

    # -- records -------------------------------------------------------------------------------

    def _top_record(self, record: McapRecord | None, pos: int) -> None:
        if isinstance(record, Chunk):
            self._chunk(record, pos)
        elif isinstance(record, Message):
            self._message(record, f"at byte {pos}", pos)
        elif isinstance(record, Channel):
            self._channel(record, pos)
        elif isinstance(record, Metadata):
            self._metadata(record, pos)
        elif isinstance(record, Header):
            self.ours = self.ours or record.library == LIBRARY

    def _chunk(self, chunk: Chunk, pos: int) -> None:
        self.chunks.append(pos)
        where = f"the chunk at byte {pos}"
        if chunk.uncompressed_crc == 0 and self.ours:
            self._skip_chunk(chunk, pos, f"{where}{{held}} has no CRC (its CRC field is zero), yet teachbus writes "
                                         f"one in every chunk: its {{count}} records cannot be trusted and are skipped")
            return
        try:
            records = chunk_records(chunk)
        except CRCValidationError:
            self._skip_chunk(chunk, pos, f"{where}{{held}} fails its CRC check (a byte in it changed): "
                                         "its {count} records are skipped")
            return
        except UNREADABLE as err:
            self._skip_chunk(chunk, pos, f"{where}{{held}} does not read ({str(err) or type(err).__name__}): "
                                         "its {count} records are skipped")
            return
        self._messages(records, f"in the chunk at byte {pos}", pos)

    def _messages(self, records: list[McapRecord], where: str, pos: int) -> None:
        """A chunk's records. The usual one (an engine record of its channel's kind and version,
        right after the last) is taken here; any other goes to `_message`, which names it."""
        kinds, add, decode_event, recode = self.kinds, self.entries.append, self.decode_event, self.recode
        if recode is None:
            decode_input = self.repeated.decode
        else:  # an older version's segment: each record upcast on its own
            upcast_input = self.decode_input
            decode_input = lambda payload, channel: upcast_input(payload)  # noqa: E731
        last, taken = self.last_seq, 0  # kept here, and in self only around `_message`, which reads them
        for record in records:
            if type(record) is not tuple:
                if type(record) is Channel:
                    self._channel(record, pos)
                continue
            channel, _, log_time, seq, payload = record
            kind = kinds.get(channel)
            if type(kind) is tuple and last is not None and seq == last + 1:
                is_input, expected = kind
                try:
                    decoded = decode_input(payload, channel) if is_input else decode_event(payload)
                except (msgspec.ValidationError, msgspec.DecodeError):
                    decoded = None
                if decoded is not None and (type(decoded.body) is expected and decoded.v == SCHEMA_VERSION
                                            if is_input else type(decoded) is expected):
                    taken += 1
                    add(Entry(seq, log_time, decoded, payload if recode is None else recode(decoded)))
                    last = seq
                    continue
            self.last_seq, self.messages, taken = last, self.messages + taken, 0
            self._message(as_message(record), where, pos)
            last = self.last_seq
        self.last_seq, self.messages = last, self.messages + taken

    def _skip_chunk(self, chunk: Chunk, pos: int, what: str) -> None:
        seqs = [r.publish_time for r in records_as_far_as_they_read(chunk)
                if type(r) is Message and self.kinds.get(r.channel_id) is not _DERIVED]
        held = f" (records {seqs[0]} to {seqs[-1]}, as far as they read)" if seqs else ""
        self.note(what.format(held=held, count=len(seqs) or "unknown number of"), pos, len(chunk.data),
                  seqs[0] if seqs else None)
        self._pass_over(seqs)

    def _pass_over(self, seqs: list[int]) -> None:
        """Count the records of a skipped chunk as seen, as far as they follow on, so that they
        are not named again as missing."""
        for seq in seqs:
            if self.last_seq is None or seq != self.last_seq + 1:
                break
            self.last_seq = seq

    def _channel(self, record: Channel, pos: int) -> None:
        channel, topic = record.id, record.topic
        known = self.topics.get(channel)
        if known is not None:
            if known != topic:
                self.note(f"channel {channel} is {known!r} at byte {self.channel_at[channel]} but {topic!r} at byte {pos}",
                          pos)
            return
        self.topics[channel] = topic
        self.kinds[channel] = _channel_kind(topic)
        self.channel_at[channel] = pos

    def _metadata(self, record: Metadata, pos: int) -> None:
        if record.name != METADATA_NAME:
            return
        self.ours = True
        found = dict(record.metadata)
        checksum = found.pop(CHECKSUM_KEY, None)
        if checksum is not None:
            if checksum != metadata_checksum(found):
                self.note(f"the `{METADATA_NAME}` metadata at byte {pos} is damaged (its checksum does not match): "
                          "its settings and schema version cannot be trusted", pos)
            self.checksummed = True
        version = _UPCAST.get(found.get(SCHEMA_VERSION_KEY, "").strip())
        if version is not None:
            self.decode_input, self.decode_event = self.upcaster.decoders(version)
            self.recode = self.upcaster.encode
        bad_settings = _settings_problem(found.get(SETTINGS_KEY))
        if bad_settings:
            self.note(f"the session's settings in the `{METADATA_NAME}` metadata at byte {pos} do not decode "
                      f"({bad_settings}): the journal cannot be replayed with the settings it was made with", pos)
        self.metadata.update(found)

    def _message(self, message: Message, where: str, pos: int) -> None:
        """One message: `where` says where it is ("at byte N", "in the chunk at byte N"), `pos` the byte."""
        self.messages += 1
        channel, seq = message.channel_id, message.publish_time
        kind = self.kinds.get(channel)
        if kind is _DERIVED:
            return
        if kind is None:  # a topic no journal holds, or a channel never defined: named once per channel
            self.skipped_on.setdefault(channel, []).append(seq)
            self.first_skipped_at.setdefault(channel, self.entries_read())
            if self.last_seq is not None and seq == self.last_seq + 1:
                self.last_seq = seq  # named with its channel, not again as missing
            return
        payload = message.data
        is_input, expected = kind
        try:
            record = self.decode_input(payload) if is_input else self.decode_event(payload)
        except (msgspec.ValidationError, msgspec.DecodeError) as err:
            self.note(f"record {seq} {where} on {self.topics[channel]} does not decode ({err}); skipped", pos,
                      len(payload), seq)
            return
        if (type(record.body) if is_input else type(record)) is not expected:
            self.note(f"record {seq} {where} on {self.topics[channel]} holds another kind of record; skipped",
                      pos, len(payload), seq)
            return
        if is_input and record.v != SCHEMA_VERSION:
            raise JournalRecordVersionMismatch(self.file, seq, f"{self.topics[channel]}, {where}", record.v)
        last = self.last_seq
        if last is not None and seq != last + 1:
            if seq <= last:
                self._repeated(seq, f"{where}", pos, len(payload))
                return
            missing = f"record {last + 1}" if seq == last + 2 else f"records {last + 1} to {seq - 1}"
            self.note(f"{missing} missing before byte {pos} (the journal goes on at record {seq})", pos, 0, last + 1)
        self.last_seq = seq
        self.entries.append(Entry(seq, message.log_time, record, payload if self.recode is None else self.recode(record)))

    def _repeated(self, seq: int, where: str, pos: int, size: int) -> None:
        """A record whose seq does not come after the last one's (a copy): skipped, and named
        with the ones right after it as one stretch."""
        run = self.repeats
        if run is not None and run[1] + 1 == seq and self.damage and self.damage[-1] is run[3]:
            first, _, where, note, dropped, pos = run
        else:
            first, dropped, note = seq, 0, None
        records = f"record {first}" if first == seq else f"records {first} to {seq}"
        what = (f"{records} {where} {'comes' if first == seq else 'come'} after record {self.last_seq}: "
                "a copy, or out of order; skipped")
        updated = Damage(self.name, what, dropped + size, pos, first, DAMAGED, self.entries_read())
        if note is None:
            self.damage.append(updated)
        else:
            self.damage[-1] = updated
        self.repeats = (first, seq, where, updated, dropped + size, pos)

    def _name_skipped_channels(self) -> None:
        for channel, seqs in self.skipped_on.items():
            span = f"record {seqs[0]}" if len(seqs) == 1 else f"{len(seqs)} records ({seqs[0]} to {seqs[-1]})"
            if channel in self.topics:
                what = (f"channel {channel} (defined at byte {self.channel_at[channel]}) has topic "
                        f"{self.topics[channel]!r}, which no journal holds: its {span} skipped")
            else:
                what = f"{span} on channel {channel}, which the segment never defines, skipped"
            self.note(what, self.channel_at.get(channel), seq=seqs[0], entries_before=self.first_skipped_at[channel])

    # -- after the records: the pending file of an unclosed segment, or the closed one's summary

    def _read_pending(self) -> Iterator[None]:
        """The frames of the segment's pending file: records flushed (and acknowledged) before
        the chunk holding them was written. Those a chunk holds too are passed over."""
        path = pending_path(self.file)
        try:
            data = path.read_bytes()
        except FileNotFoundError:
            return
        except OSError as err:
            self.note(f"its pending file {path} cannot be read ({err.strerror or err})", None)
            return
        pos, name, base = 0, str(path), self.last_seq
        while pos < len(data):
            if pos + _FRAME_HEAD.size > len(data):
                break
            length, crc = _FRAME_HEAD.unpack_from(data, pos)
            start, end = pos + _FRAME_HEAD.size, pos + _FRAME_HEAD.size + length
            if end > len(data):
                break
            if zlib.crc32(memoryview(data)[start:end]) != crc:
                self.note(f"the frame at byte {pos} of its pending file {name} fails its CRC check: the records "
                          "after it there are skipped", pos, len(data) - pos)
                return
            chunk = Chunk(compression="", data=data[start:end], message_start_time=0, message_end_time=0,
                          uncompressed_crc=crc, uncompressed_size=length)
            where = f"in the frame at byte {pos} of its pending file"
            try:
                records = breakup_chunk(chunk)
            except UNREADABLE as err:
                self.note(f"the frame at byte {pos} of its pending file {name} does not read ({err})", pos, length)
                records = []
            for record in records:
                if type(record) is Message and (base is None or record.publish_time > base):
                    self.pending.append(record)
                    self._message(record, where, pos)
            pos = end
            yield
        if pos < len(data):
            self.note(f"its pending file {name} ends inside a frame at byte {pos} (the engine stopped while writing "
                      "it, before acknowledging its records)", pos, len(data) - pos, kind=TRUNCATED)

    def _check_summary(self) -> None:
        """Name damage to what follows the data section: summary, statistics, chunk index,
        footer, closing magic. No record is lost to it, but an indexed reader (Foxglove's,
        `mcap`'s) cannot open the segment; `teachbus replay --repair` writes it again."""
        data, footer_at = self.data, len(self.data) - len(MAGIC) - _FOOTER_BYTES
        has_footer = footer_at >= self.data_end and data[footer_at:footer_at + 9] == _FOOTER_HEAD
        if data[-len(MAGIC):] != MAGIC and not has_footer:
            self.note("the file ends without its summary (the engine stopped while closing it, or the file was cut "
                      "after its records): every record is there; `teachbus replay LOG --repair` writes the summary",
                      self.data_end, len(self.data) - self.data_end, kind=TRUNCATED)
            return
        problem = self._summary_problem() if data[-len(MAGIC):] == MAGIC else "the closing magic is damaged"
        if problem:
            self.note(f"its summary is damaged ({problem}): no record is lost, but an indexed reader such as "
                      "Foxglove's cannot open the segment; `teachbus replay LOG --repair` writes it again from "
                      "the records", self.data_end, kind=SUMMARY)

    def _summary_problem(self) -> str:
        data, size = self.data, len(self.data)
        at = size - len(MAGIC) - _FOOTER_BYTES
        if at < self.data_end or data[at:at + RECORD_HEAD.size] != _FOOTER_HEAD:
            return "the footer is not where it belongs"
        footer = record_at(data, at)
        if not self.data_end <= footer.summary_start <= at or not footer.summary_start <= footer.summary_offset_start <= at:
            return f"the footer at byte {at} points outside the summary"
        if footer.summary_crc and zlib.crc32(data[footer.summary_start:at + _FOOTER_BYTES - 4]) != footer.summary_crc:
            return f"the summary and footer from byte {footer.summary_start} fail their CRC check"
        records: list[McapRecord] = []
        # CRC-checked, the summary is what its writer wrote: its summary offsets lead to the
        # statistics, and the chunk index (thousands of records in a long journal) need not be read
        pos = footer.summary_offset_start if footer.summary_crc else footer.summary_start
        try:
            for start, pos, record in walk(data, pos, at, passed_over=frozenset()):
                if not isinstance(record, _SUMMARY_TYPES):
                    return f"the record at byte {start} is no summary record"
                records.append(record)
            if pos != at:
                return f"the record at byte {pos} is no summary record"
            statistics_at = [r for r in records if isinstance(r, SummaryOffset) and r.group_opcode == Opcode.STATISTICS]
            if statistics_at:
                records.append(record_at(data, statistics_at[0].group_start, at))
        except Unread as stop:
            if stop.error is None:
                return f"the record at byte {stop.pos} is no summary record"
            return f"the record at byte {stop.pos} does not read ({stop.error})"
        indexed = sorted((r.chunk_start_offset, r.chunk_length) for r in records if isinstance(r, ChunkIndex))
        if self.chunks and indexed and [o for o, _ in indexed] != self.chunks:
            return "its chunk index does not match the chunks"
        statistics = [r for r in records if isinstance(r, Statistics)]
        if statistics and (statistics[0].message_count != self.messages or statistics[0].chunk_count != len(self.chunks)):
            return (f"its statistics count {statistics[0].message_count} messages in {statistics[0].chunk_count} "
                    f"chunks; the segment has {self.messages} in {len(self.chunks)}")
        return ""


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
