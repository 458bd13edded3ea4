"""Context learning by multiple demonstrations (MD): ANOVA disconnects nodes, equations 11-12 weigh the rest."""

from __future__ import annotations

from typing import Any, NamedTuple

import msgspec
import numpy as np

from engine.contexts.actions import ACTIONS, PrimitiveCall, recognise_action
from engine.contexts.anova import critical_f, one_way
from engine.contexts.network import Network, Percepts, activate, initial_state
from engine.contexts.projection import activated, context_begun, demonstration_started, end_demonstration  # noqa: F401 - studies and tests take it here
from schemas.contexts import Context, Demonstration, Goal, LearningState, NodeRow, Segment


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


def next_context(state: LearningState, command: Command) -> tuple[str, str] | None:
    """The context a command begins, (its label, its action), or None when it goes on with the
    one in progress: a new action (or label) ends the current context and starts the next."""
    demo = state.current
    if demo is None:
        raise ValueError("no demonstration in progress")
    action = recognise_action(command.call, command.holding)
    if action is None:
        return None  # a release belongs to the context in progress
    segs = demo.segments
    last = segs[-1] if segs else None
    label = command.context or f"{ACTIONS[action].context_label} #{len(segs) + 1}"
    if last is not None and last.action == action and (command.context is None or command.context == last.context):
        return None
    return label, action


def record_command(state: LearningState, command: Command) -> LearningState:
    """Recognise the command's action; a new action (or label) ends the current context and starts the next."""
    begun = next_context(state, command)
    return state if begun is None else context_begun(state, *begun, command.time_ns)


def observe(net: Network, state: LearningState, percepts: Percepts, time_ns: int) -> LearningState:
    """One sensor read-out: update activations and, while a context is being taught, record a sample."""
    return activated(state, activate(net, state.network, percepts, time_ns))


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
    anova: dict[int, NodeRow] = {i: one_way(net.names[i], [g[:, i] for g in groups], alpha) for i in connected}
    kept_idx = [i for i in connected if not anova[i].significant]
    # Equations 11-12: N_xi = samples with activation > 0, mu_xi = mean activation in demo i.
    mass = {i: float(sum(np.count_nonzero(g[:, i] > 0) * g[:, i].mean() for g in groups)) for i in kept_idx}
    p = sum(mass.values())  # eq. 12 summed over the kept nodes, so a context's weights sum to 1
    weights = {net.names[i]: (mass[i] / p if p > 0 else 0.0) for i in kept_idx}
    for i in connected:
        rows.append(msgspec.structs.asdict(msgspec.structs.replace(anova[i], weight=weights.get(net.names[i], 0.0))))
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


class Learned(NamedTuple):
    """What learning made of the demonstrations: the new state, one table per learned context,
    and for each goal it could not learn, why (goal, reason), in goal order."""

    state: LearningState
    tables: list[dict[str, Any]]
    refused: tuple[tuple[str, str], ...]
    # learned contexts without an object of attention, each with why (`unattended_reason`)
    unattended: tuple[str, ...] = ()


def _shown(demo: Demonstration) -> list[tuple[str, str]]:
    """The contexts (name, action) a demonstration showed: a last context cut short before it
    gave two read-outs was not shown (it has nothing to learn from)."""
    shown = [(s.context, s.action) for s in demo.segments]
    if demo.segments and len(demo.segments[-1].samples) < 2:
        shown = shown[:-1]
    return shown


def goal_shape(goal: str, demos: list[Demonstration]) -> tuple[list[tuple[str, str]], str]:
    """The goal's contexts in order (the longest demonstration's) and "" when every demonstration
    showed a beginning of them (a demonstration cut short shows fewer); else why not."""
    shown = [_shown(d) for d in demos]
    shape = max(shown, key=len)
    first = shown.index(shape) + 1
    for k, s in enumerate(shown, start=1):
        at = next((i for i, pair in enumerate(s) if pair != shape[i]), None)  # no longer than shape
        if at is not None:
            return shape, (f"demonstrations of {goal!r} disagree: number {k} teaches {s[at][0]} ({s[at][1]}) "
                           f"where number {first} teaches {shape[at][0]} ({shape[at][1]})")
    return shape, ""


def learn_goals(net: Network, state: LearningState, alpha: float = 0.05) -> Learned:
    """Learn every demonstrated goal that can be learned: its contexts (each from the demonstrations
    that showed it, at least two) and the goal sequence. A goal shown fewer than twice, whose
    demonstrations disagree on its contexts, or with a context shown fewer than twice (the other
    demonstrations cut short before it) is not learned, and the reason is returned."""
    by_goal: dict[str, list[Demonstration]] = {}
    for demo in state.demonstrations:
        by_goal.setdefault(demo.goal, []).append(demo)
    contexts = {c.name: c for c in state.contexts}
    goals = {g.name: g for g in state.goals}
    tables: list[dict[str, Any]] = []
    refused: list[tuple[str, str]] = []
    for goal in sorted(by_goal):
        demos = by_goal[goal]
        learned, reason = _learn_goal(net, goal, demos, alpha)
        if reason:
            refused.append((goal, reason))
            continue
        for context, table in learned:
            contexts[context.name] = context
            tables.append(table)
        # The end of one context is the start of the next: the goal is the taught order.
        goals[goal] = Goal(name=goal, contexts=tuple(c.name for c, _ in learned))
    new = msgspec.structs.replace(
        state,
        contexts=tuple(contexts[n] for n in sorted(contexts)),
        goals=tuple(goals[n] for n in sorted(goals)),
    )
    blind = tuple(unattended_reason(contexts[tb["context"]]) for tb in tables if contexts[tb["context"]].attention is None)
    return Learned(new, tables, tuple(refused), blind)


def _learn_goal(net: Network, goal: str, demos: list[Demonstration],
                alpha: float) -> tuple[list[tuple[Context, dict[str, Any]]], str]:
    """One goal's contexts with their tables, or why the goal cannot be learned."""
    if len(demos) < 2:
        return [], f"goal {goal!r} needs at least two demonstrations, has {len(demos)}"
    shape, reason = goal_shape(goal, demos)
    if reason:
        return [], reason
    if not shape:
        return [], f"no demonstration of {goal!r} showed a context"
    out = []
    for k, (name, action) in enumerate(shape):
        # A demonstration cut short before this context adds nothing to it.
        showing = [(n, d) for n, d in enumerate(demos, start=1) if len(_shown(d)) > k]
        if len(showing) < 2:
            return [], f"{name!r} of {goal!r} was shown in only {len(showing)} demonstration; it needs two"
        groups = [_dense_samples(net, d.segments[k]) for _, d in showing]
        if any(g.shape[0] < 2 for g in groups):
            return [], f"context {name!r} has a demonstration with fewer than 2 samples"
        context, table = learn_context(net, name, action, groups, alpha)
        table["goal"] = goal
        table["demonstrations_used"] = [n for n, _ in showing]  # numbered in the goal's order
        out.append((context, table))
    return out, ""


def unattended_reason(context: Context) -> str:
    """Why a learned context has no object of attention, in words: carried out, its action would
    work on anything with its feature (a sign taken for the victim), so it is not carried out."""
    if not context.kept:
        return f"{context.name} kept nothing to look for: the F test disconnected every node"
    feature = ACTIONS[context.action].feature.lower()
    cut = ", ".join(context.disconnected) or "nothing"
    return f"{context.name} kept no kind of {feature} thing that was active when it ended (the F test disconnected {cut})"


def unattended(state: LearningState, pending: tuple[str, ...]) -> str:
    """The first of the contexts to run that was learned without an object of attention ("" none)."""
    blind = {c.name for c in state.contexts if c.attention is None}
    return next((name for name in pending if name in blind), "")


def unattended_refusal(state: LearningState, pending: tuple[str, ...]) -> str:
    """Why the contexts to run are not carried out, when one has no object of attention ("" they can)."""
    blind = unattended(state, pending)
    return f"I learned {blind} without anything to attend to; show it to me again" if blind else ""


def learn_contexts(net: Network, state: LearningState, alpha: float = 0.05) -> tuple[LearningState, list[dict[str, Any]]]:
    """Learn every demonstrated goal (see `learn_goals`); raises ValueError when one cannot be learned."""
    learned = learn_goals(net, state, alpha)
    if learned.refused:
        raise ValueError("; ".join(reason for _, reason in learned.refused))
    return learned.state, learned.tables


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
