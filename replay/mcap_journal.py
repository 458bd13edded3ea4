"""The journal on disk: MCAP, `json` message encoding with `jsonschema` schemas.

One channel per topic (`in/<kind>`, `events/<kind>`); `log_time` is simulated time and
`sequence` the engine's sequence number. Messages are written unchunked, so each flushed
record is complete on disk the moment `flush` returns: a killed engine loses nothing it
acknowledged. A journal path is a directory of segments (`segment-00000.mcap`, ...); a
resumed session writes the next segment.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from mcap.writer import CompressionType, Writer

from engine.journal import Entry
from schemas import events, export

SEGMENT_GLOB = "segment-*.mcap"
PROFILE = "teachbus"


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
        return "teachbus.Input", json.dumps(export.input_schema(), sort_keys=True).encode()
    kind = topic.split("/", 1)[1]
    event_type = next(t for t in events.EVENT_TYPES if t.__struct_config__.tag == kind)
    return f"teachbus.{event_type.__name__}", json.dumps(export.event_schema(event_type), sort_keys=True).encode()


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
        self._file = open(self.path, "wb")
        self._writer = Writer(self._file, use_chunking=False, compression=CompressionType.NONE)
        self._writer.start(profile=PROFILE, library="teachbus")
        if metadata:
            self._writer.add_metadata("teachbus", dict(sorted(metadata.items())))
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._closed = False
        self.flush()

    def _channel(self, topic: str) -> int:
        channel = self._channels.get(topic)
        if channel is None:
            name, data = _schema_for_topic(topic)
            schema = self._schemas.get(name)
            if schema is None:
                schema = self._writer.register_schema(name=name, encoding="jsonschema", data=data)
                self._schemas[name] = schema
            channel = self._writer.register_channel(topic=topic, message_encoding="json", schema_id=schema)
            self._channels[topic] = channel
        return channel

    def append(self, entry: Entry) -> None:
        self._writer.add_message(
            channel_id=self._channel(entry.topic),
            log_time=entry.time_ns,
            publish_time=entry.time_ns,
            data=entry.data,
            sequence=entry.seq & 0xFFFFFFFF,
        )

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
        self._writer.finish()
        self._file.close()
