"""Shared helpers for the simulation tests."""

from __future__ import annotations

from adapters.sim import World


def pose_of(world: World, obj: str) -> tuple[float, ...]:
    """Current pose (x, y, z, qw, qx, qy, qz) of an object."""
    return next(o.pose for o in world.objects() if o.id == obj)


def ok(world: World, actor: str, primitive: str, *args: str) -> None:
    """Perform a primitive and assert that it succeeded."""
    r = world.perform(actor, primitive, list(args))
    assert r.ok, f"{actor} {primitive} {args}: {r.reason}"
