"""Goal inference: implicit (bottom-up activation, priming, response facilitation) and explicit (named goal)."""

from __future__ import annotations

import math
import re
from typing import Iterable

import msgspec

from engine.contexts.actions import ACTIONS, Situation
from engine.contexts.learning import Context, Goal, LearningState
from engine.contexts.network import Network, NetworkState, activate, activation_of


class Facilitation(msgspec.Struct, frozen=True):
    """An observed act (an action name) that raises the chance of performing it, decaying from `time_ns`."""

    action: str
    boost: float
    time_ns: int


class Selection(msgspec.Struct, frozen=True):
    """Result of goal selection: chosen goal and context, and every goal's and context's score."""

    goal: str | None
    context: str | None
    goal_scores: tuple[tuple[str, float], ...]
    context_scores: tuple[tuple[str, float], ...]


FACILITATION_HALF_LIFE_NS = 10_000_000_000


def prime(net: Network, state: NetworkState, nodes: Iterable[str], time_ns: int, strength: float = 1.0) -> NetworkState:
    """Pre-activate concepts (e.g. a piece of concrete shown to the robot); they spread and then decay."""
    return activate(net, state, {n: strength for n in sorted(set(nodes))}, time_ns)


def observe_act(facilitations: tuple[Facilitation, ...], action: str, time_ns: int,
                boost: float = 0.2) -> tuple[Facilitation, ...]:
    """Response facilitation: remember an act in the repertoire that was just observed."""
    if action not in ACTIONS:
        raise KeyError(f"{action!r} is not a known action")
    return facilitations + (Facilitation(action=action, boost=boost, time_ns=time_ns),)


def facilitation_at(facilitations: tuple[Facilitation, ...], time_ns: int) -> dict[str, float]:
    """Current facilitation per action (sum of decaying boosts), in action order."""
    out: dict[str, float] = {}
    for f in facilitations:
        if f.time_ns <= time_ns:
            out[f.action] = out.get(f.action, 0.0) + f.boost * math.pow(0.5, (time_ns - f.time_ns) / FACILITATION_HALF_LIFE_NS)
    return dict(sorted(out.items()))


def context_activation(net: Network, contexts: tuple[Context, ...], network: NetworkState) -> dict[str, float]:
    """Bottom-up activation of each context: sum of its kept nodes' activation times the learned weight."""
    act = activation_of(net, network)
    return {c.name: sum(w * act.get(n, 0.0) for n, w in c.kept) for c in sorted(contexts, key=lambda c: c.name)}


def select_goal(net: Network, state: LearningState, network: NetworkState, time_ns: int,
                facilitations: tuple[Facilitation, ...] = ()) -> Selection:
    """Implicit selection: the goal of the most activated context (plus facilitation of its action) wins."""
    boost = facilitation_at(facilitations, time_ns)
    ctx = {c.name: c for c in state.contexts}
    scores = {name: a + boost.get(ctx[name].action, 0.0) for name, a in context_activation(net, state.contexts, network).items()}
    goal_scores: dict[str, float] = {}
    best_context: dict[str, str] = {}
    for g in state.goals:
        members = [(scores.get(c, 0.0), c) for c in g.contexts]
        top = max(members, key=lambda m: (m[0], -g.contexts.index(m[1])))
        goal_scores[g.name] = top[0]
        best_context[g.name] = top[1]
    ranked = sorted(goal_scores.items(), key=lambda kv: (-kv[1], kv[0]))
    chosen = ranked[0][0] if ranked and ranked[0][1] > 0.0 else None
    return Selection(
        goal=chosen,
        context=best_context.get(chosen) if chosen else None,
        goal_scores=tuple(ranked),
        context_scores=tuple(sorted(scores.items(), key=lambda kv: (-kv[1], kv[0]))),
    )


def _words(text: str) -> tuple[str, ...]:
    return tuple(w for w in re.findall(r"[a-z0-9]+", text.lower()) if w not in {"the", "a", "an", "please"})


def goal_from_request(state: LearningState, text: str) -> str | None:
    """Explicit determination: the learned goal an utterance such as "Take the rubble from the human" names."""
    said = _words(text)
    for g in state.goals:
        if _words(g.name) == said:
            return g.name
    # otherwise the goal whose name's words the utterance contains most of (all of them required)
    hits = [(g.name, len(_words(g.name))) for g in state.goals if set(_words(g.name)) <= set(said)]
    return max(hits, key=lambda h: (h[1], h[0]))[0] if hits else None


def pending_contexts(net: Network, state: LearningState, goal: str, situation: Situation) -> tuple[str, ...]:
    """The goal's contexts still to run: leading contexts whose effect already holds are skipped."""
    g: Goal = next(g for g in state.goals if g.name == goal)
    ctx = {c.name: c for c in state.contexts}
    seq = g.contexts
    # Work backwards: if a later context's effect holds, everything up to it is done. A context
    # learned without an object of attention is never done already: with no category, any rubble
    # lying near anything explorable would look like its effect.
    for k in range(len(seq) - 1, -1, -1):
        c = ctx[seq[k]]
        if c.attention is not None and ACTIONS[c.action].satisfied(net, situation, c.attention):
            return seq[k + 1:]
    return seq
