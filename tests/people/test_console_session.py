"""The keyboard console without a terminal: prompt_toolkit's pipe input and `DummyOutput`
stand in for the keyboard and the screen. The console honours `run`'s options, answers its
`:commands` from the live session, and completes learned verbs and object descriptions."""

from __future__ import annotations

import json
import socket
import threading

from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from engine.cli import console
from engine.cli.main import _parser
from engine.wording import generate
from replay.reader import read_journal

WAIT_S = 60.0
PASSING = generate.ing(generate.verb("pass"))  # what the replies call passing


class Screen:
    """What the console printed; a test waits for a text to appear (no sleeps)."""

    def __init__(self) -> None:
        self.lines: list[str] = []
        self._changed = threading.Condition()

    def say(self, text: str) -> None:
        with self._changed:
            self.lines.append(text)
            self._changed.notify_all()

    def wait_for(self, text: str, after: int = 0) -> int:
        """Waits until a printed line from `after` on holds `text`; returns the index after it."""
        def found() -> int | None:
            return next((i + 1 for i in range(after, len(self.lines)) if text in self.lines[i]), None)

        with self._changed:
            assert self._changed.wait_for(lambda: found() is not None, WAIT_S), f"no {text!r}; got {self.lines[after:]}"
            return found()

    def since(self, index: int) -> str:
        return "\n".join(self.lines[index:])


def _args(tmp_path, *more: str):
    return _parser().parse_args(["run", "--scene", "handover", "--log", str(tmp_path / "typed"), *more])


class Session:
    """`console.interactive` in a thread, typed to through a pipe."""

    def __init__(self, args) -> None:
        self.screen = Screen()
        self.code: int | None = None
        self.console: console.Console | None = None
        self.completer: console.Completer | None = None
        self._pipe_context = create_pipe_input()  # kept: the pipe closes when it goes
        self._pipe = self._pipe_context.__enter__()
        self._thread = threading.Thread(target=self._run, args=(args,), daemon=True)

    def _run(self, args) -> None:
        self.code = console.interactive(args, prompt_input=self._pipe, prompt_output=DummyOutput(), say=self.screen.say,
                                        started=self._started)

    def _started(self, con: console.Console, completer: console.Completer) -> None:
        self.console, self.completer = con, completer

    def __enter__(self) -> "Session":
        self._thread.start()
        return self

    def type(self, text: str) -> None:
        self._pipe.send_text(text + "\n")

    def end(self) -> int:
        self.type(":quit")
        self._thread.join(WAIT_S)
        assert not self._thread.is_alive()
        return self.code

    def __exit__(self, *exc) -> None:
        if self._thread.is_alive():
            self._pipe.send_text(":quit\n")
            self._thread.join(WAIT_S)
        self._pipe_context.__exit__(None, None, None)


def test_every_run_option_reaches_the_keyboard_session(tmp_path):
    args = _args(tmp_path, "--local", "--world", "tabletop", "--non-transparent", "--json", "--foxglove", "8799",
                 "--seed", "4", "--session", "mine")
    o = console.SessionOptions.from_args(args)
    assert (o.local, o.physics, o.settings.transparent, o.as_json, o.foxglove, o.seed, o.settings.session) == \
        (True, False, False, True, 8799, 4, "mine")
    resumed = console.SessionOptions.from_args(_args(tmp_path, "--resume", str(tmp_path / "old")))
    assert resumed.resume and not resumed.local and resumed.physics and not resumed.truncate_damaged
    truncating = console.SessionOptions.from_args(_args(tmp_path, "--resume", str(tmp_path / "old"), "--truncate-damaged"))
    assert truncating.resume and truncating.truncate_damaged


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_foxglove_listens_while_the_console_runs(tmp_path):
    port = _free_port()
    screen = Screen()
    options = console.SessionOptions(log=tmp_path / "fox", local=True, physics=False, foxglove=port)
    con = console.Console(options, output=screen.say).start()
    try:
        with socket.create_connection(("127.0.0.1", port), timeout=5):
            pass  # the port is open: `run --foxglove` without `--script` streams too
        assert f"ws://127.0.0.1:{port}" in screen.since(0)
    finally:
        con.close()
        con.wait(WAIT_S)
    assert con.result is not None and con.result.completed
    assert con.foxglove.port == 0  # the server stopped with the session


def test_non_transparent_and_json_are_honoured(tmp_path):
    with Session(_args(tmp_path, "--local", "--world", "tabletop", "--non-transparent", "--json")) as s:
        s.screen.wait_for("you are human")
        assert s.end() == 0
    report = json.loads(s.screen.lines[-1])
    assert report["completed"] and report["log"] == str(tmp_path / "typed")
    settings = json.loads(read_journal(tmp_path / "typed").metadata["settings"])
    assert settings["transparent"] is False


def test_commands_list_actions_objects_words_and_explain_from_inside_the_session(tmp_path, handover_log):
    """Started with the handover's knowledge: the learned actions are there from the start."""
    with Session(_args(tmp_path, "--local", "--world", "tabletop", "--knowledge", str(handover_log))) as s:
        screen = s.screen
        mark = screen.wait_for("[robot is idle]")
        s.type(":actions")
        mark = screen.wait_for("actions learned:", mark)
        after = screen.wait_for("pickUp", mark - 1)
        assert "pass" in screen.since(mark - 1)
        s.type(":words")
        mark = screen.wait_for("the words the robot knows", after)
        assert "knife" in screen.since(mark - 1).split()
        s.type(":explain pass")
        mark = screen.wait_for("action pass: loaded at seq", mark)  # from --knowledge, not taught here
        assert "Learning State" in screen.since(mark - 1)
        s.type(":explain nosuch")
        mark = screen.wait_for("no action 'nosuch' was learned (learned: pass, pickUp)", mark)
        s.type(":frobnicate")
        mark = screen.wait_for("no command :frobnicate", mark)

        s.type("Pass me the plate")
        mark = screen.wait_for(f"[robot is {PASSING} you the white plate", mark)
        mark = screen.wait_for("waiting to see you touching the white plate", mark)
        s.type(":objects")  # the world has been seen by now
        mark = screen.wait_for("objects seen", mark)
        assert "knife: silver knife" in screen.since(mark - 1) and "plate: white plate" in screen.since(mark - 1)
        completer = s.completer
        assert "pickUp" in completer.candidates("pi", "Please pi")  # a learned verb
        assert "silver knife" in completer.candidates("sil", "Pass me the sil")  # an object's description
        assert completer.candidates("pa", ":explain pa") == ["pass"]
        s.type("@human graspObject plate")
        mark = screen.wait_for("robot: Ok.", mark)
        s.type(":objects")
        mark = screen.wait_for("objects seen", mark)
        assert "held by you" in next(line for line in screen.since(mark - 1).splitlines() if "plate: white plate" in line)
        assert s.end() == 0
    said = [e.record.body.text for e in read_journal(tmp_path / "typed").entries
            if e.is_input and e.record.kind == "utterance"]
    assert said == ["Pass me the plate"]

