"""`teachbus plot LOG --what scene|plan|network|relations --out FILE.png [--at SEQ[,SEQ...] | --strip N]`.

Every picture is drawn from the journal alone, and a session without what is asked says so:
* scene (`engine.cli.plot_scene`): the table seen from above at a sequence number, or as a
  time strip of several (`--at SEQ,SEQ,...`, `--strip N`); heights, who holds what, labels
  that never overlap.
* plan: the partial-order plan the session's task learner learned (seed 002) as a graph, its
  ordering constraints as arrows towards "done" (`plan_from_journal`, `draw_plan`).
* network (`engine.cli.plot_network`): the session's node activations and the contexts it
  learned (seed 001).
* relations (`engine.cli.plot_relations`): the relations the session's task learner observed,
  against the relation models (seed 002).

Matplotlib with the Agg backend (`engine.cli.plot_base`); a single picture is `SIZE_PX` pixels at `DPI`.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any, Mapping, Sequence

import matplotlib.pyplot as plt

from engine.cli.plot_base import DPI, SIZE_PX, figure, object_colour, save, single_axes, texts  # noqa: F401
from engine.cli.plot_network import draw_network, network_series_from_journal  # noqa: F401
from engine.cli.plot_scene import (STRIP_MAX, ScenePicture, draw_scene, draw_strip, plot_scene,  # noqa: F401
                                   plot_strip, scene_at, strip_seqs, worlds_at)
from engine.cli.reading import UserError

_figure = single_axes
_save = save


# --- plan --------------------------------------------------------------------------------
def plan_graph(plan) -> dict[str, Any]:
    """A `schemas.tasks.Plan` as {"nodes": [{"id", "label"}], "edges": [[before, after]]}."""
    from engine.transparency.plans import SINK

    nodes = [{"id": a.object, "label": a.name + "".join(f"\n{r}" for r in a.objectives)} for a in plan.actions]
    nodes.append({"id": SINK, "label": SINK})
    edges = {(child, node) for node, children in plan.tree for child in children}
    edges |= {tuple(c) for c in plan.constraints}
    return {"nodes": nodes, "edges": sorted([list(e) for e in edges])}


def plan_from_journal(entries) -> dict[str, Any] | None:
    """The plan the session's task learner learned last (the `plan` of its last
    `task_demonstration_ended`), as nodes and edges, with each action's objectives as the
    clarifications after it left them (`task_goal_clarified`: the objectives of the edited
    object's move `after` the edit); None if there is none. Its "title" says which task, from
    how many demonstrations, and how many clarifications."""
    from schemas import events

    found, task, demonstrations, clarified = None, "", 0, []
    for e in entries:
        r = e.record
        if isinstance(r, events.TaskDemonstrationEnded) and r.plan is not None and r.plan.actions:
            found, task, demonstrations, clarified = plan_graph(r.plan), r.task, r.demonstrations, []
        elif isinstance(r, events.TaskGoalClarified) and found is not None and r.task == task:
            clarified.append(r)
    if found is None:
        return None
    for edit in clarified:
        for node in found["nodes"]:
            if isinstance(node, dict) and node.get("id") == edit.object:
                node["label"] = f"Move({edit.object})" + "".join(f"\n{o}" for o in edit.after)
    shown = f" after {len(clarified)} clarification{'s' if len(clarified) != 1 else ''}" if clarified else ""
    plural = "s" if demonstrations != 1 else ""
    found["title"] = f"plan learned for {task or 'the task'} from {demonstrations} demonstration{plural}{shown}"
    return found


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


# --- command -----------------------------------------------------------------------------
def parse_moments(at) -> list[int] | None:
    """`--at`: None, a sequence number, or several as "SEQ,SEQ,..." (a time strip)."""
    if at is None:
        return None
    if isinstance(at, int):
        return [at]
    try:
        seqs = [int(part) for part in str(at).split(",") if part.strip()]
    except ValueError:
        raise UserError(f"--at takes sequence numbers, one or several as SEQ,SEQ,...: not {at!r}") from None
    if not seqs or any(s < 0 for s in seqs):
        raise UserError(f"--at takes sequence numbers (0 or more): not {at!r}")
    return seqs


def check_out(out: Path) -> None:
    """`--out`: a file to write in a directory that exists (a typo in the directory is not
    made into a new directory)."""
    if out.is_dir():
        raise UserError(f"--out {out} is a directory: give the PNG file to write, e.g. --out {out / 'scene.png'}")
    if not out.parent.is_dir():
        raise UserError(f"--out {out}: there is no directory {out.parent}: create it first, or write elsewhere")


def run(args: argparse.Namespace) -> int:
    from engine.cli import reading

    check_out(Path(args.out))
    read = reading.read(args.log)
    what = args.what
    if what == "scene":
        _plot_scene(args, read)
    elif what == "plan":
        graph = plan_from_journal(read.entries)
        if graph is None:
            raise UserError(f"{args.log} holds no learned plan: its session taught no task by demonstration "
                            "(a seed 002 task learner journals one; see tests/sessions/cleanup.txt)")
        fig, _ = draw_plan(graph, graph.get("title", "partial-order plan"))
        save(fig, args.out)
    elif what == "network":
        from engine.cli import plot_network

        network = plot_network.network_from_journal(read.entries)
        if network is None:
            raise UserError(f"{args.log} holds no learned network: its session journaled no network activation "
                            "and learned no contexts (a seed 001 session does; see tests/sessions/rubble.txt)")
        save(plot_network.draw_network(network), args.out)
    elif what == "relations":
        from engine.cli import plot_relations

        observed = plot_relations.relations_from_journal(read.entries, read.metadata)
        if observed is None:
            raise UserError(f"{args.log} holds no relations: its session has no task learning, so no relation "
                            "was observed (a seed 002 task learner observes them; see tests/sessions/cleanup.txt)")
        save(plot_relations.draw_relations(observed, f"relations observed in {Path(args.log).name}"), args.out)
    else:
        raise UserError(f"unknown picture {what!r}: scene, plan, network or relations")
    print(f"wrote {args.out}")
    return 0


def _plot_scene(args: argparse.Namespace, read) -> None:
    if not any(e.is_input for e in read.entries):
        raise UserError(f"{args.log} holds no inputs, so there is no scene to draw")
    last = read.entries[-1].seq
    seqs = parse_moments(getattr(args, "at", None))
    strip = getattr(args, "strip", None)
    if strip is not None:
        if seqs is not None:
            raise UserError("give --at SEQ,SEQ,... or --strip N, not both")
        if not 1 <= strip <= STRIP_MAX:
            raise UserError(f"--strip takes 1 to {STRIP_MAX} moments, not {strip}")
        seqs = strip_seqs(read.entries, strip)
    past = [s for s in seqs or [] if s > last]
    if past:
        raise UserError(f"--at {past[0]} is past the end of {args.log}: its last sequence number is {last}")
    if seqs is not None and len(seqs) > STRIP_MAX:
        raise UserError(f"--at takes at most {STRIP_MAX} moments, not {len(seqs)}")
    if seqs is None or len(seqs) == 1:
        plot_scene(read.entries, read.metadata, args.out, seqs[0] if seqs else None)
    else:
        plot_strip(read.entries, read.metadata, args.out, seqs)
