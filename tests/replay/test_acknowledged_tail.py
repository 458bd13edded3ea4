"""No acknowledged record is lost without an error (issue 30.1).

A cut tail looks, from a segment's bytes alone, like a crash mid-write. The journal's `acked`
file (written after each flush's fsync) says how far it was acknowledged, so a journal whose
records end before that seq — its last segment cut, or an earlier one — fails `replay
--check`, and `--resume` refuses it unless `--truncate-damaged`, which says how many
acknowledged records it drops. A crash itself (the tail only of what was never
acknowledged) stays a truncation that a resume continues."""

from __future__ import annotations

import importlib
import shutil

import pytest

from engine import app
from engine.cli import session
from engine.settings import Settings
from replay.mcap_journal import McapJournal, acknowledged_path, pending_path, read_acknowledged
from replay.reader import JournalDamaged, read_journal
from tests.reliability.helpers import handover_lines

cli = importlib.import_module("engine.cli.main")
EXTRA = {"scene": "handover", "seed": "0"}


@pytest.fixture(scope="module")
def session_entries(tmp_path_factory):
    log = tmp_path_factory.mktemp("session") / "journal"
    assert session.run_local("handover", handover_lines(), log, Settings(), physics=False).result.completed
    read = read_journal(log)
    assert read.damage == [] and read.acknowledged == read.entries[-1].seq
    return read.entries


@pytest.fixture
def three_segments(session_entries, tmp_path):
    """The session's records in three segments, each closed (as three resumed runs write them)."""
    log = tmp_path / "journal"
    thirds = len(session_entries) // 3
    for part in (session_entries[:thirds], session_entries[thirds:2 * thirds], session_entries[2 * thirds:]):
        # each flush its own chunk: where chunks end must not depend on the clock (a loaded machine
        # made the cut fall inside a cascade one run in two)
        journal = McapJournal(log, metadata=app.settings_metadata(Settings(), EXTRA), chunk_seconds=0.0)
        for i in range(0, len(part), 7):
            journal.extend(part[i:i + 7])
            journal.flush()
        journal.close()
    return log


def _cut(segment, fraction: float = 0.5) -> None:
    data = segment.read_bytes()
    segment.write_bytes(data[:int(len(data) * fraction)])


@pytest.mark.parametrize("segment", [2, 1, 0], ids=["the last segment", "the middle one", "the first"])
def test_a_cut_segment_fails_the_check_and_names_the_acknowledged_records_missing(three_segments, session_entries,
                                                                                 capsys, segment):
    _cut(three_segments / f"segment-{segment:05d}.mcap")
    read = read_journal(three_segments)
    assert read.damaged and len(read.entries) < len(session_entries)
    assert cli.main(["replay", str(three_segments), "--check"]) == 1
    out = capsys.readouterr().out
    assert "check: failed: the journal does not read whole" in out
    if segment == 2:  # nothing after it: only the acked file tells
        last = read.entries[-1].seq
        assert (f"records {last + 1} to {session_entries[-1].seq} ({session_entries[-1].seq - last} acknowledged records) "
                "are not in the journal") in out


def test_a_cut_last_segment_is_not_resumed_without_truncate_damaged(three_segments, session_entries, capsys):
    _cut(three_segments / "segment-00002.mcap")
    before = sorted(p.name for p in three_segments.iterdir())
    with pytest.raises(JournalDamaged, match="cannot resume .*acknowledged records.*--truncate-damaged"):
        session.engine_for_log(Settings(), three_segments, True, None, EXTRA)
    assert sorted(p.name for p in three_segments.iterdir()) == before  # nothing written, nothing set aside
    kept = read_journal(three_segments).entries
    engine = session.engine_for_log(Settings(), three_segments, True, None, EXTRA, truncate_damaged=True)
    engine.journal.close()
    dropped = session_entries[-1].seq - kept[-1].seq
    assert f"{dropped} acknowledged records are dropped (up to record {session_entries[-1].seq})" in capsys.readouterr().err
    read = read_journal(three_segments)
    assert read.damaged == [] and [e.data for e in read.entries[:len(kept)]] == [e.data for e in kept]
    # where the cut fell inside a cascade, the resumed engine decides the rest of it again: the
    # last kept input's events, and nothing else
    completed = read.entries[len(kept):]
    assert all(getattr(e.record, "cause", None) == kept[-1].seq for e in completed), completed
    assert "segment-00002.mcap.damaged" in {p.name for p in three_segments.iterdir()}


def test_the_command_line_refuses_the_resume_in_one_line(three_segments, capsys):
    _cut(three_segments / "segment-00002.mcap")
    assert cli.main(["engine", "--log", str(three_segments), "--resume", "--listen", "tcp/127.0.0.1:0"]) == 2
    err = capsys.readouterr().err
    assert "cannot resume" in err and "acknowledged records" in err and "Traceback" not in err


def test_a_crash_loses_only_what_was_never_acknowledged(session_entries, tmp_path):
    """Killed after some flushes and halfway through writing a batch: every flushed record
    reads back (from chunks and the pending file), the journal is a truncation, not damage,
    and a resume continues it."""
    log = tmp_path / "journal"
    journal = McapJournal(log, metadata=app.settings_metadata(Settings(), EXTRA), chunk_seconds=3600)
    flushed = session_entries[:100]
    for i in range(0, len(flushed), 9):
        journal.extend(flushed[i:i + 9])
        journal.flush()
    journal.extend(session_entries[100:104])  # a batch not flushed, so never acknowledged
    journal._file.flush()
    pending = pending_path(journal.path)
    with open(pending, "ab") as torn:  # its frame was being written when the engine died
        torn.write(b"\x40\x00\x00\x00\x00\x00")
    journal._file.close()
    read = read_journal(log)
    assert read.entries == flushed and read.damaged == [] and read.acknowledged == flushed[-1].seq
    engine = session.engine_for_log(Settings(), log, True, None, EXTRA)
    engine.journal.close()
    assert read_journal(log).damaged == []


def test_a_pending_file_cut_inside_acknowledged_records_is_damage(session_entries, tmp_path):
    log = tmp_path / "journal"
    journal = McapJournal(log, metadata=app.settings_metadata(Settings(), EXTRA), chunk_seconds=3600)
    for i in range(0, 60, 6):
        journal.extend(session_entries[i:i + 6])
        journal.flush()
    journal._file.close()  # killed with every record in the pending file
    pending = pending_path(journal.path)
    shutil.copy(pending, tmp_path / "whole.pending")
    _cut(pending, 0.5)
    read = read_journal(log)
    assert read.damaged and read.damaged[-1].seq == read.entries[-1].seq + 1
    assert f"({60 - len(read.entries)} acknowledged records) are not in the journal" in read.damaged[-1].what


def test_the_acked_file_only_lags_and_an_unreadable_one_is_no_alarm(session_entries, tmp_path):
    log = tmp_path / "journal"
    journal = McapJournal(log, metadata=app.settings_metadata(Settings(), EXTRA))
    journal.extend(session_entries[:10])
    journal.flush()
    assert read_acknowledged(log) == (10, "")
    journal.extend(session_entries[10:20])  # not flushed: not acknowledged
    assert read_acknowledged(log) == (10, "")
    journal.close()
    assert read_acknowledged(log) == (20, "")
    acknowledged_path(log).write_bytes(b"0000000000000000\x00\x00\x00")  # a power loss tore it
    read = read_journal(log)
    assert read.damaged == [] and read.acknowledged is None and read.entries == session_entries[:20]
    assert any("does not read" in d.what for d in read.damage)
