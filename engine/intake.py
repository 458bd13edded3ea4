"""Acceptance: the engine's clock and, per source, which input ids it has taken.

The rule for ids: each source numbers its inputs 1, 2, 3, ... in an id space of its own, its
epoch (`inputs.Input.epoch`, chosen by the adapter when it starts). An adapter's first input
(id 1) of another epoch than its source's starts a fresh space: so nothing put before an
adapter starts (or before it starts again, after `adapter_left`) can take its ids; any other
id counts in the source's space as it is. Within a space, an id above the
highest accepted is new; the ids it skips are remembered as gaps, and one of them arriving
later is rejected as out of order, so the sender knows it was not applied; any other id at or
below the highest is a duplicate (acknowledged again, not applied). Only an id the engine took
is ever a duplicate: memory is bounded (the last `GAP_MEMORY` gaps, each a range of ids), and
an id older than the gaps remembered is rejected as too old to tell, never called a duplicate.
Two limits refuse an id outright: one more than `limits.max_id_jump` past its source's highest
(a forged id must not lock a source out), and a new source beyond `limits.max_sources`. Within
the jump a forger's id is taken, and its ack goes to the source's own key naming the payload it
took (`inputs.Ack.digests`): the real adapter, seeing ids it never sent taken, or one of its own
taken with another payload, numbers its inputs above them (`adapters/client.py`).

The clock: simulated time advances from the clock's source, the worlds' inputs (`CLOCK_KINDS`:
ticks, percepts, results; the source policy lets only simulations send them). Any other input's
`time_ns` (a teacher's, the engine's own) may lead the worlds' latest by at most
`limits.max_time_lead_ns`, else it is rejected (`time_refusal`): no utterance can push the clock
or hold off a timeout. Without a world (the console alone) time stays within that lead of 0.

`classify` is the one place the id rule is decided, `time_refusal` the time rule; the engine
asks both of every input (`Engine.accept`, `Engine.accept_batch`), including while percepts
wait to be folded.
"""

from __future__ import annotations

from typing import Mapping, NamedTuple

import msgspec

from engine.fold import Subsystem
from schemas import inputs

NAME = "intake"
GAP_MEMORY = 64  # gaps (ranges of skipped ids) remembered per source
CLOCK_KINDS = frozenset((inputs.Tick, inputs.Percepts, inputs.ActionResult, inputs.ObservationResult,
                         inputs.Capabilities, inputs.BodyAction, inputs.Observed))


class SourceMark(msgspec.Struct, frozen=True):
    """Where a source is in its id space: the highest id taken, the gaps below it (ranges of
    ids skipped, `(first, last)`), and `forgotten`: ids at or below it whose fate fell out of
    the gaps remembered."""

    high: int = 0
    gaps: tuple[tuple[int, int], ...] = ()
    epoch: int = 0
    forgotten: int = 0


class Intake(msgspec.Struct, frozen=True):
    clock_ns: int = 0
    sources: dict[str, SourceMark] = {}
    world_ns: int = 0  # the latest time the clock's source (the worlds) reported


def initial() -> Intake:
    return Intake()


class Verdict(NamedTuple):
    """What `classify` found: `status` one of NEW, DUPLICATE (acknowledged again, not applied),
    OUT_OF_ORDER, TOO_OLD, TOO_FAR, TOO_MANY_SOURCES (the last four rejected, with `reason`)."""

    status: str
    reason: str = ""


NEW, DUPLICATE, OUT_OF_ORDER, TOO_OLD, TOO_FAR, TOO_MANY_SOURCES = (
    "new", "duplicate", "out_of_order", "too_old", "too_far", "too_many_sources")
_NEW, _DUPLICATE = Verdict(NEW), Verdict(DUPLICATE)  # made once: most inputs get one of these
_NO_MARK = SourceMark()
_NOTHING_WAITS: Mapping[str, SourceMark] = {}


def classify(marks: Mapping[str, SourceMark], source: str, input_id: int, limits,
             waiting: Mapping[str, SourceMark] = _NOTHING_WAITS, epoch: int = 0) -> Verdict:
    """The verdict on input `input_id` of id space `epoch` from `source`: the one acceptance rule.

    `marks` are the folded intake's (`Intake.sources`); `waiting` the marks of the sources with
    inputs journaled but not yet folded, as folding them will make them (`taken`), which stand in
    for their folded marks. `limits` has `max_id_jump` and `max_sources` (`Settings.limits`)."""
    mark = waiting.get(source)
    if mark is None:
        mark = marks.get(source)
    known = mark is not None
    if mark is not None and mark.epoch != epoch and input_id == 1:
        mark = None  # an adapter's first input: a fresh id space, nothing taken in it yet
    high = 0 if mark is None else mark.high
    if input_id <= high:
        if input_id <= mark.forgotten:
            return Verdict(TOO_OLD, f"input {input_id} from {source} is older than the ids the engine remembers; not applied")
        if mark.gaps and any(first <= input_id <= last for first, last in mark.gaps):
            return Verdict(OUT_OF_ORDER, f"input {input_id} from {source} arrived out of order")
        return _DUPLICATE
    if input_id - high > limits.max_id_jump:
        return Verdict(TOO_FAR, f"input id {input_id} from {source} jumps more than {limits.max_id_jump} past its last ({high})")
    if not known and len(marks) + sum(1 for s in waiting if s not in marks) >= limits.max_sources:
        return Verdict(TOO_MANY_SOURCES, f"too many sources (limit {limits.max_sources})")
    return _NEW


def time_refusal(world_ns: int, record: inputs.Input, limits) -> str | None:
    """Why `record`'s time is refused, or None: an input not from the clock's source may lead
    the worlds' latest time (`world_ns`) by at most `limits.max_time_lead_ns`."""
    if record.time_ns - world_ns <= limits.max_time_lead_ns or type(record.body) in CLOCK_KINDS:
        return None
    return (f"time_ns {record.time_ns} of {record.kind} input {record.input_id} from {record.source} leads the "
            f"simulation's clock ({world_ns}) by more than {limits.max_time_lead_ns} ns; only the simulation advances time")


def world_time(world_ns: int, record: inputs.Input) -> int:
    """The clock's source's latest time once `record` is taken."""
    if type(record.body) in CLOCK_KINDS and record.time_ns > world_ns:
        return record.time_ns
    return world_ns


def taken(mark: SourceMark | None, input_id: int, epoch: int = 0) -> SourceMark:
    """A source's mark once the new id `input_id` of space `epoch` is taken after `mark` (None:
    nothing yet). Only an input with id 1 starts a space of its epoch; any other id counts in
    the source's space as it is (an adapter given its first id on a resumed journal, or a
    forger's id, which the real adapter numbers above: `adapters/client.py`)."""
    if mark is None or (mark.epoch != epoch and input_id == 1):
        mark = SourceMark(epoch=epoch)
    if input_id <= mark.high + 1:
        return SourceMark(input_id, mark.gaps, mark.epoch, mark.forgotten)
    return _with_gap(mark, input_id, mark.epoch)


def _with_gap(mark: SourceMark, input_id: int, epoch: int) -> SourceMark:
    """`mark` once `input_id`, past its highest + 1, is taken: the ids between are a gap; the
    oldest gap is forgotten once more than `GAP_MEMORY` are held."""
    gaps = mark.gaps + ((mark.high + 1, input_id - 1),)
    forgotten = mark.forgotten
    if len(gaps) > GAP_MEMORY:
        forgotten = gaps[-GAP_MEMORY - 1][1]
        gaps = gaps[-GAP_MEMORY:]
    return SourceMark(input_id, gaps, epoch, forgotten)


def _taken(intake: Intake, seq: int, time_ns: int, record: inputs.Input) -> Intake:
    source = record.source
    sources = {**intake.sources, source: taken(intake.sources.get(source), record.input_id, record.id_space)}
    return Intake(time_ns if time_ns > intake.clock_ns else intake.clock_ns, sources, world_time(intake.world_ns, record))


def _taken_run(intake: Intake, run) -> Intake:
    """`_taken` for each input of a run (percepts and ticks: the clock's source's, so each
    one's time is the worlds'), making one new mark per stretch of ids that follow one another
    in one source's space instead of one per input."""
    marks = dict(intake.sources)
    clock, world = intake.clock_ns, intake.world_ns
    source, high, epoch = None, -1, None  # the stretch being taken: its source, highest id, epoch as sent
    for _, time_ns, record in run:
        input_id = record.input_id
        if input_id != high + 1 or record.source != source or record.epoch != epoch:
            if source is not None:
                marks[source] = _at(marks[source], high)
            source, epoch = record.source, record.epoch
            marks[source] = taken(marks.get(source), input_id, record.id_space)
        high = input_id
        if time_ns > clock:
            clock = time_ns
        if record.time_ns > world:
            world = record.time_ns
    if source is not None:
        marks[source] = _at(marks[source], high)
    return Intake(clock, marks, world)


def _at(mark: SourceMark, high: int) -> SourceMark:
    return SourceMark(high, mark.gaps, mark.epoch, mark.forgotten)


def _adapter_left(intake: Intake, seq: int, time_ns: int, record: inputs.Input) -> Intake:
    """A restarted adapter numbers its inputs from 1 again, so forget where it was."""
    taken = _taken(intake, seq, time_ns, record)
    sources = {k: v for k, v in taken.sources.items() if k != record.body.adapter}
    return Intake(taken.clock_ns, sources, taken.world_ns)


FOLDS = {t: _taken for t in inputs.InputBody.__args__}
FOLDS[inputs.AdapterLeft] = _adapter_left
# The clock's source's streams, folded as one run (a tick has a decider that looks at every one,
# so the engine still decides on each: `Engine._later_types`)
RUN_FOLDS = {inputs.Percepts: _taken_run, inputs.Tick: _taken_run}

SUBSYSTEM = Subsystem(name=NAME, initial=initial, folds=FOLDS, run_folds=RUN_FOLDS)
