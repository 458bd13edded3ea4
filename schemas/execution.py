"""A goal being carried out, as a value: its stack of frames and what it waits on (seed 000, 3.1-3.2)."""

from __future__ import annotations

from typing import Literal

import msgspec

from schemas.scripts import Node, Step
from schemas.terms import Term

WaitKind = Literal["action", "observe", "timer", "answer"]  # answer: a question to the teacher
FrameKind = Literal["primitive", "script", "block", "operator"]
Phase = Literal["pre", "overall", "run", "branch", "effects"]
ConditionRole = Literal["pre", "overall", "effect", "if", "until"]


class Wait(msgspec.Struct, frozen=True, omit_defaults=True):
    kind: WaitKind
    request_id: int
    adapter: str
    deadline_ns: int
    condition: str = ""  # the grounded predicate being observed
    other_agent: bool = False  # waiting on another agent to act: the engine is quiescent
    on_false: ConditionRole | Literal[""] = ""  # the role of the condition being observed


class Frame(msgspec.Struct, frozen=True, omit_defaults=True):
    kind: FrameKind
    name: str
    actor: str
    args: tuple[str, ...]
    bindings: dict[str, str] = {}
    nodes: tuple[Node, ...] = ()
    pc: int = 0
    phase: Phase = "pre"
    index: int = 0  # which condition or effect is being checked
    until: str = ""  # a repeat block's condition
    watches: tuple[int, ...] = ()  # request ids of concurrent overall-condition observers
    pre: tuple[str, ...] = ()
    overall: tuple[str, ...] = ()
    effects: tuple[str, ...] = ()
    adapter: str = ""

    @property
    def step(self) -> Step:
        return Step(self.actor, self.name, self.args)


class Active(msgspec.Struct, frozen=True, omit_defaults=True):
    goal_id: int
    goal: Term
    by: str
    stack: tuple[Frame, ...] = ()
    wait: Wait | None = None
