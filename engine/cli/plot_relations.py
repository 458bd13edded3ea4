"""`teachbus plot LOG --what relations`: the spatial relations this session's task learner
observed (seed 002), against the relation models it judged them by.

Each `task_move_observed` names the relations a demonstrated move ended in; where the objects
were then is the `world` projection folded to that record. Every relation R(a, b) is drawn as
the offset a - b in its relation's panel, over that relation's Gaussian (the models are the
data file `engine/transparency/relations_data/models.json`, as seed 002's figure 9 shows
`Left_Of`), with how many deviations from the mean it lies. A session without task learning
observed no relations, and says so (`relations_from_journal` is None).
"""

from __future__ import annotations

from typing import Any, Mapping, Sequence

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.patches import Ellipse

from engine.cli.plot_base import DPI, SIZE_PX, figure


def has_task_learning(entries) -> bool:
    from schemas import events

    return any(isinstance(e.record, (events.TaskMoveObserved, events.TaskLearnerUpdated)) for e in entries)


def relations_from_journal(entries, metadata: Mapping[str, str]) -> list[dict[str, Any]] | None:
    """Every relation observed at the end of a demonstrated move: {relation, a, b, seq, task,
    move object, offset (x, y, z), deviations}; None if the session has no task learning."""
    from engine.cli.plot_scene import worlds_at
    from engine.transparency import relations
    from schemas import events

    if not has_task_learning(entries):
        return None
    moves = [(e.seq, e.record) for e in entries if isinstance(e.record, events.TaskMoveObserved)]
    worlds = worlds_at(entries, metadata, [seq for seq, _ in moves])
    models = relations.load_models()
    found: list[dict[str, Any]] = []
    for (seq, move), world in zip(moves, worlds):
        for rel in move.objectives:
            a, b = world.objects.get(rel.a), world.objects.get(rel.b)
            model = next((m for m in models.models if m.name == rel.name), None)
            if a is None or b is None or model is None:
                continue
            offset = np.subtract(a.pose[:3], b.pose[:3])
            found.append({"relation": rel.name, "a": rel.a, "b": rel.b, "seq": seq, "task": move.task,
                          "moved": move.object, "offset": [float(v) for v in offset],
                          "deviations": float(relations.mahalanobis(model, offset))})
    return found


def draw_relations(observed: Sequence[Mapping[str, Any]], title: str = "") -> plt.Figure:
    """One panel per relation observed: its model and the session's samples, numbered; the
    numbers are explained in each panel's list of samples."""
    from engine.transparency import relations

    models = relations.load_models()
    names = sorted({o["relation"] for o in observed})
    fig = figure()
    if not names:
        ax = fig.add_axes((0.05, 0.05, 0.9, 0.9))
        ax.set_axis_off()
        ax.text(0.5, 0.5, "the task learner observed no relations in this session", ha="center", va="center")
        return fig
    columns = min(3, len(names))
    rows = (len(names) + columns - 1) // columns
    fig.set_size_inches(SIZE_PX[0] / DPI, max(SIZE_PX[1], 560 * rows) / DPI)
    for k, name in enumerate(names):
        ax = fig.add_subplot(rows, columns, k + 1)
        model = next(m for m in models.models if m.name == name)
        samples = [o for o in observed if o["relation"] == name]
        _draw_model(ax, model, models.threshold)
        at: dict[tuple[float, float], list[int]] = {}  # samples in one place share one label
        for i, o in enumerate(samples, 1):
            x, y = _feature_xy(model, relations, o["offset"])
            at.setdefault((round(x, 3), round(y, 3)), []).append(i)
        for (x, y), numbers in at.items():
            ax.plot(x, y, "o", ms=5, color="#1a5fb4", zorder=4)
            ax.annotate(",".join(map(str, numbers)), (x, y), xytext=(4, 4), textcoords="offset points", fontsize=7, zorder=5)
        listing = "\n".join(f"{i}: {o['a']} - {o['b']} (seq {o['seq']}, {o['deviations']:.1f} sd)"
                            for i, o in enumerate(samples, 1))
        ax.text(0.5, -0.3, listing, transform=ax.transAxes, ha="center", va="top", fontsize=6)
        ax.set_title(f"{name} ({len(samples)} observed; model n = {model.n})", fontsize=9)
    fig.subplots_adjust(hspace=1.1, wspace=0.35, bottom=0.25, top=0.9)
    fig.suptitle(title or "relations the task learner observed, against the relation models")
    return fig


def _feature_xy(model, relations, offset) -> tuple[float, float]:
    if model.feature == relations.DISTANCE:
        return float(np.linalg.norm(offset)), 0.0
    return float(offset[0]), float(offset[1])


def _draw_model(ax: plt.Axes, model, threshold: float) -> None:
    from engine.transparency import relations

    mean, cov = np.asarray(model.mean), np.asarray(model.cov)
    if model.feature == relations.DISTANCE:
        sd = float(np.sqrt(cov[0, 0]))
        xs = np.linspace(max(0.0, mean[0] - 4 * sd), mean[0] + 4 * sd, 200)
        density = np.exp(-0.5 * ((xs - mean[0]) / sd) ** 2)
        ax.plot(xs, density, "r-", lw=1)
        ax.axvspan(mean[0] - threshold * sd, mean[0] + threshold * sd, color="r", alpha=0.1)
        ax.set_xlabel("|A - B| (m)", fontsize=7)
        ax.set_yticks([])
        return
    values, vectors = np.linalg.eigh(cov[:2, :2])
    angle = float(np.degrees(np.arctan2(vectors[1, 1], vectors[0, 1])))
    for k, style in ((1.0, "-"), (threshold, "--")):
        ax.add_patch(Ellipse(tuple(mean[:2]), 2 * k * np.sqrt(values[1]), 2 * k * np.sqrt(values[0]), angle=angle,
                             fill=False, lw=1.2, ls=style, edgecolor="r"))
    ax.plot(*mean[:2], "r+", ms=10)
    ax.set_xlabel("A - B, x (m)", fontsize=7)
    ax.set_ylabel("y (m)", fontsize=7)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
