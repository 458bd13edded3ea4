"""The projections as one JSON-ready object, for `teachbus state` and for tests."""

from __future__ import annotations

from engine import world
from engine.goals import manager


def state_json(state) -> dict:
    w: world.World = state[world.NAME]
    goals: manager.Goals = state[manager.NAME]
    out = {
        "facts": sorted(w.facts),
        "actions": manager.actions_view(goals),
        "goals": manager.goals_view(goals),
        "learning": manager.learning_view(goals),
        "objects": {oid: {"type": o.type, "colour": o.colour, "position": list(o.pose[:3])} for oid, o in sorted(w.objects.items())},
        "adapters": {name: {"primitives": [p.name for p in c.primitives], "observers": [o.predicate for o in c.observers]}
                     for name, c in sorted(w.adapters.items())},
        "clock_ns": state["intake"].clock_ns,
    }
    for name in sorted(state):
        view = getattr(_subsystem_module(name), "state_view", None)
        if view is not None:
            out.update(view(state[name]))
    return out


def _subsystem_module(name: str):
    import importlib

    aliases = {"tasks": "engine.transparency.subsystem", "contexts": "engine.contexts.subsystem"}
    for candidate in ([aliases[name]] if name in aliases else []) + [f"engine.{name}", f"engine.{name}.subsystem"]:
        try:
            return importlib.import_module(candidate)
        except ImportError:
            continue
    return None
