"""The single-writer loop: accept an input, journal it, decide, journal and fold the events.

`Engine.accept` is the whole imperative core; the shell around it (bus, files) only moves
bytes. Nothing here reads a clock or a random source: time is the inputs' simulated time.
"""

from __future__ import annotations

import re
from collections import deque
from typing import Iterable, NamedTuple

import msgspec

from engine import access, fold, intake
from engine.journal import Entry, Journal
from engine.settings import Settings
from schemas import SCHEMA_VERSION, codec, events, inputs

KEY_PREFIX = "teachbus"


class Outcome(NamedTuple):
    ack: inputs.Ack | None  # None: nothing to acknowledge (the payload named no source)
    entries: list[Entry]  # journaled in this call, in order


def input_key(session: str, kind: str) -> str:
    return f"{KEY_PREFIX}/{session}/in/{kind}"


def input_keys(session: str) -> dict[str, str]:
    """Each input key of a session and the kind it carries."""
    return {input_key(session, kind): kind for kind in inputs.INPUT_KINDS}


def _preview(payload: bytes, limit: int = 96) -> str:
    return payload[:limit].decode("utf-8", "backslashreplace")


UNFOLDED_LIMIT = 4096  # records journaled but not yet folded, at most (see `Engine.state`)


class Engine:
    """Holds the current state and the next sequence number; owns the journal it writes.

    Inputs that no decider reads (percepts) are journaled at once but folded later, as one
    run, when anything next reads `state`: runs fold several times faster than records one
    by one (see `fold.Registry.fold`), and the journal and every state anyone sees are the same.
    """

    def __init__(
        self,
        registry: fold.Registry,
        journal: Journal,
        settings: Settings = Settings(),
        state: fold.State | None = None,
        next_seq: int = 1,
    ) -> None:
        self.registry = registry
        self.journal = journal
        self.settings = settings
        self._state = registry.initial() if state is None else state
        self.next_seq = next_seq
        self.source_policy = None  # an `engine.access.SourcePolicy`: who may send which kind (None: anyone)
        self._input_keys = input_keys(settings.session)
        self._max_id_jump = settings.limits.max_id_jump
        self._foldable_later = frozenset(
            t for t in registry.run_folds if not registry.deciders.get(t) and t not in access.ADMITTED_BY_STATE)
        self._unfolded: list[tuple[int, int, inputs.Input]] = []
        self._unfolded_high: dict[str, int] = {}  # per source, the highest input id among them
        self._unfolded_clock = 0  # the time stamped on the last of them

    @property
    def state(self) -> fold.State:
        if self._unfolded:
            self._fold_unfolded()
        return self._state

    @property
    def last_folded(self) -> fold.State:
        """The state as last folded, folding nothing: safe to read from another thread (the
        bus's) while the engine's runs; all it lacks is the percepts waiting to be folded."""
        return self._state

    def _fold_unfolded(self) -> None:
        self._state = self.registry.fold(self._state, self._unfolded)
        self._unfolded.clear()  # in place, as the next: `accept_batch` holds them
        self._unfolded_high.clear()

    # --- entry points --------------------------------------------------------------------
    def accept(self, key: str, payload: bytes, identity: str | None = None) -> Outcome:
        """Validate and apply one payload that arrived on `key`; never raises on bad input.

        `identity` is who published it, where the transport says so; with a source policy the
        envelope's source must be one that identity may use, and may send this kind."""
        limits = self.settings.limits
        if len(payload) > limits.max_input_bytes:
            return self._reject(key, payload, f"message of {len(payload)} bytes is over the limit of {limits.max_input_bytes}",
                                hint=False)
        kind = self._input_keys.get(key)
        if kind is None:
            return self._reject(key, payload, f"unknown input key {key!r}")
        try:
            record = codec.decode_input(payload)
        except (msgspec.ValidationError, msgspec.DecodeError) as err:
            return self._reject(key, payload, f"invalid {kind} input: {err}")
        except RecursionError:
            return self._reject(key, payload, f"invalid {kind} input: nested too deeply")
        if self.source_policy is not None:
            why = self.source_policy.check(record.kind, record.source, identity, record)
            if why is not None:
                return self._reject(key, payload, why, record)
        return self.accept_input(record, key=key, payload=payload, key_kind=kind)

    def accept_batch(self, items: Iterable[tuple[str, bytes]]) -> tuple[list[inputs.Ack], list[Entry]]:
        """`accept` each (key, payload) in turn: the same journal and state, in less time, and
        the same acks, except that inputs of one source accepted in a row may share one.

        Percepts from a source whose earlier percepts wait to be folded take a shorter path:
        decoded, checked for all that could make `accept` treat them otherwise (version,
        names, an id that follows), stamped, and journaled and acknowledged together as a
        stream. Everything else is `accept`ed."""
        acks: list[inputs.Ack] = []
        entries: list[Entry] = []
        stream: list[Entry] = []  # emptied in place once journaled: the loop holds its `append`
        seq = clock = 0
        percepts_key, max_bytes = input_key(self.settings.session, "percepts"), self.settings.limits.max_input_bytes
        decode, version, jump = codec.decode_input, SCHEMA_VERSION, self._max_id_jump
        streamed, names_known, highs = inputs.Percepts, inputs.names_known, self._unfolded_high
        add_to_stream, add_unfolded = stream.append, self._unfolded.append
        may_stream = self.source_policy is None  # with a policy, every input is checked against it
        for key, payload in items:
            record = None
            if key == percepts_key and may_stream and len(payload) <= max_bytes:
                try:
                    record = decode(payload)
                except (msgspec.ValidationError, msgspec.DecodeError, RecursionError):
                    pass
                else:
                    source, input_id = record.source, record.input_id
                    high = highs.get(source)
                    if (high is not None and high < input_id <= high + jump and record.v == version
                            and type(record.body) is streamed and names_known(record)):
                        if not stream:
                            seq, clock = self.next_seq, self._unfolded_clock
                        t = record.time_ns
                        if t < clock:
                            t = clock
                        clock = t
                        add_to_stream(Entry(seq, t, record, payload))
                        add_unfolded((seq, t, record))
                        highs[source] = input_id
                        seq += 1
                        continue
            if stream:
                self._journal_stream(stream, acks, entries)
                stream.clear()
            outcome = self.accept(key, payload) if record is None else self.accept_input(record, key, payload, "percepts")
            if outcome.ack is not None:
                acks.append(outcome.ack)
            entries.extend(outcome.entries)
        if stream:
            self._journal_stream(stream, acks, entries)
        return acks, entries

    def _journal_stream(self, stream: list[Entry], acks: list[inputs.Ack], entries: list[Entry]) -> None:
        """Journal percepts already stamped and added to the unfolded ones (by `accept_batch` or
        `_fold_later`); one ack for each run of consecutive ids from one source."""
        last = stream[-1]
        self.next_seq = last.seq + 1
        self._unfolded_clock = last.time_ns
        self.journal.extend(stream)
        entries.extend(stream)
        first = stream[0]
        source, first_id, first_seq, next_id = first.record.source, first.record.input_id, first.seq, first.record.input_id
        for entry in stream:
            record = entry.record
            if record.source != source or record.input_id != next_id:
                acks.append(inputs.Ack(source, first_id, first_seq, True, count=next_id - first_id))
                source, first_id, first_seq = record.source, record.input_id, entry.seq
            next_id = record.input_id + 1
        acks.append(inputs.Ack(source, first_id, first_seq, True, count=next_id - first_id))
        if len(self._unfolded) >= UNFOLDED_LIMIT:
            self._fold_unfolded()

    def accept_input(self, record: inputs.Input, key: str | None = None, payload: bytes = b"",
                     key_kind: str | None = None) -> Outcome:
        """Apply an already decoded input (the engine's own, or a replayed one).

        `payload` is the JSON it was decoded from, if any: the journal keeps an input as the
        bytes it arrived as (the shell moves bytes), and an input made here is encoded.
        `key_kind` is the kind `accept` already read from the key."""
        key = key or input_key(self.settings.session, record.kind)
        if record.v != SCHEMA_VERSION:
            return self._reject(key, payload, f"schema version {record.v} is not supported (this engine reads {SCHEMA_VERSION})", record)
        if (key_kind or self._input_keys.get(key)) != record.kind:
            return self._reject(key, payload, f"a {record.kind} input does not belong on {key!r}", record)
        bad = inputs.first_bad_name(record)
        if bad is not None:
            return self._reject(key, payload, f"the name {bad[:64]!r} has characters other than letters, digits and _ . - ?", record)
        foldable_later = type(record.body) in self._foldable_later
        if foldable_later:
            high = self._unfolded_high.get(record.source)
            if high is not None and high < record.input_id <= high + self._max_id_jump:
                return self._fold_later(record, payload)  # new, as the checks below would find once it is folded
        if foldable_later and record.source not in self._unfolded_high:
            # nothing of this source waits to be folded, so the folded state knows all of it
            state_intake: intake.Intake = self._state[intake.NAME]
            waiting_sources = sum(1 for s in self._unfolded_high if s not in state_intake.sources)
        else:
            state_intake, waiting_sources = self.state[intake.NAME], 0
        status = intake.classify(state_intake, record.source, record.input_id)
        if status == "duplicate":
            return Outcome(inputs.Ack(record.source, record.input_id, 0, True, "duplicate"), [])
        if status == "out_of_order":
            return self._reject(key, payload, f"input {record.input_id} from {record.source} arrived out of order", record)
        mark = state_intake.sources.get(record.source)
        if record.input_id - (mark.high if mark else 0) > self.settings.limits.max_id_jump:
            return self._reject(key, payload, f"input id {record.input_id} from {record.source} jumps more than "
                                              f"{self.settings.limits.max_id_jump} past its last ({mark.high if mark else 0})", record)
        if record.source not in state_intake.sources and len(state_intake.sources) + waiting_sources >= self.settings.limits.max_sources:
            return self._reject(key, payload, f"too many sources (limit {self.settings.limits.max_sources})", record)
        if foldable_later:
            return self._fold_later(record, payload)
        return self._apply(record, payload)

    def replay_entry(self, entry: Entry) -> Entry:
        """Journal and fold a record as it was first written (acceptance rejections on replay)."""
        self.next_seq = entry.seq
        return self._append(entry.time_ns, entry.record)

    # --- internals -----------------------------------------------------------------------
    def _clock_for(self, record: inputs.Input) -> int:
        return max(self.state[intake.NAME].clock_ns, record.time_ns)

    def _fold_later(self, record: inputs.Input, payload: bytes) -> Outcome:
        """Stamp and journal an accepted input that no decider reads; it is folded with the next run."""
        clock = self._unfolded_clock if self._unfolded else self._state[intake.NAME].clock_ns
        time_ns = record.time_ns if record.time_ns > clock else clock
        entry = Entry(self.next_seq, time_ns, record, payload or codec.encode(record))
        self._unfolded.append((entry.seq, time_ns, record))
        self._unfolded_high[record.source] = record.input_id
        acks: list[inputs.Ack] = []
        entries: list[Entry] = []
        self._journal_stream([entry], acks, entries)
        return Outcome(acks[0], entries)

    def _append(self, time_ns: int, record: fold.Record, data: bytes = b"") -> Entry:
        entry = Entry(self.next_seq, time_ns, record, data or codec.encode(record))
        self.next_seq += 1
        self.journal.append(entry)
        self._state = self.registry.evolve(self.state, entry.seq, time_ns, record)
        return entry

    def _apply(self, record: inputs.Input, payload: bytes) -> Outcome:
        time_ns = self._clock_for(record)
        pointless = access.admit(self.state, record)  # e.g. a result nobody waits for
        first = self._append(time_ns, record, payload)
        entries = [first]
        if pointless is not None:
            # journaled (so a resend is a duplicate) but answered only by the rejection
            entries.append(self._append(time_ns, events.InputRejected(
                cause=first.seq, source=record.source, key=input_key(self.settings.session, record.kind), reason=pointless)))
            return Outcome(inputs.Ack(record.source, record.input_id, first.seq, False, pointless), entries)
        entries.extend(self._cascade(first))
        return Outcome(inputs.Ack(record.source, record.input_id, first.seq, True), entries)

    def _cascade(self, first: Entry) -> Iterable[Entry]:
        """Run deciders on the input and on every event they produce, breadth first."""
        limit = self.settings.limits.max_events_per_input
        produced = 0
        pending: deque[Entry] = deque([first])
        while pending:
            entry = pending.popleft()
            for decide in self.registry.deciders_for(entry.record):
                for event in decide(self.state, entry.seq, entry.time_ns, entry.record):
                    produced += 1
                    if produced > limit:
                        yield self._append(entry.time_ns, events.InputRejected(
                            cause=first.seq, source="engine", key="",
                            reason=f"deciding on record {first.seq} produced over {limit} events; stopped"))
                        return
                    new = self._append(entry.time_ns, event)
                    pending.append(new)
                    yield new

    def _reject(self, key: str, payload: bytes, reason: str, record: inputs.Input | None = None,
                hint: bool = True) -> Outcome:
        source = record.source if record is not None else _source_hint(payload, decode=hint)
        event = events.InputRejected(cause=0, source=source, key=key, reason=reason, preview=_preview(payload))
        entry = self._append(self.state[intake.NAME].clock_ns, event)
        ack = inputs.Ack(record.source, record.input_id, 0, False, reason) if record is not None else None
        return Outcome(ack, [entry])


_SOURCE_FIELD = re.compile(rb'"source"\s*:\s*"([A-Za-z0-9_.\-?]{1,64})"')


def _source_hint(payload: bytes, decode: bool = True) -> str:
    """The source a malformed payload claims, if it can be read, for the rejection's log line
    (`decode=False`: only looked for in the first bytes, for a payload too big to decode)."""
    if not decode:
        found = _SOURCE_FIELD.search(payload[:512])
        return found.group(1).decode() if found else ""
    try:
        raw = msgspec.json.decode(payload[:4096])
    except (msgspec.DecodeError, UnicodeDecodeError, RecursionError):
        return ""
    source = raw.get("source") if isinstance(raw, dict) else None
    return source[:64] if isinstance(source, str) else ""
