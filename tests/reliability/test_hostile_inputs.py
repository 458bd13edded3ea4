"""Inputs meant to crash the engine: each is refused or rejected, and the engine goes on.

The engine runs as `teachbus engine` in a subprocess; the hostile peer is a program of its own
(`tests/reliability/attacker.py`) on the same bus, in the trusting mode (`--open`), so that it
may put on any key the engine subscribes to (with the session's keys it could not connect at
all: `test_session_keys.py`). Each attack ends with an input of its own
that is journaled, on the same link: once that is seen, everything before it was handled.
"""

from __future__ import annotations

import json
import subprocess
import time

from adapters import bus as buses
from adapters.client import AdapterClient
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import SCHEMA_VERSION, events, inputs, keys
from tests.reliability.helpers import Journaled, Peer, env, inputs_from, python, stop

SETTINGS = Settings()
UTTERANCE = keys.source_input_key("default", "utterance", "teacher2")


def utterance(input_id: int, time_ns: int | str = 0, source: str = "teacher2") -> str:
    return (f'{{"source":"{source}","input_id":{input_id},"body":{{"kind":"utterance","speaker":"human",'
            f'"text":"Look up."}},"time_ns":{time_ns},"v":{SCHEMA_VERSION}}}')


def nested_script(depth: int) -> str:
    """An action script with `depth` nested `if`s."""
    return ("action deep(?actor,?object)\n  args ?actor ?object\n" + "  if touching(?actor,?object)\n" * depth
            + "  ?actor.look(up)\n" + "  end\n" * depth + "end\n")


def test_inputs_beyond_every_bound_are_rejected_and_the_engine_goes_on(tmp_path):
    log, endpoint = tmp_path / "journal", session.free_endpoint()
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", env=env(), open_bus=True)
    too_deep = "[" * 100_000 + "]" * 100_000
    steps = [
        ["put", UTTERANCE, utterance(1, time_ns=2 ** 64)],  # killed the engine in the journal writer
        ["put", UTTERANCE, utterance(1, time_ns=2 ** 63)],
        ["put", UTTERANCE, utterance(2 ** 64)],
        ["put", UTTERANCE, utterance(1, time_ns=-1)],
        ["put", UTTERANCE, utterance(1).replace(f'"v":{SCHEMA_VERSION}', f'"v":{2 ** 70}')],
        ["put", UTTERANCE, too_deep],
        ["put", UTTERANCE, utterance(1, time_ns=2 ** 63 - 1)],  # the largest time: refused by the clock (issue 30.5)
        ["put", UTTERANCE, utterance(2)],
        ["put", UTTERANCE, utterance(3)],
    ]
    try:
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
            assert session.wait_for_engine(bus, SETTINGS.session)
            journaled = Journaled(bus)
            with Peer(steps, connect=(endpoint,)):
                assert journaled.wait_for(lambda ms: len(inputs_from(ms, "teacher2")) == 2)
            teacher = AdapterClient(bus, "default", "teacher").start()
            assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).accepted
            assert engine.poll() is None, "the engine exited"
    finally:
        stop(engine)
    read = read_journal(log)
    rejected = [e.record.reason for e in read.entries if isinstance(e.record, events.InputRejected)]
    assert len(rejected) == 7, rejected
    assert sum("invalid utterance input" in r for r in rejected) == 6
    assert sum("only the simulation advances time" in r for r in rejected) == 1
    assert max(e.time_ns for e in read.entries) < 2 ** 62  # nothing pushed the clock
    assert check(read.entries, read.metadata).divergence is None


def test_a_knowledge_file_that_cannot_be_read_is_one_line_and_the_engine_starts(tmp_path):
    files = {"garbage.asl": b"this is not a script\n", "binary.asl": bytes(range(256)) * 8,
             "deep.asl": nested_script(1500).encode(), "garbage.mcap": b"\x89MCAP0\r\nnot a journal at all"}
    for name, data in files.items():
        (tmp_path / name).write_bytes(data)
    for name in [*files, "missing.asl"]:
        log, endpoint, err = tmp_path / f"journal-{name}", session.free_endpoint(), tmp_path / f"{name}.stderr"
        with open(err, "w") as stderr:
            engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", knowledge=tmp_path / name, env=env(),
                                          stderr=stderr, open_bus=True)
        try:
            with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
                ready = _ready_or_exited(bus, engine)
                if ready:  # the engine started without the file, and works
                    teacher = AdapterClient(bus, "default", "teacher").start()
                    assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).accepted
        finally:
            stop(engine)
        said = err.read_text()
        assert "Traceback" not in said, said
        if not ready:  # or it refused to start: in a line or two, naming the file
            assert engine.returncode != 0 and len(said.strip().splitlines()) <= 2, said
            assert str(tmp_path / name) in said, said


def _ready_or_exited(bus, engine, timeout_s: float = 30.0) -> bool:
    """Whether the engine came up on the bus (True) or exited first (False)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if session.wait_for_engine(bus, SETTINGS.session, 0.5):
            return True
        if engine.poll() is not None:
            return False
    raise AssertionError("the engine neither came up nor exited")


def test_an_imported_answer_nested_too_deeply_is_rejected_and_the_engine_goes_on(tmp_path):
    """`--import-from other`: the other session's answer holds a script of 1,500 nested `if`s
    (it raised RecursionError and the engine exited) and one nested too deeply to decode."""
    peer_endpoint, endpoint, log = session.free_endpoint(), session.free_endpoint(), tmp_path / "journal"
    answer = json.dumps({"scripts": [nested_script(1500), nested_script(40)]})
    steps = [["serve", keys.knowledge_key("other"), answer], ["say", "ready"], ["wait_stdin"]]
    with Peer(steps, listen=(peer_endpoint,)) as peer:
        assert peer.said("ready")
        with open(tmp_path / "engine.stderr", "w") as stderr:
            engine = subprocess.Popen([python(), "-m", "engine.cli", "engine", "--log", str(log), "--listen", endpoint,
                                       "--connect", peer_endpoint, "--scene", "handover", "--import-from", "other", "--open"],
                                      env=env(), stderr=stderr)
        try:
            with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
                assert session.wait_for_engine(bus, SETTINGS.session)
                teacher = AdapterClient(bus, "default", "teacher").start()
                assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).accepted
        finally:
            stop(engine)
    said = (tmp_path / "engine.stderr").read_text()
    assert "Traceback" not in said, said
    read = read_journal(log)
    knowledge = [e for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Knowledge)]
    assert len(knowledge) == 1 and len(knowledge[0].record.body.unread) == 2  # both kept, with why
    reasons = [e.record.reason for e in read.entries if isinstance(e.record, events.InputRejected)]
    assert len(reasons) == 2 and all("nest more than 32 deep" in r for r in reasons), reasons
    assert check(read.entries, read.metadata).divergence is None
