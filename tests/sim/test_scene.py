"""Scene data files: the handover scene and a user-written scene load without code changes."""

import pytest

from adapters.sim import SceneError, World, load_scene
from adapters.sim.scene import parse_scene


def test_handover_scene_has_the_demo_cast():
    spec = load_scene("handover")
    assert {o.id for o in spec.objects} >= {"knife", "plate", "cup", "spoon", "red_block", "blue_block"}
    agents = {a.id: a for a in spec.agents}
    assert agents["self"].kind == "robot" and agents["self"].name == "Simon"
    assert agents["human"].kind == "human"
    assert [o.name for o in spec.objects if o.type == "block"] == ["red block", "blue block"]


def test_user_scene_file_builds_a_world(tmp_path):
    path = tmp_path / "shelf.toml"
    path.write_text(
        """
[[fixtures]]
id = "bench"
size = [1.0, 1.0, 0.1]
pose = [0, 0, -0.05]

[[agents]]
id = "human"
kind = "human"
name = "Bo"
base = [0.6, 0, 0, 180]
eye = [0.6, 0, 0.4]
hand = [0.3, 0, 0.2]

[[objects]]
id = "green_block"
type = "block"
colour = "green"
size = [0.04, 0.04, 0.04]
pose = [0.2, 0.0, 0.02]
"""
    )
    w = World.from_scene_file(path)
    w.step(10)
    assert [o.id for o in w.objects()] == ["green_block"]
    assert w.objects()[0].size == (0.04, 0.04, 0.04)
    assert w.perform("human", "graspObject", ["green_block"]).ok
    assert w.observe("holding", ["human", "green_block"])


def test_bad_scenes_are_rejected_with_a_reason():
    with pytest.raises(SceneError, match="duplicate"):
        parse_scene({"objects": [{"id": "a", "size": [1, 1, 1]}, {"id": "a", "size": [1, 1, 1]}]})
    with pytest.raises(SceneError, match="size"):
        parse_scene({"objects": [{"id": "a"}]})
    with pytest.raises(SceneError, match="kind"):
        parse_scene({"agents": [{"id": "x", "kind": "dog"}]})
    with pytest.raises(SceneError, match="not found"):
        load_scene("no_such_scene")
