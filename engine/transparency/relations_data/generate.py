"""Seeded generator of the synthetic expert-labelled relation examples (section 5.1).

Run once: `python -m engine.transparency.relations_data.generate [out.json]`, then
`python -m engine.transparency.relations` trains models.json from it. Positives of a
direction relation put A at distance r ~ U(0.06, 0.30) m from B at a bearing within
about 30 degrees of the direction; Next_To puts A within 0.05-0.15 m of B in any
direction. Held-out ("test") examples include negatives: the opposite or a
perpendicular direction, or too far away.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

SEED = 20120502
N_TRAIN = 200
N_TEST = 60
BEARING = {"Left_Of": np.pi, "Right_Of": 0.0, "Top_Of": np.pi / 2, "Bottom_Of": -np.pi / 2}
SPREAD = np.radians(30.0)
OUT = Path(__file__).parent / "examples.json"


def _referent(rng: np.random.Generator) -> np.ndarray:
    return np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.35, 0.35), rng.uniform(0.0, 0.03)])


def _offset(rng: np.random.Generator, bearing: float | None, near: bool) -> np.ndarray:
    if near:
        r, theta = rng.uniform(0.05, 0.15), rng.uniform(-np.pi, np.pi)
    else:
        r, theta = rng.uniform(0.06, 0.30), rng.normal(bearing, SPREAD)
    return np.array([r * np.cos(theta), r * np.sin(theta), rng.normal(0.0, 0.02)])


def _example(rng, name, offset, label, split) -> dict:
    b = _referent(rng)
    a = b + offset
    return {"relation": name, "a": [round(float(v), 5) for v in a], "b": [round(float(v), 5) for v in b],
            "label": label, "split": split}


def generate(seed: int = SEED) -> dict:
    """All examples, in a fixed order, from one seeded Generator."""
    rng = np.random.default_rng(seed)
    out: list[dict] = []
    for name in ("Left_Of", "Right_Of", "Top_Of", "Bottom_Of", "Next_To"):
        near = name == "Next_To"
        bearing = BEARING.get(name)
        for split, n in (("train", N_TRAIN), ("test", N_TEST)):
            for _ in range(n):
                out.append(_example(rng, name, _offset(rng, bearing, near), True, split))
        for _ in range(N_TEST):
            if near:
                r, theta = rng.uniform(0.30, 0.60), rng.uniform(-np.pi, np.pi)
                offset = np.array([r * np.cos(theta), r * np.sin(theta), 0.0])
            elif rng.random() < 0.5:
                turn = rng.choice([np.pi / 2, np.pi, -np.pi / 2])
                offset = _offset(rng, bearing + turn, False)
            else:
                r, theta = rng.uniform(0.55, 0.9), rng.normal(bearing, SPREAD)
                offset = np.array([r * np.cos(theta), r * np.sin(theta), 0.0])
            out.append(_example(rng, name, offset, False, "test"))
    return {"version": 1, "seed": seed, "examples": out}


if __name__ == "__main__":
    path = Path(sys.argv[1]) if len(sys.argv) > 1 else OUT
    path.write_text(json.dumps(generate(), separators=(",", ":")) + "\n")
    print(f"wrote {path}")
