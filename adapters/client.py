"""An adapter's side of the bus: announce yourself, send inputs, wait for their acks.

Delivery is at least once: every input sent stays "unacknowledged" until the engine's ack
for it arrives. `send_and_wait` publishes, waits for the ack with a bound, and publishes
again, in id order, every input still unacknowledged up to it (so a lost percept or action
result is never skipped, which the engine would reject as out of order). The engine applies
each input id once and acknowledges a duplicate again.

When the engine's liveliness token disappears (a crash), `send_and_wait` waits, bounded by
`engine_wait_s`, for a restarted engine's token, then republishes at once. Effects the
engine publishes may likewise come twice (a resumed engine republishes the requests still
outstanding): `on` drops a payload identical to one already delivered on that kind.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from typing import Callable

from schemas import codec, inputs, keys

ENGINE = "engine"
SEEN_EFFECTS = 4096  # effect payloads remembered per kind, to drop a republished one
MAX_UNACKED = 65536  # inputs kept for resending; past this the oldest are given up
KEPT_ACKS = 4096  # acks kept for inputs nobody waits for yet (a streamer that never waits); then the oldest go


class AckTimeout(TimeoutError):
    """Raised when the engine did not acknowledge an input after every retry."""


class AdapterClient:
    def __init__(self, bus, session: str, name: str, first_id: int = 1, engine_wait_s: float = 30.0,
                 kept_acks: int = KEPT_ACKS) -> None:
        self.bus = bus
        self.kept_acks = kept_acks
        self.session = session
        self.name = name
        self.engine_wait_s = engine_wait_s
        self._next_id = first_id
        self._lock = threading.Lock()
        self._acks: dict[int, inputs.Ack] = {}
        self._ranges: list[inputs.Ack] = []  # acks of several inputs each (see `inputs.Ack`)
        self._waiting: set[int] = set()
        self._unacked: OrderedDict[int, inputs.Input] = OrderedDict()
        self._arrived = threading.Condition(self._lock)
        self._engine_alive = False
        self._engine_epoch = 0  # bumped whenever the engine's token appears or disappears
        self._watching = False
        self.last_quiescent = True
        self.last_idle = True
        self.resent = 0  # inputs published again (for tests and benchmarks)
        self._handlers: dict[str, tuple[Callable[[str, bytes], None], ...]] = {}

    def start(self) -> "AdapterClient":
        # One subscription for every effect and ack: its callbacks run one at a time, in the
        # order the engine published, so an effect is always handled before the ack that
        # follows it (two subscriptions' callbacks could run in either order).
        self.bus.subscribe(keys.out_key(self.session, "*"), self._on_out)
        self.bus.watch_liveliness(keys.alive_key(self.session, ENGINE), self._on_engine)
        self._watching = True
        self.bus.token(keys.alive_key(self.session, self.name))
        return self

    def _on_engine(self, key: str, alive: bool) -> None:
        with self._arrived:
            self._engine_alive = alive
            self._engine_epoch += 1
            self._arrived.notify_all()

    @property
    def engine_alive(self) -> bool:
        return self._engine_alive

    def _on_ack(self, key: str, payload: bytes) -> None:
        try:
            acks = codec.decode_acks(payload)  # one message per engine batch: a list of acks
        except Exception:  # noqa: BLE001 - a malformed ack is ignored, the send will retry
            return
        mine = [ack for ack in acks if ack.source == self.name]
        if not mine:
            return
        with self._arrived:
            mine = [ack for ack in mine if self._believable(ack)]
            for ack in mine:
                if self._unacked:
                    self._forget_acknowledged(ack)
                if ack.count > 1:
                    self._ranges.append(ack)
                elif ack.reason != "duplicate" or self._find_ack(ack.input_id) is None:
                    self._acks[ack.input_id] = ack  # a resend's ack never hides the first one's seq
            if len(self._acks) + len(self._ranges) > 2 * self.kept_acks:
                self._forget_oldest_acks()
            self._arrived.notify_all()

    def _believable(self, ack: inputs.Ack) -> bool:
        """Whether `ack` could be the engine's (under the lock): it answers only ids this client
        sent, and arrives while the engine is there. Any other was forged, and is ignored."""
        if ack.last_id >= self._next_id:
            return False
        return not self._watching or self._engine_alive

    def _forget_acknowledged(self, ack: inputs.Ack) -> None:
        """Stop keeping for resending the inputs `ack` covers (walking the shorter of the two)."""
        if ack.count <= len(self._unacked):
            for input_id in range(ack.input_id, ack.input_id + ack.count):
                self._unacked.pop(input_id, None)
        else:
            for input_id in [i for i in self._unacked if ack.covers(i)]:
                del self._unacked[input_id]

    def _forget_oldest_acks(self) -> None:
        """Keep the newest `kept_acks` acks of each kind, and any a thread waits for."""
        waited = self._waiting
        singles = [i for i in self._acks if i not in waited]  # oldest first: acks arrive in id order
        for input_id in singles[:max(0, len(singles) - self.kept_acks)]:
            del self._acks[input_id]
        if len(self._ranges) > self.kept_acks:
            old, new = self._ranges[:-self.kept_acks], self._ranges[-self.kept_acks:]
            self._ranges = [r for r in old if any(r.covers(i) for i in waited)] + new

    def _find_ack(self, input_id: int) -> inputs.Ack | None:
        ack = self._acks.get(input_id)
        if ack is not None:
            return ack
        for ack in reversed(self._ranges):
            if ack.covers(input_id):
                return ack.of(input_id)
        return None

    def _on_out(self, key: str, payload: bytes) -> None:
        kind = key.rsplit("/", 1)[-1]
        if kind == "ack":
            self._on_ack(key, payload)
            return
        for handler in self._handlers.get(kind, ()):
            handler(key, payload)

    def on(self, kind: str, callback: Callable[[bytes], None]) -> None:
        """Call `callback(payload)` for each effect published on out/<kind>, once per payload."""
        seen: OrderedDict[bytes, None] = OrderedDict()
        guard = threading.Lock()

        def deliver(key: str, payload: bytes) -> None:
            with guard:
                if payload in seen:
                    return
                seen[payload] = None
                if len(seen) > SEEN_EFFECTS:
                    seen.popitem(last=False)
            callback(payload)

        with self._lock:
            self._handlers = {**self._handlers, kind: self._handlers.get(kind, ()) + (deliver,)}

    def next_input(self, body: inputs.Body, time_ns: int = 0) -> inputs.Input:
        with self._lock:
            input_id = self._next_id
            self._next_id += 1
        return inputs.Input(source=self.name, input_id=input_id, body=body, time_ns=time_ns)

    def published(self, last_id: int) -> None:
        """The caller published inputs of this source up to `last_id` itself, raw (a benchmark's
        stream): their acks are believed. Acks of ids no one sent are otherwise ignored."""
        with self._lock:
            self._next_id = max(self._next_id, last_id + 1)

    def publish(self, record: inputs.Input) -> None:
        # on the key that names the source: with an access file, only this adapter's identity may use it
        self.bus.put(keys.source_input_key(self.session, record.kind, record.source), codec.encode(record))

    def send(self, body: inputs.Body, time_ns: int = 0) -> inputs.Input:
        record = self.next_input(body, time_ns)
        with self._lock:
            self._unacked[record.input_id] = record
            while len(self._unacked) > MAX_UNACKED:
                self._unacked.popitem(last=False)
        self.publish(record)
        return record

    def unacknowledged(self) -> list[inputs.Input]:
        with self._lock:
            return list(self._unacked.values())

    def republish(self, upto: int) -> int:
        """Publish again, in id order, every unacknowledged input with an id up to `upto`."""
        with self._lock:
            pending = [r for i, r in self._unacked.items() if i <= upto]
        for record in pending:
            self.publish(record)
        self.resent += len(pending)
        return len(pending)

    def wait_ack(self, input_id: int, timeout_s: float, wake_on_engine: bool = False) -> inputs.Ack | None:
        with self._arrived:
            epoch = self._engine_epoch
            self._waiting.add(input_id)
            try:
                self._arrived.wait_for(
                    lambda: self._find_ack(input_id) is not None or (wake_on_engine and self._engine_epoch != epoch),
                    timeout=timeout_s)
            finally:
                self._waiting.discard(input_id)
            ack = self._find_ack(input_id)
            self._acks.pop(input_id, None)
            # acks of inputs nobody waits for (percepts, results) are kept only until a later wait
            for stale in [i for i in self._acks if i < input_id and i not in self._waiting]:
                del self._acks[stale]
            self._ranges = [r for r in self._ranges
                            if r.last_id > input_id or any(r.covers(i) for i in self._waiting)]
        if ack is not None:
            self.last_quiescent = ack.quiescent
            self.last_idle = ack.idle
        return ack

    def _wait_for_engine(self, timeout_s: float) -> bool:
        with self._arrived:
            return self._arrived.wait_for(lambda: self._engine_alive, timeout=timeout_s)

    def send_and_wait(self, body: inputs.Body, time_ns: int = 0, timeout_s: float = 2.0, retries: int = 5) -> inputs.Ack:
        record = self.send(body, time_ns)
        attempts = 0
        while True:
            ack = self.wait_ack(record.input_id, timeout_s, wake_on_engine=self._watching)
            if ack is not None:
                return ack
            if self._watching and not self._engine_alive:
                # The engine is gone (crashed, restarting): wait for it, bounded, then resend at once.
                if not self._wait_for_engine(self.engine_wait_s):
                    raise AckTimeout(f"the engine did not come back within {self.engine_wait_s:.0f} s to acknowledge "
                                     f"{record.kind} input {record.input_id} from {self.name}")
            else:
                attempts += 1
                if attempts > retries:
                    raise AckTimeout(f"the engine did not acknowledge {record.kind} input {record.input_id} from {self.name}")
            self.republish(record.input_id)
