"""The journal on disk: MCAP, `json` message encoding with `jsonschema` schemas.

One channel per topic (`in/<kind>`, `events/<kind>`); `log_time` is simulated time and
`publish_time` the engine's sequence number, whole (64 bits; the reader takes it from
there). MCAP's `sequence` field is 32 bits: it holds the sequence number's low 32 bits, for
tools that show it. Each schema is rewritten into the form Foxglove's JSON Schema reader
accepts (`replay.viewer_schemas.foxglove_schema`), so a standard viewer opens the file as it is.

The journal holds engine records only. Messages of other kinds (the Foxglove scene,
`replay.foxglove.SceneJournal`, which wraps this journal) go into the same file through
`add_channel` and `write_extra`; the reader skips their topics.

Chunks, sized for hours. Records are written in zstd-compressed chunks (Foxglove and `mcap`
read zstd), each with the CRC-32 of its records and followed by its message indexes; `close`
writes the chunk indexes into the summary, so Foxglove and `mcap` read the file indexed. A
chunk stays open across flushes and is written at the first flush once it holds
`CHUNK_BYTES` or is `CHUNK_SECONDS` old (or at once, mid-batch, past `CHUNK_BYTES`), so a
reader of the file sees a record within about `CHUNK_SECONDS` of its flush while a session's
hour is a few thousand chunks, not one per flush. Schemas and channels are written outside
chunks, ahead of the chunk of their first message, so a chunk that fails its CRC loses only
its own records.

Durable per flush. The shell publishes acks only after `flush` returns, so everything it
covers must be on stable storage by then, chunk written or not: `flush` appends the open
chunk's records not yet saved, as one frame (length, CRC-32, the MCAP Message records), to
the segment's pending file (`segment-00000.mcap.pending`) and fsyncs it (`fdatasync`); when
it writes a chunk instead, it fsyncs the segment (and empties the pending file once that
holds `PENDING_KEPT_BYTES`). So after a crash a segment's records are its whole chunks and
then its pending frames (the reader passes over a frame's records that a chunk holds too);
`close` removes the pending file.

How far it was acknowledged. After each flush the writer rewrites, in place and without an
fsync, the journal's `acked` file (beside the segments; `NAME.mcap.acked` for a lone file):
the highest seq flushed, with its CRC. Written after the fsync of the records it speaks of,
it reaches the disk after them, so it can lag them but never claim more than the journal
holds (no false alarm after a power loss), and a journal whose records end before it (a cut
tail) is damage the reader names. `TEACHBUS_JOURNAL_FSYNC=0` turns the fsyncs off, for
journals thrown away whose acks need not mean stable storage: the baseline of the bench's
durable-acks figure, and the worker processes of the generated handover trials
(`tests/sim/trials.py`, in tests and the bench). No `teachbus` command sets it.

A journal path is a directory of segments (`segment-00000.mcap`, ...); a resumed session
writes the next segment. Every segment's `teachbus` metadata names the schema version it was
written with and carries a checksum of itself (metadata records sit outside chunks, so no
chunk CRC covers them); a segment with that metadata was written by teachbus, whose chunks
always carry a CRC.

The file is written with mcap's public record types (`mcap.records`) and packed here
(Message, Chunk and MessageIndex records with `struct`; mcap's `Writer.add_message` costs
tens of microseconds a message).
"""

from __future__ import annotations

import contextlib
import functools
import os
import struct
import sys
import time
import zlib
from array import array
from itertools import accumulate
from pathlib import Path
from typing import NamedTuple

import zstandard
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (Attachment, AttachmentIndex, Channel, ChunkIndex, DataEnd, Footer, Header, McapRecord,
                          Metadata, MetadataIndex, Schema, Statistics, SummaryOffset)

from engine.journal import Entry
from replay.viewer_schemas import foxglove_schema, schema_bytes
from schemas import SCHEMA_VERSION, events, export, inputs

SEGMENT_GLOB = "segment-*.mcap"
MAGIC = b"\x89MCAP0\r\n"
# opcode, record length, channel, sequence (low 32 bits), log_time (simulated), publish_time (the whole seq)
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")
_MESSAGE_OPCODE = 0x05
_MESSAGE_FIELDS_BYTES = 22  # channel, sequence, log_time, publish_time
_LOW_32_BITS = 0xFFFFFFFF  # MCAP's `sequence` is a uint32; the whole seq is in `publish_time`
PROFILE = LIBRARY = "teachbus"
METADATA_NAME = "teachbus"
SCHEMA_VERSION_KEY = "schema_version"
CHECKSUM_KEY = "checksum"  # of the other metadata pairs (`metadata_checksum`)
# A batch of records reaches the file in one write at its flush: each write lets go of the
# GIL, and a thread that gets it may keep it for a switch interval (5 ms) before handing back.
WRITE_BUFFER_BYTES = 1 << 20
CHUNK_BYTES = 1 << 20  # of records: a chunk is written at the first flush (or batch's end) past this size,
CHUNK_SECONDS = 0.25  # or at the first flush this long after its first record
COMPRESSION = "zstd"
ZSTD_LEVEL = 3
PENDING_SUFFIX = ".pending"
# The pending file is emptied once it holds this much and its records are all in chunks: a
# truncation costs about as much as an fdatasync, and one per chunk took a tenth off ingest
# (a reader passes over the frames whose records a chunk holds, so keeping them costs nothing)
PENDING_KEPT_BYTES = 4 << 20
ACKNOWLEDGED_NAME = "acked"
_FRAME_HEAD = struct.Struct("<II")  # a pending frame's length and CRC-32
FSYNC_ENV = "TEACHBUS_JOURNAL_FSYNC"  # "0": flush without fsync (throw-away journals only, see above)
# opcode, length, message start time, end time, uncompressed size, crc, length of the compression's name;
# then the name, and the compressed records' length
_CHUNK_HEAD = struct.Struct("<BQQQQII")
_U64 = struct.Struct("<Q")
_CHUNK_FIELDS_BYTES = _CHUNK_HEAD.size - 9 + _U64.size  # and the compression's name
_MESSAGE_INDEX_HEAD = struct.Struct("<BQHI")  # opcode, length, channel, length of its (time, offset) pairs
_CHUNK_OPCODE, _MESSAGE_INDEX_OPCODE = 0x06, 0x07


def metadata_checksum(metadata: dict[str, str]) -> str:
    """The CRC-32 of the metadata's pairs (all but the checksum's own), sorted, as 8 hex digits."""
    crc = 0
    for key, value in sorted(metadata.items()):
        if key != CHECKSUM_KEY:
            crc = zlib.crc32(b"%d:%s%d:%s" % (len(key), key.encode(), len(value), value.encode()), crc)
    return f"{crc:08x}"


def fsync_by_default() -> bool:
    return os.environ.get(FSYNC_ENV, "1").strip() != "0"


def segment_paths(path: Path) -> list[Path]:
    """The journal's files in order: the file itself, or a directory's segments."""
    if path.is_dir():
        return sorted(path.glob(SEGMENT_GLOB))
    return [path]


def next_segment(directory: Path) -> Path:
    existing = segment_paths(directory)
    index = int(existing[-1].stem.split("-")[1]) + 1 if existing else 0
    return directory / f"segment-{index:05d}.mcap"


def _schema_for_topic(topic: str) -> tuple[str, bytes]:
    if topic.startswith("in/"):
        return _input_schema()
    return _event_schema(topic.split("/", 1)[1])


# A schema depends only on the record's type, so each is made once a process: a new journal (a
# generated trial's, a test's) wrote its two dozen schemas again, a third of a tabletop trial's CPU
# once inputs held terms (2026-12-25, twelfth session, docs/performance.md).
@functools.cache
def _input_schema() -> tuple[str, bytes]:
    return "teachbus.Input", schema_bytes(foxglove_schema(export.input_schema()))


@functools.cache
def _event_schema(kind: str) -> tuple[str, bytes]:
    event_type = next(t for t in events.EVENT_TYPES if t.__struct_config__.tag == kind)
    return f"teachbus.{event_type.__name__}", schema_bytes(foxglove_schema(export.event_schema(event_type)))


def _message(channel: int, seq: int, time_ns: int, data: bytes) -> bytes:
    return _MESSAGE_HEAD.pack(_MESSAGE_OPCODE, _MESSAGE_FIELDS_BYTES + len(data), channel, seq & _LOW_32_BITS,
                              time_ns, seq) + data


class _MessageStatistics:
    """How many messages each channel has, and their first and last log times (for the summary)."""

    def __init__(self) -> None:
        self.per_channel: dict[int, int] = {}
        self.first_time: int | None = None
        self.last_time = 0

    def count(self, channel: int, n: int, first_time: int, last_time: int) -> None:
        self.per_channel[channel] = self.per_channel.get(channel, 0) + n
        if self.first_time is None or first_time < self.first_time:
            self.first_time = first_time
        if last_time > self.last_time:
            self.last_time = last_time


class _Chunk:
    """The messages of the chunk being built: their bytes and log times, and which channel each
    run of them is on. Their message indexes are worked out when the chunk is written, so a
    message costs two list appends here."""

    def __init__(self) -> None:
        self.parts: list[bytes] = []  # one Message record each
        self.times: list[int] = []  # each one's log time
        self.runs: list[tuple[int, int]] = []  # (channel, index of the first message of a run on it)
        self.size = 0  # bytes in `parts`, as of the last `add_message` or `extend`
        self.pending_from = 0  # the first of `parts` not yet in the pending file
        self.opened_at = 0.0  # when its first record came (monotonic seconds; no decision depends on it)
        self.first_time: int | None = None
        self.last_time = 0

    def add_message(self, channel: int, time_ns: int, record: bytes) -> None:
        if not self.runs or self.runs[-1][0] != channel:
            self.runs.append((channel, len(self.parts)))
        self.parts.append(record)
        self.times.append(time_ns)
        self.size += len(record)
        self.note_times(time_ns, time_ns)

    def note_times(self, first_time: int, last_time: int) -> None:
        """Widen the chunk's time range (a batch's range covers each of its chunks)."""
        if self.first_time is None or first_time < self.first_time:
            self.first_time = first_time
        if last_time > self.last_time:
            self.last_time = last_time

    def message_indexes(self) -> dict[int, bytes]:
        """Each channel's (log time, offset in the chunk) pairs, as MCAP's little-endian uint64s."""
        offsets = array("Q", [0])
        offsets.extend(accumulate(map(len, self.parts)))
        times = array("Q", self.times)
        ranges: dict[int, list[tuple[int, int]]] = {}
        for (channel, start), (_, end) in zip(self.runs, self.runs[1:] + [(0, len(self.parts))]):
            ranges.setdefault(channel, []).append((start, end))
        out: dict[int, bytes] = {}
        for channel, spans in ranges.items():
            n = sum(end - start for start, end in spans)
            pairs = array("Q", bytes(16 * n))
            if len(spans) == 1:
                (start, end), = spans
                pairs[0::2], pairs[1::2] = times[start:end], offsets[start:end]
            else:
                pairs[0::2] = array("Q", (t for start, end in spans for t in times[start:end]))
                pairs[1::2] = array("Q", (o for start, end in spans for o in offsets[start:end]))
            if sys.byteorder != "little":
                pairs.byteswap()
            out[channel] = pairs.tobytes()
        return out


class McapJournal:
    """Appends entries to a new segment file; `flush` makes them durable (see the module's
    docstring: the pending file, or a closed chunk, then fsync)."""

    def __init__(self, path: Path, metadata: dict[str, str] | None = None, fsync: bool | None = None,
                 compression: str = COMPRESSION, chunk_seconds: float = CHUNK_SECONDS, clock=time.monotonic) -> None:
        """`compression`: "zstd", or "" for chunks as they are (as teachbus wrote them before
        2026-12-24: a journal to read with a hex dump); `chunk_seconds` 0: a chunk per flush;
        `clock`: the seconds a chunk's age is told by (monotonic; no decision depends on it)."""
        if compression not in ("zstd", ""):
            raise ValueError(f"unknown chunk compression {compression!r} (zstd, or none)")
        path = Path(path)
        if path.suffix == ".mcap":
            path.parent.mkdir(parents=True, exist_ok=True)
            self.path = path
        else:
            path.mkdir(parents=True, exist_ok=True)
            self.path = next_segment(path)
        self._journal_path = path
        self._fsync = fsync_by_default() if fsync is None else fsync
        self._file = open(self.path, "wb", buffering=WRITE_BUFFER_BYTES)
        self._pending = _PendingFile(pending_path(self.path))
        self._acknowledged = _AcknowledgedFile(acknowledged_path(path))
        self._chunk = _Chunk()
        self._chunk_indexes: list[_ChunkPlace] = []
        self._compression = compression
        self._compress = zstandard.ZstdCompressor(level=ZSTD_LEVEL).compress if compression else bytes
        self._chunk_seconds = chunk_seconds
        self._clock = clock
        self._builder = RecordBuilder()
        self._schemas: dict[str, Schema] = {}  # by name
        self._channels: dict[str, Channel] = {}  # by topic
        self._channel_by_type: dict[type, int] = {}  # a record's channel by its (body) type, found once
        self._metadata_indexes: list[MetadataIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._statistics = _MessageStatistics()
        self._highest_seq = 0  # of the engine records given so far
        self._file_unsynced = False  # written to the segment since its last fsync
        self._pending_stale = False  # the pending file holds records of chunks written since
        self._closed = False
        self._file.write(MAGIC)
        self._write_record(Header(profile=PROFILE, library=LIBRARY))
        self._add_metadata(METADATA_NAME, {**(metadata or {}), SCHEMA_VERSION_KEY: str(SCHEMA_VERSION)})
        self.flush()
        if self._fsync:
            _fsync_directory(self.path.parent)  # the new files' names are durable too

    # -- records: the engine's, and others through a narrow interface -------------------------

    def append(self, entry: Entry) -> None:
        self._write_message(self._channel_of(entry), entry.seq, entry.time_ns, entry.data)
        if entry.seq > self._highest_seq:
            self._highest_seq = entry.seq

    def extend(self, entries: list[Entry]) -> None:
        """`append` each entry: a stream of percepts comes in runs of them."""
        pack, opcode, fields_bytes, low_bits, envelope = (_MESSAGE_HEAD.pack, _MESSAGE_OPCODE, _MESSAGE_FIELDS_BYTES,
                                                          _LOW_32_BITS, inputs.Input)
        if not entries:
            return
        first_time, last_time = min(e.time_ns for e in entries), max(e.time_ns for e in entries)
        last_type, channel = None, 0
        chunk = self._chunk
        if not chunk.parts:
            chunk.opened_at = self._clock()
        add, add_time, runs = chunk.parts.append, chunk.times.append, chunk.runs
        start = len(chunk.parts)
        for entry in entries:
            record = entry.record
            key = type(record.body) if type(record) is envelope else type(record)
            if key is not last_type:
                channel = self._channel_by_type.get(key)
                if channel is None:  # a new channel: written ahead of the chunk
                    channel = self._channel_of(entry)
                last_type = key
                if not runs or runs[-1][0] != channel:
                    runs.append((channel, len(chunk.parts)))
            seq, t, data = entry.seq, entry.time_ns, entry.data
            add(pack(opcode, fields_bytes + len(data), channel, seq & low_bits, t, seq) + data)
            add_time(t)
        chunk.size += sum(map(len, chunk.parts[start:]))
        chunk.note_times(first_time, last_time)
        self._highest_seq = max(self._highest_seq, entries[-1].seq, entries[0].seq)
        if chunk.size >= CHUNK_BYTES:  # checked once a batch: a chunk holds at least one
            self._end_chunk()

    def add_channel(self, topic: str, schema_name: str, schema_data: bytes) -> int:
        """The id of `topic`'s channel (`json` messages, a `jsonschema` schema), registered
        the first time: for messages that are not engine records, written with `write_extra`."""
        channel = self._channels.get(topic)
        if channel is None:
            schema = self._schemas.get(schema_name)
            if schema is None:
                schema = Schema(id=len(self._schemas) + 1, name=schema_name, encoding="jsonschema", data=schema_data)
                self._schemas[schema_name] = schema
                self._write_ahead_of_chunk(schema)
            channel = Channel(id=len(self._channels) + 1, topic=topic, message_encoding="json", schema_id=schema.id,
                              metadata={})
            self._channels[topic] = channel
            self._write_ahead_of_chunk(channel)
        return channel.id

    def write_extra(self, channel: int, seq: int, time_ns: int, data: bytes) -> None:
        """One message on `channel` (from `add_channel`), at simulated time `time_ns`, with
        sequence number `seq` (a derived message's: the record it comes from)."""
        self._write_message(channel, seq, time_ns, data)

    def attach(self, name: str, media_type: str, data: bytes, time_ns: int = 0) -> None:
        offset, length = self._write_record(Attachment(create_time=time_ns, log_time=time_ns, name=name,
                                                       media_type=media_type, data=data))
        self._attachment_indexes.append(AttachmentIndex(offset=offset, length=length, log_time=time_ns,
                                                        create_time=time_ns, data_size=len(data), name=name,
                                                        media_type=media_type))

    def flush(self) -> None:
        """Every record so far on stable storage (unless fsync is off): the chunk being built
        is written to the segment once it is `CHUNK_BYTES` large or `CHUNK_SECONDS` old, and its
        records are otherwise appended to the pending file; then the acknowledged seq is noted."""
        chunk = self._chunk
        if chunk.parts and (chunk.size >= CHUNK_BYTES or self._clock() - chunk.opened_at >= self._chunk_seconds):
            self._end_chunk()  # its records reach stable storage with the segment's fsync below
            chunk = self._chunk
        self._file.flush()
        if self._file_unsynced:  # a chunk, or a channel the pending records name
            if self._fsync:
                _fdatasync(self._file.fileno())
            self._file_unsynced = False
        if self._pending_stale and chunk.pending_from == 0 and self._pending.size >= PENDING_KEPT_BYTES:
            self._pending.clear()  # every record in it is in the segment's chunks now, on stable storage
            self._pending_stale = False
        if len(chunk.parts) > chunk.pending_from:
            self._pending.append(b"".join(chunk.parts[chunk.pending_from:]), self._fsync)
            chunk.pending_from = len(chunk.parts)
        self._acknowledged.note(self._highest_seq)

    def close(self) -> None:
        """Write the summary (what `mcap info` and viewers read first) and the footer."""
        if self._closed:
            return
        self._closed = True
        self._end_chunk()
        self._write_record(DataEnd(data_section_crc=0))
        summary_start = self._file.tell()
        self._file.write(summary_and_footer(summary_start, list(self._schemas.values()),
                                            list(self._channels.values()), self._summary_statistics(),
                                            [place.index() for place in self._chunk_indexes],
                                            self._attachment_indexes, self._metadata_indexes))
        self._file.flush()
        if self._fsync:
            _fdatasync(self._file.fileno())
        self._file.close()
        self._pending.remove()
        self._acknowledged.note(self._highest_seq)
        self._acknowledged.close()

    # -- inside ---------------------------------------------------------------------------------

    def _channel_of(self, entry: Entry) -> int:
        record = entry.record
        key = type(record.body) if type(record) is inputs.Input else type(record)
        channel = self._channel_by_type.get(key)
        if channel is None:
            channel = self._channel_by_type[key] = self.add_channel(entry.topic, *_schema_for_topic(entry.topic))
        return channel

    def _write_message(self, channel: int, seq: int, time_ns: int, data: bytes) -> None:
        if not self._chunk.parts:
            self._chunk.opened_at = self._clock()
        self._chunk.add_message(channel, time_ns, _message(channel, seq, time_ns, data))
        if self._chunk.size >= CHUNK_BYTES:
            self._end_chunk()

    def _write_ahead_of_chunk(self, record: McapRecord) -> None:
        """A schema or channel, into the file now: before the chunk being built, which uses it."""
        self._file.write(self._encode(record))
        self._file_unsynced = True

    def _end_chunk(self) -> None:
        """Write the chunk being built, compressed, then its message indexes (one write), and
        start a new one."""
        chunk = self._chunk
        if not chunk.parts:
            return
        self._chunk = _Chunk()
        data, place, counts = encode_chunk(chunk, self._file.tell(), self._compression, self._compress)
        for channel, n in counts.items():
            self._statistics.count(channel, n, place.first_time, place.last_time)
        self._file.write(data)
        self._chunk_indexes.append(place)
        self._file_unsynced = True
        self._pending_stale = self._pending_stale or chunk.pending_from > 0

    def _encode(self, record: McapRecord) -> bytes:
        record.write(self._builder)
        return self._builder.end()

    def _write_record(self, record: McapRecord) -> tuple[int, int]:
        """Write one record outside chunks (after the chunk being built); its (offset, length) in the file."""
        self._end_chunk()
        offset, data = self._file.tell(), self._encode(record)
        self._file.write(data)
        self._file_unsynced = True
        return offset, len(data)

    def _add_metadata(self, name: str, metadata: dict[str, str]) -> None:
        metadata = {**metadata, CHECKSUM_KEY: metadata_checksum(metadata)}
        offset, length = self._write_record(Metadata(name=name, metadata=dict(sorted(metadata.items()))))
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=length, name=name))

    def _summary_statistics(self) -> Statistics:
        stats = self._statistics
        return Statistics(attachment_count=len(self._attachment_indexes), channel_count=len(self._channels),
                          channel_message_counts=dict(stats.per_channel), chunk_count=len(self._chunk_indexes),
                          message_count=sum(stats.per_channel.values()),
                          message_start_time=stats.first_time or 0, message_end_time=stats.last_time,
                          metadata_count=len(self._metadata_indexes), schema_count=len(self._schemas))


def encode_chunk(chunk: _Chunk, start: int, compression: str, compress) -> tuple[bytes, "_ChunkPlace", dict[int, int]]:
    """A Chunk record of `chunk`'s messages (`compress`ed, named `compression`) and their
    message indexes, to be written at byte `start`; what the summary's chunk index says of
    it; how many messages each channel has in it."""
    records = b"".join(chunk.parts)
    compressed = compress(records)
    first_time, last_time = chunk.first_time or 0, chunk.last_time
    name = compression.encode()
    head = _CHUNK_HEAD.pack(_CHUNK_OPCODE, _CHUNK_FIELDS_BYTES + len(name) + len(compressed), first_time, last_time,
                            len(records), zlib.crc32(records), len(name)) + name + _U64.pack(len(compressed))
    indexes_start = start + len(head) + len(compressed)
    index_parts: list[bytes] = []
    index_offsets: dict[int, int] = {}
    counts: dict[int, int] = {}
    position = indexes_start
    for channel, pairs in chunk.message_indexes().items():
        counts[channel] = len(pairs) // 16
        index = _MESSAGE_INDEX_HEAD.pack(_MESSAGE_INDEX_OPCODE, 6 + len(pairs), channel, len(pairs)) + pairs
        index_offsets[channel] = position
        index_parts.append(index)
        position += len(index)
    place = _ChunkPlace(first_time, last_time, start, len(head) + len(compressed), index_offsets,
                        position - indexes_start, compression, len(compressed), len(records))
    return b"".join([head, compressed, *index_parts]), place, counts


class _ChunkPlace(NamedTuple):
    """What the summary's chunk index says of one chunk, kept small until `close` writes it
    (an hour's journal has thousands)."""
    first_time: int
    last_time: int
    start: int
    length: int
    message_index_offsets: dict[int, int]
    message_index_length: int
    compression: str
    compressed_size: int
    uncompressed_size: int

    def index(self) -> ChunkIndex:
        return ChunkIndex(message_start_time=self.first_time, message_end_time=self.last_time,
                          chunk_start_offset=self.start, chunk_length=self.length,
                          message_index_offsets=self.message_index_offsets,
                          message_index_length=self.message_index_length, compression=self.compression,
                          compressed_size=self.compressed_size, uncompressed_size=self.uncompressed_size)


def summary_and_footer(start: int, schemas: list[Schema], channels: list[Channel], statistics: Statistics,
                       chunk_indexes: list[ChunkIndex], attachment_indexes: list[AttachmentIndex],
                       metadata_indexes: list[MetadataIndex]) -> bytes:
    """The summary section written at `start` (after the data end), the footer with the CRC of
    both, and the closing magic: the end of a segment (`McapJournal.close`, `replay.repair`)."""
    builder = RecordBuilder()

    def encode(record: McapRecord) -> bytes:
        record.write(builder)
        return builder.end()

    groups: list[tuple[Opcode, list[McapRecord]]] = [
        (Opcode.SCHEMA, list(schemas)), (Opcode.CHANNEL, list(channels)), (Opcode.STATISTICS, [statistics]),
        (Opcode.CHUNK_INDEX, list(chunk_indexes)), (Opcode.ATTACHMENT_INDEX, list(attachment_indexes)),
        (Opcode.METADATA_INDEX, list(metadata_indexes)),
    ]
    parts: list[bytes] = []
    offsets: list[SummaryOffset] = []
    position = start
    for opcode, records in groups:
        if not records:
            continue
        group = b"".join(encode(r) for r in records)
        offsets.append(SummaryOffset(group_opcode=opcode, group_start=position, group_length=len(group)))
        parts.append(group)
        position += len(group)
    parts.extend(encode(o) for o in offsets)
    summary = b"".join(parts)
    footer = encode(Footer(summary_start=start, summary_offset_start=position, summary_crc=0))
    crc = zlib.crc32(footer[:-4], zlib.crc32(summary))  # the summary and the footer up to its crc
    return summary + encode(Footer(summary_start=start, summary_offset_start=position, summary_crc=crc)) + MAGIC


# -- the files beside a segment ---------------------------------------------------------------


def pending_path(segment: Path) -> Path:
    """Where a segment's records not yet in one of its chunks wait (see the module's docstring)."""
    return segment.with_name(segment.name + PENDING_SUFFIX)


def acknowledged_path(journal: Path) -> Path:
    """The file naming the highest seq the journal at `journal` (a directory, or one .mcap file) acknowledged."""
    journal = Path(journal)
    return journal.with_name(journal.name + ".acked") if journal.suffix == ".mcap" else journal / ACKNOWLEDGED_NAME


def is_journal_file(path: Path) -> bool:
    """A file a journal directory holds: a segment, a segment's pending file, the acked note."""
    name = Path(path).name
    return path.suffix == ".mcap" or name.endswith(".mcap" + PENDING_SUFFIX) or name == ACKNOWLEDGED_NAME


def frame(payload: bytes) -> bytes:
    """One flush's records as the pending file holds them: their length, their CRC-32, them."""
    return _FRAME_HEAD.pack(len(payload), zlib.crc32(payload)) + payload


def acknowledged_text(seq: int) -> bytes:
    digits = b"%020d" % seq
    return b"%s %08x\n" % (digits, zlib.crc32(digits))


def read_acknowledged(journal: Path) -> tuple[int | None, str]:
    """The highest seq the journal acknowledged, and "" ; or None and why it is not known ("" if
    the journal never noted one: written before teachbus kept the note)."""
    try:
        text = acknowledged_path(journal).read_bytes()
    except FileNotFoundError:
        return None, ""
    except OSError as err:
        return None, f"cannot read {acknowledged_path(journal)}: {err.strerror or err}"
    digits, _, crc = text.strip().partition(b" ")
    if len(digits) != 20 or not digits.isdigit() or acknowledged_text(int(digits)) != text:
        return None, f"{acknowledged_path(journal)} does not read (a write cut short, as a power loss leaves it)"
    return int(digits), ""


def record_acknowledged(journal: Path, seq: int) -> None:
    """Say that the journal at `journal` acknowledged records up to `seq`, and no further (a
    resume that set damaged records aside: they are no longer the journal's)."""
    note = _AcknowledgedFile(acknowledged_path(journal))
    note.note(seq, force=True)
    note.close()


def set_aside(segment: Path) -> None:
    """Rename a segment (and its pending file) to `*.damaged`: kept for a look, no longer read."""
    segment = Path(segment)
    pending = pending_path(segment)
    if pending.exists():
        pending.rename(pending.with_name(pending.name + ".damaged"))
    segment.rename(segment.with_name(segment.name + ".damaged"))


class _PendingFile:
    """The records a segment holds outside its chunks so far, each flush's as one frame."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self._size = 0

    @property
    def size(self) -> int:
        return self._size

    def append(self, records: bytes, fsync: bool) -> None:
        data = frame(records)
        os.pwrite(self._fd, data, self._size)
        self._size += len(data)
        if fsync:
            _fdatasync(self._fd)

    def clear(self) -> None:
        """Empty it: its records are in chunks on stable storage (not fsynced: records left in it
        by a crash are copies, which the reader passes over)."""
        os.ftruncate(self._fd, 0)
        self._size = 0

    def remove(self) -> None:
        os.close(self._fd)
        with contextlib.suppress(OSError):
            self.path.unlink()


class _AcknowledgedFile:
    """The highest seq flushed, rewritten in place after each flush and never fsynced: it
    reaches the disk after the records it speaks of, so it may lag them, never run ahead."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self._fd: int | None = None
        self._noted = 0

    def note(self, seq: int, force: bool = False) -> None:
        if seq <= self._noted and not force:
            return
        if self._fd is None:
            self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT, 0o644)
        os.pwrite(self._fd, acknowledged_text(seq), 0)
        self._noted = seq

    def close(self) -> None:
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None


def _fdatasync(fd: int) -> None:
    (getattr(os, "fdatasync", None) or os.fsync)(fd)


def _fsync_directory(directory: Path) -> None:
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return  # a platform without directory handles
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)
