"""Learned actions outlive the session: action-script files, and another robot's engine."""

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
    assert sorted(parse_scripts("\n".join(knowledge[0].scripts)), key=lambda s: s.name)[0].name == "pass"
