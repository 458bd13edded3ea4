"""The SAPIEN rubble world: scene data, Go to Location, Grip with a handover, falling rubble, percepts."""

from __future__ import annotations

import math

import pytest

from adapters.sim.rubble import GO_TO, GRIP, RubbleWorld, load_rubble_scene
from adapters.sim.scene import SceneError
from schemas import codec, inputs

SPEC = load_rubble_scene("rubble")


def _dist(a, b) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def test_scene_has_the_seed_cast_and_agrees_with_the_ontology():
    from engine.contexts.network import load_network

    names = {t.name for t in SPEC.things()}
    assert {"John", "Mary", "Kate", "David", "Stone1", "Stone2", "Concrete", "Brick", "Safe Sign", "Red Sign"} <= names
    assert any(not t.tag for t in SPEC.objects)  # untagged rubble too
    net = load_network()
    for t in SPEC.things():
        if t.tag:
            assert net.tags[t.tag] == t.name
    colours = {t.name: t.colour for t in SPEC.signs}
    assert colours == {"Safe Sign": "white", "Red Sign": "red"}
    assert SPEC.offers == (("john", "stone1"),)


def test_bad_scene_files_are_refused(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('[[objects]]\nid = "a"\nsize = [0.1, 0.1, 0.1]\n[[objects]]\nid = "a"\nsize = [0.1, 0.1, 0.1]\n')
    with pytest.raises(SceneError, match="duplicate"):
        load_rubble_scene(bad)
    bad.write_text('[[offers]]\nperson = "nobody"\nobject = "a"\n')
    with pytest.raises(SceneError, match="offer"):
        load_rubble_scene(bad)
    with pytest.raises(SceneError, match="not found"):
        load_rubble_scene(tmp_path / "missing.toml")


def test_rubble_falls_and_rests():
    w = RubbleWorld(SPEC)
    start = w.position("debris2")[2]
    assert w.settle(max_s=5.0)
    d1, d2 = w.position("debris1"), w.position("debris2")
    assert d2[2] < start  # it fell ...
    assert d2[2] > d1[2]  # ... onto the other piece of the pile
    for o in SPEC.objects:
        if o.id != "debris2":
            assert w.position(o.id)[2] == pytest.approx(o.size[2] / 2, abs=0.01)


def test_go_to_location_drives_at_its_speed_and_stops_short():
    w = RubbleWorld(SPEC)
    assert w.go_to_location(4.0, 3.0, stop_m=0.8)
    assert _dist(w.robot_xy, (4.0, 3.0)) == pytest.approx(0.8, abs=0.01)
    assert w.time_ns / 1e9 == pytest.approx(4.2 / SPEC.robot.speed_m_s, abs=0.05)
    assert w.base.pose.p[0] == pytest.approx(w.x, abs=1e-4)  # the body went where it was driven


def test_the_handover_grip_and_release_at_the_safe_sign():
    w = RubbleWorld(SPEC)
    assert not w.grip("Stone1", max_s=2.0)  # out of reach, and John has not held it out
    assert w.go_to_location(*w.bodies()["John"], stop_m=0.8)
    t0 = w.time_ns
    assert w.grip("Stone1")
    assert w.holding_name == "Stone1" and w.time_ns - t0 >= SPEC.robot.grip_s * 1e9 - 1
    assert w.position("stone1")[2] > 0.5  # lifted out of John's hand
    sign = w.bodies()["Safe Sign"]
    assert w.go_to_location(*sign, stop_m=0.8)
    assert _dist(w.bodies()["Stone1"], w.robot_xy) < 0.6  # carried along
    assert w.release() and w.holding is None
    assert w.settle()
    assert w.position("stone1")[2] == pytest.approx(SPEC.objects[0].size[2] / 2, abs=0.01)  # lies on the ground
    assert _dist(w.bodies()["Stone1"], sign) < 1.5


def test_act_takes_primitive_calls():
    class Call:  # the fields of the engine's PrimitiveCall
        def __init__(self, primitive, x=None, y=None, stop_m=0.8, obj=None, close=True):
            self.primitive, self.x, self.y, self.stop_m, self.obj, self.close = primitive, x, y, stop_m, obj, close

    w = RubbleWorld(SPEC)
    for _ in range(5):
        w.act(Call(GO_TO, 10.0, 0.0))
    assert w.x == pytest.approx(5 * 0.2 * SPEC.robot.speed_m_s, abs=1e-6) and w.time_ns == 1_000_000_000
    w.act(Call(GRIP, obj="Brick"))  # far away: nothing happens
    assert w.holding is None
    with pytest.raises(ValueError):
        w.set_command("Fly")


def test_same_calls_same_world_bit_for_bit():
    def run():
        w = RubbleWorld(SPEC, placement={"John": (3.0, 1.0), "Stone1": (2.6, 0.8)})
        w.go_to_location(3.0, 1.0)
        w.grip("Stone1")
        w.go_to_location(*w.bodies()["Safe Sign"])
        w.release()
        w.settle()
        return w.snapshot(), [o.pose for o in w.objects()]

    assert run() == run()


def test_placement_bystander_and_start_time():
    w = RubbleWorld(SPEC, placement={"Kate": (0.0, 0.0), "Safe Sign": (2.0, 2.0)}, bystander="Kate", start_ns=7_000_000_000)
    assert w.time_ns == 7_000_000_000
    assert w.bodies()["Safe Sign"] == (2.0, 2.0)
    w.go_to_location(5.0, 0.0, stop_m=0.0)
    kate = w.bodies()["Kate"]
    assert _dist(kate, (w.x - 1.2, w.y + 1.0)) < 0.01  # keeps next to the robot
    with pytest.raises(SceneError):
        RubbleWorld(SPEC, placement={"Nobody": (0.0, 0.0)})


def test_rfid_percepts_are_valid_inputs():
    from engine.contexts.rfid import ReaderModel, ranged, read
    import numpy as np

    w = RubbleWorld(SPEC, robot=(3.0, 0.0))
    rng = np.random.default_rng(3)
    reads = ranged(read(w.robot_xy, w.tag_positions(), rng, ReaderModel()))
    tags = {r.tag for r in reads}
    assert tags and tags <= {"E200-0001", "E200-0101"}  # John and Stone1: only what is within range
    body = w.percepts_body(reads)
    data = codec.encode(inputs.Input(source="rfid", input_id=1, body=body))
    back = codec.decode_input(data).body
    assert {o.id for o in back.objects} == tags
    assert back.agents[0].kind == "robot" and back.agents[0].id == "self"
    for o, r in zip(sorted(back.objects, key=lambda o: o.id), sorted(reads, key=lambda r: r.tag)):
        assert math.hypot(o.pose[0] - 3.0, o.pose[1]) == pytest.approx(r.distance_m, abs=1e-5)


@pytest.mark.parametrize("actor, primitive, args", [
    ("self", "grip", []), ("self", "grip", ["Stone1"]), ("Simon", "grip", ["Simon", "Stone1"]),
    ("self", "grip", ["John"]), ("self", "release", []), ("self", "goToLocation", ["nobody"]),
    ("self", "goToLocation", []), ("John", "grip", ["Stone1"]), ("self", "wave", []),
])
def test_both_rubble_worlds_refuse_a_request_in_the_same_words(actor, primitive, args):
    """The SAPIEN world and the study's kinematic one check a request to the robot alike
    (`adapters.sim.rubble_scene.robot_request`): the same refusal, said the same way."""
    from studies.rubble.kinematic_adapter import KinematicRubbleWorld, Scenery

    layout = {"Stone1": (9.0, 0.0), "John": (9.5, 0.0)}
    sapien_world = RubbleWorld(SPEC, placement=layout)
    kinematic_world = KinematicRubbleWorld(Scenery(layout))
    refused = [w.result(w.start(actor, primitive, args)) for w in (sapien_world, kinematic_world)]
    assert refused[0] is not None and not refused[0].ok and refused[0].reason
    assert (refused[1].ok, refused[1].reason) == (False, refused[0].reason)
