"""An adapter's side of the bus: announce yourself, send inputs, wait for their acks.

Delivery is at least once: `send_and_wait` publishes, waits for the ack with a bound, and
publishes the same input again if none came. The engine applies each input id once.
"""

from __future__ import annotations

import threading
from typing import Callable

from adapters import bus as keys
from schemas import codec, inputs


class AckTimeout(TimeoutError):
    """Raised when the engine did not acknowledge an input after every retry."""


class AdapterClient:
    def __init__(self, bus, session: str, name: str, first_id: int = 1) -> None:
        self.bus = bus
        self.session = session
        self.name = name
        self._next_id = first_id
        self._lock = threading.Lock()
        self._acks: dict[int, inputs.Ack] = {}
        self._arrived = threading.Condition(self._lock)
        self.last_quiescent = True
        self.last_idle = True

    def start(self) -> "AdapterClient":
        self.bus.subscribe(keys.out_key(self.session, "ack"), self._on_ack)
        self.bus.token(keys.alive_key(self.session, self.name))
        return self

    def _on_ack(self, key: str, payload: bytes) -> None:
        try:
            ack = codec.decode_ack(payload)
        except Exception:  # noqa: BLE001 - a malformed ack is ignored, the send will retry
            return
        if ack.source != self.name:
            return
        with self._arrived:
            self._acks[ack.input_id] = ack
            self._arrived.notify_all()

    def on(self, kind: str, callback: Callable[[bytes], None]) -> None:
        """Call `callback(payload)` for each effect published on out/<kind>."""
        self.bus.subscribe(keys.out_key(self.session, kind), lambda key, payload: callback(payload))

    def next_input(self, body: inputs.Body, time_ns: int = 0) -> inputs.Input:
        with self._lock:
            input_id = self._next_id
            self._next_id += 1
        return inputs.Input(source=self.name, input_id=input_id, body=body, time_ns=time_ns)

    def publish(self, record: inputs.Input) -> None:
        self.bus.put(keys.in_key(self.session, record.kind), codec.encode(record))

    def send(self, body: inputs.Body, time_ns: int = 0) -> inputs.Input:
        record = self.next_input(body, time_ns)
        self.publish(record)
        return record

    def wait_ack(self, input_id: int, timeout_s: float) -> inputs.Ack | None:
        with self._arrived:
            self._arrived.wait_for(lambda: input_id in self._acks, timeout=timeout_s)
            ack = self._acks.pop(input_id, None)
        if ack is not None:
            self.last_quiescent = ack.quiescent
            self.last_idle = ack.idle
        return ack

    def send_and_wait(self, body: inputs.Body, time_ns: int = 0, timeout_s: float = 2.0, retries: int = 5) -> inputs.Ack:
        record = self.send(body, time_ns)
        for _ in range(retries):
            ack = self.wait_ack(record.input_id, timeout_s)
            if ack is not None:
                return ack
            self.publish(record)
        ack = self.wait_ack(record.input_id, timeout_s)
        if ack is None:
            raise AckTimeout(f"the engine did not acknowledge {record.kind} input {record.input_id} from {self.name}")
        return ack
