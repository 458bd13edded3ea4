"""The journal opens as it is in Foxglove: schemas Foxglove reads, the scene as Foxglove
messages valid against the official schemas the foxglove-sdk ships, and a log that says
what it is (metadata and attachments)."""

from __future__ import annotations

import json
import re
import warnings

import jsonschema
import pytest
from mcap.reader import make_reader

import foxglove_rules
from replay import foxglove as fox
from replay.mcap_journal import segment_paths
from schemas import events, export

ROOT_SCENE = "adapters/sim/scenes/handover.toml"


def _messages(log):
    for path in segment_paths(log):
        with open(path, "rb") as f:
            reader = make_reader(f)
            for schema, channel, message in reader.iter_messages():
                yield schema, channel, message


def _summary(log):
    path = segment_paths(log)[0]
    with open(path, "rb") as f:
        reader = make_reader(f)
        metadata = {m.name: dict(m.metadata) for m in reader.iter_metadata()}
    with open(path, "rb") as f:
        attachments = {a.name: (a.media_type, bytes(a.data)) for a in make_reader(f).iter_attachments()}
    return metadata, attachments


def test_msgspec_schemas_as_they_are_would_be_refused_by_foxglove():
    with pytest.raises(ValueError):
        foxglove_rules.check(export.event_schema(events.StepLearned))
    with pytest.raises(ValueError):
        foxglove_rules.check(export.input_schema())


def test_every_input_and_event_schema_is_read_by_foxglove_and_stays_a_valid_json_schema():
    schemas = [export.input_schema()] + [export.event_schema(t) for t in events.EVENT_TYPES]
    for original in schemas:
        converted = fox.foxglove_schema(original)
        assert foxglove_rules.check(converted) > 0
        jsonschema.Draft202012Validator.check_schema(converted)
        assert all(r.startswith("#/") for r in foxglove_rules.refs(converted))


def test_a_schema_foxglove_reads_grows_with_its_type_not_with_the_nesting_of_its_unions():
    """Every journal segment carries each channel's schema: a goal's progress (frames of unions
    of unions) once took 400 kB of every segment, 95 times its msgspec schema."""
    schemas = [export.input_schema()] + [export.event_schema(t) for t in events.EVENT_TYPES]
    for original in schemas:
        converted = fox.schema_bytes(fox.foxglove_schema(original))
        assert len(converted) <= 10 * len(json.dumps(original)), original.get("title")


def test_every_channel_of_a_session_journal_has_a_schema_foxglove_reads_and_every_message_fits_it(handover_log):
    validators, topics = {}, set()
    for schema, channel, message in _messages(handover_log):
        topics.add(channel.topic)
        assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
        if schema.id not in validators:
            parsed = json.loads(schema.data)
            foxglove_rules.check(parsed, schema.name)
            validators[schema.id] = jsonschema.Draft202012Validator(parsed)
        validators[schema.id].validate(json.loads(message.data))
    assert {"in/utterance", "in/percepts", "events/step_learned", fox.SCENE_TOPIC, fox.TRANSFORMS_TOPIC} <= topics


def test_schemas_derived_from_the_sdk_match_its_message_types():
    scene = fox.sdk_json_schema("foxglove.SceneUpdate")
    entity = scene["properties"]["entities"]["items"]
    assert entity["title"] == "foxglove.SceneEntity"
    assert {"timestamp", "frame_id", "id", "cubes", "texts", "spheres"} <= set(entity["required"])
    assert entity["properties"]["timestamp"]["properties"]["nsec"]["maximum"] == 999_999_999
    tf = fox.sdk_json_schema("foxglove.FrameTransforms")["properties"]["transforms"]["items"]
    assert {"parent_frame_id", "child_frame_id", "translation", "rotation"} <= set(tf["required"])


def _sdk_object(value, schema):
    """Build the foxglove-sdk message object for `value` (raises if a field is unknown)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", DeprecationWarning)
        from foxglove import messages as m
    if schema.get("type") == "array":
        return [_sdk_object(v, schema["items"]) for v in value]
    if schema.get("type") == "object":
        title = schema.get("title", "")
        cls = {"time": m.Timestamp, "duration": m.Duration}.get(title) or getattr(m, title.split(".")[-1])
        return cls(**{k: _sdk_object(v, schema["properties"][k]) for k, v in value.items()})
    return value


def test_the_scene_channel_validates_against_the_official_foxglove_schema(handover_log, handover_read):
    official = {name: jsonschema.Draft202012Validator(fox.sdk_json_schema(name))
                for name in (fox.SCENE_SCHEMA, fox.TRANSFORMS_SCHEMA)}
    scenes = transforms = 0
    for schema, channel, message in _messages(handover_log):
        if channel.topic not in fox.DERIVED_TOPICS:
            continue
        value = json.loads(message.data)
        official[schema.name].validate(value)
        assert len(_sdk_object(value, fox.sdk_json_schema(schema.name)).encode()) > 0
        if channel.topic == fox.SCENE_TOPIC:
            scenes += 1
        else:
            transforms += 1
    assert scenes >= 2 and transforms >= 2  # written when something moved, not every tick
    percepts = sum(1 for e in handover_read.entries if e.is_input and e.record.kind == "percepts")
    assert scenes < percepts


def test_the_scene_puts_each_object_where_the_percepts_say_with_its_id(handover_log, handover_read):
    last_percepts = [e for e in handover_read.entries if e.is_input and e.record.kind == "percepts"][-1].record.body
    last_scene = None
    for schema, channel, message in _messages(handover_log):
        if channel.topic == fox.SCENE_TOPIC:
            last_scene = json.loads(message.data)
    entities = {e["id"]: e for e in last_scene["entities"]}
    for o in last_percepts.objects:
        cube = entities[f"object/{o.id}"]["cubes"][0]
        assert [cube["pose"]["position"][k] for k in "xyz"] == pytest.approx(list(o.pose[:3]))
        assert [cube["size"][k] for k in "xyz"] == pytest.approx(list(o.size))
        assert entities[f"object/{o.id}"]["texts"][0]["text"] == o.id
    assert {"agent/self", "agent/human"} <= set(entities)


def test_frame_transforms_follow_the_gripper_and_the_hand(handover_log):
    children = set()
    for schema, channel, message in _messages(handover_log):
        if channel.topic == fox.TRANSFORMS_TOPIC:
            for t in json.loads(message.data)["transforms"]:
                assert t["parent_frame_id"] == fox.FRAME
                children.add(t["child_frame_id"])
    assert {"self_gripper", "human_hand"} <= children


def test_the_reader_skips_the_derived_channels_and_replay_stays_exact(handover_log, handover_read):
    from replay.check import check

    assert handover_read.damage == []
    seqs = [e.seq for e in handover_read.entries]
    assert seqs == sorted(seqs) and len(seqs) == len(set(seqs))
    assert check(handover_read.entries, handover_read.metadata).divergence is None


def test_the_log_explains_itself_with_metadata_and_attachments(handover_log, handover_read):
    from pathlib import Path

    metadata, attachments = _summary(handover_log)
    meta = metadata["teachbus"]
    assert meta["scene"] == "handover" and meta["seed"] == "3"
    assert re.fullmatch(r"[0-9a-f]{40}", meta["git_revision"])
    assert meta["lexicon_version"].startswith("sha256:")
    assert meta["script"].endswith("handover.txt")
    root = Path(__file__).resolve().parents[2]
    assert attachments["scene/handover.toml"] == ("application/toml", (root / ROOT_SCENE).read_bytes())
    assert attachments["script/handover.txt"][1] == (root / "adapters/sessions/handover.txt").read_bytes()
    assert handover_read.metadata["scene"] == "handover"  # the reader still finds its metadata


def test_the_sapien_world_gives_the_robots_links_as_frame_transforms():
    from adapters import bus
    from adapters.client import AdapterClient
    from adapters.sim.world import World
    from adapters.sim_adapter import SimAdapter
    from schemas import codec

    sim = SimAdapter(World.from_scene_file("handover"), AdapterClient(bus.LocalBus(bus.LocalHub()), "default", "sim"))
    percepts = sim.percepts()
    robot = next(a for a in percepts.agents if a.kind == "robot")
    names = [link.name for link in robot.links]
    assert "panda_link0" in names and "panda_hand_tcp" in names
    tcp = robot.links[names.index("panda_hand_tcp")]
    assert tcp.pose[:3] == pytest.approx(robot.pose[:3], abs=1e-6)  # the gripper pose is the TCP link's
    message = fox.frame_transforms(0, percepts.agents)
    jsonschema.validate(message, fox.sdk_json_schema(fox.TRANSFORMS_SCHEMA))
    assert {f"self/{n}" for n in names} <= {t["child_frame_id"] for t in message["transforms"]}
    human = next(a for a in percepts.agents if a.kind == "human")
    assert b'"links"' not in codec.encode(human)  # no links: encoded exactly as before the field existed


def _scene_updates(log):
    return [json.loads(m.data) for _, channel, m in _messages(log) if channel.topic == fox.SCENE_TOPIC]


def test_the_scene_draws_the_table_from_the_scene_file(handover_log):
    from adapters.sim.scene import load_scene

    table = next(f for f in load_scene("handover").fixtures if f.id == "table")
    for update in _scene_updates(handover_log):
        cube = {e["id"]: e for e in update["entities"]}["fixture/table"]["cubes"][0]
        assert [cube["size"][k] for k in "xyz"] == pytest.approx(list(table.size))
        assert [cube["pose"]["position"][k] for k in "xyz"] == pytest.approx(list(table.pose[:3]))


@pytest.fixture(scope="module")
def sapien_handover_log(tmp_path_factory):
    """A SAPIEN handover session's journal (about 6 s): the robot has links there."""
    from adapters.session_script import load_script
    from engine.cli import session
    from engine.settings import Settings
    from pathlib import Path

    script = Path(__file__).resolve().parents[2] / "adapters/sessions/handover.txt"
    log = tmp_path_factory.mktemp("sapien") / "handover"
    outcome = session.run_local("handover", load_script(script), log, Settings(), physics=True, script=script)
    assert outcome.result.completed, outcome.result.problem
    return log


def test_a_sapien_session_draws_the_table_the_robots_links_and_the_hand_and_every_message_validates(sapien_handover_log):
    from replay.reader import read_journal

    official = jsonschema.Draft202012Validator(fox.sdk_json_schema(fox.SCENE_SCHEMA))
    updates = _scene_updates(sapien_handover_log)
    for update in updates:
        official.validate(update)
    entities = {e["id"]: e for e in updates[-1]["entities"]}
    assert {"fixture/table", "agent/human", "agent/self", "agent/self/links"} <= set(entities)
    robot = next(a for e in read_journal(sapien_handover_log).entries
                 if e.is_input and e.record.kind == "percepts" for a in e.record.body.agents if a.kind == "robot")
    links = entities["agent/self/links"]
    assert len(links["spheres"]) == len(robot.links) >= 10  # a sphere at every link's origin
    assert links["lines"] and all(len(line["points"]) >= 2 for line in links["lines"])
    tcp = [link.name for link in robot.links].index("panda_hand_tcp")
    drawn_tcp = {tuple(round(e["spheres"][tcp]["pose"]["position"][k], 3) for k in "xyz")
                 for u in updates for e in u["entities"] if e["id"] == "agent/self/links"}
    assert len(drawn_tcp) > 1  # the arm moves in the session, and its drawn links with it


def test_the_shipped_layout_shows_channels_a_session_journal_has(sapien_handover_log):
    from pathlib import Path

    layout = json.loads((Path(__file__).resolve().parents[2] / "docs/foxglove-layout.json").read_text())
    topics = {channel.topic for _, channel, _ in _messages(sapien_handover_log)}
    panels = layout["configById"]
    shown = {t for p in panels.values() for t in p.get("topics", {})} | {p["topicPath"] for p in panels.values() if "topicPath" in p}
    assert {fox.SCENE_TOPIC, "events/said"} <= shown <= topics
    placed = json.dumps(layout["layout"])
    assert all(f'"{panel}"' in placed for panel in panels)  # every configured panel is on screen


def test_the_guides_picture_renders_from_a_journal(sapien_handover_log, tmp_path):
    import render_foxglove_scene

    out = tmp_path / "scene.png"
    assert render_foxglove_scene.main([str(sapien_handover_log), str(out), "--at", "0.35"]) == 0
    assert out.read_bytes().startswith(b"\x89PNG")
