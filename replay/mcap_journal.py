"""The journal on disk: MCAP, `json` message encoding with `jsonschema` schemas.

One channel per topic (`in/<kind>`, `events/<kind>`); `log_time` is simulated time and
`publish_time` the engine's sequence number, whole (64 bits; the reader takes it from
there). MCAP's `sequence` field is 32 bits: it holds the sequence number's low 32 bits, for
tools that show it. Each schema is rewritten into the form Foxglove's JSON Schema reader
accepts (`replay.foxglove.foxglove_schema`), so a standard viewer opens the file as it is.

The journal holds engine records only. Messages of other kinds (the Foxglove scene,
`replay.foxglove.SceneJournal`) go into the same file through `add_channel` and
`write_extra`; the reader skips their topics.

Messages are written unchunked, so each flushed record is complete on disk the moment
`flush` returns: a killed engine loses nothing it acknowledged. A journal path is a
directory of segments (`segment-00000.mcap`, ...); a resumed session writes the next
segment. Every segment's `teachbus` metadata names the schema version it was written with.

The file is written with mcap's public record types (`mcap.records`); Message records are
packed here in one `struct.pack` (mcap's `Writer.add_message` costs tens of microseconds),
and the summary (schemas, channels, statistics, indexes) is written by `close`.
"""

from __future__ import annotations

import os
import struct
import zlib
from pathlib import Path

from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (Attachment, AttachmentIndex, Channel, DataEnd, Footer, Header, McapRecord, Metadata,
                          MetadataIndex, Schema, Statistics, SummaryOffset)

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
# A batch of records reaches the file in one write at its flush: each write lets go of the
# GIL, and a thread that gets it may keep it for a switch interval (5 ms) before handing back.
WRITE_BUFFER_BYTES = 1 << 20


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


class McapJournal:
    """Appends entries to a new segment file; `flush` makes them durable against a crash."""

    def __init__(self, path: Path, metadata: dict[str, str] | None = None, fsync: bool = False) -> None:
        path = Path(path)
        if path.suffix == ".mcap":
            path.parent.mkdir(parents=True, exist_ok=True)
            self.path = path
        else:
            path.mkdir(parents=True, exist_ok=True)
            self.path = next_segment(path)
        self._fsync = fsync
        self._file = open(self.path, "wb", buffering=WRITE_BUFFER_BYTES)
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

    # -- records: the engine's, and others through a narrow interface -------------------------

    def append(self, entry: Entry) -> None:
        self._write_message(self._channel_of(entry), entry.seq, entry.time_ns, entry.data)

    def extend(self, entries: list[Entry]) -> None:
        """`append` each entry, in one write: a stream of percepts comes in runs of them."""
        if len(entries) < 2:
            for entry in entries:
                self.append(entry)
            return
        pack, opcode, fields_bytes, low_bits, envelope = (_MESSAGE_HEAD.pack, _MESSAGE_OPCODE, _MESSAGE_FIELDS_BYTES,
                                                          _LOW_32_BITS, inputs.Input)
        parts: list[bytes] = []
        add = parts.append
        written = 0  # messages of this batch already in the file
        runs: list[tuple[int, int]] = []  # (channel, index of its first record) where it changes
        last_type, channel = None, 0
        for entry in entries:
            record = entry.record
            key = type(record.body) if type(record) is envelope else type(record)
            if key is not last_type:
                channel = self._channel_by_type.get(key)
                if channel is None:  # a new channel: its record goes right before its first message
                    self._file.write(b"".join(parts))
                    written += len(parts)
                    parts.clear()
                    channel = self._channel_of(entry)
                last_type = key
                runs.append((channel, written + len(parts)))
            seq, t, data = entry.seq, entry.time_ns, entry.data
            add(pack(opcode, fields_bytes + len(data), channel, seq & low_bits, t, seq) + data)
        self._file.write(b"".join(parts))
        first_time, last_time = min(e.time_ns for e in entries), max(e.time_ns for e in entries)
        for (channel, start), (_, end) in zip(runs, runs[1:] + [(0, written + len(parts))]):
            self._statistics.count(channel, end - start, first_time, last_time)

    def add_channel(self, topic: str, schema_name: str, schema_data: bytes) -> int:
        """The id of `topic`'s channel (`json` messages, a `jsonschema` schema), registered
        the first time: for messages that are not engine records, written with `write_extra`."""
        channel = self._channels.get(topic)
        if channel is None:
            schema = self._schemas.get(schema_name)
            if schema is None:
                schema = Schema(id=len(self._schemas) + 1, name=schema_name, encoding="jsonschema", data=schema_data)
                self._schemas[schema_name] = schema
                self._write_record(schema)
            channel = Channel(id=len(self._channels) + 1, topic=topic, message_encoding="json", schema_id=schema.id,
                              metadata={})
            self._channels[topic] = channel
            self._write_record(channel)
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
        self._file.flush()
        if self._fsync:
            os.fsync(self._file.fileno())

    def close(self) -> None:
        """Write the summary (what `mcap info` and viewers read first) and the footer."""
        if self._closed:
            return
        self._closed = True
        self._write_record(DataEnd(data_section_crc=0))
        summary_start = self._file.tell()
        summary, offsets_start = self._summary(summary_start)
        footer = self._encode(Footer(summary_start=summary_start, summary_offset_start=offsets_start, summary_crc=0))
        crc = zlib.crc32(footer[:-4], zlib.crc32(summary))  # the summary and the footer up to its crc
        self._file.write(summary)
        self._write_record(Footer(summary_start=summary_start, summary_offset_start=offsets_start, summary_crc=crc))
        self._file.write(MAGIC)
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
        self._file.write(_message(channel, seq, time_ns, data))
        self._statistics.count(channel, 1, time_ns, time_ns)

    def _encode(self, record: McapRecord) -> bytes:
        record.write(self._builder)
        return self._builder.end()

    def _write_record(self, record: McapRecord) -> tuple[int, int]:
        """Write one record; its (offset, length) in the file."""
        offset, data = self._file.tell(), self._encode(record)
        self._file.write(data)
        return offset, len(data)

    def _add_metadata(self, name: str, metadata: dict[str, str]) -> None:
        offset, length = self._write_record(Metadata(name=name, metadata=dict(sorted(metadata.items()))))
        self._metadata_indexes.append(MetadataIndex(offset=offset, length=length, name=name))

    def _summary_statistics(self) -> Statistics:
        stats = self._statistics
        return Statistics(attachment_count=len(self._attachment_indexes), channel_count=len(self._channels),
                          channel_message_counts=dict(stats.per_channel), chunk_count=0,
                          message_count=sum(stats.per_channel.values()),
                          message_start_time=stats.first_time or 0, message_end_time=stats.last_time,
                          metadata_count=len(self._metadata_indexes), schema_count=len(self._schemas))

    def _summary(self, start: int) -> tuple[bytes, int]:
        """The summary section written at `start`, and where its summary offsets begin."""
        groups: list[tuple[Opcode, list[McapRecord]]] = [
            (Opcode.SCHEMA, list(self._schemas.values())),
            (Opcode.CHANNEL, list(self._channels.values())),
            (Opcode.STATISTICS, [self._summary_statistics()]),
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
