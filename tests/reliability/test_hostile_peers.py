"""Peers that claim to be someone else, with the access file and in the trusting mode (`--open`).

Each attacker is a program of its own (`tests/reliability/attacker.py`) on a real Zenoh bus on
loopback, the engine `teachbus engine` in a subprocess. An attack ends with a step of its own
that shows on the bus (an input or token allowed to it, on the same link): once that is seen,
everything it sent before was handled.
"""

from __future__ import annotations

import json
import threading
from pathlib import Path

import pytest

from adapters import bus as buses
from adapters.client import AdapterClient
from engine import access
from engine.cli import session
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import codec, events, inputs, keys
from tests.reliability.helpers import SIM_AND_OBSERVER, Journaled, Peer, env, inputs_from, stop

SETTINGS = Settings()
S = SETTINGS.session
ACCESS = '''
session = "default"
[engine]
password = "engine-secret"
[[identity]]
name = "alice"
password = "alice-secret"
sources = ["alice"]
kinds = ["utterance"]
[[identity]]
name = "bob"
password = "bob-secret"
sources = ["bob"]
kinds = ["utterance"]
''' + SIM_AND_OBSERVER + ''''''


def utterance(source: str, input_id: int, text: str = "Look up.") -> str:
    return codec.encode(inputs.Input(source=source, input_id=input_id,
                                     body=inputs.Utterance(speaker="human", text=text))).decode()


def adapters_left(records: list[dict]) -> list[str]:
    return [m["record"]["body"]["adapter"] for m in records
            if m["topic"] == "in/adapter_left"]


@pytest.fixture
def guarded(tmp_path):
    """An engine with the access file: (endpoint, the Zenoh files per identity, journal path)."""
    toml = tmp_path / "access.toml"
    toml.write_text(ACCESS)
    files = access.zenoh_files(access.load(toml), tmp_path / "zenoh")
    log, endpoint = tmp_path / "journal", session.free_endpoint()
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", config=files["engine"],
                                  env={**env(), "TEACHBUS_ACCESS": str(toml)})
    yield endpoint, files, log
    stop(engine)


def bus_as(files: dict[str, Path], name: str, endpoint: str) -> buses.ZenohBus:
    return buses.ZenohBus(buses.BusConfig(connect=(endpoint,), config_file=str(files[name])))


def test_an_identity_may_use_only_its_own_sources(guarded):
    """alice sends as bob (id 1,000,000): on bob's key Zenoh refuses it, on hers the engine
    does; bob's own first input is then taken, not acknowledged as a duplicate."""
    endpoint, files, log = guarded
    with bus_as(files, "observer", endpoint) as observer, bus_as(files, "bob", endpoint) as bob_bus:
        assert session.wait_for_engine(observer, S) and session.wait_for_engine(bob_bus, S)
        journaled = Journaled(observer)
        steps = [["put", keys.source_input_key(S, "utterance", "bob"), utterance("bob", 1_000_000, "as bob, on his key")],
                 ["put", keys.input_key(S, "utterance"), utterance("bob", 1_000_000, "as bob, on no one's key")],
                 ["put", keys.source_input_key(S, "utterance", "alice"), utterance("bob", 1_000_000, "as bob, on her key")],
                 ["put", keys.source_input_key(S, "utterance", "alice"), utterance("alice", 1)]]
        with Peer(steps, connect=(endpoint,), config=files["alice"]):
            assert journaled.wait_for(lambda ms: inputs_from(ms, "alice"))
        bob = AdapterClient(bob_bus, S, "bob").start()
        ack = bob.send_and_wait(inputs.Utterance(speaker="human", text="Look down."))
        assert ack.accepted and ack.seq > 0 and ack.reason == ""
    read = read_journal(log)
    said = [(e.record.body.text, e.seq) for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Utterance)]
    assert [text for text, _ in said] == ["Look up.", "Look down."]
    reasons = [e.record.reason for e in read.entries if isinstance(e.record, events.InputRejected)]
    assert reasons == ["source 'bob' may not send on 'teachbus/default/in/utterance/alice'"]


def test_liveliness_tokens_only_from_the_identity_that_may_be_that_adapter(guarded):
    """alice holds and drops `alive/bob` and holds `alive/sim`: the engine journals neither; bob's
    inputs go on being taken once, and the real simulation's leaving is still seen."""
    endpoint, files, log = guarded
    with bus_as(files, "observer", endpoint) as observer, bus_as(files, "bob", endpoint) as bob_bus:
        assert session.wait_for_engine(observer, S) and session.wait_for_engine(bob_bus, S)
        journaled = Journaled(observer)
        bob = AdapterClient(bob_bus, S, "bob").start()
        assert bob.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).seq > 0
        steps = [["token", keys.alive_key(S, "bob")], ["drop", keys.alive_key(S, "bob")],
                 ["token", keys.alive_key(S, "sim")],
                 ["token", keys.alive_key(S, "alice")], ["drop", keys.alive_key(S, "alice")],
                 ["say", "done"], ["wait_stdin"]]
        with Peer(steps, connect=(endpoint,), config=files["alice"]) as alice:
            assert journaled.wait_for(lambda ms: "alice" in adapters_left(ms))
            with bus_as(files, "sim", endpoint) as sim_bus:
                assert session.wait_for_engine(sim_bus, S)
                sim = AdapterClient(sim_bus, S, "sim").start()
                assert sim.send_and_wait(inputs.Tick(), time_ns=1_000_000).seq > 0
            assert journaled.wait_for(lambda ms: "sim" in adapters_left(ms)), "alice's token hid the simulation's leaving"
            assert alice.said("done")
        # bob's resent id 1 is still a duplicate: his mark was not forgotten
        bob.republish(1)
        assert bob.send_and_wait(inputs.Utterance(speaker="human", text="Look down.")).seq > 0
    read = read_journal(log)
    left = [e.record.body.adapter for e in read.entries if e.is_input and isinstance(e.record.body, inputs.AdapterLeft)]
    assert left[:2] == ["alice", "sim"] and left[2:] in ([], ["bob"])  # bob's own leaving, as his bus closed
    said = [(e.record.body.text, e.seq) for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Utterance)]
    assert [text for text, _ in said] == ["Look up.", "Look down."]


@pytest.fixture
def open_engine(tmp_path):
    """An engine with no access file: (endpoint, journal path)."""
    log, endpoint = tmp_path / "journal", session.free_endpoint()
    engine = session.spawn_engine(SETTINGS, log, endpoint, "handover", env=env(), open_bus=True)
    yield endpoint, log, engine
    stop(engine)


def test_a_token_that_is_no_adapter_name_is_ignored(open_engine):
    endpoint, log, _ = open_engine
    long_name = "x" * 200
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        steps = [["token", keys.alive_key(S, long_name)], ["drop", keys.alive_key(S, long_name)],
                 ["token", keys.alive_key(S, "marker")], ["drop", keys.alive_key(S, "marker")]]
        with Peer(steps, connect=(endpoint,)):
            assert journaled.wait_for(lambda ms: "marker" in adapters_left(ms))
    read = read_journal(log)
    left = [e.record.body.adapter for e in read.entries if e.is_input and isinstance(e.record.body, inputs.AdapterLeft)]
    assert left == ["marker"]
    assert check(read.entries, read.metadata).divergence is None


def test_made_up_sources_do_not_lock_out_the_teacher(open_engine, tmp_path):
    """1,100 forged teacher sources, then the real teacher: taken, and after `--resume` too."""
    endpoint, log, engine = open_engine
    forged = utterance("teacher{i}", 1).replace("Look up.", "forged")
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,), extra={"connect/retry": session.RECONNECT})) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        steps = [["put_many", keys.input_key(S, "utterance"), forged, 1100],
                 ["put", keys.input_key(S, "tutor_command"),
                  codec.encode(inputs.Input(source="tutor1", input_id=1, body=inputs.TutorCommand(command="stop"))).decode()]]
        with Peer(steps, connect=(endpoint,)):
            assert journaled.wait_for(lambda ms: inputs_from(ms, "tutor1"))
        teacher = AdapterClient(bus, S, "teacher").start()
        assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).seq > 0
        stop(engine)
        resumed = session.spawn_engine(SETTINGS, log, endpoint, "handover", resume=True, env=env(), open_bus=True)
        try:
            assert session.wait_for_engine(bus, S)
            assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look down.")).seq > 0
            assert AdapterClient(bus, S, "sim").start().send_and_wait(inputs.Tick(), time_ns=1).seq > 0
        finally:
            stop(resumed)
    read = read_journal(log)
    sources = {e.record.source for e in read.entries if e.is_input}
    assert len([s for s in sources if s.startswith("teacher")]) == access.DEFAULT_POLICY.sources_per_pattern + 1
    assert {"teacher", "sim", "tutor1"} <= sources


def test_the_default_bus_is_closed(tmp_path):
    """With no configuration a session listens on loopback only and gossips to no one; one that
    connects (an adapter) listens nowhere, nor does an identity's session made from an access
    file: no peer but the one it connected to can hand it acks or effects."""
    conf = buses.zenoh_config(buses.BusConfig())
    assert json.loads(conf.get_json("listen/endpoints")) == ["tcp/127.0.0.1:0"]
    assert json.loads(conf.get_json("scouting/gossip/enabled")) is False
    assert json.loads(conf.get_json("scouting/multicast/enabled")) is False
    adapter = buses.zenoh_config(buses.BusConfig(connect=("tcp/127.0.0.1:7447",)))
    assert json.loads(adapter.get_json("listen/endpoints")) == []
    toml = tmp_path / "access.toml"
    toml.write_text(ACCESS)
    files = access.zenoh_files(access.load(toml), tmp_path / "zenoh")
    identity = buses.zenoh_config(buses.BusConfig(config_file=str(files["alice"])))
    assert json.loads(identity.get_json("listen/endpoints")) == []


def test_a_peer_of_the_engine_is_not_introduced_to_the_simulation(open_engine):
    """The attacker connects to the engine only; the simulation's session never hears of it:
    neither its token nor the forged action it keeps publishing reach the simulation."""
    endpoint, _, _ = open_engine
    forged = codec.encode(events.ActionRequested(cause=1, request_id=99, goal_id=1, adapter="sim", actor="self",
                                                 name="graspObject", args=("knife",))).decode()
    seen = Seen()
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as sim_bus:
        assert session.wait_for_engine(sim_bus, S)
        sim_bus.subscribe(keys.out_key(S, "sim", "action"), lambda key, payload: seen.add(key))
        sim_bus.watch_liveliness(keys.alive_key(S, "attacker"), lambda key, alive: seen.add(key))
        steps = [["token", keys.alive_key(S, "attacker")], ["say", "ready"]] + \
                [["put", keys.out_key(S, "sim", "action"), forged]] * 100 + [["wait_stdin"]]
        with Peer(steps, connect=(endpoint,)) as attacker:
            assert attacker.said("ready")
            # gossip introduced such a peer within 3 s
            assert not seen.wait_any(GOSSIP_WINDOW_S), f"the simulation heard the attacker: {seen.keys}"


GOSSIP_WINDOW_S = 4.0
FORGED_SEQ = 999_999


class Seen:
    """Keys that arrived, and a bounded wait for the first."""

    def __init__(self) -> None:
        self.keys: list[str] = []
        self._cond = threading.Condition()

    def add(self, key: str) -> None:
        with self._cond:
            self.keys.append(key)
            self._cond.notify_all()

    def wait_for(self, key: str, timeout_s: float = 20.0) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: key in self.keys, timeout_s)

    def wait_any(self, timeout_s: float) -> bool:
        with self._cond:
            return self._cond.wait_for(lambda: bool(self.keys), timeout_s)


def test_an_adapter_ignores_acks_it_can_tell_are_forged(open_engine):
    """A peer that reaches the teacher directly (a teacher that listens) forges acks: one for
    4,000,000,000 inputs, one for ids never sent (taken at most as ids someone else used: the
    teacher numbers its next input above them), and, while the engine is down, one for the
    input just sent."""
    endpoint, log, engine = open_engine
    teacher_endpoint = session.free_endpoint()
    marker = keys.out_key(S, "teacher", "marker")  # on the acks' own priority: it arrives after them

    def ack(input_id: int, count: int = 1) -> str:
        return codec.encode([inputs.Ack(source="teacher", input_id=input_id, seq=FORGED_SEQ, accepted=True, count=count)]).decode()

    def forge(*acks: str, mark: str) -> None:
        steps = [["wait_matching", keys.ack_key(S, "teacher")], ["wait_matching", marker]]
        steps += [["put", keys.ack_key(S, "teacher"), a] for a in acks] + [["put", marker, mark]]
        with Peer(steps, connect=(teacher_endpoint,)):
            assert seen.wait_for(mark)

    seen = Seen()
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,), listen=(teacher_endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        bus.subscribe(marker, lambda key, payload: seen.add(payload.decode()))
        teacher = AdapterClient(bus, S, "teacher", engine_wait_s=1.0).start()
        first = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up."))
        assert first.seq > 0
        forge(ack(1, 4_000_000_000), ack(2, 3), mark="counts")
        second = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look down."), timeout_s=5.0)
        assert second.seq != FORGED_SEQ, "the forged ack for ids 2..4 was believed"
        stop(engine)
        with teacher._arrived:
            assert teacher._arrived.wait_for(lambda: not teacher.engine_alive, 20)
        third = teacher.send(inputs.Utterance(speaker="human", text="Pass me the knife."))
        forge(ack(third.input_id), mark="engine down")
        assert teacher.wait_ack(third.input_id, 0.5) is None, "a forged ack was believed while the engine was down"
    read = read_journal(log)
    said = [(e.record.body.text, e.seq) for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Utterance)]
    assert said == [("Look up.", first.seq), ("Look down.", second.seq)]


class HoldingFirstUtterance:
    """A teacher's bus that holds back its first utterance after `arm()` until `release()`, or
    loses it if never released (so it is still in flight, unacknowledged, when a forger's input
    overtakes it)."""

    def __init__(self, bus: buses.ZenohBus) -> None:
        self._bus = bus
        self._armed = False
        self._held: list[tuple[str, bytes]] = []
        self.holding = threading.Event()

    def arm(self) -> None:
        self._armed = True

    def put(self, key: str, payload: bytes) -> None:
        if self._armed and "/in/utterance/" in key:
            self._armed = False
            self._held.append((key, payload))
            self.holding.set()
            return
        self._bus.put(key, payload)

    def release(self) -> None:
        for key, payload in self._held:
            self._bus.put(key, payload)
        self._held.clear()

    def __getattr__(self, name: str):
        return getattr(self._bus, name)


def second_utterance_in_flight(bus: buses.ZenohBus):
    """A teacher whose "Look up." (id 1) was taken and whose "Look down." (id 2) is held on its
    way, its `send_and_wait` waiting in a thread (it would resend only after a minute):
    (teacher, link, thread, the list its ack is put in)."""
    link = HoldingFirstUtterance(bus)
    teacher = AdapterClient(link, S, "teacher").start()
    assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).seq > 0
    link.arm()
    answer: list[inputs.Ack] = []
    in_flight = threading.Thread(target=lambda: answer.append(teacher.send_and_wait(
        inputs.Utterance(speaker="human", text="Look down."), timeout_s=60.0)))
    in_flight.start()
    assert link.holding.wait(10)
    return teacher, link, in_flight, answer


def journaled_utterances(log) -> list[tuple[str, str, int]]:
    read = read_journal(log)
    return [(e.record.source, e.record.body.text, e.record.input_id) for e in read.entries
            if e.is_input and isinstance(e.record.body, inputs.Utterance)]


def test_one_forged_input_does_not_lock_out_the_real_sender(open_engine):
    """No access file: a peer sends as the teacher with an id 4,096 past the teacher's last, the
    farthest the engine takes. Its ack, addressed to the teacher, tells the teacher those ids are
    taken: the input the teacher had in flight is renumbered above them and applied, and so is
    the next; neither is acknowledged as a duplicate it never was."""
    endpoint, log, _ = open_engine
    jump = SETTINGS.limits.max_id_jump
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        teacher, _, in_flight, answer = second_utterance_in_flight(bus)
        steps = [["put", keys.source_input_key(S, "utterance", "teacher"), utterance("teacher", 1 + jump, "forged")]]
        with Peer(steps, connect=(endpoint,)):
            in_flight.join(30)
        assert not in_flight.is_alive(), "the teacher's input in flight was never applied"
        after = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look at the knife."))
    assert teacher.renumbered == 1
    (down,) = answer
    assert down.accepted and down.seq > 0 and down.reason == ""
    assert after.accepted and after.seq > 0 and after.reason == ""
    assert journaled_utterances(log) == [("teacher", "Look up.", 1), ("teacher", "forged", 1 + jump),
                                         ("teacher", "Look down.", 2 + jump), ("teacher", "Look at the knife.", 3 + jump)]


def test_a_forged_input_with_the_id_of_one_in_flight_does_not_take_its_place(open_engine):
    """No access file: the teacher's utterance id 2 is on its way when a peer sends one of its own
    with exactly that id, which the engine takes first. Its ack names the forged payload, so the
    teacher knows id 2 is not its own: it renumbers its utterance and sends it again, and the
    engine accepts it and acts on it; the original, arriving late, is a mere duplicate."""
    endpoint, log, _ = open_engine
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        teacher, link, in_flight, answer = second_utterance_in_flight(bus)
        steps = [["put", keys.source_input_key(S, "utterance", "teacher"), utterance("teacher", 2, "Release the knife.")]]
        with Peer(steps, connect=(endpoint,)):
            assert journaled.wait_for(lambda ms: any(m["record"]["input_id"] == 2 for m in inputs_from(ms, "teacher")))
        link.release()
        in_flight.join(30)
        assert not in_flight.is_alive(), "the teacher's input in flight was never applied"
    assert teacher.renumbered == 1
    (down,) = answer
    assert down.accepted and down.seq > 0 and down.reason == "" and down.input_id == 3
    assert journaled_utterances(log) == [("teacher", "Look up.", 1), ("teacher", "Release the knife.", 2),
                                         ("teacher", "Look down.", 3)]
    read = read_journal(log)
    goals = [(e.record.cause, str(e.record.goal)) for e in read.entries if isinstance(e.record, events.GoalSubmitted)]
    assert goals[-1] == (down.seq, "look(self,down)"), "the teacher's own utterance was not acted on"
    assert check(read.entries, read.metadata).divergence is None


def test_an_ack_of_ids_far_beyond_the_engines_jump_is_not_followed(open_engine):
    """The engine would refuse an id more than `max_id_jump` past the teacher's last, so an ack
    claiming one was taken is forged (here by a peer the teacher listens to): the teacher does
    not follow it, and its next input is taken as it is."""
    endpoint, log, _ = open_engine
    teacher_endpoint = session.free_endpoint()
    jump = SETTINGS.limits.max_id_jump
    marker = keys.out_key(S, "teacher", "marker")
    seen = Seen()
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,), listen=(teacher_endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        bus.subscribe(marker, lambda key, payload: seen.add(payload.decode()))
        teacher = AdapterClient(bus, S, "teacher").start()
        assert teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look up.")).seq > 0
        far = codec.encode([inputs.Ack(source="teacher", input_id=2 + jump, seq=FORGED_SEQ, accepted=True)]).decode()
        steps = [["wait_matching", keys.ack_key(S, "teacher")], ["wait_matching", marker],
                 ["put", keys.ack_key(S, "teacher"), far], ["put", marker, "sent"]]
        with Peer(steps, connect=(teacher_endpoint,)):
            assert seen.wait_for("sent")
        ack = teacher.send_and_wait(inputs.Utterance(speaker="human", text="Look down."))
    assert ack.seq > 0 and ack.seq != FORGED_SEQ and ack.input_id == 2
    assert journaled_utterances(log) == [("teacher", "Look up.", 1), ("teacher", "Look down.", 2)]


def test_a_forged_input_of_the_simulation_mid_session_does_not_stop_it(open_engine, tmp_path):
    """Mid-session, a peer sends a tick as the simulation, 4,096 ids past its last: the simulation
    (the clock, streaming percepts and ticks) numbers its inputs above the forged one and the
    session goes on to its end; the journal replays exactly."""
    from adapters.runner import SessionRunner
    from adapters.session_script import load_script
    from adapters.sim_adapter import SimAdapter

    endpoint, log, _ = open_engine
    jump = SETTINGS.limits.max_id_jump
    script = tmp_path / "short.txt"
    script.write_text("human: Look up.\nhuman: Grasp the knife.\nhuman: Release the knife.\n")
    with buses.ZenohBus(buses.BusConfig(connect=(endpoint,))) as bus:
        assert session.wait_for_engine(bus, S)
        journaled = Journaled(bus)
        world = session.load_world("handover", 0, physics=False)
        sim = SimAdapter(world, AdapterClient(bus, S, "sim").start())
        runner = SessionRunner(sim, AdapterClient(bus, S, "teacher").start(), load_script(script))
        runner.start()
        outcome: list = []
        running = threading.Thread(target=lambda: outcome.append(runner.run()))
        steps = [["wait_matching", keys.source_input_key(S, "tick", "sim")], ["say", "ready"],
                 ["put_stdin", keys.source_input_key(S, "tick", "sim")], ["wait_stdin"]]
        with Peer(steps, connect=(endpoint,)) as forger:
            assert forger.said("ready")
            running.start()
            assert journaled.wait_for(lambda ms: len(inputs_from(ms, "sim")) >= 4)  # the stream has begun
            high = max(m["record"]["input_id"] for m in inputs_from(journaled.records[:], "sim"))
            forger.tell(codec.encode(inputs.Input(source="sim", input_id=high + jump, body=inputs.Tick())).decode())
            assert journaled.wait_for(lambda ms: any(m["record"]["input_id"] == high + jump for m in inputs_from(ms, "sim")))
        running.join(60)
        assert not running.is_alive(), "the session stopped after the forged tick"
    (result,) = outcome
    assert result.completed, result.problem
    assert [line for line in result.transcript if line.startswith("robot")] == ["robot: Ok."] * 3
    read = read_journal(log)
    sim_ids = [e.record.input_id for e in read.entries if e.is_input and e.record.source == "sim"]
    after = sim_ids[sim_ids.index(high + jump) + 1:]
    assert after and all(i > high + jump for i in after), "the simulation's inputs after the forged one were not taken"
    # an input in flight when the forged one was taken is sent again renumbered; the original, if
    # it arrives after, is refused as out of order (an id below the forged one never taken), never
    # acknowledged as a duplicate
    refused = [e.record.reason for e in read.entries if isinstance(e.record, events.InputRejected) and e.record.source == "sim"]
    assert all("arrived out of order" in reason for reason in refused), refused
    assert check(read.entries, read.metadata).divergence is None
