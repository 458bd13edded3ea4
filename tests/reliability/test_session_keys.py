"""Secure by default (issue 30.2): a process without the session's keys gets nothing from a session.

The engine is `teachbus engine` in a subprocess, with the keys it makes for its session
(`engine.session_keys`: mutual TLS under the session's own authority). Each attacker is a program
of its own (`tests/reliability/attacker.py`) that knows all a foreign process can: the port, and
even the session's public CA certificate. Three of them, one over plain TCP, one over TLS with no
certificate and one with a certificate of an authority of its own that bears the script's very
common name, try what a local process could do before (issue 30, point 3): put an input the
engine takes, read `out/**` and `events`, hold the liveliness tokens `alive/sim` and
`alive/teacher`, and see the engine. And a fake engine, listening with a certificate for the
same names from another authority, is refused by `teachbus sim`. Each attack also runs against
`--open`, today's trusting mode, where it succeeds: the same attacker, so the test can fail.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from adapters.client import AdapterClient
from engine import session_keys
from engine.cli import session
from engine.settings import Settings
from replay.reader import read_journal
from schemas import codec, inputs, keys
from tests.reliability.helpers import EVENT_WAIT_S, Journaled, Peer, engine_bus, env, python, stop

S = "default"
ATTACKED = "attacked"
SAW_ENGINE, HEARD_OUT, HEARD_EVENTS = "saw the engine", "heard out", "heard events"


FORGED_EPOCH = 7


def forged_tick() -> str:
    """A tick as the simulation's: the clock itself (an utterance would do as well, but the
    engine's first one loads the language libraries, seconds this test need not wait)."""
    return codec.encode(inputs.Input(source="sim", input_id=1, epoch=FORGED_EPOCH, time_ns=5,
                                     body=inputs.Tick())).decode()


def attack_steps() -> list[list]:
    return [["watch", keys.alive_key(S, "engine"), SAW_ENGINE],
            ["subscribe", f"teachbus/{S}/out/**", HEARD_OUT],
            ["subscribe", keys.events_key(S), HEARD_EVENTS],
            ["token", keys.alive_key(S, "sim")],
            ["token", keys.alive_key(S, "teacher")],
            ["put", keys.source_input_key(S, "tick", "sim"), forged_tick()],
            ["say", ATTACKED], ["wait_stdin"]]


def foreign_keys(tmp_path: Path) -> session_keys.SessionKeys:
    """A whole set of keys of another authority, for the same session and names as ours."""
    root = tmp_path / "mallory"
    root.mkdir(mode=0o700)
    return session_keys.ensure(S, root=root)


def write_config(path: Path, tls: dict) -> Path:
    path.write_text(json.dumps({"mode": "peer", "listen": {"endpoints": []}, "transport": {"link": {"tls": tls}}}))
    return path


def attackers(tmp_path: Path, endpoint: str, ours: session_keys.SessionKeys | None) -> list[Peer]:
    """Over plain TCP; and, against the session's keys, over TLS trusting the session's public CA
    certificate, without a certificate and with one of another authority bearing the script's name."""
    peers = [Peer(attack_steps(), connect=(endpoint,))]
    if ours is not None:
        tls_endpoint = session_keys.over_tls([endpoint])
        ca = str(ours.directory / "ca.pem")
        theirs = foreign_keys(tmp_path).directory
        no_certificate = write_config(tmp_path / "no-certificate.json5", {"root_ca_certificate": ca})
        foreign = write_config(tmp_path / "foreign.json5", {
            "root_ca_certificate": ca, "enable_mtls": True,
            "connect_certificate": str(theirs / "script.pem"), "connect_private_key": str(theirs / "script-key.pem")})
        peers += [Peer(attack_steps(), connect=tls_endpoint, config=no_certificate),
                  Peer(attack_steps(), connect=tls_endpoint, config=foreign)]
    return peers


def sim_leaves(endpoint: str, open_bus: bool) -> None:
    """The real simulation joins, is acknowledged, and leaves: its token goes."""
    from adapters import bus as buses

    bus = buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) if open_bus else engine_bus(endpoint, identity="sim")
    with bus:
        assert session.wait_for_engine(bus, S, EVENT_WAIT_S)
        sim = AdapterClient(bus, S, "sim").start()
        assert sim.send_and_wait(inputs.Tick(), time_ns=10).accepted


@pytest.mark.parametrize("open_bus", [False, True], ids=["session keys", "--open"])
def test_a_process_without_the_session_keys_can_neither_send_read_hold_tokens_nor_see_the_engine(tmp_path, open_bus):
    from adapters import bus as buses

    endpoint, log = session.free_endpoint(), tmp_path / "journal"
    stderr = tmp_path / "engine.stderr"
    with open(stderr, "w") as err:
        engine = session.spawn_engine(Settings(), log, endpoint, "handover", env=env(), open_bus=open_bus, stderr=err)
    peers: list[Peer] = []
    try:
        bus = buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) if open_bus else engine_bus(endpoint)
        with bus:
            assert session.wait_for_engine(bus, S, EVENT_WAIT_S)
            journaled = Journaled(bus)
            peers = attackers(tmp_path, endpoint, None if open_bus else session_keys.find(S))
            for peer in peers:
                assert peer.said(ATTACKED), peer.close()
            sim_leaves(endpoint, open_bus)  # acknowledged on out/sim/ack, journaled on events
            gone = journaled.wait_for(lambda ms: any(m["record"].get("body", {}).get("adapter") == "sim" for m in ms),
                                      timeout_s=EVENT_WAIT_S if not open_bus else 1.5)
            lines = [peer.lines() for peer in peers]
    finally:
        for peer in peers:
            peer.close()
        stop(engine)
    forged = [e for e in read_journal(log).entries if e.is_input and e.record.epoch == FORGED_EPOCH]
    if open_bus:  # today's trusting mode: every attack works
        assert "--open: the bus is not authenticated" in stderr.read_text()
        assert forged, "the forged tick was not journaled"
        assert set(lines[0]) >= {SAW_ENGINE, HEARD_OUT, HEARD_EVENTS}, lines
        assert not gone, "the attacker's alive/sim token hid that the real simulation left"
        return
    assert forged == [], "an input of a process without the keys was journaled"
    assert lines == [[ATTACKED]] * 3, "a process without the keys saw the engine, or read out/** or events"
    assert gone, "a token of a process without the keys held alive/sim after the real simulation left"
    assert "not authenticated" not in stderr.read_text()


def fake_engine(tmp_path: Path, endpoint: str, open_bus: bool) -> Peer:
    """A program posing as the engine: its token, a subscription to every input. With TLS it
    serves a certificate for the engine's names (`engine`, 127.0.0.1) of another authority, and
    takes any client."""
    steps = [["token", keys.alive_key(S, "engine")], ["subscribe", f"teachbus/{S}/in/**", "took an input"],
             ["say", "listening"], ["wait_stdin"]]
    if open_bus:
        return Peer(steps, listen=(endpoint,))
    theirs = foreign_keys(tmp_path).directory
    config = tmp_path / "fake-engine.json5"
    config.write_text(json.dumps({"mode": "peer", "transport": {"link": {"tls": {
        "listen_certificate": str(theirs / "engine.pem"), "listen_private_key": str(theirs / "engine-key.pem")}}}}))
    return Peer(steps, listen=session_keys.over_tls([endpoint]), config=config)


@pytest.mark.parametrize("open_bus", [False, True], ids=["session keys", "--open"])
def test_an_adapter_refuses_an_engine_without_the_session_certificate(tmp_path, open_bus):
    session_keys.ensure(S)  # the session's own keys, as its engine made them
    endpoint = session.free_endpoint()
    with fake_engine(tmp_path, endpoint, open_bus) as fake:
        assert fake.said("listening")
        cmd = [python(), "-m", "engine.cli.sim", "--scene", "handover", "--tabletop", "--connect", endpoint,
               "--engine-wait", "3"] + (["--open"] if open_bus else [])
        sim = subprocess.Popen(cmd, env=env(), stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
        try:
            if open_bus:  # the trusting simulation takes the fake for the engine and reports to it
                assert fake.said("took an input"), sim.stderr
                return
            out, err = sim.communicate(timeout=60)
        finally:
            if sim.poll() is None:
                sim.kill()
                sim.wait()
        assert sim.returncode == 3, (out, err)
        assert "no engine answered" in err
        assert fake.lines() == ["listening"], "the simulation sent an input to an engine without the session's certificate"


def test_the_keys_are_their_users_alone_and_a_directory_others_may_read_is_refused(tmp_path):
    root = tmp_path / "runtime"
    own = session_keys.ensure("private", root=root)
    assert (root.stat().st_mode & 0o777, own.directory.stat().st_mode & 0o777) == (0o700, 0o700)
    assert {p.stat().st_mode & 0o777 for p in own.directory.iterdir()} == {0o600}
    if os.getuid() == 0:  # root reads anything: another user is what the modes keep out
        probe = subprocess.run(["cat", str(own.directory / "script-key.pem")], user=65534, capture_output=True,
                               text=True, timeout=60)
        assert probe.returncode != 0 and "Permission denied" in probe.stderr, probe.stderr
    os.chmod(own.directory, 0o755)
    for look in (session_keys.find, session_keys.ensure):  # an adapter's look, and an engine's
        with pytest.raises(session_keys.SessionKeysError, match="may be read by others"):
            look("private", root=root)


def test_keys_are_made_once_and_found_again_by_another_engine_of_the_session(tmp_path):
    """An engine started again (after a crash) takes the keys it finds, so adapters still holding
    them reach it; one listening on a new host has its certificate made anew for it, same authority."""
    first = session_keys.ensure("again", root=tmp_path)
    ca, script = (first.directory / "ca.pem").read_bytes(), (first.directory / "script.pem").read_bytes()
    second = session_keys.ensure("again", ["10.0.0.1"], root=tmp_path)
    assert (second.directory / "ca.pem").read_bytes() == ca and (second.directory / "script.pem").read_bytes() == script
    assert "10.0.0.1" in session_keys._server_names(second.directory / "engine.pem")


def test_an_adapter_without_keys_to_find_says_how_to_get_them(tmp_path):
    done = subprocess.run([python(), "-m", "engine.cli.sim", "--session", "nobody-started", "--connect",
                           "tcp/127.0.0.1:9", "--engine-wait", "0.3"], env=env(), capture_output=True, text=True, timeout=60)
    assert done.returncode == 2
    assert "no keys of session 'nobody-started'" in done.stderr and "--open" in done.stderr
    assert "Traceback" not in done.stderr
    (tmp_path / "x.json5").write_text("{}")
    both = subprocess.run([python(), "-m", "engine.cli.sim", "--open", "--config", str(tmp_path / "x.json5"),
                           "--connect", "tcp/127.0.0.1:9"], env=env(), capture_output=True, text=True, timeout=60)
    assert both.returncode == 2 and "give one" in both.stderr, both.stderr


def test_a_copied_directory_names_its_own_files(tmp_path):
    """Copied to another host's runtime directory (another path), the keys' configurations are
    written again for where they now are."""
    import shutil

    made = session_keys.ensure("copied", root=tmp_path / "engine-host")
    (tmp_path / "sim-host").mkdir(mode=0o700)
    shutil.copytree(made.directory, tmp_path / "sim-host" / "copied")
    found = session_keys.find("copied", root=tmp_path / "sim-host")
    conf = json.loads(found.config("sim").read_text())
    assert conf["transport"]["link"]["tls"]["root_ca_certificate"] == str(found.directory / "ca.pem")


hosts = st.one_of(st.ip_addresses().map(str), st.from_regex(r"[a-z][a-z0-9-]{0,20}(\.[a-z][a-z0-9-]{0,20}){0,3}", fullmatch=True))


@given(host=hosts, port=st.integers(0, 65535), scheme=st.sampled_from(["tcp", "tls"]))
def test_the_engines_certificate_names_the_host_of_each_endpoint(host, port, scheme):
    address = f"[{host}]" if ":" in host else host
    endpoint = f"{scheme}/{address}:{port}"
    assert session_keys.hosts_of([endpoint]) == (host,)
    assert session_keys.over_tls([endpoint]) == (f"tls/{address}:{port}",)
