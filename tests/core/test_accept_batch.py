"""`Engine.accept_batch` (the shell's path: streams of percepts journaled in one write and
acknowledged together) must journal, acknowledge and fold exactly what `Engine.accept` one
payload at a time does."""

from __future__ import annotations

from hypothesis import given
from hypothesis import strategies as st

from engine import app
from engine.core import input_key
from engine.journal import MemoryJournal
from engine.settings import Limits, Settings
from schemas import codec, inputs
from tests.core.sessions import OBJECTS, sessions

SETTINGS = Settings(limits=Limits(max_id_jump=5, max_sources=3))  # small limits, so streams reach them
BAD_NAME = inputs.ObjectPercept("no good", "block", "red", (0.05, 0.05, 0.05), (0.1, 0.2, 0.0, 1, 0, 0, 0))


def _key(kind: str) -> str:
    return input_key(SETTINGS.session, kind)


GOOD = ("next", "percepts", 1)
TROUBLE = st.sampled_from([  # (id step, key kind, schema version)
    ("repeat", "percepts", 1), ("late", "percepts", 1), ("skip", "percepts", 1), ("too far", "percepts", 1),
    ("next", "tick", 1), ("next", "utterance", 1), ("next", "percepts", 2),
])
STEPS = {"next": 1, "repeat": 0, "late": -2, "skip": 3, "too far": 7}
_garbage = st.sampled_from([b"", b"{", b'{"source":"sim"}', b"[1,2]", b"\xff\xfe"])


@st.composite
def bus_streams(draw) -> list[tuple[str, bytes]]:
    """What a bus might bring: a session, then runs of percepts with some trouble mixed in
    (repeated, late, skipped and far-jumping ids, wrong keys, a newer schema, bad names, garbage)."""
    session = draw(sessions(max_size=8))
    items = [(_key(r.kind), codec.encode(r)) for r in session]
    ids: dict[str, int] = {}
    time_ns = session[-1].time_ns
    for _ in range(draw(st.integers(1, 60))):
        if draw(st.integers(0, 19)) == 0:
            items.append((_key("percepts"), draw(_garbage)))
        source = draw(st.sampled_from(["camera", "camera", "lidar", "radar"]))
        step, kind, version = draw(TROUBLE) if draw(st.integers(0, 7)) == 0 else GOOD
        objects = draw(st.lists(st.sampled_from(OBJECTS + (BAD_NAME,) if draw(st.integers(0, 7)) == 0 else OBJECTS),
                                max_size=2, unique=True))
        ids[source] = max(1, ids.get(source, 0) + STEPS[step])
        time_ns = max(0, time_ns + draw(st.integers(-2, 3)) * 1_000_000)  # now and then earlier than the last
        record = inputs.Input(source=source, input_id=ids[source], time_ns=time_ns, v=version,
                              body=inputs.Percepts(objects=tuple(objects)))
        items.append((_key(kind), codec.encode(record)))
    return items


def one_at_a_time(items):
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    acks = []
    for key, payload in items:
        outcome = engine.accept(key, payload)
        if outcome.ack is not None:
            acks.append(outcome.ack)
    return engine, journal.entries, acks


def in_batches(items, cuts):
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    acks = []
    bounds = [0, *sorted(cuts), len(items)]
    for lo, hi in zip(bounds, bounds[1:]):
        batch_acks, _ = engine.accept_batch(items[lo:hi])
        acks.extend(batch_acks)
        engine.state  # the shell reads the state after each batch
    return engine, journal.entries, acks


@given(bus_streams(), st.data())
def test_accepting_in_batches_journals_acknowledges_and_folds_as_one_at_a_time(items, data):
    cuts = data.draw(st.lists(st.integers(0, len(items)), max_size=6))
    single, single_entries, single_acks = one_at_a_time(items)
    batched, batched_entries, batched_acks = in_batches(items, cuts)
    assert [(e.seq, e.time_ns, e.data) for e in batched_entries] == [(e.seq, e.time_ns, e.data) for e in single_entries]
    assert inputs.each_ack(batched_acks) == single_acks
    assert batched.registry.snapshot(batched.state) == single.registry.snapshot(single.state)


def test_a_stream_of_percepts_is_journaled_before_it_is_folded_and_folded_when_the_state_is_read():
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    knife, plate = OBJECTS[0], OBJECTS[1]
    items = [(_key("percepts"), codec.encode(inputs.Input(source="sim", input_id=i, time_ns=i, body=inputs.Percepts(objects=(o,)))))
             for i, o in enumerate((knife, plate, knife), start=1)]
    acks, entries = engine.accept_batch(items)
    assert [(a.input_id, a.seq) for a in inputs.each_ack(acks)] == [(1, 1), (2, 2), (3, 3)] and all(a.accepted for a in acks)
    assert len(acks) == 1  # consecutive ids of one source, journaled in a row: one ack
    assert [e.seq for e in journal.entries] == [1, 2, 3]
    world = engine.state["world"]
    assert sorted(world.objects) == ["knife", "plate"] and engine.state["intake"].sources["sim"].high == 3
