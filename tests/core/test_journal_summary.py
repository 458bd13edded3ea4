"""The MCAP journal's summary (what tools such as `mcap info` and Foxglove show first) counts
every message the engine wrote, one record at a time or a stream of percepts at once."""

from __future__ import annotations

import tempfile
from collections import Counter
from pathlib import Path

from hypothesis import given, settings
from hypothesis import strategies as st
from mcap.reader import make_reader

from engine import app
from engine.core import input_key
from engine.settings import Settings
from replay.mcap_journal import McapJournal, segment_paths
from schemas import codec, inputs
from tests.core.sessions import OBJECTS, sessions

def _percepts(start_id: int, count: int, time_ns: int) -> list[tuple[str, bytes]]:
    key = input_key("default", "percepts")
    return [(key, codec.encode(inputs.Input(source="camera", input_id=start_id + i, time_ns=time_ns + i * 40_000_000,
                                            body=inputs.Percepts(objects=(OBJECTS[i % len(OBJECTS)],)))))
            for i in range(count)]


@settings(max_examples=25, deadline=None)
@given(sessions(max_size=10), st.lists(st.integers(1, 40), max_size=4), st.data())
def test_the_summary_counts_every_message_written(session, stream_lengths, data):
    items = [(input_key("default", r.kind), codec.encode(r)) for r in session]
    next_id, time_ns = 1, session[-1].time_ns if session else 0
    for length in stream_lengths:
        items += _percepts(next_id, length, time_ns)
        next_id, time_ns = next_id + length, time_ns + length * 40_000_000
    cuts = sorted(data.draw(st.lists(st.integers(0, len(items)), max_size=5)))
    with tempfile.TemporaryDirectory() as tmp:
        journal = McapJournal(Path(tmp) / "journal")
        engine = app.fresh_engine(Settings(), journal)
        for lo, hi in zip([0, *cuts], [*cuts, len(items)]):
            engine.accept_batch(items[lo:hi])
            engine.state
        journal.close()
        with open(segment_paths(Path(tmp) / "journal")[0], "rb") as f:
            reader = make_reader(f)
            statistics = reader.get_summary().statistics
            times, per_channel = [], Counter()
            for _, channel, message in reader.iter_messages(log_time_order=False):
                times.append(message.log_time)
                per_channel[channel.id] += 1
    assert statistics.message_count == len(times) == sum(per_channel.values())
    assert {c: n for c, n in statistics.channel_message_counts.items() if n} == dict(per_channel)
    if times:
        assert (statistics.message_start_time, statistics.message_end_time) == (min(times), max(times))
