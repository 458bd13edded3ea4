"""The scene a task is taught in through the engine: the seed tasks' own scenes, or one made
from a task file's objects (a table that holds them, the robot across it from the teacher)."""

from __future__ import annotations

from pathlib import Path

from studies.tasks import spec as task_spec

# The task files that have a scene of their own laid out in their frame (adapters/sim/scenes/).
SCENES = {"cleanup": "cleanup", "door": "door"}

# Box sizes [x, y, z] in metres by object shape or type, as the seed tasks' scenes have them.
SIZES = {
    "block": (0.04, 0.04, 0.04), "arch": (0.08, 0.04, 0.04), "keystone": (0.05, 0.04, 0.04),
    "panel": (0.2, 0.16, 0.01), "window": (0.2, 0.16, 0.01), "tag": (0.04, 0.04, 0.002),
}
DEFAULT_SIZE = (0.05, 0.05, 0.05)
MARGIN_M = 0.15  # table beyond the outermost object
ROBOT_REACH_M = 0.85


def scene_for(spec: task_spec.TaskSpec, out_dir: Path) -> str:
    """A scene name or file for `spec`: its own scene, else one made from its objects and
    written into `out_dir` (the command line checks first that the engine has the task's
    relation alphabet: `experiment.check_teachable`)."""
    if spec.name in SCENES:
        return SCENES[spec.name]
    path = Path(out_dir) / f"{spec.name}-scene.toml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(scene_text(spec))
    return str(path)


def _size(obj: task_spec.ObjectSpec) -> tuple[float, float, float]:
    return SIZES.get(obj.shape) or SIZES.get(obj.type) or DEFAULT_SIZE


def _toml_list(values) -> str:
    return "[" + ", ".join(f"{v:.4g}" for v in values) + "]"


def scene_text(spec: task_spec.TaskSpec) -> str:
    """The scene file of a task: a table around its objects, Simon across it from the teacher."""
    half_x = max(abs(o.position[0]) + _size(o)[0] / 2 for o in spec.objects) + MARGIN_M
    half_y = max(abs(o.position[1]) + _size(o)[1] / 2 for o in spec.objects) + MARGIN_M
    half_x, half_y = max(half_x, 0.6), max(half_y, 0.5)
    lines = [
        f"# Made from the task file {spec.name!r} by studies/transparency/scenes.py: its objects on a table that",
        "# holds them (x to the teacher's right, y away from them, z up), the robot across the table.",
        "[scene]", f'name = "{spec.name}"', f'description = "A table laid out for the task {spec.phrase!r}."', "",
        "[physics]", "timestep_ns = 4_000_000", "static_friction = 1.0", "dynamic_friction = 0.9",
        "restitution = 0.0", "solver_position_iterations = 8", "solver_velocity_iterations = 1", "",
        "[[fixtures]]", 'id = "table"', 'type = "table"', 'colour = "brown"',
        f"size = {_toml_list((2 * half_x, 2 * half_y, 0.05))}", "pose = [0.0, 0.0, -0.025]", "",
        "[[agents]]", 'id = "self"', 'kind = "robot"', 'name = "Simon"', 'body = "panda"',
        f"base = {_toml_list((0.0, half_y + 0.25, 0.0, -90.0))}", f"eye = {_toml_list((0.0, half_y + 0.35, 0.9))}",
        f"reach = {ROBOT_REACH_M}", "home = [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785]", "",
        "[[agents]]", 'id = "human"', 'kind = "human"', 'name = "Ada"', 'body = "hand"',
        f"base = {_toml_list((0.0, -half_y - 0.35, 0.0, 90.0))}", f"eye = {_toml_list((0.0, -half_y - 0.35, 0.45))}",
        "reach = 0.8", f"hand = {_toml_list((0.1, -half_y, 0.25))}", "",
    ]
    for obj in sorted(spec.objects, key=lambda o: o.id):
        size = _size(obj)
        # At the task file's height, not resting on the table at half its size: the engine's relations
        # then see the positions the library's do (door_seed's 2 mm tags at z = 0, not 0.001, where a
        # relation at its model's edge fell the other way).
        lines += ["[[objects]]", f'id = "{obj.id}"', f'type = "{obj.type}"', f'colour = "{obj.colour or "white"}"',
                  f"size = {_toml_list(size)}", f"pose = {_toml_list(obj.position)}"]
        if obj.fixed:
            lines.append("density = 5000.0")
        lines.append("")
    return "\n".join(lines)
