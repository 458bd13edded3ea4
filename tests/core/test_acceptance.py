"""One acceptance rule (`intake.classify`): an input is new, a duplicate, out of order, too far
ahead or from a source too many, and the verdict is the same whichever way it comes in:
`accept` one at a time (percepts waiting to be folded between), `accept` with nothing waiting
(the state read before each), or `accept_batch` (streams of percepts stamped as they come)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from engine import fold, intake, subsystems, world
from engine.core import Engine, input_key
from engine.journal import MemoryJournal
from engine.settings import Limits, Settings
from schemas import codec, events, inputs

LIMITS = Limits(max_id_jump=5, max_sources=4)
SETTINGS = Settings(limits=LIMITS)
SOURCES = ("camera", "lidar", "radar", "sonar", "gps")  # one more than `max_sources` allows
THING = inputs.ObjectPercept("knife", "knife", "silver", (0.2, 0.02, 0.02), (0.4, 0.2, 0.01, 1, 0, 0, 0))


def core_engine(full: bool = False) -> Engine:
    """An engine of the subsystems acceptance rests on, intake (the rule) and world (percepts),
    or (`full`) of them all, where a decider looks at some percepts (so they are not folded later)."""
    chosen = subsystems.default_subsystems(SETTINGS) if full else [intake.SUBSYSTEM, world.SUBSYSTEM]
    return Engine(fold.Registry(chosen), MemoryJournal(), SETTINGS)


def _item(kind: str, source: str, input_id: int, time_ns: int, body) -> tuple[str, bytes]:
    record = inputs.Input(source=source, input_id=input_id, time_ns=time_ns, body=body)
    return input_key(SETTINGS.session, kind), codec.encode(record)


OPS = st.sampled_from(["next"] * 6 + ["repeat", "gap", "jump", "late", "old"])


@st.composite
def deliveries(draw) -> list[tuple[str, bytes]]:
    """Mostly percepts from several sources with ids that repeat, skip, jump far, fill a gap
    late or go back; now and then a tick (applied at once: what waits is folded first) or an
    adapter leaving (its source starts again from 1)."""
    items = []
    sent: dict[str, list[int]] = {}
    shell_id = 0
    for n in range(draw(st.integers(1, 80))):
        roll = draw(st.integers(0, 19))
        if roll == 0:  # an adapter leaves: forgotten, it numbers from 1 again
            shell_id += 1
            adapter = draw(st.sampled_from(SOURCES))
            items.append(_item("adapter_left", "shell", shell_id, n, inputs.AdapterLeft(adapter=adapter)))
            sent.pop(adapter, None)
            continue
        source = draw(st.sampled_from(SOURCES[:3] * 3 + SOURCES[3:]))
        ids = sent.setdefault(source, [])
        high = max(ids, default=0)
        op = draw(OPS)
        if op == "repeat" and ids:
            input_id = ids[-1]
        elif op == "gap":
            input_id = high + draw(st.integers(2, 4))
        elif op == "jump":
            input_id = high + LIMITS.max_id_jump + draw(st.integers(1, 3))
        elif op == "late" and high > 1:
            missing = sorted(set(range(1, high)) - set(ids))
            input_id = draw(st.sampled_from(missing)) if missing else high
        elif op == "old" and high > 0:
            input_id = draw(st.integers(1, high))
        else:
            input_id = high + 1
        ids.append(input_id)
        time_ns = draw(st.integers(0, 200)) * 1_000_000  # out of time order now and then
        if roll == 1:
            items.append(_item("tick", source, input_id, time_ns, inputs.Tick()))
        else:
            items.append(_item("percepts", source, input_id, time_ns, inputs.Percepts(objects=(THING,))))
    return items


def verdicts(acks: list[inputs.Ack]) -> list[tuple[str, int, str]]:
    """Per input: (source, id, what became of it): new at its sequence number, duplicate, or the reason."""
    out = []
    for ack in inputs.each_ack(acks):
        what = f"new at {ack.seq}" if ack.accepted and ack.seq > 0 else ack.reason
        out.append((ack.source, ack.input_id, what))
    return out


def one_at_a_time(items, fold_first: bool, full: bool = False):
    engine = core_engine(full)
    acks = []
    for key, payload in items:
        if fold_first:
            engine.state  # nothing waits: the rule sees the folded marks only
        acks.append(engine.accept(key, payload).ack)
    return engine, acks


def in_batches(items, cuts, full: bool = False):
    engine = core_engine(full)
    acks = []
    bounds = [0, *sorted(cuts), len(items)]
    for lo, hi in zip(bounds, bounds[1:]):
        acks.extend(engine.accept_batch(items[lo:hi])[0])
    return engine, acks


class Model:
    """The rule written out plainly, apart from the engine: per source its highest id and the
    last `GAP_MEMORY` ids it skipped."""

    def __init__(self) -> None:
        self.high: dict[str, int] = {}
        self.skipped: dict[str, list[int]] = {}

    def verdict(self, source: str, input_id: int) -> str:
        high = self.high.get(source)
        if high is not None and input_id <= high:
            return "out of order" if input_id in self.skipped[source] else "duplicate"
        if input_id - (high or 0) > LIMITS.max_id_jump:
            return "jumps"
        if high is None and len(self.high) >= LIMITS.max_sources:
            return "too many sources"
        self.skipped[source] = (self.skipped.get(source, []) + list(range((high or 0) + 1, input_id)))[-intake.GAP_MEMORY:]
        self.high[source] = input_id
        return "new"

    def left(self, adapter: str) -> None:
        self.high.pop(adapter, None)
        self.skipped.pop(adapter, None)


def _status(what: str) -> str:
    if what.startswith("new at"):
        return "new"
    for status in ("duplicate", "out of order", "jumps", "too many sources"):
        if status in what:
            return status
    return what


@pytest.mark.parametrize("full", [False, True], ids=["core subsystems", "all subsystems"])
@given(items=deliveries(), data=st.data())
def test_the_verdicts_are_the_same_one_at_a_time_with_or_without_percepts_waiting_and_in_batches(full, items, data):
    cuts = data.draw(st.lists(st.integers(0, len(items)), max_size=6))
    waiting, waiting_acks = one_at_a_time(items, fold_first=False, full=full)
    folded, folded_acks = one_at_a_time(items, fold_first=True, full=full)
    batched, batched_acks = in_batches(items, cuts, full=full)
    assert verdicts(waiting_acks) == verdicts(folded_acks) == verdicts(batched_acks)
    assert [(e.seq, e.time_ns, e.data) for e in batched.journal.entries] == \
           [(e.seq, e.time_ns, e.data) for e in waiting.journal.entries] == \
           [(e.seq, e.time_ns, e.data) for e in folded.journal.entries]
    snapshot = folded.registry.snapshot(folded.state)
    assert batched.registry.snapshot(batched.state) == snapshot == waiting.registry.snapshot(waiting.state)
    # and they are the rule's
    model = Model()
    expected = []
    for key, payload in items:
        record = codec.decode_input(payload)
        expected.append(model.verdict(record.source, record.input_id))
        if isinstance(record.body, inputs.AdapterLeft) and expected[-1] == "new":
            model.left(record.body.adapter)
    assert [_status(what) for _, _, what in verdicts(batched_acks)] == expected


@given(st.lists(st.tuples(st.sampled_from(SOURCES), st.integers(1, 40)), max_size=60),
       st.lists(st.tuples(st.sampled_from(SOURCES), st.integers(1, 50)), min_size=1, max_size=20))
def test_marks_of_inputs_waiting_to_be_folded_stand_in_for_their_folded_marks(taken_ids, probes):
    """`classify` on the folded marks with the waiting ones over them (`taken`) answers as
    `classify` on the marks once the waiting inputs are folded (`intake`'s run fold)."""
    limits = Limits(max_id_jump=10, max_sources=3)
    folded_part, waiting_part = taken_ids[:len(taken_ids) // 2], taken_ids[len(taken_ids) // 2:]
    base = intake.initial()
    for source, input_id in folded_part:
        if intake.classify(base.sources, source, input_id, limits).status == intake.NEW:
            base = intake._taken(base, 0, 0, inputs.Input(source=source, input_id=input_id, body=inputs.Percepts()))
    waiting: dict[str, intake.SourceMark] = {}
    run = []
    for source, input_id in waiting_part:
        if intake.classify(base.sources, source, input_id, limits, waiting).status == intake.NEW:
            waiting[source] = intake.taken(waiting.get(source, base.sources.get(source)), input_id)
            run.append((len(run) + 1, 0, inputs.Input(source=source, input_id=input_id, body=inputs.Percepts())))
    after = intake._taken_run(base, run)
    assert {**base.sources, **waiting} == after.sources
    for source, input_id in probes:
        assert intake.classify(base.sources, source, input_id, limits, waiting) == \
               intake.classify(after.sources, source, input_id, limits)


def test_every_verdict_in_a_stream_with_percepts_waiting():
    items = [_item("percepts", "camera", i, i, inputs.Percepts(objects=(THING,))) for i in (1, 2, 4)]
    items += [
        _item("percepts", "camera", 4, 5, inputs.Percepts()),  # duplicate of a waiting one
        _item("percepts", "camera", 3, 6, inputs.Percepts()),  # skipped by a waiting one: out of order
        _item("percepts", "camera", 4 + LIMITS.max_id_jump + 1, 7, inputs.Percepts()),  # too far
        *[_item("percepts", s, 1, 8, inputs.Percepts()) for s in SOURCES[1:]],  # the fifth source is one too many
        _item("percepts", "camera", 5, 9, inputs.Percepts()),  # new again
    ]
    expected = [("camera", 1, "new at 1"), ("camera", 2, "new at 2"), ("camera", 4, "new at 3"),
                ("camera", 4, "duplicate"), ("camera", 3, "input 3 from camera arrived out of order"),
                ("camera", 10, "input id 10 from camera jumps more than 5 past its last (4)"),
                ("lidar", 1, "new at 6"), ("radar", 1, "new at 7"), ("sonar", 1, "new at 8"),
                ("gps", 1, "too many sources (limit 4)"), ("camera", 5, "new at 10")]
    # (the rejections are journaled too, at 4, 5 and 9; a duplicate is not)
    engine, acks = one_at_a_time(items, fold_first=False)
    assert verdicts(acks) == expected
    batched, batch_acks = in_batches(items, [])
    assert verdicts(batch_acks) == expected
    rejected = [e.record for e in batched.journal.entries if isinstance(e.record, events.InputRejected)]
    assert [r.source for r in rejected] == ["camera", "camera", "gps"]
    assert batched.state[intake.NAME].sources["camera"] == intake.SourceMark(5, ((3, 3),))


def test_a_batch_of_percepts_is_one_journal_write_and_one_ack_per_run_of_ids():
    engine = core_engine()
    writes = []
    extend = engine.journal.extend
    engine.journal.extend = lambda entries: (writes.append(len(entries)), extend(entries))
    items = [_item("percepts", "camera", i, i, inputs.Percepts(objects=(THING,))) for i in range(1, 6)]
    items += [_item("percepts", "lidar", i, 10 + i, inputs.Percepts()) for i in range(1, 4)]
    acks, entries = engine.accept_batch(items)
    assert writes == [8] and [e.seq for e in entries] == list(range(1, 9))
    assert [(a.source, a.input_id, a.seq, a.count) for a in acks] == [("camera", 1, 1, 5), ("lidar", 1, 6, 3)]
    assert engine.last_folded[intake.NAME].sources == {}  # journaled, not yet folded
    assert engine.state[intake.NAME].sources == {"camera": intake.SourceMark(5), "lidar": intake.SourceMark(3)}


def test_a_forged_far_id_does_not_make_the_teachers_next_inputs_duplicates():
    """Default limits: a local peer sending as the teacher with a huge id is refused, and the
    teacher's own next inputs are still taken; a jump as large as lost inputs make is taken."""
    settings = Settings()
    engine = Engine(fold.Registry([intake.SUBSYSTEM, world.SUBSYSTEM]), MemoryJournal(), settings)

    def send(input_id: int):
        record = inputs.Input(source="teacher", input_id=input_id, time_ns=1, body=inputs.Tick())
        return engine.accept(input_key(settings.session, "tick"), codec.encode(record))

    assert send(1).ack.accepted
    forged = send(1 + 1_000_000).ack
    assert not forged.accepted and "jumps more than" in forged.reason
    assert send(2).ack.accepted and send(3).ack.accepted
    assert send(3 + 100).ack.accepted  # a hundred inputs lost on the way: still taken
