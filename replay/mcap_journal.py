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

    def append(self, entry: Entry) -> None:
        record = entry.record
        key = type(record.body) if type(record) is inputs.Input else type(record)
        channel = self._channel_by_type.get(key)
        if channel is None:
            channel = self._channel_by_type[key] = self._channel(entry.topic)
        self._write_message(channel, entry.seq, entry.time_ns, entry.data)
        if self._scene is not None:
            derived = self._scene.derive(entry)
            if derived:
                self._write_derived(derived)

    def _write_derived(self, derived_messages) -> None:
        for derived in derived_messages:
            channel = self._channel(derived.topic, derived.schema_name)
            self._write_message(channel, derived.seq, derived.time_ns, derived.data)

    def _write_message(self, channel: int, seq: int, t: int, data: bytes) -> None:
        self._file.write(_MESSAGE_HEAD.pack(_MESSAGE_OPCODE, 22 + len(data), channel, seq & 0xFFFFFFFF, t, t) + data)
        stats = self._statistics
        if stats.message_count == 0:
            stats.message_start_time = stats.message_end_time = t
        elif t < stats.message_start_time:
            stats.message_start_time = t
        elif t > stats.message_end_time:
            stats.message_end_time = t
        stats.channel_message_counts[channel] += 1
        stats.message_count += 1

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
