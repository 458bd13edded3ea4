"""`teachbus plot LOG --what scene|plan|network|relations --out FILE.png [--at SEQ]`.

* scene: the table seen from above at a sequence number (the folded `world` projection):
  objects as boxes in their colours with their ids, the agents' hands and the robot's
  gripper as rings.
* plan: a learned partial-order plan (seed 002) as a graph, its ordering constraints as
  arrows towards "done". Drawn from a plan given as nodes and edges (`plan_graph`); the
  journal's is the plan of its last `task_demonstration_ended` (`plan_from_journal`).
* network: the semantic network's node activations over the demonstrations of a context,
  as seed 001's figure 5 shows; from the journal's `network_activated` events when it has
  any, otherwise from `engine.contexts.experiment`'s rubble demonstrations.
* relations: a relation model's Gaussian with the samples it was fitted to, as seed 002's
  figure 9 shows `Left_Of` (`engine/transparency/relations_data`).

Matplotlib with the Agg backend; every picture is `SIZE_PX` pixels at `DPI`.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any, Mapping, Sequence

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Circle, Ellipse, Rectangle  # noqa: E402

DPI = 100
SIZE_PX = (1000, 800)  # width, height of every picture
TABLE_COLOUR = "#d8c3a0"
COLOURS = {
    "red": "#d91a1a", "green": "#1ab333", "blue": "#264ce6", "yellow": "#f2d91a", "white": "#f7f7f7",
    "black": "#1a1a1a", "silver": "#9aa0b4", "grey": "#808080", "gray": "#808080", "brown": "#8c5933",
    "orange": "#ff8c00", "purple": "#8c33b3", "pink": "#ff99bf",
}
AGENT_COLOURS = {"robot": "#ff8c00", "human": "#b35900"}
FALLBACK_COLOUR = "#999999"


def _figure() -> tuple[plt.Figure, plt.Axes]:
    fig = plt.figure(figsize=(SIZE_PX[0] / DPI, SIZE_PX[1] / DPI), dpi=DPI)
    ax = fig.add_axes((0.08, 0.08, 0.88, 0.84))
    return fig, ax


def _save(fig: plt.Figure, out: Path) -> Path:
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=DPI, format="png")  # no tight bbox: the size and the projection stay fixed
    plt.close(fig)
    return out


def object_colour(name: str) -> str:
    return COLOURS.get(name.lower(), FALLBACK_COLOUR)


# --- scene -------------------------------------------------------------------------------
class ScenePicture:
    """A drawn scene and where each object's centre landed in the image (x right, y down)."""

    def __init__(self, fig: plt.Figure, ax: plt.Axes, centres: dict[str, tuple[float, float]]) -> None:
        self.fig, self.ax, self._centres = fig, ax, centres

    def pixel(self, x: float, y: float) -> tuple[int, int]:
        """Image pixel (column, row) of scene point (x, y)."""
        px, py = self.ax.transData.transform((x, y))
        return int(round(px)), int(round(SIZE_PX[1] - py))

    def pixels(self) -> dict[str, tuple[int, int]]:
        return {oid: self.pixel(*xy) for oid, xy in self._centres.items()}


def draw_scene(world, title: str = "") -> ScenePicture:
    """Top-down view of an `engine.world.World` (scene frame: x forward from the robot, y left)."""
    fig, ax = _figure()
    ax.set_facecolor(TABLE_COLOUR)
    points = [o.pose[:2] for o in world.objects.values()] + [a.pose[:2] for a in world.agents.values()]
    xs = [p[0] for p in points] or [0.0, 1.0]
    ys = [p[1] for p in points] or [-0.5, 0.5]
    pad = 0.15
    x0, x1, y0, y1 = min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad
    # equal scale on both axes, filling the axes box
    box_w, box_h = 0.88 * SIZE_PX[0], 0.84 * SIZE_PX[1]
    scale = min(box_w / (x1 - x0), box_h / (y1 - y0))
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2
    ax.set_xlim(cx - box_w / scale / 2, cx + box_w / scale / 2)
    ax.set_ylim(cy - box_h / scale / 2, cy + box_h / scale / 2)
    ax.set_xlabel("x (m), forward from the robot")
    ax.set_ylabel("y (m), to the robot's left")
    for agent in sorted(world.agents.values(), key=lambda a: a.id):
        x, y = agent.pose[:2]
        ring = Circle((x, y), 0.06, fill=False, lw=3, edgecolor=AGENT_COLOURS.get(agent.kind, "k"), zorder=2)
        ax.add_patch(ring)
        what = "gripper" if agent.kind == "robot" else "hand"
        ax.annotate(f"{agent.name} ({agent.id}) {what}", (x, y), xytext=(0, -30), textcoords="offset points",
                    ha="center", fontsize=9, color="k", zorder=5)
    centres = {}
    for obj in sorted(world.objects.values(), key=lambda o: o.id):
        x, y = obj.pose[:2]
        sx, sy = max(obj.size[0], 0.02), max(obj.size[1], 0.02)
        ax.add_patch(Rectangle((x - sx / 2, y - sy / 2), sx, sy, facecolor=object_colour(obj.colour),
                               edgecolor="k", lw=0.8, zorder=3))
        ax.annotate(obj.id, (x, y), xytext=(0, 14), textcoords="offset points", ha="center", fontsize=9, zorder=5)
        centres[obj.id] = (float(x), float(y))
    ax.set_title(title or "scene from above")
    ax.set_aspect("equal", adjustable="box")
    return ScenePicture(fig, ax, centres)


def scene_at(entries, metadata: Mapping[str, str], at: int | None):
    from engine import app, world
    from engine.cli.reading import tracked

    state = app.fold_entries(app.settings_from_metadata(dict(metadata)), tracked(entries, "folding"), at)
    return state[world.NAME]


def plot_scene(entries, metadata: Mapping[str, str], out: Path, at: int | None = None) -> ScenePicture:
    w = scene_at(entries, metadata, at)
    last = max((e.seq for e in entries if at is None or e.seq <= at), default=0)
    picture = draw_scene(w, f"scene {metadata.get('scene', '')} at seq {last}".replace("  ", " "))
    _save(picture.fig, out)
    return picture


# --- plan --------------------------------------------------------------------------------
def plan_graph(plan) -> dict[str, Any]:
    """A `engine.transparency.plans.Plan` as {"nodes": [{"id", "label"}], "edges": [[before, after]]}."""
    from engine.transparency.plans import SINK

    nodes = [{"id": a.object, "label": a.name + "".join(f"\n{r}" for r in a.objectives)} for a in plan.actions]
    nodes.append({"id": SINK, "label": SINK})
    edges = {(child, node) for node, children in plan.tree for child in children}
    edges |= {tuple(c) for c in plan.constraints}
    return {"nodes": nodes, "edges": sorted([list(e) for e in edges])}


def plan_from_journal(entries) -> dict[str, Any] | None:
    """The last plan a task learner journaled (the `plan` of the last `task_demonstration_ended`),
    as nodes and edges; None if there is none."""
    from schemas import events

    found = None
    for e in entries:
        r = e.record
        if isinstance(r, events.TaskDemonstrationEnded) and r.plan.strip():
            found = plan_from_text(r.plan) or found
    return found


def plan_from_text(text: str) -> dict[str, Any] | None:
    """A plan in its journaled text form (`engine.transparency.plans.plan_text`: the sink, and
    under each node, indented, the actions that precede it, each followed by its objectives as
    "· relation" lines; then "order: a < b, ..." for the ordering constraints) as the graph
    `plan_graph` makes of the `Plan` itself; None if the text holds no plan. A plan given as JSON
    nodes and edges is taken as it is."""
    from engine.transparency.plans import SINK

    try:
        given = json.loads(text)
    except ValueError:
        given = None
    if isinstance(given, dict) and "nodes" in given and "edges" in given:
        return given
    order: list[str] = []
    objectives: dict[str, list[str]] = {}
    edges: set[tuple[str, str]] = set()
    parents: list[tuple[int, str]] = []  # (depth, node) of the nodes above the current line
    for line in text.splitlines():
        body = line.strip()
        if not body:
            continue
        if body.startswith("order:"):
            for pair in body[len("order:"):].split(","):
                before, sep, after = pair.partition("<")
                if sep and before.strip() and after.strip():
                    edges.add((before.strip(), after.strip()))
            continue
        if body.startswith("·"):
            if parents:
                objectives.setdefault(parents[-1][1], []).append(body[1:].strip())
            continue
        depth = (len(line) - len(line.lstrip(" "))) // 2
        node = body[len("Move("):-1] if body.startswith("Move(") and body.endswith(")") else body
        while parents and parents[-1][0] >= depth:
            parents.pop()
        if parents:
            edges.add((node, parents[-1][1]))  # a child precedes its parent
        parents.append((depth, node))
        if node not in order:
            order.append(node)
    actions = [n for n in order if n != SINK]
    if not actions:
        return None
    nodes = [{"id": n, "label": f"Move({n})" + "".join(f"\n{o}" for o in objectives.get(n, []))} for n in actions]
    nodes.append({"id": SINK, "label": SINK})
    return {"nodes": nodes, "edges": sorted([list(e) for e in edges])}


def _layers(nodes: Sequence[str], edges: Sequence[Sequence[str]]) -> dict[str, int]:
    """Each node's column, as late as it can be: the sinks last, every node one column
    before the earliest of its successors (so few edges skip a column)."""
    succs: dict[str, set[str]] = {n: set() for n in nodes}
    for a, b in edges:
        succs.setdefault(a, set()).add(b)
        succs.setdefault(b, set())
    height: dict[str, int] = {}

    def up(n: str, trail: tuple[str, ...] = ()) -> int:
        if n in height:
            return height[n]
        if n in trail:  # a cycle: not a partial order, but draw it anyway
            return 0
        height[n] = 1 + max((up(s, trail + (n,)) for s in sorted(succs[n])), default=-1)
        return height[n]

    for n in sorted(succs):
        up(n)
    top = max(height.values(), default=0)
    return {n: top - h for n, h in height.items()}


def draw_plan(graph: Mapping[str, Any], title: str = "partial-order plan") -> tuple[plt.Figure, dict[str, tuple[float, float]]]:
    """Draw a plan given as nodes and edges; returns the figure and each node's centre."""
    fig, ax = _figure()
    ax.set_axis_off()
    nodes = [n["id"] if isinstance(n, Mapping) else str(n) for n in graph["nodes"]]
    labels = {(n["id"] if isinstance(n, Mapping) else str(n)): (n.get("label", n["id"]) if isinstance(n, Mapping) else str(n))
              for n in graph["nodes"]}
    edges = [tuple(e) for e in graph["edges"]]
    layer = _layers(nodes, edges)
    columns: dict[int, list[str]] = {}
    for n in sorted(layer, key=lambda n: (layer[n], n)):
        columns.setdefault(layer[n], []).append(n)
    width = max(columns) + 1 if columns else 1
    pos = {}
    for col, members in columns.items():
        for i, n in enumerate(members):
            pos[n] = ((col + 0.5) / width, 1 - (i + 0.5) / len(members))
    boxes = {}
    for n, (x, y) in pos.items():
        boxes[n] = ax.text(x, y, labels.get(n, n), transform=ax.transAxes, ha="center", va="center", fontsize=10, zorder=3,
                           bbox=dict(boxstyle="round,pad=0.5", facecolor="#e8f0ff" if n != "done" else "#d8f5d8", edgecolor="#334"))
    fig.canvas.draw()  # place the boxes, so that arrows can be clipped at their edges
    for a, b in edges:
        skip = abs(layer.get(b, 0) - layer.get(a, 0)) > 1
        ax.annotate("", xy=pos[b], xytext=pos[a], xycoords="axes fraction", zorder=4,
                    arrowprops=dict(arrowstyle="-|>", lw=1.5, color="#444444", mutation_scale=18,
                                    patchA=boxes[a].get_bbox_patch(), patchB=boxes[b].get_bbox_patch(),
                                    connectionstyle=f"arc3,rad={0.3 if skip else 0.0}"))
    ax.set_title(title)
    return fig, pos


# --- network -----------------------------------------------------------------------------
def network_series_from_experiment(context: str = "Find Human", demos: int = 4, seed: int = 0) -> dict[str, Any]:
    """Node activations sampled while `context` was demonstrated (seed 001's rubble goal)."""
    from engine.contexts import experiment

    taught = experiment.teach_rubble(demos, seed)
    names = list(taught.net.names)
    rows: list[np.ndarray] = []
    boundaries: list[int] = []
    for demo in taught.state.demonstrations:
        for seg in demo.segments:
            if seg.context != context:
                continue
            for nodes, values in seg.samples:
                row = np.zeros(len(names))
                row[list(nodes)] = values
                rows.append(row)
            boundaries.append(len(rows))
    matrix = np.array(rows) if rows else np.zeros((0, len(names)))
    keep = [i for i in range(len(names)) if matrix.shape[0] and matrix[:, i].max() > 0]
    return {"context": context, "nodes": [names[i] for i in keep],
            "activation": matrix[:, keep].tolist(), "demonstrations": boundaries[:-1], "source": f"experiment rubble (seed {seed})"}


def network_series_from_journal(entries) -> dict[str, Any] | None:
    """The activations journaled by the contexts subsystem (`network_activated`: the activated
    nodes as positions in the network's sorted node names), as one series over the nodes ever
    activated; None if the journal has none."""
    from engine.contexts import subsystem as contexts
    from schemas import events

    names: tuple[str, ...] | None = None
    seen: set[str] = set()
    rows: list[dict[str, float]] = []
    for e in entries:
        r = e.record
        if isinstance(r, events.NetworkActivated):
            if names is None:
                names = contexts.initial().learning.names
            net = r.network
            row = {names[i]: float(a) for i, a in zip(net.nodes, net.activation) if 0 <= i < len(names)}
            rows.append(row)
            seen.update(row)
    if not rows:
        return None
    nodes = sorted(seen)
    return {"context": "", "nodes": nodes, "activation": [[row.get(n, 0.0) for n in nodes] for row in rows],
            "demonstrations": [], "source": "journal"}


def draw_network(series: Mapping[str, Any]) -> plt.Figure:
    fig, ax = _figure()
    matrix = np.asarray(series["activation"], float)
    cmap = plt.get_cmap("tab20")
    for i, node in enumerate(series["nodes"]):
        ax.plot(np.arange(matrix.shape[0]), matrix[:, i], lw=1.4, color=cmap(i % 20), label=node)
    for b in series.get("demonstrations", []):
        ax.axvline(b - 0.5, color="k", ls="--", lw=0.8)
    ax.set_xlabel("sample (demonstrations separated by dashed lines)")
    ax.set_ylabel("activation")
    ax.set_ylim(0, max(1.05, float(matrix.max()) * 1.05 if matrix.size else 1.05))
    ax.legend(loc="upper right", fontsize=7, ncol=2)
    what = f'learning the "{series["context"]}" context' if series.get("context") else "the session"
    ax.set_title(f"Node activation levels for {what} ({series['source']})")
    return fig


# --- relations ---------------------------------------------------------------------------
def draw_relation(name: str = "Left_Of") -> plt.Figure:
    from engine.transparency import relations

    models = relations.load_models()
    model = models.get(name)
    examples = relations.load_examples()
    samples = np.array([np.subtract(ex.a, ex.b) for ex in examples.examples
                        if ex.relation == name and ex.label and ex.split == "train"])
    fig, ax = _figure()
    mean = np.asarray(model.mean)
    cov = np.asarray(model.cov)
    if model.feature == relations.DISTANCE:
        d = np.linalg.norm(samples, axis=1) if len(samples) else np.zeros(0)
        ax.hist(d, bins=30, density=True, color="#9ab", label=f"{len(d)} training samples")
        sd = float(np.sqrt(cov[0, 0]))
        xs = np.linspace(max(0.0, mean[0] - 4 * sd), mean[0] + 4 * sd, 200)
        ax.plot(xs, np.exp(-0.5 * ((xs - mean[0]) / sd) ** 2) / (sd * np.sqrt(2 * np.pi)), "r-", label="Gaussian model")
        ax.axvspan(mean[0] - models.threshold * sd, mean[0] + models.threshold * sd, color="r", alpha=0.1,
                   label=f"holds within {models.threshold:g} deviations")
        ax.set_xlabel("Relational_Distance |A - B| (m)")
    else:
        if len(samples):
            ax.scatter(samples[:, 0], samples[:, 1], s=10, color="#2a6", alpha=0.7, label=f"{len(samples)} training samples")
        c2 = cov[:2, :2]
        values, vectors = np.linalg.eigh(c2)
        angle = float(np.degrees(np.arctan2(vectors[1, 1], vectors[0, 1])))
        for k, style in ((1.0, "-"), (models.threshold, "--")):
            ax.add_patch(Ellipse(tuple(mean[:2]), 2 * k * np.sqrt(values[1]), 2 * k * np.sqrt(values[0]), angle=angle,
                                 fill=False, lw=2, ls=style, edgecolor="r", label=f"{k:g} deviation{'s' if k != 1 else ''}"))
        gx, gy = np.meshgrid(np.linspace(mean[0] - 0.4, mean[0] + 0.4, 120), np.linspace(mean[1] - 0.4, mean[1] + 0.4, 120))
        inv = np.linalg.inv(c2)
        d = np.stack([gx - mean[0], gy - mean[1]], axis=-1)
        density = np.exp(-0.5 * np.einsum("...i,ij,...j->...", d, inv, d))
        ax.contourf(gx, gy, density, levels=np.linspace(0.05, 1.0, 8), cmap="Reds", alpha=0.35)
        ax.plot(*mean[:2], "r+", ms=14, mew=2, label="mean")
        ax.set_xlabel("Relational_Position x: A - B (m)")
        ax.set_ylabel("Relational_Position y: A - B (m)")
        ax.set_aspect("equal", adjustable="datalim")
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title(f"{name}: Gaussian over {model.feature} (n = {model.n})")
    return fig


# --- command -----------------------------------------------------------------------------
def run(args: argparse.Namespace) -> int:
    from engine.cli import reading

    what = args.what
    if what == "relations":
        _save(draw_relation(getattr(args, "relation", None) or "Left_Of"), args.out)
    elif what == "network":
        read = reading.read(args.log) if args.log is not None and Path(args.log).exists() else None
        series = network_series_from_journal(read.entries) if read is not None else None
        _save(draw_network(series or network_series_from_experiment()), args.out)
    else:
        read = reading.read(args.log)
        if what == "scene":
            if not any(e.is_input for e in read.entries):
                raise reading.UserError(f"{args.log} holds no inputs, so there is no scene to draw")
            plot_scene(read.entries, read.metadata, args.out, args.at)
        elif what == "plan":
            graph = plan_from_journal(read.entries)
            if graph is None:
                raise reading.UserError(f"{args.log} holds no learned plan (a seed 002 task learner journals one)")
            fig, _ = draw_plan(graph)
            _save(fig, args.out)
        else:
            raise reading.UserError(f"unknown picture {what!r}")
    print(f"wrote {args.out}")
    return 0
