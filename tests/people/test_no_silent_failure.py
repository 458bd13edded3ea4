"""No silent failure (issues 29.2 and 30.7): every reading command given something that is not
a journal, an empty journal or a missing path, a knowledge file with no action in it, and
every contradictory or out-of-range flag, is one `teachbus:` line and a non-zero exit; a
knowledge file that loads says what it loaded."""

from __future__ import annotations

import importlib
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import HANDOVER, ROOT

cli = importlib.import_module("engine.cli.main")

READERS = {
    "state": ["state", "{log}"],
    "state --json": ["state", "{log}", "--json"],
    "log": ["log", "{log}"],
    "explain": ["explain", "{log}"],
    "actions": ["actions", "{log}"],
    "replay": ["replay", "{log}"],
    "replay --check": ["replay", "{log}", "--check"],
    "plot": ["plot", "{log}", "--out", "{out}"],
    "transcript": ["transcript", "{log}"],
}


def one_line_refusal(capsys, argv: list[str]) -> str:
    code = cli.main(argv)
    captured = capsys.readouterr()
    assert code != 0, f"{argv} was accepted"
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("teachbus: "), captured.err
    assert captured.out == "", f"{argv} printed a result as well: {captured.out!r}"
    return lines[0]


def not_journals(tmp_path: Path) -> dict[str, Path]:
    text = tmp_path / "notes.mcap"
    text.write_text("hello\n")
    empty = tmp_path / "empty.mcap"
    empty.write_bytes(b"")
    return {"text file": text, "README": ROOT / "README.md", "empty file": empty,
            "missing": tmp_path / "nothing-here", "empty directory": tmp_path}


@pytest.mark.parametrize("command", sorted(READERS))
@pytest.mark.parametrize("case", ["text file", "README", "empty file", "missing", "empty directory"])
def test_a_reading_command_refuses_what_is_not_a_journal_in_one_line(capsys, tmp_path, command, case):
    path = not_journals(tmp_path)[case]
    argv = [a.format(log=path, out=tmp_path / "x.png") for a in READERS[command]]
    line = one_line_refusal(capsys, argv)
    assert str(path) in line
    expected = {"text file": "is not a journal", "README": "is not a journal", "empty file": "is an empty journal",
                "missing": "no journal at", "empty directory": "holds no journal"}[case]
    assert expected in line
    assert not (tmp_path / "x.png").exists()


def test_a_journal_that_holds_only_its_metadata_is_an_empty_journal(capsys, tmp_path):
    from replay.mcap_journal import McapJournal

    journal = McapJournal(tmp_path / "j", metadata={"scene": "handover"})
    journal.close()
    line = one_line_refusal(capsys, ["state", str(tmp_path / "j")])
    assert "is an empty journal" in line and "no records" in line


def quick(*argv: str) -> list[str]:
    return ["run", "--script", str(HANDOVER), *argv, "--local", "--world", "tabletop"]


def test_a_knowledge_file_with_no_action_in_it_is_refused_before_anything_starts(capsys, tmp_path):
    empty_asl = tmp_path / "none.asl"
    empty_asl.write_text("# no actions here\n")
    for knowledge, words in ((ROOT / "README.md", "neither a journal"), (empty_asl, "holds no action"),
                             (tmp_path / "missing.asl", "does not exist")):
        line = one_line_refusal(capsys, quick("--knowledge", str(knowledge), "--log", str(tmp_path / "log")))
        assert words in line and str(knowledge) in line
        assert not (tmp_path / "log").exists()


def test_a_journal_that_learned_nothing_is_refused_as_knowledge(capsys, tmp_path):
    nothing = tmp_path / "nothing"
    script = tmp_path / "hello.txt"
    script.write_text("human: Hello robot.\n")
    assert cli.main(["run", "--script", str(script), "--local", "--world", "tabletop", "--log", str(nothing)]) == 0
    capsys.readouterr()
    line = one_line_refusal(capsys, quick("--knowledge", str(nothing), "--log", str(tmp_path / "log")))
    assert "no action was learned" in line


def test_a_knowledge_file_that_loads_says_what_it_loaded(capsys, tmp_path, handover_log):
    asl = tmp_path / "taught.asl"
    assert cli.main(["actions", str(handover_log), "--out", str(asl)]) == 0
    script = tmp_path / "cup.txt"
    script.write_text("human: Pass me the cup\n@human graspObject cup\n")
    for knowledge in (handover_log, asl):
        log = tmp_path / f"with-{knowledge.name}"
        capsys.readouterr()
        assert cli.main(["run", "--script", str(script), "--knowledge", str(knowledge), "--log", str(log),
                         "--local", "--world", "tabletop"]) == 0
        err = capsys.readouterr().err
        assert f"teachbus: knowledge from {knowledge}: 2 actions: pass, pickUp" in err.splitlines()


# --- flags: out of range, or contradicting one another (issue 30.7) ------------------------
FLAG_CASES = {
    "foxglove port too high": (["run", "--script", str(HANDOVER), "--foxglove", "99999"], "--foxglove 99999"),
    "foxglove port negative": (["run", "--script", str(HANDOVER), "--foxglove", "-1"], "--foxglove -1"),
    "engine truncate without resume": (["engine", "--log", "{tmp}/e", "--truncate-damaged"], "needs --resume"),
    "run truncate without resume": (["run", "--script", str(HANDOVER), "--truncate-damaged"], "needs --resume"),
    "engine resume and new": (["engine", "--log", "{log}", "--resume", "--new"], "give one of them"),
    "run resume and new": (["run", "--resume", "{log}", "--new"], "give one of them"),
    "engine resume and knowledge": (["engine", "--log", "{log}", "--resume", "--knowledge", "{log}"],
                                    "--knowledge with --resume"),
    "import-from a wildcard": (["engine", "--log", "{tmp}/e", "--import-from", "**"], "--import-from '**'"),
    "negative engine wait": (["sim", "--engine-wait", "-5"], "--engine-wait -5"),
    "plot into a missing directory": (["plot", "{log}", "--out", "/missing-teachbus-dir/x.png"],
                                      "no directory /missing-teachbus-dir"),
}


@pytest.mark.parametrize("case", sorted(FLAG_CASES))
def test_a_flag_out_of_range_or_contradicting_another_is_one_line(capsys, tmp_path, handover_log, case):
    argv, words = FLAG_CASES[case]
    argv = [a.format(tmp=tmp_path, log=handover_log) for a in argv]
    assert words in one_line_refusal(capsys, argv)
    assert not (tmp_path / "e").exists() and not Path("/missing-teachbus-dir").exists()


def test_engine_access_into_an_existing_file_is_one_line(tmp_path):
    target = tmp_path / "taken"
    target.write_text("keep me\n")
    done = subprocess.run([sys.executable, "-m", "engine.access", str(ROOT / "config" / "access.example.toml"),
                           str(target)], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode != 0 and "Traceback" not in done.stderr
    assert done.stderr.strip().splitlines() == [f"teachbus: {target} is a file: give the directory to write "
                                                "the Zenoh configurations into"]
    assert target.read_text() == "keep me\n"


def test_code_that_fails_to_load_is_not_called_a_damaged_journal(monkeypatch, handover_log):
    """An ImportError while reading (an installation out of date) is said as such, not blamed on
    the journal, which a user would then throw away."""
    import argparse

    from engine.cli import inspect
    from engine.cli.reading import UserError

    def broken_read(log):
        raise ImportError("cannot import name 'try_parse_term' from 'schemas.terms'")

    monkeypatch.setattr(inspect, "_read", broken_read)
    args = argparse.Namespace(log=handover_log, kind=[], source=None, first=None, last=None, json=False)
    with pytest.raises(UserError) as refused:
        inspect.log(args)
    said = str(refused.value)
    assert "failed to load" in said and "try_parse_term" in said and "damaged" not in said


def _replay_refused(monkeypatch, handover_log, raised: BaseException) -> str:
    """What `teachbus replay LOG` says when folding the journal's records raises `raised`."""
    import argparse

    from engine import app
    from engine.cli import inspect
    from engine.cli.reading import UserError

    def failing(*args, **kwargs):
        raise raised

    monkeypatch.setattr(app, "fold_entries", failing)
    args = argparse.Namespace(log=handover_log, check=False, json=True, progress=False)
    with pytest.raises(UserError) as refused:
        inspect.replay(args)
    return str(refused.value)


def test_an_error_in_the_code_reading_a_journal_is_not_called_damage(monkeypatch, handover_log):
    """A fold that fails on records that read correctly (an AttributeError: a field the code
    expects and the event no longer has) is a bug, said as one, with where it was raised; the
    user is not told to distrust the journal."""
    said = _replay_refused(monkeypatch, handover_log,
                           AttributeError("'ConditionalStepLearned' object has no attribute 'condition'"))
    assert "teachbus's own code failed" in said and "bug" in said and "damaged" not in said
    assert "'condition'" in said and "tests/people/test_no_silent_failure.py:" in said  # where it was raised


def test_a_record_that_does_not_decode_is_called_damage(monkeypatch, handover_log):
    """What a damaged journal raises (a record's bytes or text that no longer decode) is said as
    damage, not as a bug."""
    import msgspec

    from common.term_syntax import TermSyntaxError

    for raised in (msgspec.ValidationError("Expected `int`, got `str` - at `$.goal_id`"),
                   TermSyntaxError("unexpected ')' at 7"), UnicodeDecodeError("utf-8", b"\xff", 0, 1, "invalid start byte")):
        said = _replay_refused(monkeypatch, handover_log, raised)
        assert "the journal is damaged" in said and "bug" not in said, said
