"""Render one `foxglove.SceneUpdate` of a journal with matplotlib: what Foxglove's 3D panel
shows, drawn headlessly (cubes as boxes, spheres as dots, lines as lines), for the guide.

    .venv/bin/python tests/people/render_foxglove_scene.py LOG OUT.png [--at 0.5]

`--at` picks the scene message at that fraction of the session (0 first, 1 last).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))


def scene_messages(log: Path) -> list[dict]:
    from mcap.reader import make_reader

    from replay import foxglove as fox
    from replay.mcap_journal import segment_paths

    found = []
    for path in segment_paths(log):
        with open(path, "rb") as f:
            for _, _, message in make_reader(f).iter_messages(topics=[fox.SCENE_TOPIC]):
                found.append(json.loads(message.data))
    return found


def _rotation(q: dict) -> np.ndarray:
    x, y, z, w = q["x"], q["y"], q["z"], q["w"]
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def _box_faces(cube: dict) -> list[np.ndarray]:
    half = np.array([cube["size"][k] for k in "xyz"]) / 2
    corners = np.array([[sx, sy, sz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]) * half
    p = cube["pose"]
    world = corners @ _rotation(p["orientation"]).T + np.array([p["position"][k] for k in "xyz"])
    faces = ((0, 1, 3, 2), (4, 5, 7, 6), (0, 1, 5, 4), (2, 3, 7, 6), (0, 2, 6, 4), (1, 3, 7, 5))
    return [world[list(f)] for f in faces]


def _rgba(c: dict) -> tuple[float, float, float, float]:
    return (c["r"], c["g"], c["b"], c["a"])


def render(update: dict, out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    fig = plt.figure(figsize=(8, 6), dpi=110)
    ax = fig.add_subplot(projection="3d", computed_zorder=False)  # drawn in order: the table first
    fixtures_first = sorted(update["entities"], key=lambda e: not e["id"].startswith("fixture/"))
    for entity in fixtures_first:
        for cube in entity["cubes"]:
            ax.add_collection3d(Poly3DCollection(_box_faces(cube), facecolor=_rgba(cube["color"]), edgecolor=(0.2, 0.2, 0.2, 0.5), linewidth=0.3))
        for line in entity["lines"]:
            pts = np.array([[p[k] for k in "xyz"] for p in line["points"]])
            ax.plot(pts[:, 0], pts[:, 1], pts[:, 2], color=_rgba(line["color"])[:3], linewidth=4)
        for sphere in entity["spheres"]:
            p = sphere["pose"]["position"]
            ax.scatter([p["x"]], [p["y"]], [p["z"]], s=2000 * sphere["size"]["x"], color=_rgba(sphere["color"])[:3], depthshade=False)
        for text in entity["texts"]:
            p = text["pose"]["position"]
            ax.text(p["x"], p["y"], p["z"], text["text"], fontsize=7)
    ax.set_xlim(-0.3, 1.4)
    ax.set_ylim(-0.85, 0.85)
    ax.set_zlim(-0.1, 1.0)
    ax.set_box_aspect((1.7, 1.7, 1.1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.view_init(elev=22, azim=-70)
    ax.set_title("foxglove/scene: table, Panda links, objects, the human's hand")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--at", type=float, default=0.5)
    args = parser.parse_args(argv)
    updates = scene_messages(args.log)
    if not updates:
        print(f"{args.log}: no scene messages", file=sys.stderr)
        return 1
    render(updates[min(len(updates) - 1, int(args.at * len(updates)))], args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
