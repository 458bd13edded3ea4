"""Handovers both ways: robot to human (the plate) and human to robot (the spoon)."""

import numpy as np

from adapters.sim import World
from tests.sim.sim_helpers import ok, pose_of


def test_robot_hands_the_plate_to_the_human():
    w = World.from_scene_file("handover")
    ok(w, "self", "graspObject", "plate")
    ok(w, "self", "moveObject", "plate", "up")
    ok(w, "self", "moveObject", "plate", "forward")
    assert w.observe("moved", ["plate", "forward"])
    ok(w, "self", "look", "up")
    assert not w.observe("touching", ["human", "plate"])
    h = w.start("human", "graspObject", ["plate"])
    assert w.run_until(lambda: w.observe("touching", ["human", "plate"]), 2000)
    assert w.run_until(lambda: w.result(h) is not None, 500) and w.result(h).ok
    assert w.observe("holding", ["human", "plate"]) and w.observe("holding", ["self", "plate"])
    held_at = pose_of(w, "plate")
    ok(w, "self", "releaseObject", "plate")
    w.step(100)
    assert not w.observe("holding", ["self", "plate"])
    assert w.observe("holding", ["human", "plate"]) and w.observe("touching", ["human", "plate"])
    assert np.allclose(pose_of(w, "plate")[:3], held_at[:3], atol=0.01)
    ok(w, "human", "moveObject", "plate", "back")
    ok(w, "human", "releaseObject", "plate")
    w.step(400)
    plate = pose_of(w, "plate")
    assert not w.observe("holding", ["human", "plate"])
    assert abs(plate[2] - (0.0 + 0.01)) < 0.003  # table top + half height
    assert abs(plate[3]) > 0.999  # lying flat
    assert float(np.linalg.norm(w.bodies["plate"].linear_velocity)) < 1e-3
    assert w.observe("touching", ["plate", "table"])


def test_human_hands_the_spoon_to_the_robot():
    w = World.from_scene_file("handover")
    assert w.perform("self", "graspObject", ["spoon"]).reason == "the spoon is out of my reach"
    ok(w, "human", "graspObject", "spoon")
    ok(w, "human", "moveObject", "spoon", "up")
    ok(w, "human", "moveObject", "spoon", "forward")
    ok(w, "human", "moveObject", "spoon", "forward")
    assert w.observe("moved", ["spoon", "forward"])
    ok(w, "self", "graspObject", "spoon")
    assert w.observe("holding", ["self", "spoon"]) and w.observe("holding", ["human", "spoon"])
    ok(w, "human", "releaseObject", "spoon")
    w.step(100)
    assert w.observe("holding", ["self", "spoon"]) and not w.observe("holding", ["human", "spoon"])
    assert pose_of(w, "spoon")[2] > 0.1
    ok(w, "self", "moveObject", "spoon", "back")
    assert w.observe("holding", ["self", "spoon"])
