"""Speed figure: simulated seconds per wall second for a pick-and-handover sequence.

Run: python -m adapters.sim.speedcheck  (or python adapters/sim/speedcheck.py)
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
    from adapters.sim.world import World
else:
    from .world import World

# The handover demo: the robot picks the plate and holds it out, the human takes it and puts it down.
HANDOVER = (
    ("self", "findObject", ["plate"]),
    ("self", "graspObject", ["plate"]),
    ("self", "moveObject", ["plate", "up"]),
    ("self", "moveObject", ["plate", "forward"]),
    ("self", "look", ["up"]),
    ("human", "graspObject", ["plate"]),
    ("self", "releaseObject", ["plate"]),
    ("human", "moveObject", ["plate", "down"]),
    ("human", "releaseObject", ["plate"]),
)


def pick_and_handover(world: World) -> list[tuple[str, str, bool, str]]:
    """Run HANDOVER, then let things settle for 1 s; returns (actor, primitive, ok, reason) per step."""
    out = []
    for actor, prim, args in HANDOVER:
        r = world.perform(actor, prim, args)
        out.append((actor, prim, r.ok, r.reason))
    world.step(int(round(1.0 / world.dt)))
    return out


def main() -> int:
    """Print the speed ratio; exit status 1 if any step failed."""
    t0 = time.perf_counter()
    world = World.from_scene_file("handover")
    t1 = time.perf_counter()
    results = pick_and_handover(world)
    t2 = time.perf_counter()
    sim_s = world.time_ns / 1e9
    for actor, prim, ok, reason in results:
        print(f"  {actor:>6} {prim:<14} {'ok' if ok else 'FAILED: ' + reason}")
    print(f"dt = {world.dt_ns} ns; scene build {t1 - t0:.2f} s wall")
    print(f"simulated {sim_s:.2f} s in {t2 - t1:.2f} s wall: {sim_s / (t2 - t1):.1f}x real time")
    return 0 if all(ok for _, _, ok, _ in results) else 1


if __name__ == "__main__":
    raise SystemExit(main())
