"""Carrying out a selected goal through the goal manager (seed 001, section V).

A goal is a sequence of contexts; each context maps to one action and each action to one
primitive. Here each context's action becomes goals for the primitives an adapter offers,
submitted to the goal manager one at a time, the next chosen when the previous succeeded:

    Explore and Reach       goToLocation(<robot>,<object of attention>)   e.g. a person
    Grab                    grip(<robot>,<object of attention>)            e.g. the rubble held out
    Move to Safe Location   goToLocation(<robot>,<safe place>), then release(<robot>,<what it holds>)

The object of attention is the perceived object (read by RFID within `ATTENTION_MEMORY_NS`)
of the context's attention category that has the action's feature, preferring one the
action's conditions apply to, then the most relevant to the context (its learned weights),
then the nearest. When nothing fits, the robot strolls (a square spiral of waypoints, goals
`goToLocation(<robot>,<a ground point's name>)`, `common.points`) until something does, at most `MAX_STROLLS` legs. A
context is done when its last goal succeeded; a failed goal ends the goal, with its reason. A
drive is cut short (`preemption`: the subsystem has the goal manager cancel its goal) when a
re-check shows the context's effect holds, its object of attention is gone, or one turned up
while strolling; the context then goes on from what holds (`on_preempted`), or another goal
asked for begins (`switched`).

Pure: every function takes values and returns values; iteration is in sorted order.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import msgspec

from common.points import point_name
from engine.contexts.actions import ACTIONS, GO_TO, GRIP, Seen, Situation
from engine.contexts.learning import Context, LearningState, unattended_refusal
from engine.contexts.network import Network
from schemas import events
from schemas.contexts import Carrying
from schemas.terms import Predicate, Term, pred

GO = "goToLocation"
TAKE = "grip"
RELEASE = "release"
PRIMITIVES_NEEDED = (GO, RELEASE, TAKE)
MAX_STROLLS = 8
STROLL_LEG_M = 3.0
ATTENTION_MEMORY_NS = 1_000_000_000  # a thing read this recently (5 read-outs) can be the object of attention


Transitions = tuple[events.Event, ...]


class Plan(NamedTuple):
    """What follows: the next value (None: the goal ended), the goal to submit (None), the
    transitions to record (their `cause` 0: the decider gives them the record that caused them),
    and what to say ("")."""

    carrying: Carrying | None
    step: Term | None
    notes: Transitions
    said: str


def _step_chosen(c: Carrying, context: str, obj: str) -> events.ContextStepChosen:
    return events.ContextStepChosen(cause=0, goal=c.goal, context=context, phase=c.phase, object=obj, step=c.step)


def entity(node: str) -> str:
    """A network node as a term constant the rubble adapter resolves: "Safe Sign" -> safe_sign."""
    return node.lower().replace(" ", "_")


def goal_of(primitive: str, robot: str, thing: str) -> Predicate:
    """The goal-manager goal of one primitive on a thing or a point: goToLocation(self,john)."""
    return pred(primitive, robot, thing)


def _sentence(text: str) -> str:
    text = text.strip().rstrip(".")
    return text + "." if text else ""


def relevance(net: Network, context: Context, node: str) -> float:
    """How strongly a perceived object's node and its concepts are linked to the context."""
    kept = dict(context.kept)
    return kept.get(node, 0.0) + sum(kept.get(a, 0.0) for a in net.ancestors(node))


def stroll_waypoint(anchor: tuple[float, float], index: int) -> tuple[float, float]:
    """Square spiral around `anchor` (legs 1, 1, 2, 2, 3, 3, ... times STROLL_LEG_M)."""
    x, y = anchor
    dirs = ((1, 0), (0, 1), (-1, 0), (0, -1))
    for k in range(index + 1):
        length = (k // 2 + 1) * STROLL_LEG_M
        dx, dy = dirs[k % 4]
        x, y = x + dx * length, y + dy * length
    return x, y


def attention_of(net: Network, context: Context, situation: Situation) -> Seen | None:
    """The object of attention for the context's action among the perceived objects, or None."""
    action = ACTIONS[context.action]
    cands = [
        o for o in situation.seen
        if o.name != situation.holding
        and (context.attention is None or o.name == context.attention or context.attention in net.ancestors(o.name))
        and net.has_feature(o.name, action.feature)
    ]
    if not cands:
        return None
    return max(cands, key=lambda o: (action.applicable(net, situation, o), relevance(net, context, o.name),
                                     -situation.distance(o), o.name))


def begin(net: Network, learning: LearningState, goal: str, pending: tuple[str, ...], situation: Situation,
          robot: str) -> Plan:
    """Start carrying out `goal` from its pending contexts."""
    c = Carrying(goal=goal, remaining=pending)
    if not pending:
        return Plan(None, None, (events.CarryingDone(cause=0, goal=goal),), f"There is nothing left to do for {goal}.")
    refusal = unattended_refusal(learning, pending)
    if refusal:  # its action would work on anything it can: refused before anything is done
        return _abandon(c, refusal, ())
    return _context_start(net, learning, c, situation, robot, ())



def _contexts(learning: LearningState) -> dict[str, Context]:
    return {c.name: c for c in learning.contexts}


def _context_start(net: Network, learning: LearningState, c: Carrying, situation: Situation, robot: str,
                   notes: Transitions) -> Plan:
    ctx = _contexts(learning)[c.remaining[0]]
    notes = notes + (events.ContextStarted(cause=0, goal=c.goal, context=ctx.name, action=ctx.action,
                                           attention=ctx.attention),)
    c = msgspec.structs.replace(c, phase="", attention="", step=None, goal_id=0, stroll_anchor=None, stroll_index=0, strolls=0)
    return _next_step(net, learning, c, situation, robot, notes)


class Check(NamedTuple):
    """The running context's conditions at one read-out (see `check`)."""

    context: str
    satisfied: bool  # its action's effect holds: the context is done
    gripper_ok: bool  # the gripper is as its action needs (holding for a move, empty otherwise)
    attention: str  # the object of attention now ("" none)


def check(net: Network, learning: LearningState, c: Carrying, situation: Situation) -> Check:
    """Re-check the running context's conditions against what the robot believes now (done at
    every read-out of the reader while a goal is carried out)."""
    ctx = _contexts(learning)[c.remaining[0]]
    action = ACTIONS[ctx.action]
    obj = attention_of(net, ctx, situation)
    return Check(context=ctx.name, satisfied=action.satisfied(net, situation, ctx.attention),
                 gripper_ok=(situation.holding is not None) == action.holding, attention=obj.name if obj else "")


PREEMPTIBLE = ("stroll", "reach", "carry")  # the drives; a grip or a release runs to its end
# A re-check cuts a step short only once its result has held this long (three read-outs at 0.2 s):
# near the reader a tag's distance estimate, from the signal strength, is off by up to a metre.
SETTLE_NS = 400_000_000


def preemption(c: Carrying, result: Check, situation: Situation) -> str:
    """Why a re-check cuts the running step short ("" when it goes on): its context's effect
    already holds (a person came within reach while strolling or reaching), an object of attention
    turned up while strolling, or the one the step drives to is no longer perceived. Only a
    drive whose goal-manager goal is known is cut short."""
    if c.goal_id == 0 or c.phase not in PREEMPTIBLE:
        return ""
    if result.satisfied and c.phase in ("stroll", "reach"):
        return "effect_holds"
    if c.phase == "stroll" and result.attention:
        return "attention_found"
    if c.phase in ("reach", "carry") and c.attention not in {o.name for o in situation.seen}:
        return "attention_gone"
    return ""


def on_preempted(net: Network, learning: LearningState, c: Carrying, situation: Situation, robot: str) -> Plan:
    """The step cut short ended (cancelled): the context again from what holds now: done when its
    effect holds (the next context starts), else its action on the object of attention now, or a
    stroll."""
    c = msgspec.structs.replace(c, phase="", attention="", step=None, goal_id=0)
    return _next_step(net, learning, c, situation, robot, ())


def switched(net: Network, learning: LearningState, c: Carrying, goal: str, pending: tuple[str, ...],
             situation: Situation, robot: str) -> Plan:
    """The step cut short because another goal was asked for ended: the running goal is given up
    and `goal` begins from its pending contexts."""
    given_up = _abandon(c, f"{goal} was asked for", ())
    plan = begin(net, learning, goal, pending, situation, robot)
    return Plan(plan.carrying, plan.step, given_up.notes + plan.notes, plan.said)


def _next_step(net: Network, learning: LearningState, c: Carrying, situation: Situation, robot: str,
               notes: Transitions) -> Plan:
    """The next goal for the running context: none when its effect already holds (the context is
    done), else its action on the object of attention, or a stroll."""
    ctx = _contexts(learning)[c.remaining[0]]
    action = ACTIONS[ctx.action]
    if action.primitive == GRIP and situation.holding is not None:
        # Already holding: the Grab's effect holds, the context is done.
        return _context_done(net, learning, c, situation, robot, notes)
    if not action.holding and action.satisfied(net, situation, ctx.attention):
        # Explore and Reach: the object of attention came near while strolling (a person walked up).
        return _context_done(net, learning, c, situation, robot, notes)
    if action.holding and situation.holding is None:
        return _abandon(c, "I am not holding anything to move", notes)
    obj = attention_of(net, ctx, situation)
    if obj is not None:
        phase = "grab" if action.primitive == GRIP else ("carry" if action.holding else "reach")
        name = TAKE if action.primitive == GRIP else GO
        step = goal_of(name, robot, entity(obj.name))
        c = msgspec.structs.replace(c, phase=phase, attention=obj.name, step=step, goal_id=0)
        return Plan(c, step, notes + (_step_chosen(c, ctx.name, obj.name),), "")
    if c.strolls >= MAX_STROLLS:
        return _abandon(c, f"I strolled around and found {looked_for(net, ctx.attention)} for {ctx.name}", notes)
    anchor = c.stroll_anchor or (round(situation.x, 3), round(situation.y, 3))
    index = c.stroll_index
    wx, wy = stroll_waypoint(anchor, index)
    if math.hypot(wx - situation.x, wy - situation.y) <= 0.2:
        index += 1
        wx, wy = stroll_waypoint(anchor, index)
    step = goal_of(GO, robot, point_name(wx, wy))
    c = msgspec.structs.replace(c, phase="stroll", attention="", step=step, goal_id=0, stroll_anchor=anchor,
                                stroll_index=index, strolls=c.strolls + 1)
    return Plan(c, step, notes + (_step_chosen(c, ctx.name, ""),), "")


def looked_for(net: Network, attention: str | None) -> str:
    """What a stroll found none of, in words: "no human", "nothing white" (a colour), "nothing"."""
    if attention is None:
        return "nothing"
    if attention in net.index and "Color" in net.ancestors(attention):
        return f"nothing {attention.lower()}"
    return f"no {attention.lower()}"


def _context_done(net: Network, learning: LearningState, c: Carrying, situation: Situation, robot: str,
                  notes: Transitions) -> Plan:
    name = c.remaining[0]
    c = msgspec.structs.replace(c, remaining=c.remaining[1:], done=c.done + (name,))
    notes = notes + (events.ContextDone(cause=0, goal=c.goal, context=name),)
    if not c.remaining:
        return Plan(None, None, notes + (events.CarryingDone(cause=0, goal=c.goal, done=c.done),), f"{c.goal}: done.")
    return _context_start(net, learning, c, situation, robot, notes)


def _abandon(c: Carrying, reason: str, notes: Transitions) -> Plan:
    context = c.remaining[0] if c.remaining else ""
    said = _sentence(f"I could not carry out {context}: {reason.strip().rstrip('.')}" if context else reason)
    return Plan(None, None, notes + (events.CarryingAbandoned(cause=0, goal=c.goal, context=context, reason=reason),), said)


def on_succeeded(net: Network, learning: LearningState, c: Carrying, situation: Situation, robot: str) -> Plan:
    """The goal-manager goal in progress succeeded: go on with the context, or the next one."""
    if c.phase == "stroll":
        return _next_step(net, learning, msgspec.structs.replace(c, stroll_index=c.stroll_index + 1), situation, robot, ())
    if c.phase == "carry":
        if situation.holding is None:
            return _abandon(c, "I dropped what I was carrying on the way", ())
        step = goal_of(RELEASE, robot, entity(situation.holding))
        c = msgspec.structs.replace(c, phase="release", step=step, goal_id=0)
        return Plan(c, step, (_step_chosen(c, c.remaining[0], situation.holding),), "")
    return _context_done(net, learning, c, situation, robot, ())


def on_failed(c: Carrying, reason: str) -> Plan:
    """The goal-manager goal in progress failed: the goal ends, and the robot says why."""
    return _abandon(c, reason or "the action failed", ())


def missing_primitives(offered) -> tuple[str, ...]:
    """The primitives carrying out needs that no adapter offers (`offered(name) -> bool`)."""
    return tuple(p for p in PRIMITIVES_NEEDED if not offered(p))


def primitive_of(call_primitive: str, close: bool) -> str:
    """The bus primitive a tele-operated seed-001 primitive is."""
    if call_primitive == GO_TO:
        return GO
    return TAKE if close else RELEASE
