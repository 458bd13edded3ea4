"""A line typed while the robot acts reaches the engine at once (issue 17, point 2): "Wait!" typed
into the real console (prompt_toolkit, through a pipe) while a grasp runs in the tabletop world
is journaled and acted on before the action ends, and the goal ends cancelled, not failed.

To type at a known moment with no sleeps, the screen types "Wait!" when the status line says the
robot is grasping and holds the session's thread (it printed that line) until the console has
queued the typed line: the world cannot finish the grasp meanwhile.
"""

from __future__ import annotations

import threading

from replay.reader import read_journal
from schemas import events, inputs
from tests.people.test_console_session import WAIT_S, Screen, Session, _args

GRASPING = "[robot is grasping the silver knife"


class _TypingScreen(Screen):
    """A screen that types `text` into the session when a printed line holds `when`."""

    def __init__(self, when: str, text: str) -> None:
        super().__init__()
        self.when, self.text = when, text
        self.session: Session | None = None
        self.queued = threading.Event()  # the console has put a typed line in its queue
        self.typed = False

    def say(self, text: str) -> None:
        super().say(text)
        if self.when in text and not self.typed:
            self.typed = True
            self.queued.clear()  # set by the lines typed before
            self.session.type(self.text)
            assert self.queued.wait(WAIT_S), "the console never queued the typed line"


def _typing_session(tmp_path, when: str, text: str) -> Session:
    session = Session(_args(tmp_path, "--local", "--world", "tabletop"))
    screen = _TypingScreen(when, text)
    screen.session, session.screen = session, screen
    started = session._started

    def on_start(con, completer) -> None:
        put = con.lines.put

        def put_and_tell(line, at_once: bool = False) -> None:
            put(line, at_once)
            screen.queued.set()

        con.lines.put = put_and_tell
        started(con, completer)

    session._started = on_start
    return session


def test_wait_typed_while_the_robot_grasps_stops_it_before_the_grasp_ends(tmp_path):
    with _typing_session(tmp_path, GRASPING, "Wait!") as s:
        mark = s.screen.wait_for("you are human")
        s.type("Grab the knife.")
        mark = s.screen.wait_for(GRASPING, mark)
        mark = s.screen.wait_for("robot: Ok, I stopped grasping the knife.", mark)
        s.type("What are you holding?")
        mark = s.screen.wait_for("robot: I am not holding anything.", mark)  # the grasp never completed
        assert s.end() == 0
    entries = read_journal(tmp_path / "typed").entries
    seq_of = {type(e.record): e.seq for e in reversed(entries)}  # the first of each kind
    said = [e for e in entries if e.is_input and isinstance(e.record.body, inputs.Utterance)]
    assert [e.record.body.text for e in said] == ["Grab the knife.", "Wait!", "What are you holding?"]
    [requested] = [e.record for e in entries if isinstance(e.record, events.ActionRequested)]
    results = [e for e in entries if e.is_input and isinstance(e.record.body, inputs.ActionResult)
               and e.record.body.request_id == requested.request_id and e.record.body.ok]
    assert said[1].seq > seq_of[events.ActionRequested] and not results, "read before the grasp ended"
    assert [e.record.code for e in entries if isinstance(e.record, events.GoalFailed)] == ["cancelled"]
    assert not [e for e in entries if isinstance(e.record, events.GoalSucceeded)]
    assert [e.record.request_id for e in entries if isinstance(e.record, events.ActionCancelled)] == [requested.request_id]
    observed = [e.record.body.facts for e in entries if e.is_input and isinstance(e.record.body, inputs.Observed)]
    assert observed and not [f for facts in observed for f in facts if f.name == "holding"], "the world never held the knife"


def test_only_a_line_typed_as_the_robot_acts_may_go_in_before_the_lines_typed_ahead_of_it():
    from adapters.runner import END_OF_LINES, LineQueue
    from adapters.session_script import Line

    q = LineQueue()
    q.put(Line(1, "say", "human", text="Look up."))  # typed ahead: waits for the robot
    assert q.take_ready() is None
    assert q.take(1.0).text == "Look up."
    q.put(Line(2, "say", "human", text="Wait!"), at_once=True)
    q.close()
    assert q.take_ready().text == "Wait!"
    assert q.take_ready() is None and q.take(1.0) == END_OF_LINES
