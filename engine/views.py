"""The projections as one JSON-ready object, for `teachbus state` and for tests."""

from __future__ import annotations

from engine import fold, world


def state_json(state, registry: fold.Registry | None = None) -> dict:
    """Facts, objects, adapters and the clock, then every subsystem's own view."""
    if registry is None:
        from engine import subsystems

        registry = subsystems.reading()
    w: world.World = state.world
    out = {
        "facts": sorted(map(str, w.facts)),
        "objects": {oid: {"type": o.type, "colour": o.colour, "position": list(o.pose[:3])} for oid, o in sorted(w.objects.items())},
        "adapters": {name: {"primitives": [p.name for p in c.primitives], "observers": [str(o.predicate) for o in c.observers]}
                     for name, c in sorted(w.adapters.items())},
        "clock_ns": state.intake.clock_ns,
    }
    out.update(registry.views(state))
    return out
