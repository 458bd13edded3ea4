"""The journal is chunked and indexed, as Foxglove and `mcap` read a file fast: each flush
writes a chunk with the CRC-32 of its records and its message indexes, and the summary holds
the chunk indexes. mcap's own reader, checking every CRC, reads back what the engine wrote."""

from __future__ import annotations

from mcap.reader import make_reader
from mcap.records import Chunk, MessageIndex
from mcap.stream_reader import StreamReader

from engine import app
from replay.foxglove import SceneJournal
from replay.mcap_journal import McapJournal
from replay.reader import read_journal
from tests.replay.journals import SETTINGS, decided_entries


def _written(path, flushes: int = 3):
    entries = decided_entries()
    journal = SceneJournal(McapJournal(path, metadata=app.settings_metadata(SETTINGS)))
    step = max(1, len(entries) // flushes)
    for i in range(0, len(entries), step):
        journal.extend(entries[i:i + step])
        journal.flush()
    journal.close()
    return entries


def test_each_flush_is_a_chunk_with_its_crc_and_indexes_and_the_summary_indexes_them(tmp_path):
    path = tmp_path / "journal.mcap"
    entries = _written(path)
    with open(path, "rb") as f:
        records = list(StreamReader(f, emit_chunks=True, validate_crcs=True).records)
    chunks = [r for r in records if isinstance(r, Chunk)]
    assert len(chunks) >= 3 and all(c.uncompressed_crc != 0 and c.compression == "" for c in chunks)
    assert any(isinstance(r, MessageIndex) for r in records)
    with open(path, "rb") as f:
        reader = make_reader(f, validate_crcs=True)
        summary = reader.get_summary()
        assert len(summary.chunk_indexes) == len(chunks) == summary.statistics.chunk_count
        topics = {c.id: c.topic for c in summary.channels.values()}
        engine_messages = [m for _, c, m in reader.iter_messages() if not topics[c.id].startswith("foxglove/")]
    assert [m.publish_time for m in engine_messages] == [e.seq for e in entries]
    assert [bytes(m.data) for m in engine_messages] == [e.data for e in entries]
    read = read_journal(path)
    assert read.damage == [] and read.entries == entries
