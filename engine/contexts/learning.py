"""Context learning by multiple demonstrations (MD): ANOVA disconnects nodes, equations 11-12 weigh the rest."""

from __future__ import annotations

from typing import Any

import msgspec
import numpy as np

from engine.contexts.actions import ACTIONS, PrimitiveCall, recognise_action
from engine.contexts.anova import AnovaRow, critical_f, one_way
from engine.contexts.network import Network, NetworkState, Percepts, activate, initial_state
from schemas.contexts import Context, Demonstration, Goal, LearningState, Segment


class Command(msgspec.Struct, frozen=True):
    """A tutor's tele-operation command, with the gripper state it was given in and an optional label."""

    call: PrimitiveCall
    time_ns: int
    holding: bool = False
    context: str | None = None  # the tutor may name the context being taught


def initial_learning_state(net: Network, time_ns: int = 0) -> LearningState:
    """Nothing demonstrated, nothing learned."""
    return LearningState(names=net.names, network=initial_state(net, time_ns))


def begin_demonstration(net: Network, state: LearningState, goal: str, time_ns: int) -> LearningState:
    """Start a demonstration of `goal`; a fresh network is used for each demonstration."""
    if state.current is not None:
        raise ValueError("a demonstration is already in progress")
    return demonstration_started(state, goal, time_ns)


def demonstration_started(state: LearningState, goal: str, time_ns: int) -> LearningState:
    """What a demonstration's start records: a fresh network (nothing activated) and an empty demonstration."""
    return msgspec.structs.replace(state, network=NetworkState(time_ns=time_ns), current=Demonstration(goal=goal))


def _close_segment(seg: Segment, time_ns: int) -> Segment:
    return seg if seg.end_ns is not None else msgspec.structs.replace(seg, end_ns=time_ns)


def record_command(state: LearningState, command: Command) -> LearningState:
    """Recognise the command's action; a new action (or label) ends the current context and starts the next."""
    demo = state.current
    if demo is None:
        raise ValueError("no demonstration in progress")
    action = recognise_action(command.call, command.holding)
    if action is None:
        return state  # a release belongs to the context in progress
    segs = demo.segments
    last = segs[-1] if segs else None
    label = command.context or f"{ACTIONS[action].context_label} #{len(segs) + 1}"
    if last is not None and last.action == action and (command.context is None or command.context == last.context):
        return state
    return context_begun(state, label, action, command.time_ns)


def context_begun(state: LearningState, context: str, action: str, time_ns: int) -> LearningState:
    """A new context of the demonstration in progress: the open one closes at `time_ns` and the
    new one starts there (no demonstration in progress: nothing changes)."""
    demo = state.current
    if demo is None:
        return state
    segs = demo.segments
    if segs:
        segs = segs[:-1] + (_close_segment(segs[-1], time_ns),)
    segs = segs + (Segment(context=context, action=action, start_ns=time_ns),)
    return msgspec.structs.replace(state, current=msgspec.structs.replace(demo, segments=segs))


def observe(net: Network, state: LearningState, percepts: Percepts, time_ns: int) -> LearningState:
    """One sensor read-out: update activations and, while a context is being taught, record a sample."""
    return activated(state, activate(net, state.network, percepts, time_ns))


def activated(state: LearningState, network: NetworkState) -> LearningState:
    """The network after a read-out and, while a context is being taught (the demonstration's
    last segment open), its activation as one sample of that context."""
    demo = state.current
    if demo is None or not demo.segments or demo.segments[-1].end_ns is not None:
        return msgspec.structs.replace(state, network=network)
    last = demo.segments[-1]
    last = msgspec.structs.replace(last, samples=last.samples + ((network.nodes, network.activation),))
    demo = msgspec.structs.replace(demo, segments=demo.segments[:-1] + (last,))
    return msgspec.structs.replace(state, network=network, current=demo)


def end_demonstration(state: LearningState, time_ns: int) -> LearningState:
    """Finish the demonstration in progress."""
    demo = state.current
    if demo is None:
        raise ValueError("no demonstration in progress")
    segs = tuple(_close_segment(s, time_ns) for s in demo.segments)
    done = msgspec.structs.replace(demo, segments=segs, end_ns=time_ns)
    return msgspec.structs.replace(state, demonstrations=state.demonstrations + (done,), current=None)


GENERALISE = 0.75  # a more general category wins if at least this fraction as active at the end


def _attention(net: Network, action: str, kept: dict[str, float], groups: list[np.ndarray]) -> str | None:
    """The object-of-attention category: a kept category whose objects have the action's feature and
    that was active when the context ended (where the action's conditions stopped holding); among
    those nearly as active as the most active one, the most general (Rubble rather than Stone)."""
    feature = ACTIONS[action].feature
    objects = [n for n, k in zip(net.names, net.kinds) if k == "object"]
    index = net.index
    at_end: dict[str, float] = {}
    for node in sorted(kept):
        if net.kinds[index[node]] == "category" and any(
            node in net.ancestors(o) and net.has_feature(o, feature) for o in objects
        ):
            at_end[node] = float(np.mean([g[-1, index[node]] for g in groups]))
    if not at_end or max(at_end.values()) <= 0.0:
        return None
    top = max(at_end.values())
    near_top = [n for n in sorted(at_end) if at_end[n] >= GENERALISE * top]
    # the most general candidates: no other candidate is a concept they belong to
    roots = [n for n in near_top if not any(m in net.ancestors(n) for m in near_top if m != n)]
    return max(roots, key=lambda n: (at_end[n], kept[n], n))


def learn_context(net: Network, name: str, action: str, groups: list[np.ndarray],
                  alpha: float = 0.05) -> tuple[Context, dict[str, Any]]:
    """MD for one context: groups[i] is demonstration i's (samples x nodes) activation matrix."""
    stacked = np.vstack(groups)
    connected = [i for i in range(len(net.names)) if np.any(stacked[:, i] > 0.0)]
    rows: list[dict[str, Any]] = []
    anova: dict[int, AnovaRow] = {i: one_way(net.names[i], [g[:, i] for g in groups], alpha) for i in connected}
    kept_idx = [i for i in connected if not anova[i].significant]
    # Equations 11-12: N_xi = samples with activation > 0, mu_xi = mean activation in demo i.
    mass = {i: float(sum(np.count_nonzero(g[:, i] > 0) * g[:, i].mean() for g in groups)) for i in kept_idx}
    p = sum(mass.values())  # eq. 12 summed over the kept nodes, so a context's weights sum to 1
    weights = {net.names[i]: (mass[i] / p if p > 0 else 0.0) for i in kept_idx}
    for i in connected:
        row = msgspec.structs.asdict(anova[i])
        row["kept"] = not anova[i].significant
        row["weight"] = weights.get(net.names[i], 0.0)
        rows.append(row)
    total_n = int(stacked.shape[0])
    table = {
        "context": name,
        "action": action,
        "demonstrations": len(groups),
        "samples": [int(g.shape[0]) for g in groups],
        "F_crit": critical_f(len(groups) - 1, total_n - len(groups), alpha),
        "rows": rows,
    }
    context = Context(
        name=name,
        action=action,
        attention=_attention(net, action, weights, groups),
        kept=tuple(sorted(weights.items())),
        disconnected=tuple(sorted(net.names[i] for i in connected if anova[i].significant)),
        demonstrations=len(groups),
    )
    table["attention"] = context.attention
    return context, table


def _dense_samples(net: Network, seg: Segment) -> np.ndarray:
    out = np.zeros((len(seg.samples), len(net.names)))
    for row, (nodes, values) in enumerate(seg.samples):
        out[row, list(nodes)] = values
    return out


def learn_contexts(net: Network, state: LearningState, alpha: float = 0.05) -> tuple[LearningState, list[dict[str, Any]]]:
    """Learn every demonstrated goal (≥ 2 demonstrations each): its contexts and the goal sequence."""
    by_goal: dict[str, list[Demonstration]] = {}
    for demo in state.demonstrations:
        by_goal.setdefault(demo.goal, []).append(demo)
    contexts = {c.name: c for c in state.contexts}
    goals = {g.name: g for g in state.goals}
    tables: list[dict[str, Any]] = []
    for goal in sorted(by_goal):
        demos = by_goal[goal]
        if len(demos) < 2:
            raise ValueError(f"goal {goal!r} needs at least two demonstrations, has {len(demos)}")
        shape = [(s.context, s.action) for s in demos[0].segments]
        for d in demos[1:]:
            if [(s.context, s.action) for s in d.segments] != shape:
                raise ValueError(f"demonstrations of {goal!r} do not teach the same contexts in the same order")
        for k, (name, action) in enumerate(shape):
            groups = [_dense_samples(net, d.segments[k]) for d in demos]
            if any(g.shape[0] < 2 for g in groups):
                raise ValueError(f"context {name!r} has a demonstration with fewer than 2 samples")
            context, table = learn_context(net, name, action, groups, alpha)
            table["goal"] = goal
            contexts[name] = context
            tables.append(table)
        # The end of one context is the start of the next: the goal is the taught order.
        goals[goal] = Goal(name=goal, contexts=tuple(name for name, _ in shape))
    new = msgspec.structs.replace(
        state,
        contexts=tuple(contexts[n] for n in sorted(contexts)),
        goals=tuple(goals[n] for n in sorted(goals)),
    )
    return new, tables


def to_json_state(state: LearningState) -> dict[str, Any]:
    """Projection for `teachbus state --json`: keys `contexts` and `goals`."""
    return {
        "contexts": {
            c.name: {
                "action": c.action,
                "attention": c.attention,
                "demonstrations": c.demonstrations,
                "kept": {n: w for n, w in c.kept},
                "disconnected": list(c.disconnected),
            }
            for c in state.contexts
        },
        "goals": {g.name: list(g.contexts) for g in state.goals},
    }
