"""Seeded generator of the synthetic expert-labelled relation examples (section 5.1).

Run once: `python -m engine.transparency.relations_data.generate [out.json]`, then
`python -m engine.transparency.relations` trains models.json from it. Positives of a
direction relation put A at distance r ~ U(0.06, 0.30) m from B at a bearing within
about 30 degrees of the direction; Next_To puts A within 0.05-0.15 m of B in any
direction. Held-out ("test") examples include negatives: the opposite or a
perpendicular direction, or too far away.

The "seed" profile (`... generate --profile seed`, written to examples_seed.json; then
`python -m engine.transparency.relations relations_data/examples_seed.json
relations_data/models_seed.json --converses`: each example is also one of its converse, so
Right_Of(B, A) holds exactly when Left_Of(A, B) does, as 7.2 takes them) is the relation alphabet at the seed's scale (chapter 7:
the door "regularly produces more than 30 relations" per action, and removing one
extraneous object "removed six relations"). Its expert labels "A is to the left of B" for any
A 0.15-0.90 m to the left of B and up to 0.80 m above or below it (`across_m`): a diagonal is
both of its directions, as table 3's G2 has Left_Of and Bottom_Of of the panel with tag 17, and
a Next_To placement more than 10 cm away is also the direction it was put on, as the seed's own
example of an extraneous objective has it ("placing the blue keystone to the right of the blue
block", 2.2); see docs/studies.md.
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
# The range of a direction's positives (metres) and where the file goes, per profile.
PROFILES = {
    "today": {"direction_m": (0.06, 0.30), "out": OUT},
    "seed": {"direction_m": (0.15, 0.90), "across_m": 0.80, "out": Path(__file__).parent / "examples_seed.json"},
}


def _referent(rng: np.random.Generator) -> np.ndarray:
    return np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.35, 0.35), rng.uniform(0.0, 0.03)])


def _offset(rng: np.random.Generator, bearing: float | None, near: bool,
            direction_m: tuple[float, float] = PROFILES["today"]["direction_m"], across_m: float = 0.0) -> np.ndarray:
    """A's offset from B: within 0.05-0.15 m for Next_To; for a direction, r along the bearing
    and, with `across_m`, a uniform offset across it (else a bearing spread of SPREAD)."""
    if near:
        r, theta = rng.uniform(0.05, 0.15), rng.uniform(-np.pi, np.pi)
    elif across_m:
        along, across = rng.uniform(*direction_m), rng.uniform(-across_m, across_m)
        return np.array([along * np.cos(bearing) - across * np.sin(bearing),
                         along * np.sin(bearing) + across * np.cos(bearing), rng.normal(0.0, 0.02)])
    else:
        r, theta = rng.uniform(*direction_m), rng.normal(bearing, SPREAD)
    return np.array([r * np.cos(theta), r * np.sin(theta), rng.normal(0.0, 0.02)])


def _example(rng, name, offset, label, split) -> dict:
    b = _referent(rng)
    a = b + offset
    return {"relation": name, "a": [round(float(v), 5) for v in a], "b": [round(float(v), 5) for v in b],
            "label": label, "split": split}


def generate(seed: int = SEED, profile: str = "today") -> dict:
    """All examples, in a fixed order, from one seeded Generator."""
    rng = np.random.default_rng(seed)
    direction_m = PROFILES[profile]["direction_m"]
    across_m = PROFILES[profile].get("across_m", 0.0)
    far_m = (max(0.55, direction_m[1] + 0.25), max(0.9, direction_m[1] + 0.6))  # negatives: too far away
    out: list[dict] = []
    for name in ("Left_Of", "Right_Of", "Top_Of", "Bottom_Of", "Next_To"):
        near = name == "Next_To"
        bearing = BEARING.get(name)
        for split, n in (("train", N_TRAIN), ("test", N_TEST)):
            for _ in range(n):
                out.append(_example(rng, name, _offset(rng, bearing, near, direction_m, across_m), True, split))
        for _ in range(N_TEST):
            if near:
                r, theta = rng.uniform(0.30, 0.60), rng.uniform(-np.pi, np.pi)
                offset = np.array([r * np.cos(theta), r * np.sin(theta), 0.0])
            elif rng.random() < 0.5:
                turn = rng.choice([np.pi / 2, np.pi, -np.pi / 2])
                offset = _offset(rng, bearing + turn, False, direction_m, across_m)
            else:
                r, theta = rng.uniform(*far_m), rng.normal(bearing, SPREAD)
                offset = np.array([r * np.cos(theta), r * np.sin(theta), 0.0])
            out.append(_example(rng, name, offset, False, "test"))
    return {"version": 1, "seed": seed, "examples": out}


if __name__ == "__main__":
    args = sys.argv[1:]
    profile = "today"
    if args[:1] == ["--profile"] and len(args) >= 2:
        profile, args = args[1], args[2:]
    if profile not in PROFILES:
        sys.exit(f"unknown profile {profile!r} (one of {', '.join(PROFILES)})")
    path = Path(args[0]) if args else PROFILES[profile]["out"]
    path.write_text(json.dumps(generate(profile=profile), separators=(",", ":")) + "\n")
    print(f"wrote {path}")
