"""Sequence numbers are 64 bits everywhere: past 2**32 they come back from the journal as written.

MCAP's `sequence` field is 32 bits; the journal keeps the whole number in `publish_time`, and
the reader takes it from there, in its own reader and in mcap's (a chunked file)."""

from __future__ import annotations

import tempfile
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader
from mcap.writer import CompressionType, Writer

from engine.journal import Entry, entry_for
from replay.foxglove import SceneJournal
from replay.mcap_journal import McapJournal
from replay.reader import read_journal
from schemas import events, inputs
from tests.core.sessions import OBJECTS

U64_MAX = 2**64 - 1


def _record(i: int) -> inputs.Input | events.Base:
    kind = i % 3
    if kind == 0:
        return inputs.Input(source="teacher", input_id=i + 1, time_ns=i, body=inputs.Utterance(speaker="human", text=f"line {i}"))
    if kind == 1:
        moved = tuple(o.__class__(o.id, o.type, o.colour, o.size, (o.pose[0] + 0.01 * i, *o.pose[1:])) for o in OBJECTS)
        return inputs.Input(source="sim", input_id=i + 1, time_ns=i, body=inputs.Percepts(objects=moved))
    return events.Said(cause=0, text=f"said {i}", to="human")


@st.composite
def entries_past_32_bits(draw) -> list[Entry]:
    """Consecutive sequence numbers (as the engine writes them) from anywhere up to 2**64 - 1,
    most of them past 2**32 (a lone segment, which may begin anywhere)."""
    start = draw(st.one_of(st.sampled_from([2**32 - 2, 2**32 + 5, 2**40, 2**63, U64_MAX - 3]),
                           st.integers(1, U64_MAX - 200)))
    count = draw(st.integers(1, 30))
    seqs = range(start, min(start + count, U64_MAX + 1))
    return [entry_for(seq, i * 50_000_000, _record(i)) for i, seq in enumerate(seqs)]


def _write(journal, entries: list[Entry], cuts: list[int]) -> None:
    for lo, hi in zip([0, *cuts], [*cuts, len(entries)]):
        if hi - lo == 1:
            journal.append(entries[lo])
        else:
            journal.extend(entries[lo:hi])
    journal.close()


@settings(max_examples=40, deadline=None)
@given(entries_past_32_bits(), st.data())
def test_sequence_numbers_past_32_bits_come_back_as_written(entries, data):
    cuts = sorted(set(data.draw(st.lists(st.integers(0, len(entries)), max_size=4))))
    with tempfile.TemporaryDirectory() as tmp:
        _write(McapJournal(Path(tmp) / "journal.mcap"), entries, cuts)
        read = read_journal(Path(tmp) / "journal.mcap")
    assert read.damage == []
    assert [e.seq for e in read.entries] == [e.seq for e in entries]
    assert read.entries == entries


@settings(max_examples=15, deadline=None)
@given(entries_past_32_bits())
def test_the_scene_messages_carry_the_whole_sequence_number_of_their_percepts(entries):
    with tempfile.TemporaryDirectory() as tmp:
        _write(SceneJournal(McapJournal(Path(tmp) / "journal.mcap")), entries, [])
        read = read_journal(Path(tmp) / "journal.mcap")
        with open(Path(tmp) / "journal.mcap", "rb") as f:
            scene_seqs = [m.publish_time for _, c, m in make_reader(f).iter_messages() if c.topic.startswith("foxglove/")]
    assert read.entries == entries
    percepts = {e.seq for e in entries if e.is_input and e.record.kind == "percepts"}
    assert set(scene_seqs) <= percepts and bool(scene_seqs) == bool(percepts)


def test_a_chunked_copy_made_with_mcaps_writer_reads_back_the_same_sequence_numbers(tmp_path):
    entries = [entry_for(seq, i, _record(i)) for i, seq in enumerate(range(U64_MAX - 3, U64_MAX + 1))]
    _write(McapJournal(tmp_path / "ours.mcap"), entries, [])
    with open(tmp_path / "ours.mcap", "rb") as source, open(tmp_path / "chunked.mcap", "wb") as out:
        writer = Writer(out, compression=CompressionType.NONE, use_chunking=True)
        writer.start(profile="teachbus")
        schemas, channels = {}, {}
        for schema, channel, message in make_reader(source).iter_messages(log_time_order=False):
            if schema.id not in schemas:
                schemas[schema.id] = writer.register_schema(schema.name, schema.encoding, schema.data)
            if channel.id not in channels:
                channels[channel.id] = writer.register_channel(channel.topic, channel.message_encoding, schemas[schema.id])
            writer.add_message(channels[channel.id], message.log_time, message.data, message.publish_time, message.sequence)
        writer.finish()
    assert read_journal(tmp_path / "chunked.mcap").entries == entries
