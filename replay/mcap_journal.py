"""The journal on disk: MCAP, `json` message encoding with `jsonschema` schemas.

One channel per topic (`in/<kind>`, `events/<kind>`); `log_time` is simulated time and
`publish_time` the engine's sequence number, whole (64 bits; the reader takes it from
there). MCAP's `sequence` field is 32 bits: it holds the sequence number's low 32 bits, for
tools that show it. Each schema is rewritten into the form Foxglove's JSON Schema reader
accepts (`replay.foxglove.foxglove_schema`), so a standard viewer opens the file as it is.

The journal holds engine records only. Messages of other kinds (the Foxglove scene,
`replay.foxglove.SceneJournal`) go into the same file through `add_channel` and
`write_extra`; the reader skips their topics.

Records are written in chunks, one per `flush` (and one more whenever a chunk reaches
`CHUNK_BYTES` between flushes): uncompressed, each with the CRC-32 of its records and
followed by its message indexes; `close` writes the chunk indexes into the summary, so
Foxglove and `mcap` read the file indexed. Schemas and channels are written outside
chunks, ahead of the chunk of their first message, so a chunk that fails its CRC loses only
its own records (the reader checks that each channel's topic is a journal topic, and each
record of its channel's kind). `flush` writes the chunk and then fsyncs the file
(`fdatasync`), so what it covers is on stable storage when it returns: the shell publishes
acks only after it. `TEACHBUS_JOURNAL_FSYNC=0` turns the fsync off, for journals thrown away
whose acks need not mean stable storage: the baseline of the bench's durable-acks figure, and
the worker processes of the generated handover trials (`tests/sim/trials.py`, in tests and the
bench). No `teachbus` command sets it. A journal path is a directory of segments
(`segment-00000.mcap`, ...); a resumed session writes the next segment. Every segment's
`teachbus` metadata names the schema version it was written with and carries a checksum of
itself (metadata records sit outside chunks, so no chunk CRC covers them).

The file is written with mcap's public record types (`mcap.records`) and packed here
(Message, Chunk and MessageIndex records with `struct`; mcap's `Writer.add_message` costs
tens of microseconds a message).
"""

from __future__ import annotations

import os
import struct
import sys
import zlib
from array import array
from itertools import accumulate
from pathlib import Path

from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (Attachment, AttachmentIndex, Channel, ChunkIndex, DataEnd, Footer, Header, McapRecord,
                          Metadata, MetadataIndex, Schema, Statistics, SummaryOffset)

from engine.journal import Entry
from replay import foxglove
from schemas import SCHEMA_VERSION, events, export, inputs

SEGMENT_GLOB = "segment-*.mcap"
MAGIC = b"\x89MCAP0\r\n"
# opcode, record length, channel, sequence (low 32 bits), log_time (simulated), publish_time (the whole seq)
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")
_MESSAGE_OPCODE = 0x05
_MESSAGE_FIELDS_BYTES = 22  # channel, sequence, log_time, publish_time
_LOW_32_BITS = 0xFFFFFFFF  # MCAP's `sequence` is a uint32; the whole seq is in `publish_time`
PROFILE = "teachbus"
METADATA_NAME = "teachbus"
SCHEMA_VERSION_KEY = "schema_version"
CHECKSUM_KEY = "checksum"  # of the other metadata pairs (`metadata_checksum`)
# A batch of records reaches the file in one write at its flush: each write lets go of the
# GIL, and a thread that gets it may keep it for a switch interval (5 ms) before handing back.
WRITE_BUFFER_BYTES = 1 << 20
CHUNK_BYTES = 1 << 20  # a chunk ends at a flush, or at the end of a batch that takes it past this size
FSYNC_ENV = "TEACHBUS_JOURNAL_FSYNC"  # "0": flush without fsync (throw-away journals only, see above)
# opcode, length, message start time, end time, uncompressed size, crc, compression (""), records length
_CHUNK_HEAD = struct.Struct("<BQQQQIIQ")
_CHUNK_FIELDS_BYTES = _CHUNK_HEAD.size - 9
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
        return "teachbus.Input", foxglove.schema_bytes(foxglove.foxglove_schema(export.input_schema()))
    kind = topic.split("/", 1)[1]
    event_type = next(t for t in events.EVENT_TYPES if t.__struct_config__.tag == kind)
    return f"teachbus.{event_type.__name__}", foxglove.schema_bytes(foxglove.foxglove_schema(export.event_schema(event_type)))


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
    """Appends entries to a new segment file; `flush` makes them durable (chunk, then fsync)."""

    def __init__(self, path: Path, metadata: dict[str, str] | None = None, fsync: bool | None = None) -> None:
        path = Path(path)
        if path.suffix == ".mcap":
            path.parent.mkdir(parents=True, exist_ok=True)
            self.path = path
        else:
            path.mkdir(parents=True, exist_ok=True)
            self.path = next_segment(path)
        self._fsync = fsync_by_default() if fsync is None else fsync
        self._file = open(self.path, "wb", buffering=WRITE_BUFFER_BYTES)
        self._chunk = _Chunk()
        self._chunk_indexes: list[ChunkIndex] = []
        self._builder = RecordBuilder()
        self._schemas: dict[str, Schema] = {}  # by name
        self._channels: dict[str, Channel] = {}  # by topic
        self._channel_by_type: dict[type, int] = {}  # a record's channel by its (body) type, found once
        self._metadata_indexes: list[MetadataIndex] = []
        self._attachment_indexes: list[AttachmentIndex] = []
        self._statistics = _MessageStatistics()
        self._closed = False
        self._file.write(MAGIC)
        self._write_record(Header(profile=PROFILE, library="teachbus"))
        self._add_metadata(METADATA_NAME, {**(metadata or {}), SCHEMA_VERSION_KEY: str(SCHEMA_VERSION)})
        self.flush()
        if self._fsync:
            _fsync_directory(self.path.parent)  # the new file's name is durable too

    # -- records: the engine's, and others through a narrow interface -------------------------

    def append(self, entry: Entry) -> None:
        self._write_message(self._channel_of(entry), entry.seq, entry.time_ns, entry.data)

    def extend(self, entries: list[Entry]) -> None:
        """`append` each entry: a stream of percepts comes in runs of them."""
        pack, opcode, fields_bytes, low_bits, envelope = (_MESSAGE_HEAD.pack, _MESSAGE_OPCODE, _MESSAGE_FIELDS_BYTES,
                                                          _LOW_32_BITS, inputs.Input)
        if not entries:
            return
        first_time, last_time = min(e.time_ns for e in entries), max(e.time_ns for e in entries)
        last_type, channel = None, 0
        chunk = self._chunk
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
        """The records so far as a chunk, in the file and (unless fsync is off) on stable storage."""
        self._end_chunk()
        self._file.flush()
        if self._fsync:
            _fdatasync(self._file.fileno())

    def close(self) -> None:
        """Write the summary (what `mcap info` and viewers read first) and the footer."""
        if self._closed:
            return
        self._closed = True
        self._end_chunk()
        self._write_record(DataEnd(data_section_crc=0))
        summary_start = self._file.tell()
        summary, offsets_start = self._summary(summary_start)
        footer = self._encode(Footer(summary_start=summary_start, summary_offset_start=offsets_start, summary_crc=0))
        crc = zlib.crc32(footer[:-4], zlib.crc32(summary))  # the summary and the footer up to its crc
        self._file.write(summary)
        self._write_record(Footer(summary_start=summary_start, summary_offset_start=offsets_start, summary_crc=crc))
        self._file.write(MAGIC)
        self._file.flush()
        if self._fsync:
            _fdatasync(self._file.fileno())
        self._file.close()

    # -- inside ---------------------------------------------------------------------------------

    def _channel_of(self, entry: Entry) -> int:
        record = entry.record
        key = type(record.body) if type(record) is inputs.Input else type(record)
        channel = self._channel_by_type.get(key)
        if channel is None:
            channel = self._channel_by_type[key] = self.add_channel(entry.topic, *_schema_for_topic(entry.topic))
        return channel

    def _write_message(self, channel: int, seq: int, time_ns: int, data: bytes) -> None:
        self._chunk.add_message(channel, time_ns, _message(channel, seq, time_ns, data))
        if self._chunk.size >= CHUNK_BYTES:
            self._end_chunk()

    def _write_ahead_of_chunk(self, record: McapRecord) -> None:
        """A schema or channel, into the file now: before the chunk being built, which uses it."""
        self._file.write(self._encode(record))

    def _end_chunk(self) -> None:
        """Write the chunk being built, then its message indexes (one write), and start a new one."""
        chunk = self._chunk
        if not chunk.parts:
            return
        self._chunk = _Chunk()
        records = b"".join(chunk.parts)
        first_time, last_time = chunk.first_time or 0, chunk.last_time
        head = _CHUNK_HEAD.pack(_CHUNK_OPCODE, _CHUNK_FIELDS_BYTES + len(records), first_time, last_time, len(records),
                                zlib.crc32(records), 0, len(records))
        start = self._file.tell()
        indexes_start = start + len(head) + len(records)
        index_parts: list[bytes] = []
        index_offsets: dict[int, int] = {}
        position = indexes_start
        for channel, pairs in chunk.message_indexes().items():
            self._statistics.count(channel, len(pairs) // 16, first_time, last_time)
            index = _MESSAGE_INDEX_HEAD.pack(_MESSAGE_INDEX_OPCODE, 6 + len(pairs), channel, len(pairs)) + pairs
            index_offsets[channel] = position
            index_parts.append(index)
            position += len(index)
        self._file.write(b"".join([head, records, *index_parts]))
        self._chunk_indexes.append(ChunkIndex(
            message_start_time=first_time, message_end_time=last_time, chunk_start_offset=start,
            chunk_length=len(head) + len(records), message_index_offsets=index_offsets,
            message_index_length=position - indexes_start, compression="", compressed_size=len(records),
            uncompressed_size=len(records)))

    def _encode(self, record: McapRecord) -> bytes:
        record.write(self._builder)
        return self._builder.end()

    def _write_record(self, record: McapRecord) -> tuple[int, int]:
        """Write one record outside chunks (after the chunk being built); its (offset, length) in the file."""
        self._end_chunk()
        offset, data = self._file.tell(), self._encode(record)
        self._file.write(data)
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

    def _summary(self, start: int) -> tuple[bytes, int]:
        """The summary section written at `start`, and where its summary offsets begin."""
        groups: list[tuple[Opcode, list[McapRecord]]] = [
            (Opcode.SCHEMA, list(self._schemas.values())),
            (Opcode.CHANNEL, list(self._channels.values())),
            (Opcode.STATISTICS, [self._summary_statistics()]),
            (Opcode.CHUNK_INDEX, list(self._chunk_indexes)),
            (Opcode.ATTACHMENT_INDEX, list(self._attachment_indexes)),
            (Opcode.METADATA_INDEX, list(self._metadata_indexes)),
        ]
        parts: list[bytes] = []
        offsets: list[SummaryOffset] = []
        position = start
        for opcode, records in groups:
            if not records:
                continue
            group = b"".join(self._encode(r) for r in records)
            offsets.append(SummaryOffset(group_opcode=opcode, group_start=position, group_length=len(group)))
            parts.append(group)
            position += len(group)
        parts.extend(self._encode(o) for o in offsets)
        return b"".join(parts), position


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
