"""Acks and effects go to their addressee only (`out/<adapter>/<kind>`).

With the access file, eavesdroppers are programs of their own (`tests/reliability/attacker.py`)
logged in as the observer, the teacher, an identity of its own and, for comparison, the
simulation: while the teacher and the simulation run a short session, only the simulation's
identity hears what is addressed to the simulation, nobody hears the teacher's acks but the
teacher, and the observer still reads everything through `events`. Without an access file the
engine addresses the same way: an adapter hears its own acks and effects and nothing else.
"""

from __future__ import annotations

from pathlib import Path

from adapters import bus as buses
from adapters.client import AdapterClient
from adapters.runner import SessionRunner
from adapters.session_script import load_script
from adapters.sim_adapter import SimAdapter
from engine import access, app
from engine.cli import session
from engine.journal import MemoryJournal
from engine.settings import Settings
from engine.shell import EngineShell
from schemas import codec, events, inputs, keys
from tests.reliability.helpers import ENGINE_AND_TEACHER, SIM_AND_OBSERVER, Journaled, Peer, env, stop

S = "default"
ACCESS = ENGINE_AND_TEACHER + SIM_AND_OBSERVER + '''[[identity]]
name = "mallory"
password = "mallory-secret"
sources = ["mallory"]
kinds = ["utterance"]
'''
SCRIPT = "human: Look up.\nhuman: Grasp the knife.\nhuman: Release the knife.\n"
WAIT_S = 20.0


def eavesdropper(files: dict[str, Path], identity: str, endpoint: str, listens: dict[str, str]) -> Peer:
    """A program logged in as `identity` that subscribes to each key of `listens` and prints its
    text when the first sample arrives there; then `ready`."""
    steps = [["subscribe", key, text] for key, text in listens.items()] + [["say", "ready"], ["wait_stdin"]]
    return Peer(steps, connect=(endpoint,), config=files[identity])


def bus_as(files: dict[str, Path], name: str, endpoint: str) -> buses.ZenohBus:
    return buses.ZenohBus(buses.BusConfig(connect=(endpoint,), config_file=str(files[name])))


def test_each_identity_reads_only_the_acks_and_effects_addressed_to_it(tmp_path):
    toml = tmp_path / "access.toml"
    toml.write_text(ACCESS)
    files = access.zenoh_files(access.load(toml), tmp_path / "zenoh")
    script = tmp_path / "short.txt"
    script.write_text(SCRIPT)
    endpoint = session.free_endpoint()
    engine = session.spawn_engine(Settings(), tmp_path / "journal", endpoint, "handover", config=files["engine"],
                                  env={**env(), "TEACHBUS_ACCESS": str(toml)})
    with bus_as(files, "observer", endpoint) as first:  # the peers below connect once: the engine must be up
        assert session.wait_for_engine(first, S, WAIT_S)
    everything = keys.out_key(S, "*", "*")  # whatever is addressed to anyone
    peers = {
        "observer": eavesdropper(files, "observer", endpoint, {
            everything: "observer heard out", keys.out_key(S, "sim", "action"): "observer heard an action",
            keys.events_key(S): "observer read events"}),
        "teacher": eavesdropper(files, "teacher", endpoint, {  # the teacher reading the sim's requests
            keys.out_key(S, "sim", "*"): "teacher heard the sim's", keys.ack_key(S, "sim"): "teacher heard the sim's acks"}),
        "mallory": eavesdropper(files, "mallory", endpoint, {
            everything: "mallory heard out", keys.ack_key(S, "teacher"): "mallory heard the teacher's acks",
            keys.events_key(S): "mallory read events"}),
        "sim": eavesdropper(files, "sim", endpoint, {  # the addressee itself, for comparison
            keys.out_key(S, "sim", "action"): "sim heard its action", keys.ack_key(S, "sim"): "sim heard its acks"}),
    }
    try:
        for peer in peers.values():
            assert peer.said("ready")
        with bus_as(files, "sim", endpoint) as sim_bus, bus_as(files, "teacher", endpoint) as teacher_bus:
            assert session.wait_for_engine(sim_bus, S, WAIT_S) and session.wait_for_engine(teacher_bus, S, WAIT_S)
            journaled = Journaled(sim_bus)  # the sim may not read the journal: this stays empty
            world = session.load_world("handover", 0, physics=False)
            sim = SimAdapter(world, AdapterClient(sim_bus, S, "sim").start())
            teacher = AdapterClient(teacher_bus, S, "teacher").start()
            runner = SessionRunner(sim, teacher, load_script(script))
            runner.start()
            result = runner.run()
        assert peers["sim"].said("sim heard its action") and peers["sim"].said("sim heard its acks")
        assert peers["observer"].said("observer read events")
        heard = {name: peer.lines() for name, peer in peers.items()}
    finally:
        for peer in peers.values():
            peer.close()
        stop(engine)
    assert result.completed, result.problem
    assert [line for line in result.transcript if line.startswith("robot")] == ["robot: Ok."] * 3
    assert heard["observer"] == ["ready", "observer read events"]
    assert heard["teacher"] == ["ready"]
    assert heard["mallory"] == ["ready"]
    assert journaled.records == []


def test_the_engine_addresses_acks_requests_cancellations_and_speech(tmp_path):
    """Without an access file (an in-process bus): the teacher hears its acks only; the
    simulation its acks, the requests naming it, their cancellations and the robot's speech."""
    hub = buses.LocalHub()
    engine = app.fresh_engine(Settings(), MemoryJournal())
    EngineShell(engine, buses.LocalBus(hub)).start(synchronous=True)
    heard: dict[str, list[str]] = {"sim": [], "teacher": []}
    for adapter, kinds in heard.items():
        buses.LocalBus(hub).subscribe(keys.out_key(S, adapter, "*"), lambda key, payload, kinds=kinds: kinds.append(key.rsplit("/", 1)[-1]))
    world = session.load_world("handover", 0, physics=False)
    sim = SimAdapter(world, AdapterClient(buses.LocalBus(hub), S, "sim").start())
    teacher = AdapterClient(buses.LocalBus(hub), S, "teacher").start()
    script = tmp_path / "short.txt"
    script.write_text(SCRIPT)
    runner = SessionRunner(sim, teacher, load_script(script))
    runner.start()
    assert runner.run().completed
    assert set(heard["teacher"]) == {"ack"}
    assert {"ack", "action", "observe", "say"} <= set(heard["sim"])
    cancelled = [e.record for e in engine.journal.entries
                 if isinstance(e.record, (events.ActionCancelled, events.ObservationCancelled))]
    assert ("cancel" in heard["sim"]) == bool(cancelled)
    said = [e.record for e in engine.journal.entries if isinstance(e.record, events.Said)]
    assert heard["sim"].count("say") == len(said) == 3
    acks = sum(1 for kind in heard["teacher"] if kind == "ack")
    assert acks == 3  # one message per utterance, each with the teacher's ack alone


def test_a_source_no_key_can_name_gets_no_ack_and_the_engine_goes_on(tmp_path):
    """A source may be named `teacher?` (the schema allows `?`), which no Zenoh key may hold: the
    engine journals its input and publishes no ack for it, and goes on answering the others."""
    endpoint = session.free_endpoint()
    log = tmp_path / "journal"
    engine = session.spawn_engine(Settings(), log, endpoint, "handover", env=env(), open_bus=True)
    odd = codec.encode(inputs.Input(source="teacher?", input_id=1, body=inputs.Utterance(speaker="human", text="Look up.")))
    try:
        with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
            assert session.wait_for_engine(bus, S, WAIT_S)
            journaled = Journaled(bus)
            with Peer([["put", keys.input_key(S, "utterance"), odd.decode()]], connect=(endpoint,)):
                assert journaled.wait_for(lambda ms: any(m["record"].get("source") == "teacher?" for m in ms))
            teacher = AdapterClient(bus, S, "teacher").start()
            ack = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look down."))
            assert ack.accepted and ack.seq > 0
    finally:
        stop(engine)
