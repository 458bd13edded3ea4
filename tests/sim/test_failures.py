"""Failures are results with a sentence, never exceptions."""

from adapters.sim import ActionResult, World

import sapien  # after adapters.sim, which silences SAPIEN's libvulkan probe warning


def test_bad_requests_fail_with_reasons():
    w = World.from_scene_file("handover")
    cases = [
        ("self", "graspObject", ["spoon"], "the spoon is out of my reach"),
        ("self", "releaseObject", ["plate"], "I am not holding the plate"),
        ("self", "moveObject", ["plate", "up"], "I am not holding the plate"),
        ("self", "graspObject", ["spoon2"], "unknown object spoon2"),
        ("self", "teleport", ["knife"], "unknown primitive teleport"),
        ("self", "findObject", ["fork"], "unknown object fork"),
        ("bob", "look", ["up"], "unknown agent bob"),
        ("human", "graspObject", ["knife"], "the knife is out of my reach"),
        ("human", "releaseObject", ["knife"], "I am not holding the knife"),
        ("self", "graspObject", [], "graspObject needs 1 argument(s) after the actor"),
    ]
    for actor, prim, args, reason in cases:
        h = w.start(actor, prim, args)
        assert w.result(h) == ActionResult(False, reason), (actor, prim, args)
    assert w.time_ns == 0


def test_grasp_that_closes_on_nothing():
    w = World.from_scene_file("handover")
    h = w.start("self", "graspObject", ["knife"])
    w.step(300)
    w.entities["knife"].set_pose(sapien.Pose([0.3, 0.45, 0.01]))  # snatched away mid-grasp
    assert w.run_until(lambda: w.result(h) is not None, 2000)
    assert w.result(h) == ActionResult(False, "my gripper closed on nothing")
    assert not w.observe("holding", ["self", "knife"])


def test_hidden_object_is_not_found():
    w = World.from_scene_file("handover")
    # Stack the blue block on the red one: from the robot's eye the red block is covered.
    w.entities["blue_block"].set_pose(sapien.Pose([0.35, -0.32, 0.0755]))
    w.step(50)
    assert w.observe("touching", ["blue_block", "red_block"])
    r = w.perform("self", "findObject", ["red_block"])
    assert r == ActionResult(False, "I could not find the red block.")


def test_busy_actor_and_cancel():
    w = World.from_scene_file("handover")
    h = w.start("self", "graspObject", ["cup"])
    w.step(10)
    assert w.result(h) is None
    assert w.result(w.start("self", "look", ["up"])) == ActionResult(False, "I am still doing graspObject")
    w.cancel(h)
    assert w.result(h) == ActionResult(False, "cancelled")
    assert w.perform("self", "look", ["up"]).ok
