"""Damaged journals: truncated, a corrupt record in the middle, an empty file, garbage.

Each gives a clear message naming the damage, recovers every record that can be read, and
`teachbus replay/log/state` never show a traceback. A journal cut inside an input's cascade
(a crash mid-batch) is resumed into exactly the journal an uninterrupted run writes.
"""

from __future__ import annotations

import struct
import subprocess

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import importlib

cli = importlib.import_module("engine.cli.main")
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from tests.reliability.helpers import env, handover_lines, python

OP_MESSAGE, OP_CHANNEL = 0x05, 0x04


@pytest.fixture(scope="module")
def whole(tmp_path_factory):
    """A complete handover journal (tabletop world): its one segment's bytes and its entries."""
    log = tmp_path_factory.mktemp("whole") / "journal"
    outcome = session.run_local("handover", handover_lines(), log, Settings(), physics=False)
    assert outcome.result.completed
    segment = sorted(log.glob("segment-*.mcap"))[0]
    read = read_journal(segment)
    assert read.damage == []
    return segment.read_bytes(), read.entries


def records(data: bytes):
    """(offset, opcode, length, topic or '') of every record of an unchunked MCAP file."""
    out, channels, pos = [], {}, 8
    while pos + 9 <= len(data):
        opcode, length = struct.unpack_from("<BQ", data, pos)
        body = pos + 9
        topic = ""
        if opcode == OP_CHANNEL:
            (cid,) = struct.unpack_from("<H", data, body)
            (n,) = struct.unpack_from("<I", data, body + 4)
            channels[cid] = data[body + 8:body + 8 + n].decode()
        elif opcode == OP_MESSAGE:
            (cid,) = struct.unpack_from("<H", data, body)
            topic = channels.get(cid, "")
        out.append((pos, opcode, length, topic))
        pos = body + length
    return out


def messages(data: bytes):
    return [r for r in records(data) if r[1] == OP_MESSAGE and r[3].startswith(("in/", "events/"))]


def write(tmp_path, name: str, data: bytes):
    path = tmp_path / name
    path.write_bytes(data)
    return path


def cli_outputs(path, capsys) -> tuple[int, str, str]:
    """`teachbus replay --check`, `log` and `state` on a journal: codes and what they printed."""
    codes, outs, errs = [], [], []
    for argv in (["replay", str(path), "--check"], ["log", str(path)], ["state", str(path), "--json"]):
        codes.append(cli.main(argv))
        captured = capsys.readouterr()
        outs.append(captured.out)
        errs.append(captured.err)
    assert all(code in (0, 1, 2) for code in codes), codes
    return max(codes), "".join(outs), "".join(errs)


@settings(max_examples=25, deadline=None)
@given(cut=st.floats(0.02, 0.999))
def test_a_truncated_file_keeps_every_complete_record(whole, tmp_path_factory, cut):
    data, entries = whole
    path = write(tmp_path_factory.mktemp("cut"), "segment-00000.mcap", data[:int(len(data) * cut)])
    read = read_journal(path)
    assert [e.data for e in read.entries] == [e.data for e in entries[:len(read.entries)]]
    whole_ones = sum(1 for off, _, length, _ in messages(data) if off + 9 + length <= len(data) * cut)
    assert len(read.entries) == whole_ones
    assert any("ends without its summary" in d.what for d in read.damage)


def test_truncated_journal_on_the_command_line(whole, tmp_path, capsys):
    data, entries = whole
    path = write(tmp_path, "segment-00000.mcap", data[:len(data) // 2 + 7])
    code, out, err = cli_outputs(path, capsys)
    assert "ends without its summary" in err and "cut short at byte" in err
    assert "Traceback" not in out + err
    assert "records" in out


def test_a_corrupt_record_in_the_middle_is_skipped_and_named(whole, tmp_path, capsys):
    data, entries = whole
    msgs = messages(data)
    off, _, length, topic = msgs[len(msgs) // 2]
    damaged = bytearray(data)
    damaged[off + 9 + 22:off + 9 + length] = b"\xff" * (length - 22)  # the JSON no longer decodes
    path = write(tmp_path, "segment-00000.mcap", bytes(damaged))
    read = read_journal(path)
    assert len(read.entries) == len(entries) - 1
    assert any("does not decode" in d.what and topic in d.what for d in read.damage)
    code, out, err = cli_outputs(path, capsys)
    assert "does not decode" in err and "Traceback" not in out + err


def test_a_damaged_record_head_in_the_middle_is_skipped_and_reading_goes_on(whole, tmp_path, capsys):
    data, entries = whole
    msgs = messages(data)
    off = msgs[len(msgs) // 3][0]
    damaged = bytearray(data)
    damaged[off:off + 9] = b"\xee" * 9  # opcode and length destroyed
    path = write(tmp_path, "segment-00000.mcap", bytes(damaged))
    read = read_journal(path)
    assert len(read.entries) == len(entries) - 1
    assert [e.seq for e in read.entries] == [e.seq for e in entries if e.seq != entries[len(msgs) // 3].seq]
    assert any("damaged" in d.what and "reading on from byte" in d.what for d in read.damage)
    code, out, err = cli_outputs(path, capsys)
    assert "damaged" in err and "Traceback" not in out + err


def test_an_empty_file_and_garbage_and_nothing(tmp_path, capsys):
    empty = write(tmp_path, "empty.mcap", b"")
    read = read_journal(empty)
    assert read.entries == [] and "empty" in read.damage[0].what
    code, out, err = cli_outputs(empty, capsys)
    assert "the file is empty" in err and "Traceback" not in out + err
    garbage = write(tmp_path, "garbage.mcap", b"not a journal at all\x00\x01" * 100)
    code, out, err = cli_outputs(garbage, capsys)
    assert "not an MCAP file" in err and "Traceback" not in out + err
    nowhere = tmp_path / "nothing-here"
    assert cli.main(["replay", str(nowhere)]) == 2
    assert "no journal at" in capsys.readouterr().err
    nowhere.mkdir()
    assert cli.main(["replay", str(nowhere), "--check"]) == 2
    assert "holds no journal segments" in capsys.readouterr().err


def test_the_real_command_prints_no_traceback(whole, tmp_path):
    data, _ = whole
    path = write(tmp_path, "segment-00000.mcap", data[: len(data) // 3])
    done = subprocess.run([python(), "-m", "engine.cli.main", "replay", str(path), "--check"], env=env(),
                          capture_output=True, text=True, timeout=60)
    assert done.returncode in (0, 1)
    assert "Traceback" not in done.stderr and "ends without its summary" in done.stderr


def test_resuming_a_journal_cut_inside_a_cascade_completes_it(whole, tmp_path):
    """A crash mid-batch leaves an input with only some of its decided events on disk; the
    resumed engine decides that input again and writes the rest, so the journal equals an
    uninterrupted one and replays identically."""
    data, entries = whole
    msgs = messages(data)
    by_seq = {e.seq: i for i, e in enumerate(entries)}
    # an utterance whose cascade is long: cut after its second decided event
    k = next(i for i, e in enumerate(entries) if e.is_input and e.record.kind == "utterance" and i > 20
             and not entries[i + 3].is_input)
    off, _, length, _ = msgs[k + 2]
    log = tmp_path / "journal"
    log.mkdir()
    write(log, "segment-00000.mcap", data[:off + 9 + length + 5])  # and a few bytes of the next record
    assert len(read_journal(log).entries) == k + 3
    engine = session.engine_for_log(Settings(), log, True, None, {"scene": "handover", "seed": "0"})
    engine.journal.close()
    read = read_journal(log)
    end = next(i for i in range(k + 1, len(entries)) if entries[i].is_input)
    assert [e.data for e in read.entries] == [e.data for e in entries[:end]]
    assert check(read.entries, read.metadata).divergence is None
    assert by_seq
