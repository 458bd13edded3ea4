"""Semantic network: ontology nodes, weighted links, spreading activation with energy, decay with delay."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Mapping, Sequence

import numpy as np
import scipy.sparse as sp

from engine.contexts import ontology
from schemas.contexts import NetworkState

Percepts = Mapping[str, float] | Iterable[str]


@dataclass(frozen=True, eq=False)
class Network:
    """The static, predefined semantic network compiled for fast spreading (not learning state)."""

    names: tuple[str, ...]
    kinds: tuple[str, ...]
    energy: np.ndarray  # int, read-only; hops activation may still travel after entering a node
    spread_matrix: sp.csr_matrix  # row = target, column = source, value = link weight
    out_ptr: np.ndarray  # CSC of spread_matrix: links out of source s are out_ptr[s]:out_ptr[s + 1]
    out_target: np.ndarray
    out_weight: np.ndarray
    index: Mapping[str, int]  # node name -> position in activation vectors
    up: Mapping[str, tuple[str, ...]]  # node -> nodes it is_a / has (followed for feature checks)
    tags: Mapping[str, str]  # RFID tag -> node name
    delay_ns: int
    half_life_ns: int
    floor: float

    def ancestors(self, node: str) -> tuple[str, ...]:
        """Every node reachable from `node` over is_a / has links, sorted."""
        seen: set[str] = set()
        stack = [node]
        while stack:
            for parent in self.up.get(stack.pop(), ()):
                if parent not in seen:
                    seen.add(parent)
                    stack.append(parent)
        return tuple(sorted(seen))

    def has_feature(self, node: str, feature: str) -> bool:
        """Whether `node` is, or inherits, `feature` (e.g. Stone1 -> Graspable)."""
        return node == feature or feature in self.ancestors(node)


def load_network(path: str | Path | None = None) -> Network:
    """Load and compile an ontology TOML file (see ontology/rubble.toml for the format)."""
    data = ontology.read(path)
    dyn = data.get("dynamics", {})
    nodes = sorted(data["nodes"], key=lambda n: n["name"])
    energy = {n["name"]: int(n.get("energy", 1)) for n in nodes}
    kinds = {n["name"]: n.get("kind", "category") for n in nodes}
    tags = {n["tag"]: n["name"] for n in nodes if "tag" in n}
    edges = [
        (link["from"], link["to"], float(link["weight"]), float(link.get("back", link["weight"])), link.get("rel", "is_a"))
        for link in data.get("links", [])
    ]
    return build_network(
        energy, edges, kinds=kinds, tags=tags,
        delay_ns=int(dyn.get("delay_ns", 600_000_000)),
        half_life_ns=int(dyn.get("half_life_ns", 400_000_000)),
        floor=float(dyn.get("floor", 0.01)),
    )


def build_network(
    energy: Mapping[str, int],
    edges: Sequence[tuple[str, str, float, float, str]],
    *,
    kinds: Mapping[str, str] | None = None,
    tags: Mapping[str, str] | None = None,
    delay_ns: int = 600_000_000,
    half_life_ns: int = 400_000_000,
    floor: float = 0.01,
) -> Network:
    """Compile nodes (name -> energy) and edges (from, to, weight, back, rel) into a Network."""
    names = tuple(sorted(energy))
    index = {n: i for i, n in enumerate(names)}
    rows, cols, vals = [], [], []
    up: dict[str, list[str]] = {}
    for src, dst, w, back, _rel in edges:
        if src not in index or dst not in index:
            raise ValueError(f"link {src!r} -> {dst!r} names an unknown node")
        if w > 0:
            rows.append(index[dst]); cols.append(index[src]); vals.append(w)
        if back > 0:
            rows.append(index[src]); cols.append(index[dst]); vals.append(back)
        up.setdefault(src, []).append(dst)
    n = len(names)
    matrix = sp.csr_matrix((np.asarray(vals, float), (np.asarray(rows, np.int64), np.asarray(cols, np.int64))), shape=(n, n))
    matrix.sum_duplicates()
    e = np.asarray([int(energy[name]) for name in names], dtype=np.int64)
    e.flags.writeable = False
    kinds = kinds or {}
    csc = matrix.tocsc()
    csc.sort_indices()
    arrays = [csc.indptr.astype(np.int64), csc.indices.astype(np.int64), csc.data.astype(float)]
    for a in arrays:
        a.flags.writeable = False
    return Network(
        names=names,
        index=index,
        out_ptr=arrays[0],
        out_target=arrays[1],
        out_weight=arrays[2],
        kinds=tuple(kinds.get(name, "category") for name in names),
        energy=e,
        spread_matrix=matrix,
        up={k: tuple(sorted(v)) for k, v in sorted(up.items())},
        tags=dict(sorted((tags or {}).items())),
        delay_ns=delay_ns,
        half_life_ns=half_life_ns,
        floor=floor,
    )


def initial_state(net: Network, time_ns: int = 0) -> NetworkState:
    """A fresh network with nothing activated."""
    return NetworkState(time_ns=time_ns)


def dense_activation(net: Network, state: NetworkState) -> np.ndarray:
    """Activation of every node, in network order."""
    out = np.zeros(len(net.names))
    out[list(state.nodes)] = state.activation
    return out


def source_vector(net: Network, percepts: Percepts) -> np.ndarray:
    """Direct activation of the perceived nodes (strength in [0, 1]; a bare name counts 1.0)."""
    index = net.index
    vec = np.zeros(len(net.names))
    items = sorted(percepts.items()) if isinstance(percepts, Mapping) else [(p, 1.0) for p in sorted(set(percepts))]
    for name, strength in items:
        node = net.tags.get(name, name)
        if node not in index:
            raise KeyError(f"percept {name!r} is not a node or tag of the network")
        i = index[node]
        vec[i] = max(vec[i], min(1.0, max(0.0, float(strength))))
    return vec


def spread(net: Network, sources: np.ndarray) -> np.ndarray:
    """Spread source activation over the links; each source reaches as far as its energy allows.

    Activation moving over a link is multiplied by the link's weight; the remaining budget after
    entering node j is min(budget - 1, energy[j]), so a low-energy node (a feature) stops the
    spread. Contributions from several paths add up and the result is clipped to [0, 1].
    Only the links out of the current frontier are touched, so a percept costs what it reaches.
    """
    energy = net.energy
    total = sources.astype(float, copy=True)
    node = np.nonzero(sources)[0]
    budget = energy[node]
    value = sources[node]
    keep = budget > 0
    node, budget, value = node[keep], budget[keep], value[keep]
    width = int(energy.max()) + 1 if energy.size else 1
    while node.size:
        starts, ends = net.out_ptr[node], net.out_ptr[node + 1]
        counts = ends - starts
        if not counts.any():
            break
        # positions of every outgoing link of every frontier entry, without a Python loop
        offsets = np.arange(int(counts.sum())) - np.repeat(np.cumsum(counts) - counts, counts)
        links = np.repeat(starts, counts) + offsets
        target = net.out_target[links]
        contrib = np.repeat(value, counts) * net.out_weight[links]
        np.add.at(total, target, contrib)
        nb = np.minimum(np.repeat(budget, counts) - 1, energy[target])
        go = nb > 0
        if not go.any():
            break
        # merge entries that reach the same node with the same budget
        key = target[go] * width + nb[go]
        uniq, inverse = np.unique(key, return_inverse=True)
        value = np.bincount(inverse, weights=contrib[go], minlength=uniq.size)
        node, budget = uniq // width, uniq % width
    return np.clip(total, 0.0, 1.0)


def spread_dense(net: Network, sources: np.ndarray) -> np.ndarray:
    """Reference implementation of `spread` by whole-network sparse mat-vecs (for tests)."""
    energy = net.energy
    bmax = int(energy.max()) if energy.size else 0
    total = sources.astype(float, copy=True)
    frontier = np.zeros((bmax + 1, sources.size))
    active = np.nonzero(sources)[0]
    frontier[energy[active], active] = sources[active]
    cols = np.arange(sources.size)
    for _hop in range(bmax):
        if not frontier[1:].any():
            break
        moved = net.spread_matrix @ frontier[1:].T  # column b-1: what budget-b activation delivers
        nxt = np.zeros_like(frontier)
        for b in range(1, bmax + 1):
            contrib = moved[:, b - 1]
            total += contrib
            np.add.at(nxt, (np.minimum(b - 1, energy), cols), contrib)
        nxt[0] = 0.0
        frontier = nxt
    return np.clip(total, 0.0, 1.0)


def activate(net: Network, state: NetworkState, percepts: Percepts, time_ns: int) -> NetworkState:
    """Advance the network to `time_ns` given this reading's percepts (pure)."""
    if time_ns < state.time_ns:
        raise ValueError("time must not run backwards")
    incoming = spread(net, source_vector(net, percepts))
    old_idx = np.asarray(state.nodes, dtype=np.int64)
    cand = np.union1d(old_idx, np.nonzero(incoming)[0])
    old = np.zeros(cand.size)
    refreshed = np.full(cand.size, time_ns, dtype=np.int64)
    pos = np.searchsorted(cand, old_idx)
    old[pos] = state.activation
    refreshed[pos] = state.refreshed_ns
    inc = incoming[cand]
    # A node that receives activation follows it; one that receives none (its object was not read)
    # holds for delay_ns after its last refresh and then decays, so one missed reading changes nothing.
    fresh = inc >= net.floor
    decay_from = np.maximum(state.time_ns, refreshed + net.delay_ns)
    dt = np.maximum(0, time_ns - decay_from).astype(float)
    decayed = old * np.power(0.5, dt / float(net.half_life_ns))
    new = np.clip(np.where(fresh, inc, np.maximum(inc, decayed)), 0.0, 1.0)
    refreshed = np.where(fresh, time_ns, refreshed)
    on = new >= net.floor
    return NetworkState(time_ns=time_ns, nodes=tuple(cand[on].tolist()), activation=tuple(new[on].tolist()),
                        refreshed_ns=tuple(refreshed[on].tolist()))


def activation_of(net: Network, state: NetworkState) -> dict[str, float]:
    """Activated node name -> activation, in name order."""
    return {net.names[i]: a for i, a in zip(state.nodes, state.activation)}
