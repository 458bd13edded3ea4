"""`replay.reader.iter_entries`: a journal read record by record (what `teachbus state` folds,
so that a long journal's records are never all in memory) reads exactly as `read_journal`
reads it, whole or damaged: the same entries in the same order, the same damage notes."""

from __future__ import annotations

import importlib
import json
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from engine import app, views
from replay.reader import JournalNotFound, JournalStream, JournalVersionMismatch, iter_entries, read_journal
from tests.replay.journals import decided_entries, write_journal

cli = importlib.import_module("engine.cli.main")


@pytest.fixture(scope="module")
def segment_bytes(tmp_path_factory) -> bytes:
    log = write_journal(tmp_path_factory.mktemp("whole") / "journal", decided_entries())
    return next(log.glob("segment-*.mcap")).read_bytes()


def _same_as_read_journal(path: Path) -> None:
    try:
        whole = read_journal(path)
    except JournalVersionMismatch:  # a changed byte made another version of it: refused alike
        with pytest.raises(JournalVersionMismatch):
            list(iter_entries(path))
        return
    stream = iter_entries(path)
    entries = list(stream)
    assert [(e.seq, e.time_ns, e.data) for e in entries] == [(e.seq, e.time_ns, e.data) for e in whole.entries]
    assert stream.damage == whole.damage
    assert stream.metadata == whole.metadata
    assert stream.segments == whole.segments
    assert stream.count == len(whole.entries)
    assert (stream.first_seq, stream.last_seq) == ((whole.entries[0].seq, whole.entries[-1].seq) if whole.entries
                                                   else (None, None))


_damage = st.one_of(
    st.tuples(st.just("flip"), st.floats(0.0, 0.999), st.integers(1, 255)),
    st.tuples(st.just("cut"), st.floats(0.0, 0.999), st.just(0)),
    st.tuples(st.just("copy"), st.floats(0.0, 0.999), st.integers(1, 400)),
    st.tuples(st.just("drop"), st.floats(0.0, 0.999), st.integers(1, 400)),
)


def _damaged(data: bytes, damages) -> bytes:
    out = bytearray(data)
    for kind, where, n in damages:
        at = int(where * len(out)) if out else 0
        if kind == "flip" and out:
            out[at] ^= n
        elif kind == "cut":
            del out[at:]
        elif kind == "copy":
            out[at:at] = out[at:at + n]
        elif kind == "drop":
            del out[at:at + n]
    return bytes(out)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(damages=st.lists(_damage, max_size=3), segments=st.integers(1, 2))
def test_a_streamed_journal_reads_as_the_whole_one_damaged_or_not(segment_bytes, damages, segments):
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "journal"
        log.mkdir()
        for i in range(segments):  # a second segment: the same records again, so named as copies
            (log / f"segment-{i:05d}.mcap").write_bytes(_damaged(segment_bytes, damages) if i == segments - 1
                                                         else segment_bytes)
        _same_as_read_journal(log)
        _same_as_read_journal(log / "segment-00000.mcap")


def test_entries_are_handed_out_before_the_end_of_the_file_is_read(segment_bytes, tmp_path):
    log = tmp_path / "journal"
    log.mkdir()
    (log / "segment-00000.mcap").write_bytes(segment_bytes[:-40])  # cut short: a truncation, named at the end
    stream = iter_entries(log)
    first = next(iter(stream))
    assert first.seq == 1 and stream.damage == []
    assert read_journal(log).damage != []


def test_a_missing_journal_is_refused_at_once(tmp_path):
    with pytest.raises(JournalNotFound):
        iter_entries(tmp_path / "nothing")


def test_a_stream_is_read_once(segment_bytes, tmp_path):
    (tmp_path / "segment-00000.mcap").write_bytes(segment_bytes)
    stream: JournalStream = iter_entries(tmp_path)
    list(stream)
    with pytest.raises(RuntimeError):
        list(stream)


@pytest.mark.parametrize("at", [None, 1, 2, "last"])
def test_state_folds_the_streamed_journal_as_the_whole_one(segment_bytes, tmp_path, capsys, at):
    (tmp_path / "segment-00000.mcap").write_bytes(segment_bytes)
    whole = read_journal(tmp_path)
    upto = whole.entries[-1].seq if at == "last" else at
    want = views.state_json(app.fold_entries(whole.entries, upto))
    assert cli.main(["state", str(tmp_path), "--json", *([] if upto is None else ["--at", str(upto)])]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert "holding" in shown.pop("relations")  # beside the projections: the objects' relations (issue 29.5)
    assert shown == json.loads(json.dumps(want, sort_keys=True))
