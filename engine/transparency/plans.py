"""Partial-order plans of Move(<object>) actions (section 5.3, appendix B).

Learning (Algorithms 5.2, 5.3): a demonstration is the list of transitions "a precedes b"
for every pair of its actions in order (most common subsequence); a transition kept in
every demonstration is an ordering constraint; FindStructure links the constraints into
a tree under the sink node ("done"), a child preceding its parent. Linearisation
(Algorithm 5.1) runs a stack from the leaf actions, most recent child first, queueing a
follower at the bottom until all its predecessors are done. It walks the full set of
consistent constraints, not only the tree, so every constraint holds even where the tree
(which keeps one parent per node) drops one.
"""

from __future__ import annotations

from collections import deque
from typing import Callable, Mapping, Sequence

import numpy as np

from engine.transparency.relations import Relation
from schemas.tasks import Plan, PlanAction  # noqa: F401 - the plan's values, which the journal carries

SINK = "done"


def _ordered_unique(demo: Sequence[str]) -> list[str]:
    # An object moved twice in one demonstration (against the one-move rule) counts at its
    # last move, the one whose objectives the action keeps.
    last = {a: i for i, a in enumerate(demo)}
    return sorted(last, key=last.__getitem__)


def transitions(demo: Sequence[str]) -> frozenset[tuple[str, str]]:
    """All (preceding, following) pairs of one demonstration."""
    d = _ordered_unique(demo)
    return frozenset((d[i], d[j]) for i in range(len(d)) for j in range(i + 1, len(d)))


def consistent_constraints(demos: Sequence[Sequence[str]], actions: Sequence[str]) -> tuple[tuple[str, str], ...]:
    """Transitions between `actions` that occur in every demonstration (Algorithm 5.2)."""
    if not demos:
        return ()
    keep = set(actions)
    common = frozenset.intersection(*(transitions(d) for d in demos))
    return tuple(sorted(t for t in common if t[0] in keep and t[1] in keep))


def potential_parents(constraints: Sequence[tuple[str, str]], actions: Sequence[str]) -> dict[str, set[str]]:
    """Child → every node it precedes, the sink included (the map of Algorithm 5.2)."""
    parents = {a: {SINK} for a in sorted(actions)}
    for before, after in constraints:
        parents[before].add(after)
    return parents


def find_structure(parents: Mapping[str, set[str]]) -> dict[str, tuple[str, ...]]:
    """Link children under the node whose removal leaves them parentless (Algorithm 5.3)."""
    data = {k: set(v) for k, v in sorted(parents.items())}
    tree: dict[str, list[str]] = {SINK: []}

    def visit(node: str) -> None:
        for remaining in data.values():
            remaining.discard(node)
        for child in sorted(k for k, v in data.items() if not v):
            tree[node].append(child)
            tree.setdefault(child, [])
            del data[child]
        for child in tree[node]:
            visit(child)

    visit(SINK)
    for leftover in sorted(data):  # a cycle cannot arise from consistent transitions
        tree[SINK].append(leftover)
        tree.setdefault(leftover, [])
    return {k: tuple(v) for k, v in sorted(tree.items())}


def learn_plan(demos: Sequence[Sequence[str]], objectives: Mapping[str, Sequence[Relation]]) -> Plan:
    """The plan over the actions in `objectives` (object → merged objectives) from demos' orders."""
    actions = sorted(objectives)
    constraints = consistent_constraints(demos, actions)
    tree = find_structure(potential_parents(constraints, actions))
    return Plan(
        actions=tuple(PlanAction(a, tuple(sorted(set(objectives[a])))) for a in actions),
        constraints=constraints,
        tree=tuple(tree.items()),
    )


def linearise(plan: Plan, rng: np.random.Generator | None = None) -> tuple[str, ...]:
    """One linearisation (Algorithm 5.1): objects in an order that meets every constraint."""
    objs = [a.object for a in plan.actions]
    preds: dict[str, set[str]] = {o: set() for o in objs}
    succs: dict[str, list[str]] = {o: [] for o in objs}
    for before, after in plan.constraints:
        preds[after].add(before)
        succs[before].append(after)

    def order(items: list[str]) -> list[str]:
        items = sorted(items)
        if rng is not None:
            items = [items[i] for i in rng.permutation(len(items))]
        return items

    stack = deque(order([o for o in objs if not preds[o]]))
    done: list[str] = []
    while stack:
        current = stack.popleft()
        if current in done or not preds[current] <= set(done):
            continue
        done.append(current)
        for child in order(succs[current]):
            if preds[child] <= set(done):
                stack.appendleft(child)
            else:
                stack.append(child)
    return tuple(done)


def plan_text(plan: Plan, describe: Callable[[Relation], str] = str) -> str:
    """The plan as indented text: each node above the actions that precede it."""
    tree = dict(plan.tree)
    lines: list[str] = []

    def show(node: str, depth: int) -> None:
        action = plan.action(node)
        label = action.name if action else node
        lines.append("  " * depth + label)
        if action:
            for r in action.objectives:
                lines.append("  " * depth + "  · " + describe(r))
        for child in tree.get(node, ()):
            show(child, depth + 1)

    show(SINK, 0)
    if plan.constraints:
        lines.append("order: " + ", ".join(f"{a} < {b}" for a, b in plan.constraints))
    return "\n".join(lines)


def plan_dot(plan: Plan) -> str:
    """Graphviz DOT: tree edges child → parent (child first), constraints off the tree dashed."""
    out = ["digraph pop {", "  rankdir=LR;", f'  "{SINK}" [shape=doublecircle];']
    for a in plan.actions:
        label = a.name + "".join(f"\\n{r}" for r in a.objectives)
        out.append(f'  "{a.object}" [shape=box, label="{label}"];')
    tree_edges = set()
    for node, children in plan.tree:
        for child in children:
            tree_edges.add((child, node))
            out.append(f'  "{child}" -> "{node}";')
    for before, after in plan.constraints:
        if (before, after) not in tree_edges:
            out.append(f'  "{before}" -> "{after}" [style=dashed];')
    out.append("}")
    return "\n".join(out)
