"""Seed 001's learning as values: network activation, demonstrations and their segments, learned contexts and goals, carrying out.

The transitions are `engine.contexts.*`; these are what its events carry."""

from __future__ import annotations

from typing import Literal

import msgspec

from schemas.terms import Term


class NetworkState(msgspec.Struct, frozen=True, omit_defaults=True):
    """The activated nodes at `time_ns` (sparse, in network order): position, activation, last refresh."""

    time_ns: int
    nodes: tuple[int, ...] = ()
    activation: tuple[float, ...] = ()
    refreshed_ns: tuple[int, ...] = ()


class Segment(msgspec.Struct, frozen=True, omit_defaults=True):
    """One context within one demonstration: its action and the activation samples taken
    (each sample: the activated nodes' positions and activations, as in NetworkState)."""

    context: str
    action: str
    start_ns: int
    samples: tuple[tuple[tuple[int, ...], tuple[float, ...]], ...] = ()
    end_ns: int | None = None


class Demonstration(msgspec.Struct, frozen=True, omit_defaults=True):
    """One demonstration of a goal: its contexts in the order they were taught."""

    goal: str
    segments: tuple[Segment, ...] = ()
    end_ns: int | None = None


class Context(msgspec.Struct, frozen=True, omit_defaults=True):
    """A learned context: action, object-of-attention category, kept nodes with weights, disconnected nodes."""

    name: str
    action: str
    kept: tuple[tuple[str, float], ...]
    disconnected: tuple[str, ...]
    demonstrations: int
    attention: str | None = None


class Goal(msgspec.Struct, frozen=True, omit_defaults=True):
    """A learned goal: a sequence of context names."""

    name: str
    contexts: tuple[str, ...]


class LearningState(msgspec.Struct, frozen=True, omit_defaults=True):
    """All learning state: the live network, demonstrations, learned contexts and goals."""

    names: tuple[str, ...]
    network: NetworkState
    demonstrations: tuple[Demonstration, ...] = ()
    current: Demonstration | None = None
    contexts: tuple[Context, ...] = ()
    goals: tuple[Goal, ...] = ()


class Carrying(msgspec.Struct, frozen=True, omit_defaults=True):
    """A goal being carried out: the contexts still to run (the first is running), those done,
    and the goal-manager goal in progress (`goal_id` 0 until its goal_submitted is folded)."""

    goal: str
    remaining: tuple[str, ...]
    done: tuple[str, ...] = ()
    phase: str = ""  # stroll | reach | grab | carry | release
    attention: str = ""  # the network node of the object of attention ("" while strolling)
    step: Term | None = None  # the goal-manager goal in progress
    goal_id: int = 0
    stroll_anchor: tuple[float, float] | None = None
    stroll_index: int = 0
    strolls: int = 0


class Sighting(msgspec.Struct, frozen=True, omit_defaults=True):
    """Where a tagged thing was last read, and when."""

    node: str
    x: float
    y: float
    time_ns: int


class Selected(msgspec.Struct, frozen=True, omit_defaults=True):
    """The goal selected last: how, by whom, what is still to run and what was skipped."""

    goal: str
    explicit: bool
    by: str
    pending: tuple[str, ...]
    skipped: tuple[str, ...]
    seq: int


class NodeRow(msgspec.Struct, frozen=True, forbid_unknown_fields=True):
    """One node's row of a learned context's one-way ANOVA (seed 001's tables I/III/V): the sums
    of squares between and within demonstrations and their total, their degrees of freedom, F
    ("inf" when the node did not vary within any demonstration but did between them: msgspec's
    JSON has no infinity), the critical F, whether F exceeds it (the node is disconnected) or not
    (`kept`), and the kept node's weight (equations 11-12)."""

    node: str
    BG: float
    WG: float
    T: float
    BDF: int
    WDF: int
    TDF: int
    F: float | Literal["inf"]
    F_crit: float
    significant: bool
    kept: bool
    weight: float


class Disconnected(msgspec.Struct, frozen=True):
    """A node the F test disconnected from a learned context."""

    context: str
    node: str


class NotLearned(msgspec.Struct, frozen=True):
    """A demonstrated goal that could not be learned, and why (a goal shown once, tutors who disagree)."""

    goal: str
    reason: str


class ContextTable(msgspec.Struct, frozen=True, forbid_unknown_fields=True, omit_defaults=True):
    """A learned context's ANOVA table: its goal, action and object of attention, the samples of
    each demonstration it was learned from (numbered in the goal's order), the critical F, a row
    per node that was active."""

    context: str
    action: str
    demonstrations: int
    samples: tuple[int, ...]
    F_crit: float
    rows: tuple[NodeRow, ...] = ()
    goal: str = ""
    attention: str | None = None
    demonstrations_used: tuple[int, ...] = ()
