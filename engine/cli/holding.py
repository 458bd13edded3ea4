"""Who holds what, as a reader of the journal can tell: for the scene plot and the console."""

from __future__ import annotations

from schemas.terms import pred

HELD_WITHIN_M = 0.05


def holders(world) -> dict[str, list[str]]:
    """Object id -> the agents holding it (of an `engine.world.World`): the robot believes
    `holding(agent,object)` and the percepts show the agent's hand or gripper at the object
    (within `HELD_WITHIN_M`). A believed fact alone is not enough: it is kept until observed
    again, so it may be old."""
    held: dict[str, list[str]] = {}
    for aid, agent in sorted(world.agents.items()):
        for oid, obj in sorted(world.objects.items()):
            gap = sum((float(a) - float(b)) ** 2 for a, b in zip(agent.pose[:3], obj.pose[:3])) ** 0.5
            if gap <= HELD_WITHIN_M and pred("holding", aid, oid) in world.facts:
                held.setdefault(oid, []).append(aid)
    return held
