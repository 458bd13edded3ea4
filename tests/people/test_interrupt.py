"""A clean Ctrl-C (issue 29.3): SIGINT sent to a real session's process group (what a terminal
does) at several points stops it between two control periods; the journal is closed and named,
there is no traceback, the exit is 130, and `replay --check` of the interrupted journal passes.

Each point is a line the session prints; the test waits for it with a bound (never a sleep).
One point is in the SAPIEN world (`teachbus demo`, the default path: the engine in its own
process), the rest on the kinematic tabletop to keep the suite quick."""

from __future__ import annotations

import os
import queue
import signal
import socket
import subprocess
import sys
import threading
from pathlib import Path

import pytest

from conftest import HANDOVER, ROOT

BIN = Path(sys.executable).parent
WAIT_S = 240.0  # a SAPIEN session on a loaded 2-core machine


class Running:
    """A `teachbus` command in its own process group, its output read line by line."""

    def __init__(self, *argv: str, cwd: Path = ROOT) -> None:
        env = {**os.environ, "PYTHONUNBUFFERED": "1"}
        self.proc = subprocess.Popen([str(BIN / "teachbus"), *argv], cwd=cwd, env=env, stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True, start_new_session=True)
        self.lines: queue.Queue[tuple[str, str | None]] = queue.Queue()
        self.seen: dict[str, list[str]] = {"out": [], "err": []}
        for name, stream in (("out", self.proc.stdout), ("err", self.proc.stderr)):
            threading.Thread(target=self._read, args=(name, stream), daemon=True).start()

    def _read(self, name: str, stream) -> None:
        for line in stream:
            self.lines.put((name, line.rstrip("\n")))
        self.lines.put((name, None))

    def wait_for(self, text: str) -> None:
        ended = 0
        while True:
            try:
                name, line = self.lines.get(timeout=WAIT_S)
            except queue.Empty:
                raise AssertionError(f"no {text!r} within {WAIT_S} s; got {self.seen}") from None
            if line is None:
                ended += 1
                assert ended < 2, f"the process ended before {text!r}: {self.seen}"
                continue
            self.seen[name].append(line)
            if text in line:
                return

    def ctrl_c(self) -> None:
        os.killpg(self.proc.pid, signal.SIGINT)  # the whole group, as a terminal's Ctrl-C

    def end(self) -> tuple[int, str, str]:
        code = self.proc.wait(WAIT_S)
        ended = 0
        while ended < 2:
            name, line = self.lines.get(timeout=WAIT_S)
            if line is None:
                ended += 1
            else:
                self.seen[name].append(line)
        return code, "\n".join(self.seen["out"]), "\n".join(self.seen["err"])

    def kill(self) -> None:
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait()


def replay_checks(log: Path) -> None:
    from replay.check import check
    from replay.reader import read_journal

    read = read_journal(log)
    assert read.entries and read.damaged == [], read.damage
    assert check(read.entries, read.metadata).divergence is None


def assert_clean_stop(code: int, out: str, err: str, log: Path) -> None:
    assert code == 130, (code, out, err)
    assert "Traceback" not in err and "Error" not in err, err
    assert out.splitlines()[-1] == f"journal: {log}", out
    assert "(session stopped: interrupted (Ctrl-C))" in out
    replay_checks(log)


TABLETOP_POINTS = [
    pytest.param(("--local",), "robot: Sorry, I don't know how to do that.", id="local-engine-idle-between-lines"),
    pytest.param((), "human: Grasp the knife.", id="robot-about-to-act"),
    pytest.param(("--local",), "@human graspObject knife", id="local-body-action-under-way"),
]


@pytest.mark.parametrize("flags, point", TABLETOP_POINTS)
def test_ctrl_c_in_a_scripted_tabletop_session_stops_it_cleanly(tmp_path, flags, point):
    log = tmp_path / "log"
    session = Running("run", "--scene", "handover", "--script", str(HANDOVER), "--log", str(log),
                      "--world", "tabletop", *flags)
    try:
        session.wait_for(point)
        session.ctrl_c()
        assert_clean_stop(*session.end(), log)
    finally:
        session.kill()


def test_ctrl_c_in_the_sapien_demo_stops_it_cleanly(tmp_path):
    """The case of the issue: a scripted SAPIEN session (engine in its own process) interrupted
    while the robot is being taught to grasp, its arm moving."""
    log = tmp_path / "demo"
    session = Running("demo", "--log", str(log))
    try:
        session.wait_for("human: Grasp the knife.")
        session.ctrl_c()
        assert_clean_stop(*session.end(), log)
    finally:
        session.kill()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_ctrl_c_stops_the_sim_alone_and_then_the_engine_alone(tmp_path):
    log = tmp_path / "alone"
    endpoint = f"tcp/127.0.0.1:{_free_port()}"
    engine = Running("engine", "--log", str(log), "--listen", endpoint, "--scene", "handover")
    sim = None
    try:
        engine.wait_for("teachbus engine: running")
        sim = Running("sim", "--scene", "handover", "--tabletop", "--connect", endpoint, "--script", str(HANDOVER))
        sim.wait_for("human: Grasp the knife.")
        sim.ctrl_c()
        code, out, err = sim.end()
        assert code == 130 and "Traceback" not in err, (code, out, err)
        assert out.splitlines()[-1] == "(session stopped: interrupted (Ctrl-C))"
        engine.ctrl_c()
        code, out, err = engine.end()
        assert code == 130 and "Traceback" not in err, (code, out, err)
        assert out.splitlines()[-1] == f"journal: {log}"
        replay_checks(log)
    finally:
        engine.kill()
        if sim is not None:
            sim.kill()


def test_ctrl_c_in_the_console_stops_the_session_while_the_robot_acts(tmp_path):
    from replay.reader import read_journal
    from tests.people.test_console_session import Session, _args

    with Session(_args(tmp_path, "--world", "tabletop")) as s:
        mark = s.screen.wait_for("you are human")
        s.type("Grab the knife.")
        mark = s.screen.wait_for("[robot is grasping the silver knife", mark)
        s._pipe.send_text("\x03")  # Ctrl-C at the prompt
        mark = s.screen.wait_for(f"journal: {tmp_path / 'typed'}", mark)
        s._thread.join(WAIT_S)
        assert s.code == 130
        assert "the session stopped" not in s.screen.since(0)  # no error ended it
    assert read_journal(tmp_path / "typed").entries
    replay_checks(tmp_path / "typed")
