"""The journal on disk: MCAP, `json` message encoding with `jsonschema` schemas.

One channel per topic (`in/<kind>`, `events/<kind>`); `log_time` is simulated time and
`sequence` the engine's sequence number. Each schema is rewritten into the form Foxglove's
JSON Schema reader accepts (`replay.foxglove.foxglove_schema`). Next to the engine's
records the writer puts the scene as Foxglove messages (`foxglove/scene`, `foxglove/tf`,
derived from percepts by `replay.foxglove.SceneView`); they are not engine records, carry
the sequence number of the percepts they come from, and the reader skips them. Messages are written unchunked, so each flushed
record is complete on disk the moment `flush` returns: a killed engine loses nothing it
acknowledged. A journal path is a directory of segments (`segment-00000.mcap`, ...); a
resumed session writes the next segment.
"""

from __future__ import annotations

import os
import struct
from pathlib import Path

from mcap.writer import CompressionType, Writer

from engine.journal import Entry
from replay import foxglove
from schemas import events, export, inputs

SEGMENT_GLOB = "segment-*.mcap"
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")  # opcode, record length, channel, sequence, log_time, publish_time
_MESSAGE_OPCODE = 0x05
PROFILE = "teachbus"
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


class McapJournal:
    """Appends entries to a new segment file; `flush` makes them durable against a crash."""

    def __init__(self, path: Path, metadata: dict[str, str] | None = None, fsync: bool = False,
                 scene: bool = True) -> None:
        path = Path(path)
        if path.suffix == ".mcap":
            path.parent.mkdir(parents=True, exist_ok=True)
            self.path = path
        else:
            path.mkdir(parents=True, exist_ok=True)
            self.path = next_segment(path)
        self._fsync = fsync
        self._file = open(self.path, "wb", buffering=WRITE_BUFFER_BYTES)
        self._writer = Writer(self._file, use_chunking=False, compression=CompressionType.NONE)
        # mcap's add_message costs tens of microseconds in Python; a Message record is one
        # struct.pack. We write messages ourselves and keep the writer's statistics true, so
        # its summary (written by `finish`) still counts every message. Pinned: mcap < 2.
        self._statistics = self._writer._Writer__statistics
        self._writer.start(profile=PROFILE, library="teachbus")
        if metadata:
            self._writer.add_metadata("teachbus", dict(sorted(metadata.items())))
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._channel_by_type: dict[type, int] = {}  # a record's channel by its (body) type, found once
        self._closed = False
        self._scene = foxglove.SceneView() if scene else None
        self.flush()

    def _channel(self, topic: str, schema_name: str | None = None) -> int:
        channel = self._channels.get(topic)
        if channel is None:
            if schema_name is None:
                name, data = _schema_for_topic(topic)
            else:
                name, data = schema_name, foxglove.schema_bytes(foxglove.derived_schema(schema_name))
            schema = self._schemas.get(name)
            if schema is None:
                schema = self._writer.register_schema(name=name, encoding="jsonschema", data=data)
                self._schemas[name] = schema
            channel = self._writer.register_channel(topic=topic, message_encoding="json", schema_id=schema)
            self._writer._Writer__flush()  # unchunked, the writer buffers a Channel until its next record
            self._channels[topic] = channel
        return channel

    def _channel_of(self, entry: Entry) -> int:
        record = entry.record
        key = type(record.body) if type(record) is inputs.Input else type(record)
        channel = self._channel_by_type.get(key)
        if channel is None:
            channel = self._channel_by_type[key] = self._channel(entry.topic)
        return channel

    def append(self, entry: Entry) -> None:
        self._write_message(self._channel_of(entry), entry.seq, entry.time_ns, entry.data)
        if self._scene is not None:
            derived = self._scene.derive(entry)
            if derived:
                self._write_derived(derived)

    def extend(self, entries: list[Entry]) -> None:
        """`append` each entry, in one write: a stream of percepts comes in runs of them."""
        if len(entries) < 2:
            for entry in entries:
                self.append(entry)
            return
        pack, opcode, envelope = _MESSAGE_HEAD.pack, _MESSAGE_OPCODE, inputs.Input
        parts: list[bytes] = []
        add = parts.append
        channels: list[tuple[int, int]] = []  # (channel, index of its first record) where it changes
        last_type, channel = None, 0
        for entry in entries:
            record = entry.record
            key = type(record.body) if type(record) is envelope else type(record)
            if key is not last_type:
                channel, last_type = self._channel_of(entry), key
                channels.append((channel, len(parts)))
            t, data = entry.time_ns, entry.data
            add(pack(opcode, 22 + len(data), channel, entry.seq & 0xFFFFFFFF, t, t) + data)
        counts: dict[int, int] = {}
        for (channel, start), (_, end) in zip(channels, channels[1:] + [(0, len(parts))]):
            counts[channel] = counts.get(channel, 0) + end - start
        if self._scene is None:
            self._file.write(b"".join(parts))
        else:  # each scene message right after the record it comes from
            written = 0
            for index, derived in self._scene.derive_each(entries):
                self._file.write(b"".join(parts[written:index + 1]))
                written = index + 1
                self._write_derived(derived)
            self._file.write(b"".join(parts[written:]))
        times = [entry.time_ns for entry in entries]
        self._count_messages(counts, min(times), max(times))

    def _count_messages(self, counts: dict[int, int], first_t: int, last_t: int) -> None:
        """Keep the writer's statistics true for messages we wrote ourselves."""
        stats = self._statistics
        if stats.message_count == 0:
            stats.message_start_time, stats.message_end_time = first_t, last_t
        else:
            stats.message_start_time = min(stats.message_start_time, first_t)
            stats.message_end_time = max(stats.message_end_time, last_t)
        for channel, n in counts.items():
            stats.channel_message_counts[channel] += n
            stats.message_count += n

    def _write_derived(self, derived_messages) -> None:
        for derived in derived_messages:
            channel = self._channel(derived.topic, derived.schema_name)
            self._write_message(channel, derived.seq, derived.time_ns, derived.data)

    def _write_message(self, channel: int, seq: int, t: int, data: bytes) -> None:
        self._file.write(_MESSAGE_HEAD.pack(_MESSAGE_OPCODE, 22 + len(data), channel, seq & 0xFFFFFFFF, t, t) + data)
        self._count_messages({channel: 1}, t, t)

    def attach(self, name: str, media_type: str, data: bytes, time_ns: int = 0) -> None:
        self._writer.add_attachment(create_time=time_ns, log_time=time_ns, name=name, media_type=media_type, data=data)

    def flush(self) -> None:
        self._file.flush()
        if self._fsync:
            os.fsync(self._file.fileno())

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        if self._scene is not None:
            self._write_derived(self._scene.flush())  # a last scene change held back by its rate limit
        self._writer.finish()
        self._file.close()
