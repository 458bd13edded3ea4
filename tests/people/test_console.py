"""The interactive console: the person at the keyboard is the human; typed lines reach the
runner through a thread-safe queue; the robot's replies and what it is doing are shown."""

from __future__ import annotations

import os
import pty
import select
import subprocess
import sys
import time

from adapters.runner import END_OF_LINES, LineQueue
from adapters.session_script import Line
from engine.cli import console
from engine.wording import generate
from replay.check import check
from replay.reader import read_journal
from tests.people.conftest import HANDOVER, ROOT

WAIT_S = 60.0
PASSING = generate.ing(generate.verb("pass"))  # what the replies call passing


def _typed() -> list[str]:
    """The handover script as a person types it: plain sentences are the human's."""
    out = []
    for raw in HANDOVER.read_text().splitlines():
        raw = raw.strip()
        if raw and not raw.startswith("#"):
            out.append(raw.split(": ", 1)[1] if raw.startswith("human: ") else raw)
    return out


def test_a_line_queue_hands_lines_over_in_order_then_ends():
    q = LineQueue()
    q.put(Line(1, "say", "human", text="hello"))
    q.close()
    assert q.take(1.0).text == "hello"
    assert q.take(1.0) == END_OF_LINES
    assert LineQueue().take(0.01) is None


def test_typed_lines_teach_the_robot_and_the_status_says_what_it_does(tmp_path):
    shown: list[str] = []
    options = console.SessionOptions(log=tmp_path / "typed", local=True, physics=False)
    con = console.Console(options, output=shown.append).start()
    assert con.submit("this is not:") is None  # not "agent: words", so the human says it
    result = console.run_lines(con, _typed())
    assert con.finished.is_set() and con.error is None
    assert result.completed, result.problem
    text = "\n".join(shown)
    assert "robot: Sorry, I don't know how to do that." in text
    assert "[robot is learning how to pick up (while learning how to pass)]" in text
    assert "waiting to see you touching the white plate" in text  # in words, not touching(human,plate)
    assert f"[robot is {PASSING} you the white plate" in text  # not self.pass(human,object_1)
    assert "grasping the white plate" in text
    assert "(learned how to pass: the action pass)" in text
    assert "object_1" not in text and "self." not in text
    explained = console.explain_text(con.live, "pass")  # `:explain pass`, taught in this session
    assert explained.startswith("action pass: learned at seq") and "Learning State" in explained
    assert "pickUp" in console.actions_text(con.live) and "knife: silver knife" in console.objects_text(con.live)
    read = read_journal(con.journal_path)
    assert read.damage == [] and check(read.entries, read.metadata).divergence is None
    said = [e.record.body.text for e in read.entries if e.is_input and e.record.kind == "utterance"]
    assert said[0] == "this is not:" and said[1] == "Pass me the knife"


def test_a_malformed_action_line_is_refused_with_a_reason(tmp_path):
    con = console.Console(console.SessionOptions(log=tmp_path / "bad", local=True, physics=False), output=lambda s: None)
    assert "neither" in con.submit("@human")
    assert con.submit("   ") is None


def test_completion_offers_lexicon_words_object_ids_and_agents():
    objects, agents = console.scene_ids("handover")
    completer = console.Completer(console.lexicon_words(), objects, agents)
    assert "knife" in completer.candidates("kni", "Pass me the kni")
    assert "red_block" in completer.candidates("red_", "grasp the red_")
    assert completer.candidates("@hu", "@hu") == ["@human"]
    assert {"Grasp", "Grab"} <= set(completer.candidates("Gra", "Gra"))
    assert ":quit" in completer.candidates(":q", ":q")
    assert "graspObject" in completer.candidates("grasp", "@human grasp")


def _read_until(fd: int, marker: bytes, deadline: float) -> bytes:
    out = b""
    while marker not in out:
        left = deadline - time.monotonic()
        assert left > 0, f"no {marker!r} in time; got {out[-2000:]!r}"
        ready, _, _ = select.select([fd], [], [], left)
        if ready:
            try:
                chunk = os.read(fd, 4096)
            except OSError:  # the child closed the terminal
                break
            if not chunk:
                break
            out += chunk
    return out


def test_teachbus_run_without_a_script_is_a_console_on_a_terminal(tmp_path):
    """A real pseudo-terminal: prompt, a line completed with Tab, the robot's reply, history,
    the journal at the end."""
    main_fd, child_fd = pty.openpty()
    env = {**os.environ, "TEACHBUS_HISTORY": str(tmp_path / "history"), "PYTHONPATH": str(ROOT),
           "PROMPT_TOOLKIT_NO_CPR": "1", "TERM": "xterm"}
    proc = subprocess.Popen([sys.executable, "-m", "engine.cli.main", "run", "--scene", "handover", "--world", "tabletop",
                             "--log", str(tmp_path / "tty")], stdin=child_fd, stdout=child_fd, stderr=child_fd,
                            cwd=ROOT, env=env, close_fds=True)
    os.close(child_fd)
    deadline = time.monotonic() + WAIT_S
    try:
        _read_until(main_fd, b"you>", deadline)
        os.write(main_fd, b"Pass me the kni\t\n")  # Tab completes the lexicon's "knife"
        out = _read_until(main_fd, b"robot: Sorry, I don't know how to do that.", deadline)
        os.write(main_fd, b":quit\n")
        out += _read_until(main_fd, b"journal:", deadline)
        assert proc.wait(timeout=max(1.0, deadline - time.monotonic())) == 0, out.decode(errors="replace")[-3000:]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        os.close(main_fd)
    read = read_journal(tmp_path / "tty")
    assert [e.record.body.text for e in read.entries if e.is_input and e.record.kind == "utterance"] == ["Pass me the knife"]
    assert "+Pass me the knife" in (tmp_path / "history").read_text().splitlines()  # prompt_toolkit's history file


def test_the_console_reads_only_events_the_schema_has():
    """The event types the status line (and the other journal readers) follow exist under
    those names (issue 16 replaced `subsystem_changed` by typed events)."""
    import importlib
    import re
    from pathlib import Path

    from schemas import events

    for name in ("engine.cli.console_status", "engine.cli.plot_network", "engine.cli.plot_relations", "engine.cli.explain", "engine.cli.plot", "engine.cli.inspect"):
        module = importlib.import_module(name)
        used = set(re.findall(r"\bevents\.([A-Z]\w+)", Path(module.__file__).read_text()))
        assert used and not [n for n in sorted(used) if not hasattr(events, n)], name
