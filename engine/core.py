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
from engine.journal import Entry, Journal, entry_for
from engine.settings import Settings
from schemas import SCHEMA_VERSION, codec, events, inputs

KEY_PREFIX = "teachbus"


class Outcome(NamedTuple):
    ack: inputs.Ack | None  # None: nothing to acknowledge (the payload named no source)
    entries: list[Entry]  # journaled in this call, in order


def input_key(session: str, kind: str) -> str:
    return f"{KEY_PREFIX}/{session}/in/{kind}"


def kind_from_key(session: str, key: str) -> str | None:
    prefix = f"{KEY_PREFIX}/{session}/in/"
    if not key.startswith(prefix):
        return None
    kind = key[len(prefix):]
    return kind if kind in inputs.INPUT_KINDS else None


def _preview(payload: bytes, limit: int = 96) -> str:
    return payload[:limit].decode("utf-8", "backslashreplace")


class Engine:
    """Holds the current state and the next sequence number; owns the journal it writes."""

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
        self.state = registry.initial() if state is None else state
        self.next_seq = next_seq
        self.source_policy = None  # an `engine.access.SourcePolicy`: who may send which kind (None: anyone)

    # --- entry points --------------------------------------------------------------------
    def accept(self, key: str, payload: bytes, identity: str | None = None) -> Outcome:
        """Validate and apply one payload that arrived on `key`; never raises on bad input.

        `identity` is who published it, where the transport says so; with a source policy the
        envelope's source must be one that identity may use, and may send this kind."""
        limits = self.settings.limits
        if len(payload) > limits.max_input_bytes:
            return self._reject(key, payload, f"message of {len(payload)} bytes is over the limit of {limits.max_input_bytes}",
                                hint=False)
        kind = kind_from_key(self.settings.session, key)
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

    def accept_input(self, record: inputs.Input, key: str | None = None, payload: bytes = b"",
                     key_kind: str | None = None) -> Outcome:
        """Apply an already decoded input (the engine's own, or a replayed one); `key_kind` is
        the kind `accept` already read from the key."""
        key = key or input_key(self.settings.session, record.kind)
        if record.v != SCHEMA_VERSION:
            return self._reject(key, payload, f"schema version {record.v} is not supported (this engine reads {SCHEMA_VERSION})", record)
        if (key_kind or kind_from_key(self.settings.session, key)) != record.kind:
            return self._reject(key, payload, f"a {record.kind} input does not belong on {key!r}", record)
        bad = inputs.first_bad_name(record)
        if bad is not None:
            return self._reject(key, payload, f"the name {bad[:64]!r} has characters other than letters, digits and _ . - ?", record)
        state_intake: intake.Intake = self.state[intake.NAME]
        status = intake.classify(state_intake, record.source, record.input_id)
        if status == "duplicate":
            return Outcome(inputs.Ack(record.source, record.input_id, 0, True, "duplicate"), [])
        if status == "out_of_order":
            return self._reject(key, payload, f"input {record.input_id} from {record.source} arrived out of order", record)
        mark = state_intake.sources.get(record.source)
        if record.input_id - (mark.high if mark else 0) > self.settings.limits.max_id_jump:
            return self._reject(key, payload, f"input id {record.input_id} from {record.source} jumps more than "
                                              f"{self.settings.limits.max_id_jump} past its last ({mark.high if mark else 0})", record)
        if record.source not in state_intake.sources and len(state_intake.sources) >= self.settings.limits.max_sources:
            return self._reject(key, payload, f"too many sources (limit {self.settings.limits.max_sources})", record)
        return self._apply(record)

    def replay_entry(self, entry: Entry) -> Entry:
        """Journal and fold a record as it was first written (acceptance rejections on replay)."""
        self.next_seq = entry.seq
        return self._append(entry.time_ns, entry.record)

    # --- internals -----------------------------------------------------------------------
    def _clock_for(self, record: inputs.Input) -> int:
        return max(self.state[intake.NAME].clock_ns, record.time_ns)

    def _append(self, time_ns: int, record: fold.Record) -> Entry:
        entry = entry_for(self.next_seq, time_ns, record)
        self.next_seq += 1
        self.journal.append(entry)
        self.state = self.registry.evolve(self.state, entry.seq, time_ns, record)
        return entry

    def _apply(self, record: inputs.Input) -> Outcome:
        time_ns = self._clock_for(record)
        pointless = access.admit(self.state, record)  # e.g. a result nobody waits for
        first = self._append(time_ns, record)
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
