"""Who may speak: Zenoh user/password authentication and access control from an access file.

The engine (`teachbus engine --config engine.json5`, with the source policy of the same
access file) accepts connections only from known users; Zenoh's access control in the
engine's session lets the teacher publish utterances, the simulation percepts, results,
capabilities and ticks, nobody anything else on `in/**`, and only the observer subscribe to
the journal. An authenticated intruder, a session with a wrong password and one with no
credentials publish utterances and action results: none reaches the journal, while the
authorised teacher and simulation run the handover session to its end. Inside an allowed
key the envelope's source is cross-checked too.
"""

from __future__ import annotations

import shutil
import subprocess
import threading
from pathlib import Path

import pytest

from adapters import bus as buses
from adapters.client import AdapterClient
from adapters.runner import SessionRunner
from adapters.sim_adapter import SimAdapter
from engine import access
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import codec, events, inputs, keys
from tests.reliability.helpers import ENGINE_AND_TEACHER, SIM_AND_OBSERVER, Journaled, env, handover_lines, spoken, stop

ACCESS = ENGINE_AND_TEACHER + SIM_AND_OBSERVER + '''[[identity]]
name = "intruder"
password = "intruder-secret"
sources = ["intruder"]
'''
WAIT_S = 20.0


def forged(source: str, input_id: int, body) -> bytes:
    return codec.encode(inputs.Input(source=source, input_id=input_id, body=body))


def bus_as(files: dict[str, Path], name: str | None, endpoint: str, path: Path | None = None) -> buses.ZenohBus:
    config = str(path) if path else (str(files[name]) if name else None)
    return buses.ZenohBus(buses.BusConfig(connect=(endpoint,), config_file=config))


def test_only_authorised_identities_reach_the_journal(tmp_path):
    toml = tmp_path / "access.toml"
    toml.write_text(ACCESS)
    files = access.zenoh_files(access.load(toml), tmp_path / "zenoh")
    wrong = tmp_path / "wrong.json5"
    wrong.write_text('{"mode": "peer", "transport": {"auth": {"usrpwd": {"user": "teacher", "password": "guess"}}}}')
    settings = Settings()
    endpoint = session.free_endpoint()
    log = tmp_path / "journal"
    engine = session.spawn_engine(settings, log, endpoint, "handover", config=files["engine"],
                                  env={**env(), "TEACHBUS_ACCESS": str(toml)})
    journal_seen: dict[str, int] = {"observer": 0, "intruder": 0}
    lock = threading.Lock()

    def count(name):
        def on(key, payload):
            with lock:
                journal_seen[name] += 1
        return on

    try:
        with bus_as(files, "observer", endpoint) as observer, bus_as(files, "intruder", endpoint) as peeker:
            assert session.wait_for_engine(observer, settings.session, WAIT_S)
            assert session.wait_for_engine(peeker, settings.session, WAIT_S)
            observer.subscribe(keys.events_key("default"), count("observer"))
            peeker.subscribe(keys.events_key("default"), count("intruder"))  # tries to read the journal all along
            journaled = Journaled(observer)

            # --- the unauthorised: an authenticated intruder, a wrong password, no credentials
            bad_inputs = [("utterance", forged("teacher", 500, inputs.Utterance(speaker="human", text="Pass me the spoon intruder"))),
                          ("action_result", forged("sim", 500, inputs.ActionResult(request_id=1, ok=False, reason="intruder"))),
                          ("tick", forged("sim", 501, inputs.Tick()))]
            with bus_as(files, "intruder", endpoint) as intruder:
                assert session.wait_for_engine(intruder, settings.session, WAIT_S), "the intruder is authenticated, so it connects"
                for kind, payload in bad_inputs:
                    intruder.put(keys.input_key("default", kind), payload)
                intruder.token(keys.alive_key("default", "intruder"))  # after its puts, on the same link
            # its link carried traffic after the puts: the engine saw its token go
            assert journaled.wait_for(lambda ms: any(m["record"].get("body", {}).get("adapter") == "intruder" for m in ms))
            with bus_as(files, None, endpoint, wrong) as guesser, bus_as(files, None, endpoint) as anonymous:
                for b in (guesser, anonymous):
                    assert not session.wait_for_engine(b, settings.session, 3.0), "an unauthenticated session connected"
                    for kind, payload in bad_inputs:
                        b.put(keys.input_key("default", kind), payload)

            # --- the authorised session, teacher and simulation each with its own identity
            with bus_as(files, "sim", endpoint) as sim_bus, bus_as(files, "teacher", endpoint) as teacher_bus:
                assert session.wait_for_engine(sim_bus, settings.session, WAIT_S)
                assert session.wait_for_engine(teacher_bus, settings.session, WAIT_S)
                # keys the identity may not use (another's source, a kind not its own, no source): denied by Zenoh
                sim_bus.put(keys.source_input_key("default", "utterance", "teacher"), forged("teacher", 900, inputs.Utterance(speaker="human", text="sim speaking intruder")))
                teacher_bus.put(keys.source_input_key("default", "action_result", "sim"), forged("sim", 900, inputs.ActionResult(request_id=1, ok=True, reason="teacher claims a result intruder")))
                teacher_bus.put(keys.input_key("default", "utterance"), forged("teacher", 900, inputs.Utterance(speaker="human", text="no source in the key intruder")))
                # its own key, another's source in the envelope: rejected by the engine
                sim_bus.put(keys.source_input_key("default", "percepts", "sim"), forged("teacher", 901, inputs.Percepts()))
                teacher_bus.put(keys.source_input_key("default", "utterance", "teacher"), forged("sim", 902, inputs.Utterance(speaker="human", text="claims to be the sim")))
                world = session.load_world("handover", 0, physics=False)
                sim = SimAdapter(world, AdapterClient(sim_bus, "default", "sim").start())
                teacher = AdapterClient(teacher_bus, "default", "teacher").start()
                runner = SessionRunner(sim, teacher, handover_lines())
                runner.start()
                result = runner.run()
    finally:
        stop(engine)
    assert result.completed, result.problem

    read = read_journal(log)
    assert check(read.entries, read.metadata).divergence is None
    journal_text = b"\n".join(e.data for e in read.entries)
    # nothing from the unauthorised reached the journal: not as an input, not even as a rejection
    assert b"intruder" not in journal_text.replace(b'"adapter":"intruder"', b""), "an unauthorised input reached the journal"
    left = [e.record.body.adapter for e in read.entries if e.is_input and isinstance(e.record.body, inputs.AdapterLeft)]
    assert "intruder" in left, "the intruder's link did carry its later traffic (its token)"
    # the authorised source cross-check: forged sources inside allowed keys are rejected by the engine
    rejections = [e.record for e in read.entries if isinstance(e.record, events.InputRejected)]
    reasons = " | ".join(r.reason for r in rejections)
    assert "source 'teacher' may not send on 'teachbus/default/in/percepts/sim'" in reasons
    assert "source 'sim' may not send on 'teachbus/default/in/utterance/teacher'" in reasons
    assert len(rejections) == 2, reasons
    # the session went as it goes without any of this
    assert spoken(read.entries)[-1] == "Ok."
    inputs_by = {e.record.source for e in read.entries if e.is_input}
    assert inputs_by <= {"sim", "teacher", "engine"}
    # only the observer may read the journal
    assert journal_seen["observer"] > 100 and journal_seen["intruder"] == 0


def make_certificates(d: Path) -> None:
    """A CA, and an engine certificate for localhost / 127.0.0.1 signed by it (openssl)."""
    def run(*args):
        subprocess.run(["openssl", *args], cwd=d, check=True, capture_output=True, timeout=60)

    run("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "2", "-subj", "/CN=teachbus-test-ca",
        "-keyout", "ca-key.pem", "-out", "ca.pem")
    run("req", "-newkey", "rsa:2048", "-nodes", "-subj", "/CN=localhost", "-keyout", "engine-key.pem", "-out", "engine.csr")
    (d / "ext.cnf").write_text("subjectAltName=DNS:localhost,IP:127.0.0.1\n")
    run("x509", "-req", "-in", "engine.csr", "-CA", "ca.pem", "-CAkey", "ca-key.pem", "-CAcreateserial", "-days", "2",
        "-extfile", "ext.cnf", "-out", "engine.pem")


def test_tls_with_passwords_where_certificates_are_given(tmp_path):
    if shutil.which("openssl") is None:
        pytest.skip("openssl is not installed, so no test certificates can be made")
    make_certificates(tmp_path)
    toml = tmp_path / "access.toml"
    toml.write_text(ACCESS + '\n[tls]\nroot_ca_certificate = "ca.pem"\nlisten_certificate = "engine.pem"\n'
                             'listen_private_key = "engine-key.pem"\n')
    files = access.zenoh_files(access.load(toml), tmp_path / "zenoh")
    untrusting = tmp_path / "untrusting.json5"  # right password, but does not trust the engine's CA
    untrusting.write_text('{"mode": "peer", "transport": {"auth": {"usrpwd": {"user": "teacher", "password": "teacher-secret"}}}}')
    settings = Settings()
    endpoint = session.free_endpoint().replace("tcp/127.0.0.1", "tls/localhost")
    log = tmp_path / "journal"
    engine = session.spawn_engine(settings, log, endpoint, "handover", config=files["engine"],
                                  env={**env(), "TEACHBUS_ACCESS": str(toml)})
    try:
        with bus_as(files, None, endpoint, untrusting) as stranger:
            assert not session.wait_for_engine(stranger, settings.session, 3.0), "TLS let in a client without the CA"
        with bus_as(files, "teacher", endpoint) as teacher_bus:
            assert session.wait_for_engine(teacher_bus, settings.session, WAIT_S)
            teacher = AdapterClient(teacher_bus, "default", "teacher").start()
            ack = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up."))
            assert ack.accepted and ack.seq > 0
    finally:
        stop(engine)
    read = read_journal(log)
    said = [e.record for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Utterance)]
    assert [u.body.text for u in said] == ["Look up."]


def test_the_engine_checks_the_envelope_source_against_key_and_identity():
    """Where the transport names the publishing identity, the source must be one it may use."""
    from engine import app
    from engine.core import input_key
    from engine.journal import MemoryJournal

    toml_policy = access.Access(session="default", identities=(
        access.Identity("teacher", sources=("teacher",), kinds=("utterance",)),
        access.Identity("sim", sources=("sim",), kinds=("tick", "capabilities")))).policy()
    engine = app.fresh_engine(Settings(), MemoryJournal())
    engine.source_policy = toml_policy
    say = forged("teacher", 1, inputs.Utterance(speaker="human", text="Look up."))
    tick = forged("sim", 1, inputs.Tick())
    assert engine.accept(input_key("default", "utterance"), say, identity="teacher").ack.accepted
    wrong_identity = engine.accept(input_key("default", "tick"), tick, identity="teacher")
    assert not wrong_identity.ack.accepted and "identity 'teacher' may not speak as source 'sim'" in wrong_identity.ack.reason
    unknown = engine.accept(input_key("default", "tick"), tick, identity="mallory")
    assert "identity 'mallory' may not send inputs" in unknown.ack.reason
    assert engine.accept(input_key("default", "tick"), tick, identity="sim").ack.accepted
    spoofed = engine.accept(input_key("default", "capabilities"), forged("sim", 2, inputs.Capabilities(adapter="robot")))
    assert "may not advertise capabilities for adapter 'robot'" in spoofed.ack.reason
    engine_claim = engine.accept(input_key("default", "adapter_left"), forged("engine", 9, inputs.AdapterLeft(adapter="sim")))
    assert "made by the engine itself" in engine_claim.ack.reason
