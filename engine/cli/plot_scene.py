"""`teachbus plot LOG --what scene`: the table seen from above at one or several moments.

Objects are boxes in their colours, the higher ones drawn over the lower; an object resting on
another is drawn smaller than the one under it, so both show; each label names the object, its
height (z), what it rests on and who holds it (an agent whose hand is at it); a held object is
outlined in its holder's colour. The agents' hands and the robot's gripper are rings.
Labels never overlap each other or an object: each takes the first free place from a list
of offsets around its anchor, with a leader line when it had to move away.
A time strip (`--at SEQ,SEQ,...` or `--strip N`) draws several moments side by side on the
same scale.
"""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import matplotlib.pyplot as plt
from matplotlib.patches import Circle, Rectangle
from matplotlib.text import Text
from matplotlib.transforms import Bbox

from engine.cli.holding import holders
from engine.cli.plot_base import AGENT_COLOURS, SIZE_PX, TABLE_COLOUR, figure, object_colour, save

STRIP_MAX = 6
PANEL_PX = (560, 760)  # one moment of a time strip
# where a label may go, in points from its anchor: near first, then further out
OFFSETS = [(0, 18), (0, -22), (44, 0), (-44, 0), (40, 26), (-40, 26), (40, -28), (-40, -28),
           (0, 44), (0, -48), (80, 0), (-80, 0), (70, 46), (-70, 46), (70, -50), (-70, -50),
           (0, 72), (0, -76), (110, 24), (-110, 24), (110, -28), (-110, -28)]
LEADER_FROM_PT = 24  # labels moved further than this get a leader line


class ScenePicture:
    """A drawn scene: the figure, each moment's axes, where each object's centre landed, and
    every label (object or agent id -> its text) of each moment."""

    def __init__(self, fig: plt.Figure, axes: list[plt.Axes], centres: list[dict[str, tuple[float, float]]],
                 labels: list[dict[str, object]], size_px: tuple[int, int] = SIZE_PX) -> None:
        self.fig, self.axes, self._centres, self.labels, self.size_px = fig, axes, centres, labels, size_px
        self.ax = axes[0]

    def pixel(self, x: float, y: float, moment: int = 0) -> tuple[int, int]:
        """Image pixel (column, row) of scene point (x, y)."""
        px, py = self.axes[moment].transData.transform((x, y))
        return int(round(px)), int(round(self.size_px[1] - py))

    def pixels(self, moment: int = 0) -> dict[str, tuple[int, int]]:
        return {oid: self.pixel(*xy, moment) for oid, xy in self._centres[moment].items()}

    def label_texts(self, moment: int = 0) -> dict[str, str]:
        return {k: t.get_text() for k, t in self.labels[moment].items()}

    def label_boxes(self, moment: int = 0) -> dict[str, Bbox]:
        """Each label's box in display pixels, as drawn (its background box included)."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        renderer = FigureCanvasAgg(self.fig).get_renderer()
        return {k: _label_box(t, renderer) for k, t in self.labels[moment].items()}


STACKED_SCALE = 0.6  # an object resting on another: drawn at this share of the smaller footprint


def object_label(world, obj, held_by: Sequence[str], on: str | None = None) -> str:
    """'knife\\nz 0.13 m, held by Ada'; 'red_block\\nz 0.08 m, on blue_block'."""
    names = [world.agents[a].name or a for a in held_by if a in world.agents] or list(held_by)
    held = f", held by {' and '.join(names)}" if names else ""
    rests = f", on {on}" if on else ""
    return f"{obj.id}\nz {float(obj.pose[2]):.2f} m{rests}{held}"


def _footprint(obj, under) -> tuple[float, float]:
    """The size drawn from above: the object's own, or inside the one it rests on."""
    sx, sy = max(obj.size[0], 0.02), max(obj.size[1], 0.02)
    if under is None:
        return sx, sy
    return (STACKED_SCALE * min(sx, max(under.size[0], 0.02)), STACKED_SCALE * min(sy, max(under.size[1], 0.02)))


def _limits(worlds) -> tuple[float, float, float, float]:
    points = [o.pose[:2] for w in worlds for o in w.objects.values()] + \
             [a.pose[:2] for w in worlds for a in w.agents.values()]
    xs = [p[0] for p in points] or [0.0, 1.0]
    ys = [p[1] for p in points] or [-0.5, 0.5]
    pad = 0.15
    return min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad


def _fill_box(ax: plt.Axes, limits, box_px: tuple[float, float]) -> None:
    """Equal scale on both axes, the limits centred, filling the axes box."""
    x0, x1, y0, y1 = limits
    scale = min(box_px[0] / (x1 - x0), box_px[1] / (y1 - y0))
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    ax.set_xlim(cx - box_px[0] / scale / 2, cx + box_px[0] / scale / 2)
    ax.set_ylim(cy - box_px[1] / scale / 2, cy + box_px[1] / scale / 2)


def _draw_moment(ax: plt.Axes, world, title: str) -> tuple[dict[str, tuple[float, float]], dict[str, object]]:
    ax.set_facecolor(TABLE_COLOUR)
    ax.set_xlabel("x (m), forward from the robot")
    ax.set_ylabel("y (m), to the robot's left")
    held = holders(world)
    anchors: list[tuple[str, tuple[float, float], str]] = []
    for agent in sorted(world.agents.values(), key=lambda a: a.id):
        x, y = agent.pose[:2]
        ax.add_patch(Circle((x, y), 0.06, fill=False, lw=3, edgecolor=AGENT_COLOURS.get(agent.kind, "k"), zorder=2))
        what = "gripper" if agent.kind == "robot" else "hand"
        anchors.append((agent.id, (float(x), float(y)), f"{agent.name} ({agent.id}) {what}\nz {float(agent.pose[2]):.2f} m"))
    centres: dict[str, tuple[float, float]] = {}
    obstacles = []
    from engine.cli.relations_view import stacked

    resting_on = dict(stacked(world.objects))  # upper -> the object under it
    for obj in sorted(world.objects.values(), key=lambda o: (float(o.pose[2]), o.id)):  # seen from above: higher on top
        x, y = obj.pose[:2]
        under = world.objects.get(resting_on.get(obj.id, ""))
        sx, sy = _footprint(obj, under)
        by = held.get(obj.id, [])
        edge = AGENT_COLOURS.get(world.agents[by[0]].kind, "k") if by and by[0] in world.agents else "k"
        box = Rectangle((x - sx / 2, y - sy / 2), sx, sy, facecolor=object_colour(obj.colour), edgecolor=edge,
                        lw=3.0 if by else 0.8, zorder=3 + min(float(obj.pose[2]), 1.0))
        ax.add_patch(box)
        obstacles.append(box)
        centres[obj.id] = (float(x), float(y))
        anchors.append((obj.id, (float(x), float(y)), object_label(world, obj, by, resting_on.get(obj.id))))
    ax.set_title(title or "scene from above")
    ax.set_aspect("equal", adjustable="box")
    return centres, place_labels(ax, anchors, obstacles)


def _label_box(label, renderer) -> Bbox:
    """The label's text box, with its background patch when it has one (not its leader line)."""
    label.update_positions(renderer)
    box = Text.get_window_extent(label, renderer)
    patch = label.get_bbox_patch()
    if patch is not None:
        label.update_bbox_position_size(renderer)
        box = Bbox.union([box, patch.get_window_extent(renderer)])
    return box


def place_labels(ax: plt.Axes, anchors, obstacles=()) -> dict[str, object]:
    """Put each label at the first offset where it overlaps no label, object or edge of the axes."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    taken = [p.get_window_extent(renderer).padded(2) for p in obstacles]
    frame = ax.get_window_extent(renderer)
    labels = {}
    for key, xy, text in anchors:
        chosen = None
        for dx, dy in OFFSETS:
            label = ax.annotate(text, xy, xytext=(dx, dy), textcoords="offset points", ha="center", va="center",
                                fontsize=8, zorder=6, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8))
            box = _label_box(label, renderer).padded(2)
            inside = frame.x0 <= box.x0 and box.x1 <= frame.x1 and frame.y0 <= box.y0 and box.y1 <= frame.y1
            if inside and not any(box.overlaps(t) for t in taken):
                chosen = (label, box, dx, dy)
                break
            label.remove()
        if chosen is None:  # no free place: the last offset, overlapping rather than lost
            dx, dy = OFFSETS[-1]
            label = ax.annotate(text, xy, xytext=(dx, dy), textcoords="offset points", ha="center", va="center",
                                fontsize=8, zorder=6)
            chosen = (label, _label_box(label, renderer), dx, dy)
        label, box, dx, dy = chosen
        if (dx * dx + dy * dy) ** 0.5 > LEADER_FROM_PT:
            label.remove()
            label = ax.annotate(text, xy, xytext=(dx, dy), textcoords="offset points", ha="center", va="center",
                                fontsize=8, zorder=6, bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.8),
                                arrowprops=dict(arrowstyle="-", lw=0.8, color="#333333", shrinkA=0, shrinkB=7))
        taken.append(box)
        labels[key] = label
    return labels


def draw_scene(world, title: str = "") -> ScenePicture:
    """Top-down view of an `engine.world.World` (scene frame: x forward from the robot, y left)."""
    fig = figure()
    ax = fig.add_axes((0.08, 0.08, 0.88, 0.84))
    _fill_box(ax, _limits([world]), (0.88 * SIZE_PX[0], 0.84 * SIZE_PX[1]))
    centres, labels = _draw_moment(ax, world, title)
    return ScenePicture(fig, [ax], [centres], [labels])


def draw_strip(moments: Sequence[tuple[int, object]], title: str = "") -> ScenePicture:
    """Several moments (seq, world) side by side, on one scale."""
    n = len(moments)
    size = (PANEL_PX[0] * n, PANEL_PX[1])
    fig = figure(size)
    limits = _limits([w for _, w in moments])
    axes, centres, labels = [], [], []
    for i, (seq, world) in enumerate(moments):
        left = (i + 0.14) / n
        ax = fig.add_axes((left, 0.08, 0.8 / n, 0.82))
        _fill_box(ax, limits, (0.8 * PANEL_PX[0], 0.82 * PANEL_PX[1]))
        c, l = _draw_moment(ax, world, f"seq {seq}")
        axes.append(ax)
        centres.append(c)
        labels.append(l)
    if title:
        fig.suptitle(title)
    return ScenePicture(fig, axes, centres, labels, size)


# --- from the journal ----------------------------------------------------------------------
def worlds_at(entries, metadata: Mapping[str, str], seqs: Sequence[int]) -> list:
    """The `world` projection after each of `seqs` (ascending or not), folded in one pass."""
    from engine import subsystems, world

    registry = subsystems.reading()
    state = registry.initial()
    wanted = sorted(set(seqs))
    found: dict[int, object] = {}
    i = 0
    for seq in wanted:
        chunk = []
        while i < len(entries) and entries[i].seq <= seq:
            chunk.append((entries[i].seq, entries[i].time_ns, entries[i].record))
            i += 1
        state = registry.fold(state, chunk)
        found[seq] = state.world
    return [found[s] for s in seqs]


def scene_at(entries, metadata: Mapping[str, str], at: int | None):
    from engine import app, world
    from engine.cli.reading import tracked

    state = app.fold_entries(tracked(entries, "folding"), at)
    return state.world


def strip_seqs(entries, count: int) -> list[int]:
    """`count` moments spread evenly over the journal, from the first percepts to the end."""
    from schemas import inputs

    seqs = [e.seq for e in entries]
    first = next((i for i, e in enumerate(entries) if e.is_input and isinstance(e.record.body, inputs.Percepts)), 0)
    seqs = seqs[first:]
    if count <= 1 or len(seqs) <= 1:
        return seqs[-1:]
    return sorted({seqs[round(k * (len(seqs) - 1) / (count - 1))] for k in range(count)})


def plot_scene(entries, metadata: Mapping[str, str], out: Path, at: int | None = None) -> ScenePicture:
    w = scene_at(entries, metadata, at)
    last = max((e.seq for e in entries if at is None or e.seq <= at), default=0)
    picture = draw_scene(w, f"scene {metadata.get('scene', '')} at seq {last}".replace("  ", " "))
    save(picture.fig, out)
    return picture


def plot_strip(entries, metadata: Mapping[str, str], out: Path, seqs: Sequence[int]) -> ScenePicture:
    moments = list(zip(seqs, worlds_at(entries, metadata, seqs)))
    picture = draw_strip(moments, f"scene {metadata.get('scene', '')} over time".replace("  ", " "))
    save(picture.fig, out)
    return picture
