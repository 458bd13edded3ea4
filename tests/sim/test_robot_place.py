"""The robot puts an object at a place itself where its scene says `places = true` (handover),
and keeps asking a person to where it does not (the seed 002 scenes)."""

import numpy as np
import pytest

from adapters.sim import SceneError, World
from adapters.sim.scene import parse_scene
from adapters.tabletop import TabletopWorld
from tests.sim.sim_helpers import ok, pose_of

CUP_HALF, PLATE_TOP = 0.045, 0.02


def _rests_at(w: World, obj: str, x: float, y: float, z: float) -> None:
    w.step(50)
    p = pose_of(w, obj)
    assert np.allclose(p[:2], (x, y), atol=0.02), p
    assert abs(p[2] - z) < 0.004, p
    assert p[4] ** 2 + p[5] ** 2 < 1e-3  # lying as it lay (perhaps turned about the vertical), not tipped
    assert not w.observe("holding", ["self", obj])
    assert float(np.linalg.norm(w.bodies[obj].linear_velocity)) < 1e-2


def test_robot_places_the_cup_at_a_point_on_the_table():
    w = World.from_scene_file("handover")
    ok(w, "self", "placeObject", "cup", "0.45,0.0")
    _rests_at(w, "cup", 0.45, 0.0, CUP_HALF)
    assert w.observe("touching", ["cup", "table"])


def test_robot_puts_the_cup_on_the_plate():
    w = World.from_scene_file("handover")
    ok(w, "self", "placeObject", "cup", "plate")
    plate = pose_of(w, "plate")
    _rests_at(w, "cup", plate[0], plate[1], PLATE_TOP + CUP_HALF)
    assert w.observe("touching", ["cup", "plate"]) and not w.observe("touching", ["cup", "table"])


def test_robot_places_what_it_already_holds():
    w = World.from_scene_file("handover")
    ok(w, "self", "graspObject", "red_block")
    ok(w, "self", "moveObject", "red_block", "up")
    ok(w, "self", "placeObject", "red_block", "0.5,-0.2,0.0")
    _rests_at(w, "red_block", 0.5, -0.2, 0.025)


def test_refusals_say_why_and_leave_the_world_as_it_was():
    w = World.from_scene_file("handover")
    before = {o.id: o.pose for o in w.objects()}
    refusals = {
        ("cup", "1.2,0.0"): "I cannot reach that place",
        ("cup", "0.1,0.0"): "I cannot reach that place",  # over its own base
        ("cup", "spoon"): "the spoon is out of my reach",  # on the human's side
        ("spoon", "0.5,0.0"): "the spoon is out of my reach",
        ("cup", "3,3"): "there is no table there",
        ("cup", "nowhere"): "I do not know where nowhere is",
        ("cup", "cup"): "I cannot put the cup on itself",
        ("mug", "0.5,0.0"): "unknown object mug",
    }
    for (obj, location), reason in refusals.items():
        assert w.perform("self", "placeObject", [obj, location]).reason == reason
    assert {o.id: o.pose for o in w.objects()} == before
    ok(w, "self", "graspObject", "red_block")
    r = w.perform("self", "placeObject", ["cup", "0.45,0.0"])
    assert r.reason == "I am already holding the red block"
    assert w.observe("holding", ["self", "red_block"])


def test_robot_asks_a_person_in_the_seed_002_scenes():
    for scene in ("cleanup", "door"):
        w = World.from_scene_file(scene)
        obj = w.objects()[0].id
        assert w.perform("self", "placeObject", [obj, "0,0"]).reason == "I ask a person to place objects"
        assert not w.observe("places", ["self"]) and w.observe("places", ["human"])
    w = World.from_scene_file("handover")
    assert w.observe("places", ["self"]) and w.observe("places", ["human"])


def test_a_place_ends_the_same_run_after_run():
    def run() -> tuple:
        w = World.from_scene_file("handover")
        ok(w, "self", "placeObject", "cup", "0.4,0.1")
        w.step(25)
        return w.time_ns, tuple(o.pose for o in w.objects()), tuple(w.robot.qpos())

    assert run() == run()


def test_places_is_true_or_false():
    with pytest.raises(SceneError, match="places"):
        parse_scene({"agents": [{"id": "r", "kind": "robot", "places": "yes"}]})
    spec = parse_scene({"agents": [{"id": "r", "kind": "robot"}, {"id": "h", "kind": "human"}]})
    assert [a.can_place for a in spec.agents] == [False, True]


def test_a_cancelled_place_stops_the_arm_where_it_is():
    w = World.from_scene_file("handover")
    h = w.start("self", "placeObject", ["cup", "0.45,0.0"])
    w.step(600)  # grasped, on the way
    assert w.result(h) is None
    w.cancel(h)
    assert w.result(h).reason == "cancelled"
    at = np.array(w.robot.tcp_pose().p)
    w.step(100)
    assert np.allclose(w.robot.tcp_pose().p, at, atol=0.01)


def test_both_worlds_take_the_same_places():
    """Which places the robot takes is decided before it moves, alike in both worlds."""
    w = World.from_scene_file("handover")
    for x in np.arange(-0.2, 1.41, 0.2):
        for y in np.arange(-0.7, 0.71, 0.2):
            place = f"{x:.2f},{y:.2f}"
            h = w.start("self", "placeObject", ["cup", place])
            sapien_takes = w.result(h) is None  # started, not refused
            w.cancel(h)
            kinematic = TabletopWorld.from_scene_file("handover")
            k = kinematic.start("self", "placeObject", ["cup", place])
            kinematic.step(5)
            assert sapien_takes == kinematic.result(k).ok, place


def test_both_worlds_see_the_same_room_beside_the_objects():
    """Close to the objects (a grid off their edges: on an edge the worlds may differ by
    a float's rounding), both refuse the same places for the same reason."""
    w = World.from_scene_file("handover")
    for obj in ("cup", "knife"):
        for x in np.arange(0.3073, 0.75, 0.05):
            for y in np.arange(-0.4031, 0.3, 0.05):
                place = f"{x:.4f},{y:.4f}"
                h = w.start("self", "placeObject", [obj, place])
                refused = w.result(h)
                w.cancel(h)
                kinematic = TabletopWorld.from_scene_file("handover")
                k = kinematic.start("self", "placeObject", [obj, place])
                kinematic.step(5)
                assert (refused.reason if refused else "") == kinematic.result(k).reason, (obj, place)


def test_set_down_close_beside_another_the_neighbour_stays_put():
    w = World.from_scene_file("handover")
    blue = pose_of(w, "blue_block")
    ok(w, "self", "placeObject", "red_block", f"{blue[0]},{blue[1] + 0.07}")  # a 2 cm gap
    _rests_at(w, "red_block", blue[0], blue[1] + 0.07, 0.025)
    assert np.allclose(pose_of(w, "blue_block")[:3], blue[:3], atol=0.002)


def test_a_place_without_room_for_the_object_or_the_gripper_is_refused_before_it_moves():
    w = World.from_scene_file("handover")
    refusals = {
        ("knife", "0.62,0.12"): "the cup",  # its fingers would come down on the cup
        ("knife", "0.30,-0.30"): "the red block",  # the knife's blade would lie across the block
        ("cup", "0.45,-0.16"): "the plate",  # half on the plate's edge
    }
    for (obj, location), other in refusals.items():
        r = w.perform("self", "placeObject", [obj, location])
        assert r.reason == f"I cannot put the {obj} there without knocking {other}"
    assert not w.observe("holding", ["self", "knife"])


def test_the_world_without_physics_knows_the_gripper_as_it_is():
    from adapters.sim import panda, support

    assert support.GRIPPER_MAX_WIDTH == panda.MAX_GRASP_WIDTH


def test_a_degree_on_a_move_up_scales_how_far_the_arm_lifts():
    lifted = {}
    for direction in ("up", "up_a_bit"):
        w = World.from_scene_file("handover")
        ok(w, "self", "graspObject", "red_block")
        start = pose_of(w, "red_block")[2]
        ok(w, "self", "moveObject", "red_block", direction)
        lifted[direction] = pose_of(w, "red_block")[2] - start
    assert lifted["up"] > 0.1
    assert lifted["up_a_bit"] == pytest.approx(lifted["up"] / 2, abs=0.01)
