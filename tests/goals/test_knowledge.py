"""Learned actions outlive the session: action-script files, and another robot's engine."""

import json
import subprocess
import sys
import threading
from pathlib import Path

from schemas.keys import alive_key
from engine.cli.session import RECONNECT, free_endpoint, stop_engine
from engine.goals.scripts import parse_scripts, to_text
from replay.reader import read_journal
from tests.reliability.helpers import engine_bus

HANDOVER = Path("adapters/sessions/handover.txt").read_text()
TEACH_PASS = HANDOVER.split("# the human puts the knife down")[0] + "@human releaseObject knife\n"


def test_learned_scripts_save_to_a_file_and_a_new_session_starts_from_it(run_session, tmp_path):
    taught = run_session(TEACH_PASS)
    out = tmp_path / "taught.asl"
    subprocess.run([sys.executable, "-m", "engine.cli.main", "actions", str(taught.log), "--out", str(out)], check=True)
    scripts = parse_scripts(out.read_text())
    assert [s.name for s in scripts] == ["pass", "pickUp"]
    assert "".join(to_text(s) for s in scripts) == out.read_text().replace("\n\n", "\n")  # print -> parse -> print
    s = run_session("human: Pass me the plate\n@human graspObject plate\n", knowledge=out)
    assert s.replies == ["Ok."] and s.state["goals"][-1]["status"] == "succeeded"


def _engine(tmp: Path, name: str, endpoint: str, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "engine.cli.main", "engine", "--session", name, "--log", str(tmp / name),
                             *extra], stdin=subprocess.DEVNULL)


def test_a_second_robot_imports_what_the_first_was_taught_over_zenoh(run_session, tmp_path):
    taught = run_session(TEACH_PASS)
    endpoint = free_endpoint()
    first = _engine(tmp_path, "first", endpoint, "--listen", endpoint, "--knowledge", str(taught.log))
    second = None
    try:
        with engine_bus(endpoint, identity="observer", session="first") as bus:  # each engine has its session's keys
            up = threading.Event()
            bus.watch_liveliness(alive_key("first", "engine"), lambda k, alive: up.set() if alive else None)
            assert up.wait(30), "the first engine did not come up"
            # peers are not introduced to each other (no gossip): reach the second engine at its own endpoint;
            # it asks the first as the first session's observer, whose keys it finds on this machine
            second_endpoint = free_endpoint()
            second = _engine(tmp_path, "second", endpoint, "--connect", endpoint, "--listen", second_endpoint,
                             "--import-from", "first")
            with engine_bus(second_endpoint, identity="observer", session="second",
                            extra={"connect/retry": RECONNECT}) as second_bus:
                imported = threading.Event()
                second_bus.watch_liveliness(alive_key("second", "engine"), lambda k, alive: imported.set() if alive else None)
                assert imported.wait(30), "the second engine did not come up"
    finally:
        for proc in (first, second):
            if proc is not None:
                stop_engine(proc)
    read = read_journal(tmp_path / "second")
    knowledge = [e.record.body for e in read.entries if e.is_input and e.record.kind == "knowledge"]
    assert knowledge and knowledge[0].origin == "the robot of session first"
    assert sorted(knowledge[0].scripts, key=lambda s: s.name)[0].name == "pass"


# --- `--import-from`: what came of the question is said to the person who started the engine ---
def _ask(answer: bytes | None) -> tuple[int, list[str], list]:
    """`import_knowledge` on an in-process bus where session "other" answers `answer` (None: no one answers)."""
    from adapters import bus as buses
    from engine import app
    from engine.cli.session import import_knowledge
    from engine.settings import Settings
    from schemas import inputs, keys

    bus = buses.LocalBus(buses.LocalHub())
    if answer is not None:
        bus.serve(keys.knowledge_key("other"), lambda: answer)
    engine = app.fresh_engine(Settings())
    told: list[str] = []
    imported = import_knowledge(engine, bus, "other", timeout_s=0.1, tell=told.append)
    knowledge = [e.record.body for e in engine.journal.entries if e.is_input and isinstance(e.record.body, inputs.Knowledge)]
    return imported, told, knowledge


def test_an_import_that_gets_no_answer_says_so_and_journals_nothing():
    imported, told, knowledge = _ask(None)
    assert imported == 0 and knowledge == []
    assert len(told) == 1 and "session other did not answer within 0.1 s" in told[0] and "nothing imported" in told[0]


def test_an_answer_without_actions_says_so_and_journals_nothing():
    for answer in (b'{"scripts": []}', b"not json"):
        imported, told, knowledge = _ask(answer)
        assert imported == 0 and knowledge == []
        assert told == ["session other answered, but with no action this engine can read; nothing imported"]


def test_an_import_says_what_it_learned_and_what_it_did_not():
    scripts = ("action pass(?actor,?object)\n  args ?actor ?object\n  ?actor.graspObject(?object)\nend\n",
               "action broken(?actor\nend\n")  # the second cannot be read
    imported, told, knowledge = _ask(json.dumps({"scripts": list(scripts)}).encode())
    assert imported == 1 and knowledge[0].origin == "the robot of session other"
    assert [s.name for s in knowledge[0].scripts] == ["pass"]  # the one that parses, as a script
    assert told[0] == "imported 1 of 2 actions from session other: pass"
    assert len(told) == 2 and "a script from the robot of session other was not learned" in told[1]
