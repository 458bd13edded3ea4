"""Same scene and same calls give bit-identical states in two fresh processes."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = """
from adapters.sim import World
w = World.from_scene_file("handover")
seq = [("self", "graspObject", ["knife"]), ("self", "moveObject", ["knife", "up"]),
       ("human", "graspObject", ["spoon"]), ("self", "releaseObject", ["knife"])]
for actor, prim, args in seq:
    h = w.start(actor, prim, args)
    for _ in range(120):
        w.step(5)
        print(w.time_ns, [o.pose for o in w.objects()], [a.pose for a in w.agents()])
    print(w.result(h))
"""


def _run() -> str:
    out = subprocess.run(
        [sys.executable, "-c", SCRIPT], cwd=ROOT, capture_output=True, text=True, timeout=120, check=True
    )
    return out.stdout


def test_two_processes_agree_bit_for_bit():
    a, b = _run(), _run()
    assert a.count("\n") > 400
    assert "ok=True" in a
    assert a == b
