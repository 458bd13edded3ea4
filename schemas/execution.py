"""A goal being carried out, as a value: its stack of frames and what it waits on (seed 000, 3.1-3.2)."""

from __future__ import annotations

from typing import Literal, Union

import msgspec

from schemas.scripts import Node, Step
from schemas.terms import Predicate, Term, atom

WaitKind = Literal["action", "observe", "timer", "answer"]  # answer: a question to the teacher
FrameKind = Literal["primitive", "script", "block", "operator"]
Phase = Literal["pre", "overall", "run", "branch", "effects"]
ConditionRole = Literal["pre", "overall", "effect", "if", "until"]


TaughtKind = Literal["goal", "if", "said", "wait"]


class Teleoperation(msgspec.Struct, frozen=True, array_like=True, tag="teleop"):
    """The purpose of a tele-operation's goal (seed 001's contexts): the tutor who drove it."""

    tutor: str


class TaughtStep(msgspec.Struct, frozen=True, array_like=True, omit_defaults=True, tag="taught"):
    """The purpose of a goal that is a step taught under a condition (engine/goals/learning.py):
    "the goal is that C" (`goal`: C, grounded, the goal to reach), "if C, then ..." (`if`: C, the
    condition to check), 'say "Dinner is ready"' (`said`: the words as one constant), "wait until
    C" (`wait`: C); `done`: whether the step is done as it is taught (its condition holds now)."""

    kind: TaughtKind
    condition: Term
    done: bool = True


# A goal's purpose (`goal_submitted.purpose`): the requester's tag ("carry", "look", "continue"; "" none),
# a tele-operation's, or a taught step's.
Purpose = Union[str, Teleoperation, TaughtStep]


class Wait(msgspec.Struct, frozen=True, omit_defaults=True):
    kind: WaitKind
    request_id: int
    adapter: str
    deadline_ns: int
    condition: Term | None = None  # the grounded predicate being observed
    asked: str = ""  # an answer's: the value the teacher is asked which object it means
    other_agent: bool = False  # waiting on another agent to act: the engine is quiescent
    on_false: ConditionRole | Literal[""] = ""  # the role of the condition being observed


# A frame's bound argument: a value's name (an object, an agent, a place, a word), or a condition
# a step was given as its argument (the one `tellCan` says back), kept as its term.
Value = Union[str, Predicate]


class Frame(msgspec.Struct, frozen=True, omit_defaults=True):
    kind: FrameKind
    name: str
    actor: str
    args: tuple[Value, ...]
    bindings: dict[str, Value] = {}
    nodes: tuple[Node, ...] = ()
    pc: int = 0
    phase: Phase = "pre"
    index: int = 0  # which condition or effect is being checked
    until: Term | None = None  # a repeat block's condition
    watches: tuple[int, ...] = ()  # request ids of concurrent overall-condition observers
    pre: tuple[Term, ...] = ()
    overall: tuple[Term, ...] = ()
    effects: tuple[Term, ...] = ()
    adapter: str = ""

    @property
    def step(self) -> Step:
        """The bound step the frame performs, its values as terms."""
        return Step(atom(self.actor), self.name, tuple(value_term(a) for a in self.args))

    @property
    def names(self) -> tuple[str, ...]:
        """The arguments as the robot names them: a value's name, a condition's text form."""
        return tuple(map(str, self.args))


def value_term(value: Value) -> Term:
    """A frame's value as a term: a name is a constant (a variable, X or ?x, when it is written as one)."""
    return atom(value) if isinstance(value, str) else value


def bound_value(term: Term) -> Value:
    """A step's argument, bound, as a frame holds it: a constant's or a variable's name, or a predicate."""
    return term if isinstance(term, Predicate) else term.name


class Active(msgspec.Struct, frozen=True, omit_defaults=True):
    goal_id: int
    goal: Term
    by: str
    stack: tuple[Frame, ...] = ()
    wait: Wait | None = None
