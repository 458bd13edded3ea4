"""The bus: Zenoh sessions in peer mode (the keys teachbus uses are built in `schemas.keys`).

Closed by default: multicast scouting and gossip are off (a peer talks only to the endpoints
it was given, and is never told of peers that reached another one), a session that connects
somewhere (an adapter) listens nowhere, so only the peers it connected to can reach it, and
any other listens on loopback only (`tcp/127.0.0.1`, a free port), unless `listen` or the
configuration file says otherwise. Both `ZenohBus` and `LocalBus` (the same calls in one process,
for tests) have the calls of `schemas.bus.Bus`, which the engine's shell takes.

Publications: the journal stream (`events`) is for observers, so it drops what a slow
subscriber cannot take, at low priority; acks and effects block (never lost) at high priority,
in their own queue, so they never wait behind `events`.
"""

from __future__ import annotations

import json
import threading
from dataclasses import dataclass, field
from typing import Callable

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"
LOOPBACK_LISTEN = "tcp/127.0.0.1:0"  # where a session listens when nothing says where
LOOPBACK_LISTEN_TLS = "tls/127.0.0.1:0"  # the same, for a session with a certificate to serve with
DROP_WAIT = "transport/link/tx/queue/congestion_control/drop/wait_before_drop"
DROP_WAIT_US = 100
INPUT_QUEUE = 4096  # inputs waiting for the engine thread, at most; a full queue slows the publishers


@dataclass(frozen=True)
class BusConfig:
    """Where a peer listens and whom it connects to; `config_file` is a Zenoh JSON5 file."""

    listen: tuple[str, ...] = ()
    connect: tuple[str, ...] = ()
    config_file: str | None = None
    multicast: bool = False
    gossip: bool = False  # tell peers of other peers (Zenoh's scouting/gossip), where a deployment needs it
    extra: dict[str, str] = field(default_factory=dict)  # json5 path -> json5 value


def zenoh_config(config: BusConfig):
    import zenoh

    conf = zenoh.Config.from_file(config.config_file) if config.config_file else zenoh.Config()
    conf.insert_json5("mode", '"peer"')
    conf.insert_json5("scouting/multicast/enabled", "true" if config.multicast else "false")
    if config.gossip or json.loads(conf.get_json("scouting/gossip/enabled")) is None:  # a file's own choice stands
        conf.insert_json5("scouting/gossip/enabled", "true" if config.gossip else "false")
    # a full queue of `events` (the only DROP publication) waits this long before dropping: a
    # stopped reader then hardly slows the engine (Zenoh's default, 1 ms, cut a flood to a few
    # thousand inputs a second); a reader slower than a flood loses some events either way
    if conf.get_json(DROP_WAIT) == zenoh.Config().get_json(DROP_WAIT):  # a file's own choice stands
        conf.insert_json5(DROP_WAIT, str(DROP_WAIT_US))
    if config.connect:
        conf.insert_json5("connect/endpoints", json.dumps(list(config.connect)))
    if config.listen:
        conf.insert_json5("listen/endpoints", json.dumps(list(config.listen)))
    elif conf.get_json("listen/endpoints") == zenoh.Config().get_json("listen/endpoints"):  # a file's own choice stands
        connects = json.loads(conf.get_json("connect/endpoints"))
        serves_tls = json.loads(conf.get_json("transport/link/tls/listen_certificate")) is not None
        conf.insert_json5("listen/endpoints", json.dumps([] if connects else [LOOPBACK_LISTEN_TLS if serves_tls else LOOPBACK_LISTEN]))
    for path, value in sorted(config.extra.items()):
        conf.insert_json5(path, value)
    return conf


class ZenohBus:
    """One Zenoh session; callbacks get (key, payload bytes) and must not block."""

    def __init__(self, config: BusConfig) -> None:
        import zenoh

        self._zenoh = zenoh
        self.session = zenoh.open(zenoh_config(config))
        self._declared: list[object] = []
        self._publishers: dict[str, object] = {}

    def _publisher(self, key: str):
        pub = self._publishers.get(key)
        if pub is None:
            congestion, priority = _publication(self._zenoh, key)
            pub = self._publishers[key] = self.session.declare_publisher(
                key, congestion_control=congestion, priority=priority)
            self._declared.append(pub)
        return pub

    def put(self, key: str, payload: bytes) -> None:
        self._publisher(key).put(payload)

    def has_subscribers(self, key: str) -> bool:
        """Whether anyone listens on `key` now, so a publisher may skip encoding for nobody."""
        return self._publisher(key).matching_status.matching

    def subscribe_fifo(self, key_expr: str, capacity: int = INPUT_QUEUE) -> "FifoSubscription":
        """A subscription whose samples wait in a bounded queue inside Zenoh for a thread to take
        them: three times the throughput of a Python callback per sample. A full queue holds up
        Zenoh's receiving, and so (BLOCK) the publishers, instead of growing: `capacity` samples
        (the engine's shell keeps that within a number of bytes: `engine.shell.input_queue_slots`)."""
        sub = self.session.declare_subscriber(key_expr, self._zenoh.handlers.FifoChannel(capacity))
        self._declared.append(sub)
        return FifoSubscription(sub)

    def subscribe(self, key_expr: str, callback: Callable[[str, bytes], None]) -> object:
        sub = self.session.declare_subscriber(key_expr, lambda s: callback(str(s.key_expr), s.payload.to_bytes()))
        self._declared.append(sub)
        return sub

    def token(self, key: str) -> object:
        tok = self.session.liveliness().declare_token(key)
        self._declared.append(tok)
        return tok

    def watch_liveliness(self, key_expr: str, callback: Callable[[str, bool], None]) -> object:
        put = self._zenoh.SampleKind.PUT
        sub = self.session.liveliness().declare_subscriber(
            key_expr, lambda s: callback(str(s.key_expr), s.kind == put), history=True
        )
        self._declared.append(sub)
        return sub

    def serve(self, key: str, answer: Callable[[], bytes]) -> object:
        def reply(query) -> None:
            query.reply(key, answer())

        q = self.session.declare_queryable(key, reply)
        self._declared.append(q)
        return q

    def query(self, key: str, timeout_s: float) -> list[bytes]:
        replies = self.session.get(key, timeout=timeout_s)
        return [r.ok.payload.to_bytes() for r in replies if r.ok is not None]

    def close(self) -> None:
        for d in reversed(self._declared):
            undeclare = getattr(d, "undeclare", None)
            if undeclare is not None:
                try:
                    undeclare()
                except Exception:  # noqa: BLE001 - the session may already be closing
                    pass
        self._declared.clear()
        self.session.close()

    def __enter__(self) -> "ZenohBus":
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def _publication(zenoh, key: str):
    """(congestion control, priority) of a publication on `key` (see the module's docstring)."""
    if key.endswith("/events"):
        return zenoh.CongestionControl.DROP, zenoh.Priority.DATA_LOW
    if "/out/" in key:
        return zenoh.CongestionControl.BLOCK, zenoh.Priority.INTERACTIVE_HIGH
    # inputs: a burst waits for room instead of being dropped, so none is lost on a busy link
    return zenoh.CongestionControl.BLOCK, zenoh.Priority.DATA


class FifoSubscription:
    """Samples as (key, payload), taken in batches."""

    def __init__(self, subscriber) -> None:
        self._subscriber = subscriber

    def take(self, limit: int, leave_out: str = "", max_bytes: int = 1 << 62) -> list[tuple[str, bytes]]:
        """Block for one sample, then take what else waits, up to `limit` samples or `max_bytes`
        bytes in all (the sample that reaches it included); samples on the key `leave_out` are
        taken but not returned (they only wake the taker)."""
        taken: list[tuple[str, bytes]] = []
        subscriber = self._subscriber
        sample, try_recv, count, size = subscriber.recv(), subscriber.try_recv, 1, 0
        while True:
            key = str(sample.key_expr)
            if key != leave_out:
                payload = sample.payload.to_bytes()
                size += len(payload)
                taken.append((key, payload))
            if count == limit or size >= max_bytes or (sample := try_recv()) is None:
                break
            count += 1
        return taken


def _matches(key_expr: str, key: str) -> bool:
    """Zenoh-style matching for the patterns teachbus uses: '*' one chunk, '**' any chunks."""
    pattern, parts = key_expr.split("/"), key.split("/")

    def walk(i: int, j: int) -> bool:
        if i == len(pattern):
            return j == len(parts)
        if pattern[i] == "**":
            return any(walk(i + 1, k) for k in range(j, len(parts) + 1))
        if j == len(parts):
            return False
        return (pattern[i] == "*" or pattern[i] == parts[j]) and walk(i + 1, j + 1)

    return walk(0, 0)


class LocalHub:
    """What several LocalBus peers share: subscriptions, tokens, queryables."""

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.subs: list[tuple[str, Callable[[str, bytes], None]]] = []
        self.tokens: dict[str, int] = {}
        self.watchers: list[tuple[str, Callable[[str, bool], None]]] = []
        self.queryables: dict[str, Callable[[], bytes]] = {}


class LocalBus:
    """The Bus calls within one process; delivery is synchronous, in the caller's thread."""

    def __init__(self, hub: LocalHub) -> None:
        self.hub = hub
        self._tokens: list[str] = []

    def has_subscribers(self, key: str) -> bool:
        with self.hub.lock:
            return any(_matches(expr, key) for expr, _ in self.hub.subs)

    def put(self, key: str, payload: bytes) -> None:
        with self.hub.lock:
            targets = [cb for expr, cb in self.hub.subs if _matches(expr, key)]
        for cb in targets:
            cb(key, payload)

    def subscribe(self, key_expr: str, callback: Callable[[str, bytes], None]) -> object:
        with self.hub.lock:
            self.hub.subs.append((key_expr, callback))
        return callback

    def token(self, key: str) -> object:
        with self.hub.lock:
            self.hub.tokens[key] = self.hub.tokens.get(key, 0) + 1
            watchers = [cb for expr, cb in self.hub.watchers if _matches(expr, key)]
        self._tokens.append(key)
        for cb in watchers:
            cb(key, True)
        return key

    def drop_token(self, key: str) -> None:
        with self.hub.lock:
            self.hub.tokens[key] -= 1
            gone = self.hub.tokens[key] == 0
            if gone:
                del self.hub.tokens[key]
            watchers = [cb for expr, cb in self.hub.watchers if _matches(expr, key)]
        self._tokens.remove(key)
        if gone:
            for cb in watchers:
                cb(key, False)

    def watch_liveliness(self, key_expr: str, callback: Callable[[str, bool], None]) -> object:
        with self.hub.lock:
            self.hub.watchers.append((key_expr, callback))
            present = sorted(k for k in self.hub.tokens if _matches(key_expr, k))
        for key in present:
            callback(key, True)
        return callback

    def serve(self, key: str, answer: Callable[[], bytes]) -> object:
        with self.hub.lock:
            self.hub.queryables[key] = answer
        return answer

    def query(self, key: str, timeout_s: float) -> list[bytes]:
        with self.hub.lock:
            answers = [a for k, a in sorted(self.hub.queryables.items()) if _matches(key, k)]
        return [a() for a in answers]

    def close(self) -> None:
        for key in list(self._tokens):
            self.drop_token(key)
