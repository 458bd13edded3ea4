"""Predefined primitives and actions; actions pick objects of attention and parametrise primitives."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

import msgspec

from engine.contexts.network import Network

GO_TO = "Go to Location"
GRIP = "Grip"
PRIMITIVES = (GO_TO, GRIP)

NEAR_M = 1.0  # "near object": within this distance an object counts as reached
REACH_M = 0.5  # the gripper reaches objects this close
STOP_M = 0.8  # Go to Location stops this far from its target
CLOSE_M = 1.5  # "close" for Grab: near enough that the gripper closes once the object is in reach


class PrimitiveCall(msgspec.Struct, frozen=True):
    """A primitive with its parameters, as tele-operated by the tutor or issued by an action."""

    primitive: str
    x: float | None = None
    y: float | None = None
    stop_m: float = STOP_M
    obj: str | None = None
    close: bool = True


class Seen(msgspec.Struct, frozen=True):
    """An object the robot currently perceives (by its tag), with the estimated position."""

    name: str
    x: float
    y: float


class Situation(msgspec.Struct, frozen=True):
    """What actions check their conditions against: robot pose, gripper, perceived objects."""

    x: float
    y: float
    holding: str | None
    seen: tuple[Seen, ...]

    def distance(self, obj: Seen) -> float:
        """Robot-to-object distance."""
        return math.hypot(obj.x - self.x, obj.y - self.y)


@dataclass(frozen=True)
class Action:
    """An action: the primitive it drives, the SN feature its object must have, gripper condition."""

    name: str
    primitive: str
    feature: str  # static condition inferred from the SN (Explorable / Graspable)
    holding: bool  # the gripper must hold something (True) or be empty (False)
    near: bool  # dynamic, hard-coded condition: the object must be near (True) or far (False)
    context_label: str  # default name of a context learned with this action

    def applicable(self, net: Network, situation: Situation, obj: Seen) -> bool:
        """Conditions of the action on one object of attention."""
        if (situation.holding is not None) != self.holding or obj.name == situation.holding:
            return False
        if not net.has_feature(obj.name, self.feature):
            return False
        d = situation.distance(obj)
        return d <= CLOSE_M if self.near else d > NEAR_M

    def call(self, obj: Seen) -> PrimitiveCall:
        """Parameters passed to the primitive for this object of attention."""
        if self.primitive == GRIP:
            return PrimitiveCall(primitive=GRIP, obj=obj.name, close=True)
        return PrimitiveCall(primitive=GO_TO, x=obj.x, y=obj.y, stop_m=STOP_M)

    def satisfied(self, net: Network, situation: Situation, category: str | None) -> bool:
        """Whether this action's effect already holds (so its context can be skipped or ends)."""
        def in_cat(name: str) -> bool:
            return category is None or category in net.ancestors(name) or name == category

        if self.name == "Grab":
            return situation.holding is not None and in_cat(situation.holding)
        if self.name == "Move to Safe Location":
            targets = [o for o in situation.seen if in_cat(o.name) and net.has_feature(o.name, self.feature)]
            lying = [o for o in situation.seen if net.has_feature(o.name, "Graspable")]
            return situation.holding is None and any(
                math.hypot(r.x - t.x, r.y - t.y) <= NEAR_M + STOP_M for r in lying for t in targets
            )
        # Explore and Reach: done once an object of attention is near
        return situation.holding is None and any(
            in_cat(o.name) and net.has_feature(o.name, self.feature) and situation.distance(o) <= NEAR_M
            for o in situation.seen
        )


ACTIONS: Mapping[str, Action] = {
    a.name: a
    for a in (
        Action("Explore and Reach", GO_TO, "Explorable", holding=False, near=False, context_label="Find"),
        Action("Grab", GRIP, "Graspable", holding=False, near=True, context_label="Get"),
        Action("Move to Safe Location", GO_TO, "Explorable", holding=True, near=False, context_label="Move"),
    )
}


def recognise_action(call: PrimitiveCall, holding: bool) -> str | None:
    """Which predefined action a tutor's tele-operation command is (None: a release, no action)."""
    if call.primitive == GRIP and not call.close:
        return None
    for name in sorted(ACTIONS):
        action = ACTIONS[name]
        if action.primitive == call.primitive and action.holding == holding:
            return name
    return None
