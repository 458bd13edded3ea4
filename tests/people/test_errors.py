"""A mistake a user can make is one or two lines starting `teachbus:` that name the fix, a
non-zero exit, no traceback, and no journal directory left behind (issues 20.5 and 21.8)."""

from __future__ import annotations

import errno
import importlib
import socket
from pathlib import Path

import pytest

from conftest import HANDOVER

cli = importlib.import_module("engine.cli.main")


def refused(capsys, argv: list[str]) -> str:
    """What `teachbus ARGV` says on stderr; asserts it is a refusal of one or two lines."""
    code = cli.main(argv)
    err = capsys.readouterr().err
    assert code != 0, f"{argv} was accepted"
    lines = err.strip().splitlines()
    assert 1 <= len(lines) <= 2 and lines[0].startswith("teachbus: "), err
    assert "Traceback" not in err
    return err


@pytest.fixture
def runs(tmp_path, monkeypatch) -> Path:
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("TEACHBUS_RUNS", str(tmp_path / "runs"))
    return tmp_path / "runs"


def quick(*argv: str) -> list[str]:
    return ["run", *argv, "--local", "--world", "tabletop"]


def test_an_unknown_scene_lists_the_scenes_and_leaves_no_directory(capsys, runs):
    err = refused(capsys, quick("--scene", "nosuch", "--script", str(HANDOVER)))
    assert "nosuch" in err and "handover" in err and "teachbus scenes" in err
    assert not runs.exists()


def test_scenes_lists_every_scene_with_its_description(capsys):
    assert cli.main(["scenes"]) == 0
    out = capsys.readouterr().out
    handover = next(line for line in out.splitlines() if line.startswith("handover "))
    assert "knife" in handover
    assert {line.split()[0] for line in out.splitlines()} >= {"handover", "cleanup", "door", "rubble"}


def test_a_broken_scene_file_is_named(capsys, runs, tmp_path):
    scene = tmp_path / "broken.toml"
    scene.write_text("[scene]\nname = 'broken'\n[physics]\ntimestep_ns = -1\n")
    err = refused(capsys, quick("--scene", str(scene), "--script", str(HANDOVER)))
    assert "broken.toml" in err and "timestep_ns" in err
    scene.write_text("[scene\n")
    assert "broken.toml" in refused(capsys, quick("--scene", str(scene), "--script", str(HANDOVER)))
    assert not runs.exists()


def test_an_asl_typo_names_file_line_and_column(capsys, runs, tmp_path):
    asl = tmp_path / "taught.asl"
    asl.write_text("action show(x)\n  pre on(x,\n  self.graspObject(x)\nend\n")
    err = refused(capsys, quick("--script", str(HANDOVER), "--knowledge", str(asl)))
    assert "taught.asl, line 2, column 12" in err, err
    assert not runs.exists()


@pytest.mark.parametrize("content, words", [
    ("human: " + "a" * 5000 + "\n", "line 1: 5,007 characters"),
    (b"human: hi\nhuman: \xff\xfe\n", "line 2: not UTF-8"),
    (b"\x00\x01\x02", "not a text file"),
    ("human: hi\nwhat is this\n", "line 2"),
])
def test_a_bad_session_script_is_refused_at_load_with_its_line(capsys, runs, tmp_path, content, words):
    script = tmp_path / "bad.txt"
    script.write_bytes(content.encode() if isinstance(content, str) else content)
    err = refused(capsys, quick("--script", str(script)))
    assert "bad.txt" in err and words in err
    assert not runs.exists()


def test_a_missing_script_and_an_empty_session_name(capsys, runs):
    assert "nosuch.txt does not exist" in refused(capsys, quick("--script", "nosuch.txt"))
    assert "--session is empty" in refused(capsys, quick("--script", str(HANDOVER), "--session", ""))


def test_run_resume_of_a_journal_that_does_not_exist(capsys, runs):
    err = refused(capsys, quick("--script", str(HANDOVER), "--resume", str(runs / "gone")))
    assert "no journal there" in err
    assert not (runs / "gone").exists()


def test_an_unwritable_log(capsys, runs, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    assert "a-file" in refused(capsys, quick("--script", str(HANDOVER), "--log", str(blocker / "journal")))


@pytest.mark.parametrize("flag, endpoint, words", [
    ("--listen", "bogus", "tcp/HOST:PORT"),
    ("--listen", "tcp/127.0.0.1:notaport", "PORT a number"),
    ("--connect", "tcp/127.0.0.1:99999", "PORT a number"),
])
def test_a_bad_endpoint(capsys, tmp_path, flag, endpoint, words):
    err = refused(capsys, ["engine", "--log", str(tmp_path / "j"), flag, endpoint])
    assert endpoint in err and words in err
    assert not (tmp_path / "j").exists()


def test_a_port_in_use(capsys, tmp_path):
    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        err = refused(capsys, ["engine", "--log", str(tmp_path / "j"), "--listen", f"tcp/127.0.0.1:{port}"])
    assert "choose another port" in err


def test_a_missing_or_bad_bus_config(capsys, tmp_path):
    assert "does not exist" in refused(capsys, ["engine", "--log", str(tmp_path / "j"), "--config", "nope.json5"])
    bad = tmp_path / "bad.json5"
    bad.write_text("{ nonsense")
    err = refused(capsys, ["engine", "--log", str(tmp_path / "j"), "--config", str(bad)])
    assert "not a Zenoh configuration" in err and ".rs:" not in err


def test_state_at_past_the_end_says_where_the_journal_ends(capsys, handover_log, handover_read):
    last = handover_read.entries[-1].seq
    assert f"the journal ends at seq {last}" in refused(capsys, ["state", str(handover_log), "--at", "999999"])


def test_an_unknown_kind_lists_the_kinds(capsys, handover_log):
    err = refused(capsys, ["log", str(handover_log), "--kind", "nosuchkind"])
    assert "nosuchkind" in err and "said" in err and "utterance" in err


def test_explain_takes_json_before_the_action(capsys, handover_log):
    assert cli.main(["explain", str(handover_log), "--json", "pass"]) == 0
    before = capsys.readouterr().out
    assert cli.main(["explain", str(handover_log), "pass", "--json"]) == 0
    assert capsys.readouterr().out == before


def test_a_bad_flag_is_a_usage_line(capsys):
    with pytest.raises(SystemExit) as done:
        cli.main(["log", "runs/x", "--nosuchflag"])
    assert done.value.code == 2
    assert "unrecognized arguments: --nosuchflag" in capsys.readouterr().err


@pytest.mark.parametrize("teachers", ["-3", "0"])
def test_transparency_needs_at_least_one_teacher(capsys, teachers):
    with pytest.raises(SystemExit) as done:
        cli.main(["experiment", "transparency", "--teachers", teachers])
    assert done.value.code == 2
    assert "give at least 1" in capsys.readouterr().err


def test_a_full_disk_is_a_message_that_keeps_the_journal(capsys, runs, monkeypatch):
    """The writer fails with ENOSPC mid-session: one line, and what was journaled stays."""
    from engine.cli import session

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device", str(runs / "handover-0" / "segment-00000.mcap"))

    monkeypatch.setattr(session, "run_local", full)
    err = refused(capsys, quick("--script", str(HANDOVER)))
    assert "the disk is full" in err and "--resume" in err


def test_a_start_that_fails_after_the_journal_opened_leaves_no_directory(capsys, runs, monkeypatch):
    """The engine's journal is made before the bus opens; a failure there removes it again."""
    from adapters import bus

    def refuse(self, config):
        raise OSError(errno.EADDRINUSE, "Address already in use")

    monkeypatch.setattr(bus.ZenohBus, "__init__", refuse)
    err = refused(capsys, ["engine", "--log", str(runs / "e")])
    assert "port is in use" in err
    assert not (runs / "e").exists()


@pytest.mark.parametrize("argv", [["log"], ["run", "--seed", "x"], ["experiment", "transparency", "--teachers", "-3"],
                                  ["nosuchcommand"], ["state", "j", "--at"]])
def test_a_flag_mistake_is_two_lines_naming_the_help(capsys, argv):
    with pytest.raises(SystemExit) as done:
        cli.main(argv)
    assert done.value.code == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 2 and lines[0].startswith("teachbus") and lines[1].endswith("--help lists the options"), lines
