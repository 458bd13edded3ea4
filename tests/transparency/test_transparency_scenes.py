"""The seed 002 scenes match their task files, and a person's hand places objects exactly."""

from __future__ import annotations

import math

import pytest

from adapters.sim.scene import load_scene
from adapters.tabletop import TabletopWorld
from studies.tasks import spec as task_world


@pytest.mark.parametrize("name", ["cleanup", "door"])
def test_scene_matches_task(name):
    spec = task_world.load_task(name)
    scene = load_scene(name)
    objects = {o.id: o for o in scene.objects}
    assert sorted(objects) == sorted(o.id for o in spec.objects)
    for o in spec.objects:
        s = objects[o.id]
        assert s.pose[:2] == pytest.approx(o.position[:2], abs=1e-9), o.id
        assert s.type == o.type
        if o.colour:
            assert s.colour == o.colour
    kinds = {a.kind for a in scene.agents}
    assert kinds == {"robot", "human"}
    human = next(a for a in scene.agents if a.kind == "human")
    # The teacher stands at y < 0 facing +y: the scene frame is the task frame (x to their right).
    assert human.base[1] < 0 and math.isclose(math.degrees(2 * math.atan2(human.base[6], human.base[3])), 90.0)


def test_door_has_21_tags_and_the_g2_referents():
    spec = task_world.load_task("door")
    scene = load_scene("door")
    assert len(scene.objects) == 21
    assert len([o for o in scene.objects if o.type == "tag"]) == 17
    ids = {o.id for o in scene.objects}
    assert {x for r in spec.expert_goal() for x in (r.a, r.b)} <= ids


def test_tabletop_place_object():
    w = TabletopWorld.from_scene_file("cleanup")
    h = w.start("human", "placeObject", ["yellow_block", "-0.05,-0.05"])
    w.step(5)
    assert w.result(h).ok
    pos = {o.id: o.pose[:3] for o in w.objects()}
    assert pos["yellow_block"] == pytest.approx((-0.05, -0.05, 0.02))
    w.start("self", "pointTo", ["xyz_0.100_m0.200_0.020"])
    h = w.start("human", "placeObject", ["blue_block", "pointed"])
    w.step(5)
    assert w.result(h).ok
    assert {o.id: o.pose[:3] for o in w.objects()}["blue_block"] == pytest.approx((0.1, -0.2, 0.02))
    h = w.start("self", "placeObject", ["blue_block", "0,0"])
    w.step(5)
    assert not w.result(h).ok
    h = w.start("human", "placeObject", ["blue_block", "nowhere"])
    w.step(5)
    assert not w.result(h).ok


def test_sapien_place_object_and_point():
    pytest.importorskip("sapien")
    from adapters.sim.world import World

    w = World.from_scene_file("cleanup")
    assert w.perform("self", "pointTo", ["xyz_m0.150_0.148_0.020"]).ok
    assert w.pointing["self"] == "xyz_m0.150_0.148_0.020"
    assert w.perform("human", "placeObject", ["blue_keystone", "pointed"]).ok
    assert w.perform("human", "placeObject", ["yellow_block", "-0.05,-0.05"]).ok
    w.step(50)
    pos = {o.id: o.pose[:3] for o in w.objects()}
    assert pos["blue_keystone"] == pytest.approx((-0.15, 0.148, 0.02), abs=2e-3)
    assert pos["yellow_block"] == pytest.approx((-0.05, -0.05, 0.02), abs=2e-3)
    assert not w.perform("self", "placeObject", ["blue_block", "0,0"]).ok
    assert not w.perform("human", "placeObject", ["blue_block", "5,5"]).ok  # off the table


def test_sapien_door_tags_stay_put():
    pytest.importorskip("sapien")
    import numpy as np

    from adapters.sim.world import World

    w = World.from_scene_file("door")
    before = {o.id: np.array(o.pose[:3]) for o in w.objects()}
    w.step(250)
    after = {o.id: np.array(o.pose[:3]) for o in w.objects()}
    assert max(float(np.linalg.norm(after[k] - before[k])) for k in before) < 1e-3
    assert w.perform("self", "pointTo", ["xyz_0.000_m0.120_0.005"]).ok
