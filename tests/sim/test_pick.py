"""The robot finds, grasps and lifts the knife: a physical grasp, the knife follows the gripper."""

from adapters.sim import World
from tests.sim.sim_helpers import ok, pose_of


def test_robot_picks_up_the_knife():
    w = World.from_scene_file("handover")
    ok(w, "self", "findObject", "knife")
    ok(w, "self", "graspObject", "knife")
    assert w.observe("holding", ["self", "knife"])
    assert w.observe("touching", ["self", "knife"])
    z0 = pose_of(w, "knife")[2]
    ok(w, "self", "moveObject", "knife", "up")
    knife = pose_of(w, "knife")
    tcp = next(a.pose for a in w.agents() if a.id == "self")
    assert knife[2] - z0 >= 0.05
    assert abs(knife[0] - tcp[0]) < 0.02 and abs(knife[1] - tcp[1]) < 0.02 and abs(knife[2] - tcp[2]) < 0.02
    assert w.observe("moved", ["knife", "up"]) and not w.observe("moved", ["knife", "down"])
    # Let go: it falls back onto the table.
    ok(w, "self", "releaseObject", "knife")
    w.step(250)
    assert not w.observe("holding", ["self", "knife"])
    assert abs(pose_of(w, "knife")[2] - 0.01) < 0.003
    assert w.observe("touching", ["knife", "table"])


def test_look_and_visibility():
    w = World.from_scene_file("handover")
    w.step(1)
    assert w.observe("visible", ["knife"])
    ok(w, "self", "look", "up")
    assert not w.observe("visible", ["knife"])
    ok(w, "self", "findObject", "knife")
    assert w.observe("visible", ["knife"])
    ok(w, "self", "pointTo", "cup")
    ok(w, "human", "pointTo", "0.5,0.0,0.0")


def test_gaze_pointing_and_reach_observers():
    w = World.from_scene_file("handover")
    w.step(1)
    assert w.observe("looking", ["self", "forward"]) and not w.observe("looking", ["self", "up"])
    assert w.observe("reachable", ["self", "knife"]) and not w.observe("reachable", ["self", "spoon"])
    assert w.observe("reachable", ["human", "spoon"]) and not w.observe("reachable", ["human", "knife"])
    ok(w, "self", "look", "cup")
    assert w.observe("looking", ["self", "cup"])
    ok(w, "self", "pointTo", "cup")
    assert w.observe("pointing", ["self", "cup"])
    ok(w, "self", "graspObject", "knife")
    assert not w.observe("pointing", ["self", "cup"])
    assert not w.observe("no_such_predicate", ["self"])
