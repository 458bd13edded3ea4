"""The single-writer loop: accept an input, journal it, decide, journal and fold the events.

`Engine.accept` is the whole imperative core; the shell around it (bus, files) only moves
bytes. Nothing here reads a clock or a random source: time is the inputs' simulated time.
"""

from __future__ import annotations

import re
from collections import deque
from typing import Iterable, NamedTuple

import msgspec

from engine import fold, intake
from engine.journal import Entry, Journal
from engine.names import NameCache
from engine.settings import Settings
from engine.wording.faults import own_handling_fault
from engine.wording.said import say
from schemas import SCHEMA_VERSION, codec, events, inputs
from schemas.keys import input_key, input_keys  # re-exported: tests build keys with them


class Outcome(NamedTuple):
    ack: inputs.Ack | None  # None: nothing to acknowledge (the payload named no source)
    entries: list[Entry]  # journaled in this call, in order


def _preview(payload: bytes, limit: int = 96) -> str:
    return payload[:limit].decode("utf-8", "backslashreplace")


UNFOLDED_LIMIT = 4096  # records journaled but not yet folded, at most (see `Engine.state`)
UNFOLDED_BYTES = 4 * 1024 * 1024  # and at most this many bytes of them

_KIND_OF = {t: t.__struct_config__.tag for t in inputs.InputBody.__args__}  # `Input.kind`, without making a config each time

# What `Engine._check` decides for an input, before anything is journaled
_REFUSE, _REFUSE_UNREAD, _DUPLICATE, _APPLY, _LATER = "refuse", "refuse unread", "duplicate", "apply", "later"


class Engine:
    """Holds the current state and the next sequence number; owns the journal it writes.

    Inputs that no decider looks at (percepts) are journaled at once but folded later, as one
    run, when anything next reads `state`: runs fold several times faster than records one
    by one (see `fold.Registry.fold`), and the journal and every state anyone sees are the same.
    Whether an input is taken is decided by `intake.classify` alone, on the folded marks and
    the marks of the inputs waiting to be folded (`_waiting`), so nothing need be folded first.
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
        self.names = NameCache()  # names found good, in front of `inputs.first_bad_name`
        self._input_keys = input_keys(settings.session)
        filtered = registry.filtered_types()
        # the body types an input of which may be folded later, if no decider looks at it
        self._later_types = frozenset(t for t in registry.run_folds if t in filtered and t not in registry.admissions)
        self._unfolded: list[tuple[int, int, inputs.Input]] = []
        self._unfolded_bytes = 0
        self._waiting: dict[str, intake.SourceMark] = {}  # per source, its mark once they are folded
        self._waiting_clock = 0  # the time stamped on the last of them
        self._waiting_world = 0  # the latest time they report (they are the clock's source's)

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
        self._unfolded.clear()
        self._unfolded_bytes = 0
        self._waiting.clear()
        self._waiting_world = 0

    # --- entry points --------------------------------------------------------------------
    def accept(self, key: str, payload: bytes, identity: str | None = None) -> Outcome:
        """Validate and apply one payload that arrived on `key`; never raises on bad input.

        `identity` is who published it, where the transport says so; with a source policy the
        envelope's source must be one that identity may use, and may send this kind."""
        return self._act(key, payload, self._check(key, payload, identity))

    def accept_input(self, record: inputs.Input, key: str | None = None, payload: bytes = b"") -> Outcome:
        """Apply an already decoded input (the engine's own, or a replayed one).

        `payload` is the JSON it was decoded from, if any: the journal keeps an input as the
        bytes it arrived as (the shell moves bytes), and an input made here is encoded."""
        key = key or input_key(self.settings.session, record.kind)
        return self._act(key, payload, self._check_input(record, key, self._input_keys.get(key)))

    def accept_batch(self, items: Iterable[tuple[str, bytes]]) -> tuple[list[inputs.Ack], list[Entry]]:
        """`accept` each (key, payload) in turn: the same journal and state, and the same acks,
        except that inputs of one source accepted in a row may share one.

        Each is checked as `accept` checks it; the inputs to be folded later that come in a row
        are stamped as they come, then journaled in one write and acknowledged together."""
        acks: list[inputs.Ack] = []
        entries: list[Entry] = []
        stream: list[Entry] = []
        for key, payload in items:
            judged = self._check(key, payload)
            if judged[0] is _LATER:
                stream.append(self._take_later(judged[1], payload))
                continue
            if stream:
                self._journal_stream(stream, acks, entries)
                stream = []
            outcome = self._act(key, payload, judged)
            if outcome.ack is not None:
                acks.append(outcome.ack)
            entries.extend(outcome.entries)
        if stream:
            self._journal_stream(stream, acks, entries)
        return acks, entries

    def replay_entry(self, entry: Entry) -> Entry:
        """Journal and fold a record as it was first written (acceptance rejections on replay)."""
        self.next_seq = entry.seq
        return self._append(entry.time_ns, entry.record)

    # --- acceptance: decide (nothing journaled), then act ----------------------------------
    def _check(self, key: str, payload: bytes, identity: str | None = None) -> tuple[str, inputs.Input | None, str]:
        """What to do with a payload that arrived on `key`: (what, the input if decoded, the
        reason if refused). Changes nothing."""
        limits = self.settings.limits
        if len(payload) > limits.max_input_bytes:
            return _REFUSE_UNREAD, None, f"message of {len(payload)} bytes is over the limit of {limits.max_input_bytes}"
        kind = self._input_keys.get(key)
        key_source = None  # the source a key `in/<kind>/<source>` names (access control binds it to identities)
        if kind is None:
            base, _, key_source = key.rpartition("/")
            kind = self._input_keys.get(base)
            if kind is None:
                return _REFUSE, None, f"unknown input key {key!r}"
        try:
            record = codec.decode_input(payload)
        except (msgspec.ValidationError, msgspec.DecodeError) as err:
            return _REFUSE, None, f"invalid {kind} input: {err}"
        except RecursionError:
            return _REFUSE, None, f"invalid {kind} input: nested too deeply"
        if key_source is not None:
            if record.source != key_source:
                return _REFUSE, record, f"source {record.source!r} may not send on {key!r}"
            key = base
        if self.source_policy is not None:
            why = self.source_policy.check(record.kind, record.source, identity, record,
                                           self._state.intake.sources, self._waiting)
            if why is not None:
                return _REFUSE, record, why
        return self._check_input(record, key, kind)

    def _check_input(self, record: inputs.Input, key: str, key_kind: str | None) -> tuple[str, inputs.Input, str]:
        """`_check` for a decoded input; `key_kind` is the kind its key carries (None: unknown)."""
        if record.v != SCHEMA_VERSION:
            return _REFUSE, record, f"schema version {record.v} is not supported (this engine reads {SCHEMA_VERSION})"
        kind = _KIND_OF[type(record.body)]
        if key_kind != kind:
            return _REFUSE, record, f"a {kind} input does not belong on {key!r}"
        bad = self.names.first_bad_name(record)
        if bad is not None:
            return _REFUSE, record, f"the name {bad[:64]!r} has characters other than letters, digits and _ . - ?"
        folded = self._state.intake
        verdict = intake.classify(folded.sources, record.source, record.input_id,
                                  self.settings.limits, self._waiting, record.id_space)
        if verdict.status == intake.DUPLICATE:
            return _DUPLICATE, record, ""
        if verdict.status != intake.NEW:
            return _REFUSE, record, verdict.reason
        late = intake.time_refusal(max(folded.world_ns, self._waiting_world), record, self.settings.limits)
        if late is not None:
            return _REFUSE, record, late
        if type(record.body) in self._later_types and not self.registry.decides_on(record):
            return _LATER, record, ""
        return _APPLY, record, ""

    def _act(self, key: str, payload: bytes, judged: tuple[str, inputs.Input | None, str]) -> Outcome:
        what, record, reason = judged
        if what is _APPLY:
            return self._apply(record, payload)
        if what is _LATER:
            acks: list[inputs.Ack] = []
            entries: list[Entry] = []
            self._journal_stream([self._take_later(record, payload)], acks, entries)
            return Outcome(acks[0], entries)
        if what is _DUPLICATE:
            return Outcome(inputs.Ack(record.source, record.input_id, 0, True, "duplicate",
                                      epoch=self._space_of(record)), [])
        return self._reject(key, payload, reason, record, hint=what is not _REFUSE_UNREAD)

    def _stamp(self, record: inputs.Input, payload: bytes) -> Entry:
        """An accepted input's entry: the next sequence number, and its time, or the engine's
        clock if that is later (time never runs back in the journal)."""
        clock = self._waiting_clock if self._unfolded else self._state.intake.clock_ns
        time_ns = record.time_ns if record.time_ns > clock else clock
        return Entry(self.next_seq, time_ns, record, payload or codec.encode(record))

    def _take_later(self, record: inputs.Input, payload: bytes) -> Entry:
        """Stamp an accepted input that no decider looks at and add it to those waiting to be
        folded; the caller journals the entry (`_journal_stream`) before anything else."""
        entry = self._stamp(record, payload)
        self.next_seq += 1
        self._unfolded.append((entry.seq, entry.time_ns, record))
        self._unfolded_bytes += len(entry.data)
        self._waiting_clock = entry.time_ns
        source = record.source
        mark = self._waiting.get(source)
        if mark is None:
            mark = self._state.intake.sources.get(source)
        # as intake's fold of the input will make it (a later input's intake fold is `_taken`)
        self._waiting[source] = intake.taken(mark, record.input_id, record.id_space)
        self._waiting_world = intake.world_time(self._waiting_world, record)
        return entry

    def _journal_stream(self, stream: list[Entry], acks: list[inputs.Ack], entries: list[Entry]) -> None:
        """Journal inputs stamped by `_take_later`, in one write; one ack for each run of
        consecutive ids from one source (their sequence numbers are consecutive too)."""
        self.journal.extend(stream)
        entries.extend(stream)
        first = stream[0]
        source, first_id, first_seq, next_id = first.record.source, first.record.input_id, first.seq, first.record.input_id
        previous = first.record
        for entry in stream:
            record = entry.record
            if record.source != source or record.input_id != next_id:
                acks.append(inputs.Ack(source, first_id, first_seq, True, count=next_id - first_id,
                                       epoch=self._space_of(previous)))
                source, first_id, first_seq = record.source, record.input_id, entry.seq
            next_id, previous = record.input_id + 1, record
        acks.append(inputs.Ack(source, first_id, first_seq, True, count=next_id - first_id, epoch=self._space_of(previous)))
        if len(self._unfolded) >= UNFOLDED_LIMIT or self._unfolded_bytes >= UNFOLDED_BYTES:
            self._fold_unfolded()

    # --- internals -----------------------------------------------------------------------
    def _append(self, time_ns: int, record: fold.Record, data: bytes = b"") -> Entry:
        return self._write(Entry(self.next_seq, time_ns, record, data or codec.encode(record)))

    def _write(self, entry: Entry) -> Entry:
        """Journal and fold an entry stamped with the next sequence number."""
        self.next_seq = entry.seq + 1
        self.journal.append(entry)
        self._state = self.registry.evolve(self.state, entry.seq, entry.time_ns, entry.record)
        return entry

    def _apply(self, record: inputs.Input, payload: bytes) -> Outcome:
        state = self.state  # folds what waits: the deciders and the admission read it
        pointless = self.registry.admit(state, record)  # e.g. a result nobody waits for
        first = self._write(self._stamp(record, payload))
        entries = [first]
        if pointless is not None:
            # journaled (so a resend is a duplicate) but answered only by the rejection
            entries.append(self._append(first.time_ns, events.InputRejected(
                cause=first.seq, source=record.source, key=input_key(self.settings.session, record.kind), reason=pointless)))
            return Outcome(inputs.Ack(record.source, record.input_id, first.seq, False, pointless,
                                      epoch=self._space_of(record)), entries)
        failure = self._cascade(first, entries)
        if failure is not None:
            return Outcome(inputs.Ack(record.source, record.input_id, first.seq, False, failure,
                                      epoch=self._space_of(record)), entries)
        return Outcome(inputs.Ack(record.source, record.input_id, first.seq, True, epoch=self._space_of(record)), entries)

    def _cascade(self, first: Entry, entries: list[Entry]) -> str | None:
        """Run deciders on the input and on every event they produce, breadth first, appending
        what they journal to `entries`. A decider that raises stops the cascade with a journaled
        rejection of the input and the robot's one sentence saying so (deciding is pure, so a
        replay raises, rejects and says the same); what was journaled before it is kept.
        Returns the rejection's reason, or None when the cascade ran to its end."""
        limit = self.settings.limits.max_events_per_input
        produced = 0
        pending: deque[Entry] = deque([first])
        while pending:
            entry = pending.popleft()
            for decide in self.registry.deciders_for(entry.record):
                try:
                    decided = [(event, codec.encode_event(event))
                               for event in decide(fold.deciding(self.state, self.next_seq), entry.seq, entry.time_ns,
                                                   entry.record)]
                except codec.RoundTripError:
                    raise  # the engine's own bug, checked under tests: never a rejection to read past
                except Exception as err:  # noqa: BLE001 - a bug or a limit in a decider must not stop the engine
                    reason = _decider_failure(entry.seq, err)
                    entries.append(self._append(entry.time_ns, events.InputRejected(
                        cause=first.seq, source=first.record.source, key=input_key(self.settings.session, first.record.kind),
                        reason=reason)))
                    entries.append(self._append(entry.time_ns, _fault_said(first)))
                    return reason
                for event, data in decided:
                    produced += 1
                    if produced > limit:
                        entries.append(self._append(entry.time_ns, events.InputRejected(
                            cause=first.seq, source="engine", key="",
                            reason=f"deciding on record {first.seq} produced over {limit} events; stopped")))
                        return None
                    new = self._append(entry.time_ns, event, data)
                    pending.append(new)
                    entries.append(new)
        return None

    def _reject(self, key: str, payload: bytes, reason: str, record: inputs.Input | None = None,
                hint: bool = True) -> Outcome:
        source = record.source if record is not None else _source_hint(payload, decode=hint)
        event = events.InputRejected(cause=0, source=source, key=key, reason=reason, preview=_preview(payload))
        entry = self._append(self.state.intake.clock_ns, event)
        ack = (inputs.Ack(record.source, record.input_id, 0, False, reason, epoch=self._space_of(record))
               if record is not None else None)
        return Outcome(ack, [entry])

    def _space_of(self, record: inputs.Input) -> int:
        """The id space `record`'s source counts in now (after taking it, when it was taken):
        its mark's epoch, or the record's own when the source has no mark yet."""
        mark = self._waiting.get(record.source) or self._state.intake.sources.get(record.source)
        return record.id_space if mark is None else mark.epoch


FAILURE_MESSAGE_CHARS = 512


def _decider_failure(seq: int, err: Exception) -> str:
    """The rejection's reason when deciding on record `seq` raised `err`: its type and message."""
    message = str(err)[:FAILURE_MESSAGE_CHARS]
    return f"deciding on record {seq} failed: {type(err).__name__}: {message}" if message else \
        f"deciding on record {seq} failed: {type(err).__name__}"


def _fault_said(first: Entry) -> events.Said:
    """The robot's sentence when deciding on the input `first` met a fault of its own: to the
    speaker of an utterance, else to everyone."""
    body = first.record.body
    return say(first.seq, own_handling_fault(first.record.kind), body.speaker if isinstance(body, inputs.Utterance) else "")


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
