"""Acceptance: the engine's clock and, per source, which input ids it has taken.

The rule for ids: each source numbers its inputs 1, 2, 3, ... An id at or below the highest
accepted one is a duplicate (acknowledged again, not applied) unless it is one the engine
skipped, in which case it arrived out of order and is rejected, so the sender knows it was
not applied. Memory stays bounded: only the last `GAP_MEMORY` skipped ids are remembered.
"""

from __future__ import annotations

import msgspec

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


def classify(intake: Intake, source: str, input_id: int) -> str:
    """'new', 'duplicate' or 'out_of_order' for an input id from a source."""
    mark = intake.sources.get(source)
    if mark is None or input_id > mark.high:
        return "new"
    return "out_of_order" if input_id in mark.skipped else "duplicate"


_NO_MARK = SourceMark()


def _skipped_after(mark: SourceMark, input_id: int) -> tuple[int, ...]:
    """The skipped ids remembered once `input_id` is taken after `mark`."""
    if input_id <= mark.high + 1:
        return mark.skipped
    gap = range(max(mark.high + 1, input_id - GAP_MEMORY), input_id)
    return (mark.skipped + tuple(gap))[-GAP_MEMORY:]


def _taken(intake: Intake, seq: int, time_ns: int, record: inputs.Input, state=None) -> Intake:
    source, input_id = record.source, record.input_id
    mark = intake.sources.get(source, _NO_MARK)
    sources = {**intake.sources, source: SourceMark(input_id, _skipped_after(mark, input_id))}
    return Intake(time_ns if time_ns > intake.clock_ns else intake.clock_ns, sources)


def _taken_run(intake: Intake, run, state=None) -> Intake:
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


def _adapter_left(intake: Intake, seq: int, time_ns: int, record: inputs.Input, state=None) -> Intake:
    """A restarted adapter numbers its inputs from 1 again, so forget where it was."""
    taken = _taken(intake, seq, time_ns, record)
    sources = {k: v for k, v in taken.sources.items() if k != record.body.adapter}
    return Intake(taken.clock_ns, sources)


FOLDS = {t: _taken for t in inputs.InputBody.__args__}
FOLDS[inputs.AdapterLeft] = _adapter_left
RUN_FOLDS = {inputs.Percepts: _taken_run}
