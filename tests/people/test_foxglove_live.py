"""`teachbus run --foxglove`: a live Foxglove WebSocket server streams the session's channels."""

from __future__ import annotations

import json
import struct

import pytest

from engine.cli.foxglove_live import FoxgloveLive
from replay import foxglove as fox
from tests.people.ws_client import WsClient

WAIT_S = 10.0


def _advertised(client: WsClient) -> dict[str, dict]:
    channels: dict[str, dict] = {}
    while True:
        opcode, payload = client.receive()
        if opcode == 1:
            message = json.loads(payload)
            if message["op"] == "advertise":
                channels.update({c["topic"]: c for c in message["channels"]})
                return channels


def _next_binary(client: WsClient) -> tuple[int, int, bytes]:
    while True:
        opcode, payload = client.receive()
        if opcode == 2 and payload[0] == 1:  # messageData
            subscription, log_time = struct.unpack("<IQ", payload[1:13])
            return subscription, log_time, payload[13:]


@pytest.fixture()
def live():
    server = FoxgloveLive(port=0).start()
    yield server
    server.stop()


def test_a_client_sees_every_channel_and_receives_the_scene_and_the_speech(live, handover_read):
    client = WsClient("127.0.0.1", live.port, timeout_s=WAIT_S)
    try:
        channels = _advertised(client)
        assert {fox.SCENE_TOPIC, fox.TRANSFORMS_TOPIC, "events/said", "in/utterance"} <= set(channels)
        assert channels[fox.SCENE_TOPIC]["schemaName"] == "foxglove.SceneUpdate"
        assert channels["events/said"]["encoding"] == "json"
        client.send_json({"op": "subscribe", "subscriptions": [
            {"id": 1, "channelId": channels[fox.SCENE_TOPIC]["id"]},
            {"id": 2, "channelId": channels["events/said"]["id"]}]})
        assert live.wait_for_subscriber(fox.SCENE_TOPIC, WAIT_S)
        assert live.wait_for_subscriber("events/said", WAIT_S)
        live.publish(handover_read.entries)
        scene_ids: set[str] = set()
        said = None
        while said is None or "object/knife" not in scene_ids:  # each read is bounded by WAIT_S
            subscription, log_time, data = _next_binary(client)
            message = json.loads(data)
            if subscription == 1:
                scene_ids = {e["id"] for e in message["entities"]}
            else:
                said = message
        assert {"object/knife", "object/plate", "agent/self", "agent/human"} <= scene_ids
        assert said["kind"] == "said" and said["text"]
    finally:
        client.close()


def test_the_server_starts_publishes_and_stops_cleanly(handover_read):
    with FoxgloveLive(port=0) as live:
        assert live.url.startswith("ws://127.0.0.1:") and live.port > 0
        live.publish([])  # an empty batch is fine
        live.publish(handover_read.entries[:5])
    live.publish(handover_read.entries[:5])  # after stop: ignored, no error


def test_a_running_session_streams_through_the_engine_shells_hook(tmp_path):
    from adapters import bus as buses
    from adapters.session_script import load_script
    from conftest import HANDOVER
    from engine.cli import session
    from engine.settings import Settings
    from engine.shell import EngineShell

    with FoxgloveLive(port=0) as live:
        client = WsClient("127.0.0.1", live.port, timeout_s=WAIT_S)
        try:
            channels = _advertised(client)
            client.send_json({"op": "subscribe", "subscriptions": [{"id": 5, "channelId": channels["events/action_learned"]["id"]}]})
            assert live.wait_for_subscriber("events/action_learned", WAIT_S)
            hub = buses.LocalHub()
            engine = session.engine_for_log(Settings(), tmp_path / "live", False, None, {"scene": "handover", "seed": "0"})
            EngineShell(engine, buses.LocalBus(hub), on_entries=live.publish).start(synchronous=True)
            try:
                result = session._drive(buses.LocalBus(hub), Settings(), "handover", load_script(HANDOVER), None, 0, False)
            finally:
                engine.journal.close()
            assert result.completed
            learned = [json.loads(_next_binary(client)[2])["name"] for _ in range(2)]
            assert learned == ["pickUp", "pass"]
        finally:
            client.close()


def test_records_published_on_the_bus_become_journal_entries_again(handover_read):
    from engine.cli.foxglove_live import entry_from_bus_message
    from engine.shell import entry_message

    for entry in handover_read.entries[:40]:
        again = entry_from_bus_message(entry_message(entry))
        assert (again.seq, again.time_ns, again.data, again.record) == (entry.seq, entry.time_ns, entry.data, entry.record)
    assert entry_from_bus_message(b"not a record") is None
    with FoxgloveLive(port=0) as live:
        live.publish_bus_message(entry_message(handover_read.entries[0]))


def test_the_live_scene_draws_the_scene_files_table():
    from engine.cli.session import scene_fixtures
    from engine.journal import entry_for
    from schemas import inputs
    from tests.core.sessions import OBJECTS

    live = FoxgloveLive(port=0, fixtures=scene_fixtures("handover"))
    percepts = inputs.Input(source="sim", input_id=1, time_ns=1, body=inputs.Percepts(objects=OBJECTS))
    scenes = [d for d in live._scene.derive(entry_for(1, 1, percepts)) if d.topic == fox.SCENE_TOPIC]
    assert scenes and "fixture/table" in {e["id"] for e in json.loads(scenes[-1].data)["entities"]}
