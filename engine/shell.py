"""The engine on the bus: the imperative shell around `core.Engine`.

Bus callbacks only enqueue; one thread takes inputs in batches, accepts each, flushes the
journal once per batch, and only then publishes the acknowledgements, the journaled
records and the effects. So nothing is acknowledged or acted on before it is on disk.

An ack names the inputs it took by their digests (`inputs.Ack.digests`), so an adapter tells
its own input from a forger's that took its id. Acks and effects are addressed
(`out/<adapter>/<kind>`), so access control can let each adapter read only its own: an ack goes
to the input's source, a request to the adapter it names, a cancellation to the adapter its
request went to, and speech to the worlds (the adapters that advertised capabilities: the
robot's body is there). Everyone else reads `events`.
"""

from __future__ import annotations

import ctypes
import logging
import queue
import threading
from collections import OrderedDict
from typing import Callable, Iterable

import msgspec

from engine.core import Engine
from engine.journal import Entry
from schemas import codec, events, inputs, keys
from schemas.bus import Bus

OUT_KIND = {
    events.ActionRequested: "action",
    events.ObservationRequested: "observe",
    events.ObservationCancelled: "cancel",
    events.ActionCancelled: "cancel",
    events.Said: "say",
}
ENGINE_SOURCE = "engine"
_LEFT = "left"
_STOP = "stop"
NAME_MAX = inputs.Name.__metadata__[0].max_length
LOG_REJECTIONS = 100  # the first hundred rejections are logged, then one in a hundred
REQUESTS_REMEMBERED = 65536  # request id -> adapter, for addressing a cancellation
REQUESTS = (events.ActionRequested, events.ObservationRequested)
CANCELS = (events.ActionCancelled, events.ObservationCancelled)
RESULTS = (inputs.ActionResult, inputs.ObservationResult)
_log = logging.getLogger("teachbus.engine")
INPUT_QUEUE = 4096  # inputs waiting in the bus's queue for the engine thread, at most
INPUT_QUEUE_BYTES = 64 * 1024 * 1024  # and at most this many bytes: the queue's slots times the largest input


TRIM_AFTER_BYTES = 64 * 1024 * 1024
BATCH_BYTES = 4 * 1024 * 1024  # the bytes of inputs the bus's queue hands over at once, at most


def release_free_memory() -> None:
    """Have the C allocator return freed memory to the system (glibc's `malloc_trim`), so that
    the engine's resident memory comes back down after a flood of large inputs; elsewhere a no-op."""
    try:
        ctypes.CDLL(None).malloc_trim(0)
    except (OSError, AttributeError):
        pass


def input_queue_slots(max_input_bytes: int) -> int:
    """How many inputs the bus's queue may hold: it counts samples, so as many as keep it within
    `INPUT_QUEUE_BYTES` were each the largest input the engine takes. At the largest the schema
    allows (256 KB) that is 256, a whole batch, so that under a flood of small inputs a batch
    (one fdatasync) is nearly whole: at 192 slots one held 201-229 inputs on average, against
    246 with 4,096; at 512 slots the large flood kept 51 MB after (2026-12-24)."""
    return max(16, min(INPUT_QUEUE, INPUT_QUEUE_BYTES // max(1, max_input_bytes)))


def is_adapter_name(name: str) -> bool:
    """Whether `name` (an `alive/<name>` token's) may name an adapter: what an input's name may be."""
    return 0 < len(name) <= NAME_MAX and inputs.NAME_PATTERN.fullmatch(name) is not None


def entry_message(entry: Entry) -> bytes:
    """A journaled record as published on `events`: its place in the journal and its JSON."""
    head = f'{{"seq":{entry.seq},"time_ns":{entry.time_ns},"topic":"{entry.topic}","record":'
    return head.encode() + entry.data + b"}"


class EngineShell:
    def __init__(self, engine: Engine, bus: Bus, knowledge: Callable[[], bytes] | None = None,
                 on_entries: Callable[[list[Entry]], None] | None = None, max_batch: int = 256) -> None:
        self.engine = engine
        self.bus = bus
        self.session = engine.settings.session
        self.inbox: queue.Queue = queue.Queue()
        self.on_entries = on_entries
        self.max_batch = max_batch
        self.knowledge = knowledge
        self.stopped = threading.Event()
        self.largest_backlog = 0
        self._fifo = None  # the bus's own queue of inputs, where the bus has one
        self._wake_key = keys.wake_key(self.session)  # never an input: only wakes the loop
        self._republish: dict[str, list[Entry]] = {}
        self._requested: OrderedDict[int, str] = OrderedDict()  # open requests: id -> the adapter asked
        self.rejections = 0
        self._since_trim = 0  # bytes taken since the allocator last gave memory back

    def republish_when_heard(self, entries: Iterable[Entry]) -> None:
        """Publish these journaled requests again once their adapter is heard from (a resumed
        engine: the crash may have come between journaling a request and publishing it). An
        adapter's subscriptions reach us before its inputs do, so it then gets them."""
        for entry in entries:
            adapter = getattr(entry.record, "adapter", "")
            if adapter:
                self._republish.setdefault(adapter, []).append(entry)
                self._remember_request(entry.record)

    def start(self, synchronous: bool = False) -> None:
        """Declare on the bus; `synchronous` processes each input in the publisher's thread
        (for an in-process bus), otherwise inputs wait in the inbox for `run`."""
        s = self.session
        deliver = (lambda item: self.process([item])) if synchronous else self._to_inbox
        self._deliver = deliver
        fifo = None if synchronous else getattr(self.bus, "subscribe_fifo", None)
        if fifo is not None:  # bounded in bytes as well as in count
            self._fifo = fifo(keys.input_key(s, "**"), input_queue_slots(self.engine.settings.limits.max_input_bytes))
        else:
            self.bus.subscribe(keys.input_key(s, "**"), lambda key, payload: deliver((key, payload)))
        self.bus.watch_liveliness(keys.alive_key(s, "*"), self._liveliness)
        if self.knowledge is not None:
            self.bus.serve(keys.knowledge_key(s), self.knowledge)
        self.bus.token(keys.alive_key(s, ENGINE_SOURCE))

    def _liveliness(self, key: str, alive: bool) -> None:
        name = key.rsplit("/", 1)[-1]
        if alive or name == ENGINE_SOURCE:
            return
        if not is_adapter_name(name):  # it could not be journaled as an input the reader takes back
            _log.warning("ignored the liveliness token %r: not an adapter's name", key[:200])
            return
        self._deliver((_LEFT, name))

    def _to_inbox(self, item: tuple[str, object]) -> None:
        self.inbox.put(item)
        if self._fifo is not None:  # the engine thread may be waiting on the bus: wake it
            self.bus.put(self._wake_key, b"")

    def stop(self) -> None:
        self._to_inbox((_STOP, None))

    def run(self, idle: Callable[[], bool] | None = None, poll_s: float = 0.05) -> None:
        """Process inputs until `stop()`; `idle()` is asked whenever the inbox is empty."""
        if self._fifo is not None:
            self._run_fifo()
            return
        while True:
            try:
                first = self.inbox.get(timeout=poll_s)
            except queue.Empty:
                if idle is not None and idle():
                    break
                continue
            batch = [first]
            while len(batch) < self.max_batch:
                try:
                    batch.append(self.inbox.get_nowait())
                except queue.Empty:
                    break
            self.largest_backlog = max(self.largest_backlog, len(batch) + self.inbox.qsize())
            if not self.process(batch):
                break
        self.stopped.set()

    def _run_fifo(self) -> None:
        """Take inputs straight from the bus's queue in batches, then whatever waits in the
        inbox (adapters that left, a stop request)."""
        while True:
            batch = self._fifo.take(self.max_batch, leave_out=self._wake_key, max_bytes=BATCH_BYTES)
            while True:
                try:
                    batch.append(self.inbox.get_nowait())
                except queue.Empty:
                    break
            self.largest_backlog = max(self.largest_backlog, len(batch))
            if batch and not self.process(batch):
                break
            size = sum(len(payload) for key, payload in batch if type(payload) is bytes)
            self._since_trim += size
            drained = len(batch) < self.max_batch and size < BATCH_BYTES  # the take found the queue empty
            if drained and self._since_trim >= TRIM_AFTER_BYTES:
                self._since_trim = 0  # after a large intake: give back the memory it took
                release_free_memory()
        self.stopped.set()

    def process(self, batch: Iterable[tuple[str, object]]) -> bool:
        """Accept a batch; returns False when a stop request was in it."""
        acks: list[inputs.Ack] = []
        entries: list[Entry] = []
        keep_going = True
        inputs_run: list[tuple[str, bytes]] = []  # payloads from the bus, accepted together
        for key, payload in batch:
            if key != _STOP and key != _LEFT:
                inputs_run.append((key, payload))
                continue
            self._accept_run(inputs_run, acks, entries)
            inputs_run = []
            if key == _STOP:
                keep_going = False
                break
            outcome = self.engine.accept_input(self._left_input(payload))
            if outcome.ack is not None:
                acks.append(outcome.ack)
            entries.extend(outcome.entries)
        self._accept_run(inputs_run, acks, entries)
        self._log_rejections(entries)
        self.engine.journal.flush()
        registry, state = self.engine.registry, self.engine.state
        self._publish(acks, entries, registry.quiescent(state), registry.idle(state))
        if self._republish:
            for source in sorted({a.source for a in acks} & self._republish.keys()):
                if not keys.is_key_chunk(source):  # no key can name it: no one can hear it
                    del self._republish[source]
                    continue
                for entry in self._republish.pop(source):
                    self.bus.put(keys.out_key(self.session, source, OUT_KIND[type(entry.record)]), entry.data)
        if self.on_entries is not None and entries:
            self.on_entries(entries)
        return keep_going

    def _accept_run(self, run: list[tuple[str, bytes]], acks: list[inputs.Ack], entries: list[Entry]) -> None:
        if not run:
            return
        run_acks, run_entries = self.engine.accept_batch(run)
        acks.extend(run_acks)
        entries.extend(run_entries)

    def _log_rejections(self, entries: list[Entry]) -> None:
        """One line per rejection on stderr (DESIGN rule 5), thinned out under a flood."""
        rejected = events.InputRejected
        for entry in entries:
            if type(entry.record) is rejected:
                self.rejections += 1
                n = self.rejections
                if n <= LOG_REJECTIONS or n % LOG_REJECTIONS == 0:
                    r = entry.record
                    more = f" ({n} rejections so far; logging one in {LOG_REJECTIONS})" if n > LOG_REJECTIONS else ""
                    _log.warning("rejected input on %s from %r: %s%s", r.key or "?", r.source, r.reason, more)

    def _left_input(self, adapter: object) -> inputs.Input:
        mark = self.engine.state.intake.sources.get(ENGINE_SOURCE)
        next_id = (mark.high if mark else 0) + 1
        return inputs.Input(source=ENGINE_SOURCE, input_id=next_id, body=inputs.AdapterLeft(adapter=str(adapter)))

    def _publish(self, acks: list[inputs.Ack], entries: list[Entry], quiescent: bool, idle: bool) -> None:
        s = self.session
        put = self.bus.put
        events_key = keys.events_key(s)
        watched = self.bus.has_subscribers(events_key)
        for entry in entries:
            if watched:
                put(events_key, entry_message(entry))
            out = OUT_KIND.get(type(entry.record))
            if out is not None:
                for adapter in self._addressees(entry.record):
                    put(keys.out_key(s, adapter, out), entry.data)
            elif entry.is_input and isinstance(entry.record.body, RESULTS):
                self._requested.pop(entry.record.body.request_id, None)
        if acks:  # one message per source for the whole batch: a list of its acks, in order
            first_seq = entries[0].seq if entries else 0
            for source, its_acks in _by_source(acks).items():
                named = [msgspec.structs.replace(ack, quiescent=quiescent, idle=idle,
                                                 digests=_digests(ack, entries, first_seq)) for ack in its_acks]
                put(keys.ack_key(s, source), codec.encode(named))

    def _addressees(self, record) -> tuple[str, ...]:
        """The adapters an effect is for (see the module's docstring)."""
        if isinstance(record, REQUESTS):
            self._remember_request(record)
            return (record.adapter,) if keys.is_key_chunk(record.adapter) else ()
        if isinstance(record, CANCELS):
            adapter = self._requested.pop(record.request_id, None)
            if adapter is not None:
                return (adapter,) if keys.is_key_chunk(adapter) else ()
        return self._worlds()  # speech, or a cancellation of a request no longer remembered

    def _worlds(self) -> tuple[str, ...]:
        return tuple(a for a in sorted(self.engine.state.world.adapters) if keys.is_key_chunk(a))

    def _remember_request(self, record) -> None:
        self._requested[record.request_id] = record.adapter
        if len(self._requested) > REQUESTS_REMEMBERED:
            self._requested.popitem(last=False)


def _digests(ack: inputs.Ack, entries: list[Entry], first_seq: int) -> bytes:
    """What `ack` acknowledges (`inputs.Ack.digests`): the digests of the inputs it took, which
    the batch journaled at `ack.seq` on (`entries` holds every record of the batch, in seq order)."""
    if ack.seq == 0:
        return b""
    at = ack.seq - first_seq
    taken = entries[at:at + ack.count] if at >= 0 else []
    if len(taken) != ack.count or taken[0].seq != ack.seq or taken[-1].seq != ack.seq + ack.count - 1:
        return b""  # never so (a batch journals at consecutive seqs); rather name nothing than the wrong inputs
    return inputs.payload_digests([entry.data for entry in taken])


def _by_source(acks: list[inputs.Ack]) -> dict[str, list[inputs.Ack]]:
    """The acks of each source that may be addressed (in the order they came), the engine's own
    (adapters leaving) left out: no one waits for those."""
    grouped: dict[str, list[inputs.Ack]] = {}
    for ack in acks:
        if ack.source != ENGINE_SOURCE and keys.is_key_chunk(ack.source):
            grouped.setdefault(ack.source, []).append(ack)
    return grouped
