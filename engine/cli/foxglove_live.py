"""`teachbus run ... --foxglove`: a live Foxglove WebSocket server streaming the session.

It carries the same channels as the journal (`in/<kind>`, `events/<kind>` with the same
Foxglove-compatible JSON Schemas, and the derived `foxglove/scene` and `foxglove/tf`), so
Foxglove shows a running session the way it shows its journal afterwards. Every channel is
advertised when the server starts, so a client that connects early sees them all.

Use it from the session runner as the engine shell's `on_entries` hook:

    live = FoxgloveLive(port=8765)
    live.start()
    shell = EngineShell(engine, bus, on_entries=live.publish)
    ...
    live.stop()

or, in a process that only sees the bus (the engine in its own process, `run_zenoh`), fed
from the records the shell publishes on `teachbus/<session>/events`:

    bus.subscribe(events_key(session), lambda key, payload: live.publish_bus_message(payload))

Then open Foxglove, "Open connection", `ws://127.0.0.1:8765`.
"""

from __future__ import annotations

import threading
import warnings
from typing import Callable, Iterable

from engine.journal import Entry
from replay import foxglove as fox
from schemas import events, export, inputs

DEFAULT_PORT = 8765


def _topics() -> list[tuple[str, str, dict]]:
    """(topic, schema name, JSON Schema) of every channel a session can have."""
    input_schema = fox.foxglove_schema(export.input_schema())
    out = [(f"in/{kind}", "teachbus.Input", input_schema) for kind in inputs.INPUT_KINDS]
    for t in events.EVENT_TYPES:
        out.append((f"events/{t.__struct_config__.tag}", f"teachbus.{t.__name__}", fox.foxglove_schema(export.event_schema(t))))
    out.append((fox.SCENE_TOPIC, fox.SCENE_SCHEMA, fox.sdk_json_schema(fox.SCENE_SCHEMA)))
    out.append((fox.TRANSFORMS_TOPIC, fox.TRANSFORMS_SCHEMA, fox.sdk_json_schema(fox.TRANSFORMS_SCHEMA)))
    return out


class _Listener:
    """Tells `FoxgloveLive` when a client subscribes (for tests and for `wait_for_subscriber`)."""

    def __init__(self, on_subscribe: Callable[[str], None]) -> None:
        self._on_subscribe = on_subscribe

    def on_subscribe(self, client, channel) -> None:
        self._on_subscribe(channel.topic)

    def on_unsubscribe(self, client, channel) -> None:
        return None


class FoxgloveLive:
    """A Foxglove WebSocket server on its own SDK context; `publish(entries)` streams them."""

    def __init__(self, host: str = "127.0.0.1", port: int = DEFAULT_PORT, name: str = "teachbus",
                 fixtures: tuple = ()) -> None:
        self.host = host
        self.requested_port = port
        self.name = name
        self._server = None
        self._context = None
        self._channels: dict[str, object] = {}
        self._scene = fox.SceneView(fixtures=fixtures)  # the scene file's table, drawn in every scene message
        self._lock = threading.Lock()
        self._subscribed = threading.Condition()
        self._subscriptions: list[str] = []

    @property
    def port(self) -> int:
        return self._server.port if self._server is not None else 0

    @property
    def url(self) -> str:
        return f"ws://{self.host}:{self.port}"

    def start(self) -> "FoxgloveLive":
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", DeprecationWarning)
            import foxglove

        self._context = foxglove.Context()
        for topic, schema_name, schema in _topics():
            data = fox.schema_bytes(schema)
            self._channels[topic] = foxglove.Channel(
                topic, schema=foxglove.Schema(name=schema_name, encoding="jsonschema", data=data),
                message_encoding="json", context=self._context)
        self._server = foxglove.start_server(name=self.name, host=self.host, port=self.requested_port,
                                             context=self._context, server_listener=_Listener(self._note_subscription))
        return self

    def _note_subscription(self, topic: str) -> None:
        with self._subscribed:
            self._subscriptions.append(topic)
            self._subscribed.notify_all()

    def wait_for_subscriber(self, topic: str, timeout_s: float) -> bool:
        """Block until some client subscribed to `topic` (or `timeout_s` passed)."""
        with self._subscribed:
            return self._subscribed.wait_for(lambda: topic in self._subscriptions, timeout_s)

    def publish(self, entries: Iterable[Entry]) -> None:
        """Stream journaled records, and the scene messages they imply (an `on_entries` hook)."""
        if self._server is None:
            return
        with self._lock:
            for entry in entries:
                channel = self._channels.get(entry.topic)
                if channel is not None:
                    channel.log(bytes(entry.data), log_time=entry.time_ns)
                for derived in self._scene.derive(entry):
                    self._channels[derived.topic].log(derived.data, log_time=derived.time_ns)

    def publish_bus_message(self, payload: bytes) -> None:
        """Stream one record as `EngineShell` publishes it on `events` (`shell.entry_message`)."""
        entry = entry_from_bus_message(payload)
        if entry is not None:
            self.publish([entry])

    def stop(self) -> None:
        server, self._server = self._server, None
        if server is not None:
            server.stop()
        for channel in self._channels.values():
            channel.close()
        self._channels.clear()

    def __enter__(self) -> "FoxgloveLive":
        return self.start()

    def __exit__(self, *exc) -> None:
        self.stop()


def entry_from_bus_message(payload: bytes) -> Entry | None:
    """The journal entry inside an `events` message, or None if it is not one."""
    import json

    import msgspec

    from schemas import codec

    marker = payload.find(b'"record":')
    if not payload.startswith(b"{") or marker < 0 or not payload.endswith(b"}"):
        return None
    try:
        head = json.loads(payload[:marker].rstrip(b",") + b"}")
        data = payload[marker + len(b'"record":'):-1]
        topic = head["topic"]
        record = codec.decode_input(data) if topic.startswith("in/") else codec.decode_event(data)
        return Entry(int(head["seq"]), int(head["time_ns"]), record, bytes(data))
    except (ValueError, KeyError, TypeError, msgspec.ValidationError, msgspec.DecodeError):
        return None
