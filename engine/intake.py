"""Acceptance: the engine's clock and, per source, which input ids it has taken.

The rule for ids: each source numbers its inputs 1, 2, 3, ... An id at or below the highest
accepted one is a duplicate (acknowledged again, not applied) unless it is one the engine
skipped, in which case it arrived out of order and is rejected, so the sender knows it was
not applied. Memory stays bounded: only the last `GAP_MEMORY` skipped ids are remembered.
Two limits refuse an id outright: one more than `limits.max_id_jump` past its source's highest
(a forged id must not lock a source out), and a new source beyond `limits.max_sources`. Within
the jump a forger's id is taken, and its ack goes to the source's own key naming the payload it
took (`inputs.Ack.digests`): the real adapter, seeing ids it never sent taken, or one of its own
taken with another payload, numbers its inputs above them (`adapters/client.py`).

`classify` is the one place that rule is decided; the engine asks it of every input
(`Engine.accept`, `Engine.accept_batch`), including while percepts wait to be folded.
"""

from __future__ import annotations

from typing import Mapping, NamedTuple

import msgspec

from engine.fold import Subsystem
from schemas import inputs

NAME = "intake"
GAP_MEMORY = 64


class SourceMark(msgspec.Struct, frozen=True):
    high: int = 0
    skipped: tuple[int, ...] = ()


class Intake(msgspec.Struct, frozen=True):
    clock_ns: int = 0
    sources: dict[str, SourceMark] = {}


def initial() -> Intake:
    return Intake()


class Verdict(NamedTuple):
    """What `classify` found: `status` one of NEW, DUPLICATE (acknowledged again, not applied),
    OUT_OF_ORDER, TOO_FAR, TOO_MANY_SOURCES (the last three rejected, with `reason`)."""

    status: str
    reason: str = ""


NEW, DUPLICATE, OUT_OF_ORDER, TOO_FAR, TOO_MANY_SOURCES = "new", "duplicate", "out_of_order", "too_far", "too_many_sources"
_NEW, _DUPLICATE = Verdict(NEW), Verdict(DUPLICATE)  # made once: most inputs get one of these
_NO_MARK = SourceMark()
_NOTHING_WAITS: Mapping[str, SourceMark] = {}


def classify(marks: Mapping[str, SourceMark], source: str, input_id: int, limits,
             waiting: Mapping[str, SourceMark] = _NOTHING_WAITS) -> Verdict:
    """The verdict on input `input_id` from `source`: the one acceptance rule.

    `marks` are the folded intake's (`Intake.sources`); `waiting` the marks of the sources with
    inputs journaled but not yet folded, as folding them will make them (`taken`), which stand in
    for their folded marks. `limits` has `max_id_jump` and `max_sources` (`Settings.limits`)."""
    mark = waiting.get(source)
    if mark is None:
        mark = marks.get(source)
    high = 0 if mark is None else mark.high
    if input_id <= high:
        if input_id in mark.skipped:
            return Verdict(OUT_OF_ORDER, f"input {input_id} from {source} arrived out of order")
        return _DUPLICATE
    if input_id - high > limits.max_id_jump:
        return Verdict(TOO_FAR, f"input id {input_id} from {source} jumps more than {limits.max_id_jump} past its last ({high})")
    if mark is None and len(marks) + sum(1 for s in waiting if s not in marks) >= limits.max_sources:
        return Verdict(TOO_MANY_SOURCES, f"too many sources (limit {limits.max_sources})")
    return _NEW


def taken(mark: SourceMark | None, input_id: int) -> SourceMark:
    """A source's mark once the new id `input_id` is taken after `mark` (None: nothing yet)."""
    mark = _NO_MARK if mark is None else mark
    return SourceMark(input_id, _skipped_after(mark, input_id))


def _skipped_after(mark: SourceMark, input_id: int) -> tuple[int, ...]:
    """The skipped ids remembered once `input_id` is taken after `mark`."""
    if input_id <= mark.high + 1:
        return mark.skipped
    gap = range(max(mark.high + 1, input_id - GAP_MEMORY), input_id)
    return (mark.skipped + tuple(gap))[-GAP_MEMORY:]


def _taken(intake: Intake, seq: int, time_ns: int, record: inputs.Input) -> Intake:
    source, input_id = record.source, record.input_id
    sources = {**intake.sources, source: taken(intake.sources.get(source), input_id)}
    return Intake(time_ns if time_ns > intake.clock_ns else intake.clock_ns, sources)


def _taken_run(intake: Intake, run) -> Intake:
    """`_taken` for each input of a run, making one new mark per source instead of one per input."""
    marks = dict(intake.sources)
    highs: dict[str, int] = {}  # the run's highest id per source so far, marks not yet made
    clock = intake.clock_ns
    for _, time_ns, record in run:
        source, input_id = record.source, record.input_id
        high = highs.get(source)
        if high is None or input_id != high + 1:
            if high is not None:
                marks[source] = SourceMark(high, marks[source].skipped)
            mark = marks.get(source, _NO_MARK)
            marks[source] = SourceMark(mark.high, _skipped_after(mark, input_id))
        highs[source] = input_id
        if time_ns > clock:
            clock = time_ns
    for source, high in highs.items():
        marks[source] = SourceMark(high, marks[source].skipped)
    return Intake(clock, marks)


def _adapter_left(intake: Intake, seq: int, time_ns: int, record: inputs.Input) -> Intake:
    """A restarted adapter numbers its inputs from 1 again, so forget where it was."""
    taken = _taken(intake, seq, time_ns, record)
    sources = {k: v for k, v in taken.sources.items() if k != record.body.adapter}
    return Intake(taken.clock_ns, sources)


FOLDS = {t: _taken for t in inputs.InputBody.__args__}
FOLDS[inputs.AdapterLeft] = _adapter_left
RUN_FOLDS = {inputs.Percepts: _taken_run}

SUBSYSTEM = Subsystem(name=NAME, initial=initial, folds=FOLDS, run_folds=RUN_FOLDS)
