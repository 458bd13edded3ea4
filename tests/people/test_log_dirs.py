"""A `--log` that holds a journal is never appended to by accident (issue 20.1): it is refused
unless `--resume` continues it or `--new` picks the next free name, so every journal a user
can make passes `replay --check`."""

from __future__ import annotations

import importlib
from pathlib import Path

import pytest

cli = importlib.import_module("engine.cli.main")

SCRIPT = "human: Pass me the knife\n@human graspObject knife\n"


@pytest.fixture
def script(tmp_path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    path = tmp_path / "pass.txt"
    path.write_text(SCRIPT)
    return path


def run(*argv: str) -> int:
    return cli.main(["run", "--local", "--world", "tabletop", *argv])


def journal_bytes(log: Path) -> dict[str, bytes]:
    return {p.name: p.read_bytes() for p in sorted(log.iterdir())}


def test_a_second_run_on_the_same_log_is_refused_and_changes_nothing(capsys, script):
    assert run("--script", str(script), "--log", "runs/show") in (0, 1)
    before = journal_bytes(Path("runs/show"))
    capsys.readouterr()
    assert run("--script", str(script), "--log", "runs/show") == 2
    err = capsys.readouterr().err
    assert "runs/show already holds a journal" in err and "--resume" in err and "--new" in err
    assert journal_bytes(Path("runs/show")) == before
    assert not Path("runs/show-1").exists()


def test_new_starts_the_next_free_name(capsys, script):
    assert run("--script", str(script), "--log", "runs/show") in (0, 1)
    assert run("--script", str(script), "--log", "runs/show", "--new") in (0, 1)
    assert run("--script", str(script), "--log", "runs/show", "--new") in (0, 1)
    assert "journal: runs/show-2" in capsys.readouterr().out
    for name in ("show", "show-1", "show-2"):
        assert len(list(Path("runs", name).glob("segment-*.mcap"))) == 1


def test_resume_continues_the_journal_and_replay_check_agrees(capsys, script):
    assert run("--script", str(script), "--log", "runs/show") in (0, 1)
    assert run("--script", str(script), "--resume", "runs/show") in (0, 1)
    assert len(list(Path("runs/show").glob("segment-*.mcap"))) == 2
    capsys.readouterr()
    assert cli.main(["replay", "runs/show", "--check"]) == 0
    assert "decided again identically" in capsys.readouterr().out


def test_log_and_resume_naming_two_journals_is_refused(capsys, script):
    assert run("--script", str(script), "--log", "runs/a") in (0, 1)
    capsys.readouterr()
    assert run("--script", str(script), "--log", "runs/b", "--resume", "runs/a") == 2
    assert "two journals" in capsys.readouterr().err


def test_demo_and_engine_refuse_a_used_log_before_starting(capsys, script):
    assert run("--script", str(script), "--log", "runs/show") in (0, 1)
    capsys.readouterr()
    assert cli.main(["demo", "--log", "runs/show"]) == 2
    assert "already holds a journal" in capsys.readouterr().err
    assert cli.main(["engine", "--log", "runs/show"]) == 2
    assert "already holds a journal" in capsys.readouterr().err
    assert cli.main(["engine", "--log", "runs/none", "--resume"]) == 2
    assert "no journal there" in capsys.readouterr().err
    assert not Path("runs/none").exists()


def test_an_empty_directory_is_not_a_journal(capsys, script):
    Path("runs/empty").mkdir(parents=True)
    assert run("--script", str(script), "--log", "runs/empty") in (0, 1)
    capsys.readouterr()
    assert run("--script", str(script), "--resume", str(Path("runs/x"))) == 2
    Path("runs/x").mkdir()
    assert run("--script", str(script), "--resume", "runs/x") == 2
    assert "holds no journal" in capsys.readouterr().err


def test_resume_goes_on_in_the_mode_and_session_the_journal_began_with(capsys, script):
    assert run("--script", str(script), "--log", "runs/show") in (0, 1)
    capsys.readouterr()
    assert run("--script", str(script), "--resume", "runs/show", "--non-transparent") == 2
    assert "same mode" in capsys.readouterr().err
    assert run("--script", str(script), "--resume", "runs/show", "--session", "other") == 2
    assert "--session default" in capsys.readouterr().err
    assert run("--script", str(script), "--resume", "runs/show", "--knowledge", "runs/show") == 2
    assert "drop --knowledge" in capsys.readouterr().err
    assert len(list(Path("runs/show").glob("segment-*.mcap"))) == 1


def test_a_single_mcap_file_is_never_rewritten(capsys, script):
    assert run("--script", str(script), "--log", "one.mcap") in (0, 1)
    before = Path("one.mcap").read_bytes()
    capsys.readouterr()
    assert run("--script", str(script), "--resume", "one.mcap") == 2
    assert "cannot be continued" in capsys.readouterr().err
    assert run("--script", str(script), "--log", "one.mcap") == 2
    assert run("--script", str(script), "--log", "one.mcap", "--new") in (0, 1)
    assert Path("one.mcap").read_bytes() == before and Path("one-1.mcap").is_file()
