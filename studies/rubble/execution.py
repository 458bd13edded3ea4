"""The study's own carrying out of a goal (seed 001's experiment, `studies.rubble.experiment`): its
contexts in order, each through its action and primitive, on the study's simulated world, a control
step at a time. The engine carries a goal out through the goal manager (`engine.contexts.carrying`);
this loop is the seed's protocol, run thousands of times without a bus or a journal. It chooses the
object of attention by the same relevance and strolls the same spiral as the engine."""

from __future__ import annotations

import math

import msgspec

from engine.contexts.actions import ACTIONS, GO_TO, GRIP, NEAR_M, PrimitiveCall, Seen, Situation
from engine.contexts.carrying import relevance, stroll_waypoint
from engine.contexts.learning import Context, LearningState, unattended
from engine.contexts.network import Network


class Execution(msgspec.Struct, frozen=True):
    """Progress through a goal: remaining contexts, the object of attention, the stroll when nothing fits."""

    goal: str
    remaining: tuple[str, ...]
    attention: str | None = None
    stroll_anchor: tuple[float, float] | None = None
    stroll_index: int = 0
    log: tuple[str, ...] = ()
    gave_up: str = ""  # why the goal cannot be carried out ("" it goes on)

    @property
    def done(self) -> bool:
        """All contexts of the goal have run."""
        return not self.remaining


def start(goal: str, remaining: tuple[str, ...], state: LearningState | None = None) -> Execution:
    """Begin carrying out `goal` from the given contexts; with the learning `state`, a goal with a
    context learned without an object of attention is given up before it starts (as the engine's
    carrying out does, with `learning.unattended`)."""
    ex = Execution(goal=goal, remaining=remaining, log=(f"goal {goal}: {' -> '.join(remaining) or 'nothing to do'}",))
    blind = "" if state is None else unattended(state, remaining)
    if blind:
        why = f"I could not carry out {blind}: I learned it without anything to attend to"
        return msgspec.structs.replace(ex, gave_up=why, log=ex.log + (why,))
    return ex


def choose_attention(net: Network, context: Context, situation: Situation) -> Seen | None:
    """The perceived object of the context's attention category that the action can work on."""
    action = ACTIONS[context.action]
    cands = [
        o for o in situation.seen
        if (context.attention is None or context.attention in net.ancestors(o.name))
        and action.applicable(net, situation, o)
    ]
    if not cands:
        return None
    return max(cands, key=lambda o: (relevance(net, context, o.name), -situation.distance(o), o.name))


def step(net: Network, state: LearningState, ex: Execution, situation: Situation) -> tuple[Execution, PrimitiveCall | None]:
    """One control step: finish satisfied contexts, then drive the current context's primitive."""
    ctx = {c.name: c for c in state.contexts}
    while ex.remaining:
        c = ctx[ex.remaining[0]]
        action = ACTIONS[c.action]
        if action.satisfied(net, situation, c.attention):
            ex = msgspec.structs.replace(ex, remaining=ex.remaining[1:], attention=None, stroll_anchor=None,
                                         stroll_index=0, log=ex.log + (f"{c.name} done",))
            continue
        if c.action == "Move to Safe Location" and situation.holding is not None:
            # Arrived at the safe place: the action ends by opening the gripper.
            targets = [o for o in situation.seen if (c.attention is None or c.attention in net.ancestors(o.name))
                       and net.has_feature(o.name, action.feature) and o.name != situation.holding]
            if ex.attention is not None:
                targets = [o for o in targets if o.name == ex.attention]  # the place it was heading for
            best = max(targets, key=lambda o: (relevance(net, c, o.name), o.name), default=None)
            if best is not None and situation.distance(best) <= NEAR_M:
                return (msgspec.structs.replace(ex, log=ex.log + (f"{c.name}: release at {best.name}",)),
                        PrimitiveCall(primitive=GRIP, obj=situation.holding, close=False))
        obj = choose_attention(net, c, situation)
        if obj is not None:
            if obj.name != ex.attention:
                ex = msgspec.structs.replace(ex, attention=obj.name, stroll_anchor=None, stroll_index=0,
                                             log=ex.log + (f"{c.name}: {c.action} -> {obj.name}",))
            return ex, action.call(obj)
        # Nothing to attend to: stroll around until the context's objects are perceived.
        anchor = ex.stroll_anchor or (situation.x, situation.y)
        idx = ex.stroll_index
        wx, wy = stroll_waypoint(anchor, idx)
        if math.hypot(wx - situation.x, wy - situation.y) <= 0.2:
            idx += 1
            wx, wy = stroll_waypoint(anchor, idx)
        ex = msgspec.structs.replace(ex, stroll_anchor=anchor, stroll_index=idx, attention=None)
        return ex, PrimitiveCall(primitive=GO_TO, x=wx, y=wy, stop_m=0.0)
    return ex, None
