"""`teachbus plot LOG --what network`: the semantic network this session learned (seed 001).

Read from the journal only: the activation of each node at every RFID read-out
(`network_activated`), with the demonstrations and the contexts taught marked where they
began (`demonstration_started`, `context_demonstrated`), as seed 001's figure 5 shows; and
the network learned from them (the last `contexts_learned`): each context's kept nodes and
their weights, and each learned goal as its contexts in order. A session with neither has no
network, and says so (`network_from_journal` is None).
"""

from __future__ import annotations

from typing import Any, Mapping

import matplotlib.pyplot as plt
import numpy as np

from engine.cli.plot_base import figure


def network_series_from_journal(entries) -> dict[str, Any] | None:
    """The journaled activations as one series over the nodes ever activated, with where each
    demonstration and context began (as sample indices); None if the journal has none."""
    from engine.contexts.projection import node_name
    from schemas import events

    names: tuple[str, ...] = ()  # as the journal names the nodes (`network_activated.names`)
    seen: set[str] = set()
    rows: list[dict[str, float]] = []
    marks: list[tuple[int, str]] = []
    demonstrations: list[int] = []
    for e in entries:
        r = e.record
        if isinstance(r, events.GoalSelected):
            names = r.names or names
        elif isinstance(r, events.NetworkActivated):
            names = r.names or names
            net = r.network
            row = {node_name(names, i): float(a) for i, a in zip(net.nodes, net.activation)}
            rows.append(row)
            seen.update(row)
        elif isinstance(r, events.DemonstrationStarted):
            demonstrations.append(len(rows))
            marks.append((len(rows), f"demonstration {r.number}" if r.number else "demonstration"))
        elif isinstance(r, events.ContextDemonstrated) and r.context:
            marks.append((len(rows), r.context))
    if not rows:
        return None
    nodes = sorted(seen)
    return {"context": "", "nodes": nodes, "activation": [[row.get(n, 0.0) for n in nodes] for row in rows],
            "demonstrations": demonstrations[1:],  # where the second, third, ... began
            "marks": marks, "source": "journal"}


def learned_network_from_journal(entries) -> dict[str, Any] | None:
    """The network the last `contexts_learned` recorded: contexts (action, object of attention,
    kept nodes and weights) and goals as context sequences; None if nothing was learned."""
    from schemas import events

    last = None
    for e in entries:
        if isinstance(e.record, events.ContextsLearned) and e.record.learned:
            last = (e.seq, e.record)
    if last is None:
        return None
    seq, r = last
    contexts = [{"name": c.name, "action": c.action, "attention": c.attention or "", "demonstrations": c.demonstrations,
                 "kept": [[n, float(w)] for n, w in c.kept], "disconnected": list(c.disconnected)} for c in r.learned]
    return {"seq": seq, "contexts": contexts, "goals": [{"name": g.name, "contexts": list(g.contexts)} for g in r.sequences]}


def network_from_journal(entries) -> dict[str, Any] | None:
    series = network_series_from_journal(entries)
    learned = learned_network_from_journal(entries)
    if series is None and learned is None:
        return None
    return {"series": series, "learned": learned}


def weight_table(learned: Mapping[str, Any]) -> tuple[list[str], list[str], np.ndarray]:
    """(nodes, contexts, weights[node, context]) of a learned network; 0 where a node is not kept."""
    contexts = [c["name"] for c in learned["contexts"]]
    nodes = sorted({n for c in learned["contexts"] for n, _ in c["kept"]})
    weights = np.zeros((len(nodes), len(contexts)))
    for j, c in enumerate(learned["contexts"]):
        for n, w in c["kept"]:
            weights[nodes.index(n), j] = w
    return nodes, contexts, weights


def draw_activation(ax: plt.Axes, series: Mapping[str, Any] | None) -> None:
    if series is None:
        ax.set_axis_off()
        ax.text(0.5, 0.5, "no activations journaled", ha="center", va="center", transform=ax.transAxes)
        return
    matrix = np.asarray(series["activation"], float)
    cmap = plt.get_cmap("tab20")
    for i, node in enumerate(series["nodes"]):
        ax.plot(np.arange(matrix.shape[0]), matrix[:, i], lw=1.2, color=cmap(i % 20), label=node)
    top = max(1.05, float(matrix.max()) * 1.05 if matrix.size else 1.05)
    for b in series.get("demonstrations", []):
        ax.axvline(b - 0.5, color="k", ls="--", lw=0.8)
    for k, (at, label) in enumerate(m for m in series.get("marks", []) if not m[1].startswith("demonstration")):
        ax.annotate(label, (at, top), xytext=(2, -10 - 10 * (k % 3)), textcoords="offset points", fontsize=7,
                    rotation=0, ha="left", va="top", color="#333333")
        ax.axvline(at - 0.5, color="#888888", ls=":", lw=0.6)
    ax.set_ylim(0, top)
    ax.set_xlabel("RFID read-out (demonstrations separated by dashed lines, contexts by dotted ones)")
    ax.set_ylabel("activation")
    ax.legend(loc="upper right", fontsize=6, ncol=3)
    ax.set_title("Node activation levels over the session")


def draw_learned(ax: plt.Axes, learned: Mapping[str, Any] | None) -> None:
    if learned is None:
        ax.set_axis_off()
        ax.text(0.5, 0.5, "no contexts learned in this session", ha="center", va="center", transform=ax.transAxes)
        return
    nodes, contexts, weights = weight_table(learned)
    ax.imshow(weights.T, aspect="auto", cmap="Greens", vmin=0.0, vmax=max(float(weights.max()), 1e-9))
    actions = {c["name"]: c["action"] for c in learned["contexts"]}
    ax.set_yticks(range(len(contexts)), [f"{c}\n({actions[c]})" for c in contexts], fontsize=8)
    ax.set_xticks(range(len(nodes)), nodes, rotation=60, ha="right", fontsize=7)
    for j in range(len(contexts)):
        for i in range(len(nodes)):
            if weights[i, j] > 0:
                ax.text(i, j, f"{weights[i, j]:.2f}", ha="center", va="center", fontsize=6)
    goals = "; ".join(f"{g['name']} = {' > '.join(g['contexts'])}" for g in learned["goals"]) or "no goals"
    ax.set_title(f"Learned contexts: kept nodes and weights (seq {learned['seq']})\n{goals}", fontsize=9)


def draw_network(network: Mapping[str, Any]) -> plt.Figure:
    """The session's activations above, its learned contexts below."""
    fig = figure()
    top = fig.add_axes((0.08, 0.58, 0.88, 0.36))
    bottom = fig.add_axes((0.2, 0.14, 0.76, 0.32))
    draw_activation(top, network.get("series"))
    draw_learned(bottom, network.get("learned"))
    return fig
