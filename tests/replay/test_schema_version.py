"""A journal written with a schema version this code cannot read (neither its own nor the one
before it, which `replay.upcast` reads: tests/replay/test_upcast.py) is refused, in one line
naming both versions, by every command that reads one; never a traceback."""

from __future__ import annotations

import importlib

import pytest

from replay import mcap_journal, upcast
from replay.reader import JournalVersionMismatch, check_journal_version, read_journal
from schemas import SCHEMA_VERSION
from tests.replay.journals import decided_entries, write_journal

cli = importlib.import_module("engine.cli.main")
OLD = upcast.OLDEST - 1  # older than any version read


@pytest.fixture
def old_journal(tmp_path, monkeypatch):
    with monkeypatch.context() as patched:
        patched.setattr(mcap_journal, "SCHEMA_VERSION", OLD)
        return write_journal(tmp_path / "old", decided_entries())


def _says_which_versions(text: str, log) -> None:
    lines = text.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in text
    assert f"{log} was written with schema version {OLD}; this teachbus reads version {SCHEMA_VERSION}" in lines[0]


def test_the_journal_records_the_schema_version_it_was_written_with(tmp_path):
    read = read_journal(write_journal(tmp_path / "new", decided_entries()))
    assert read.metadata["schema_version"] == str(SCHEMA_VERSION) and read.entries == decided_entries()


def test_reading_an_older_journal_raises_a_clear_error(old_journal):
    with pytest.raises(JournalVersionMismatch) as raised:
        read_journal(old_journal)
    _says_which_versions(str(raised.value), old_journal)
    with pytest.raises(JournalVersionMismatch):
        check_journal_version(old_journal)


def test_a_journal_whose_later_segment_is_older_is_refused_too(old_journal, tmp_path):
    new = write_journal(tmp_path / "mixed", decided_entries())
    (new / "segment-00001.mcap").write_bytes(next(old_journal.glob("segment-*.mcap")).read_bytes())
    with pytest.raises(JournalVersionMismatch):
        read_journal(new)


@pytest.mark.parametrize("command", [["state"], ["log"], ["replay"], ["replay", "--check"], ["explain"], ["actions"]])
def test_commands_reading_a_journal_refuse_an_older_one(old_journal, capsys, command):
    status = cli.main([command[0], str(old_journal), *command[1:]])
    captured = capsys.readouterr()
    assert status != 0 and captured.out == ""
    _says_which_versions(captured.err, old_journal)


def test_resuming_an_older_journal_is_refused_before_an_engine_starts(old_journal, capsys, tmp_path):
    script = tmp_path / "one.txt"
    script.write_text("human: Look up.\n")
    before = sorted(p.name for p in old_journal.iterdir())
    for argv in (["run", "--resume", str(old_journal), "--script", str(script), "--world", "tabletop"],
                 ["run", "--resume", str(old_journal), "--script", str(script), "--world", "tabletop", "--local"],
                 ["engine", "--log", str(old_journal), "--resume", "--listen", "tcp/127.0.0.1:0"]):
        status = cli.main(argv)
        captured = capsys.readouterr()
        assert status != 0, argv
        _says_which_versions(captured.err, old_journal)
    assert sorted(p.name for p in old_journal.iterdir()) == before  # no segment was added


def test_knowledge_from_an_older_journal_is_refused(old_journal, capsys, tmp_path):
    status = cli.main(["engine", "--log", str(tmp_path / "new"), "--knowledge", str(old_journal), "--listen", "tcp/127.0.0.1:0"])
    assert status != 0
    _says_which_versions(capsys.readouterr().err, old_journal)


def _mixed_journal(directory):
    """A journal of today's version with one input record of version 1 inside (its bytes say `"v":1`)."""
    import msgspec

    from engine.journal import Entry
    from schemas import inputs

    entries = decided_entries()
    at = max(i for i, e in enumerate(entries) if e.is_input)
    odd = msgspec.structs.replace(entries[at].record, v=OLD)
    entries[at] = Entry(entries[at].seq, entries[at].time_ns, odd, msgspec.json.encode(odd))
    assert isinstance(odd, inputs.Input) and b'"v":1' in entries[at].data
    return write_journal(directory, entries), entries[at]


def test_a_journal_with_a_record_of_another_version_inside_is_refused_naming_it(tmp_path, capsys):
    log, odd = _mixed_journal(tmp_path / "mixed")
    with pytest.raises(JournalVersionMismatch, match=f"record {odd.seq} .*in/{odd.record.kind}.* schema version {OLD}"):
        read_journal(log)
    for command in (["state"], ["log"], ["replay"], ["actions"]):
        assert cli.main([command[0], str(log), *command[1:]]) == 2, command
        captured = capsys.readouterr()
        assert captured.out == "" and len(captured.err.strip().splitlines()) == 1
        assert f"record {odd.seq} (in/{odd.record.kind}" in captured.err and "mixed versions" in captured.err
    before = sorted(p.name for p in log.iterdir())
    assert cli.main(["engine", "--log", str(log), "--resume", "--listen", "tcp/127.0.0.1:0"]) == 2
    assert f"record {odd.seq} (in/{odd.record.kind}" in capsys.readouterr().err
    assert sorted(p.name for p in log.iterdir()) == before
