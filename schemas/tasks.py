"""Task learning (seed 002) as values: relations, beliefs, demonstrations, clarifications, the learning state.

The transitions are `engine.transparency.learning`; these are what its events carry."""

from __future__ import annotations

from typing import Union

import msgspec

Position = tuple[float, float, float]
DEFAULT_THRESHOLD = 0.99  # an objective is kept if it held in at least this share of demonstrations (see engine.transparency.goals)


class Relation(msgspec.Struct, frozen=True, omit_defaults=True, order=True):
    """A grounded first-order relation name(a, b) between two object ids."""

    name: str
    a: str
    b: str

    def __str__(self) -> str:
        return f"{self.name}({self.a},{self.b})"


class PlanAction(msgspec.Struct, frozen=True, omit_defaults=True):
    """A primitive Move(<object>) action and its objectives."""

    object: str
    objectives: tuple[Relation, ...] = ()

    @property
    def name(self) -> str:
        return f"Move({self.object})"


class Plan(msgspec.Struct, frozen=True, omit_defaults=True):
    """A partial-order plan: actions by object, ordering constraints and their tree."""

    actions: tuple[PlanAction, ...] = ()
    constraints: tuple[tuple[str, str], ...] = ()  # (before, after), sorted
    tree: tuple[tuple[str, tuple[str, ...]], ...] = ()  # node → children that precede it

    def action(self, obj: str) -> PlanAction | None:
        """The action moving `obj`, if the plan has one."""
        for a in self.actions:
            if a.object == obj:
                return a
        return None

    def goal(self) -> tuple[Relation, ...]:
        """The task goal: the sum total of the actions' objectives, sorted and unique."""
        return tuple(sorted({r for a in self.actions for r in a.objectives}))


class Belief(msgspec.Struct, frozen=True, omit_defaults=True):
    """What the robot believes about one object (one fiducial tag)."""

    id: str
    type: str = ""
    colour: str = ""
    shape: str = ""
    position: Position = (0.0, 0.0, 0.0)
    orientation: float = 0.0
    time: float = 0.0

    @property
    def label(self) -> str:
        """Spoken name: 'the blue block', 'tag 17'."""
        return describe(self)


class Beliefs(msgspec.Struct, frozen=True, omit_defaults=True):
    """The belief set B, sorted by object id."""

    objects: tuple[Belief, ...] = ()

    def get(self, object_id: str) -> Belief | None:
        """The belief about `object_id`, if any."""
        for b in self.objects:
            if b.id == object_id:
                return b
        return None

    def positions(self) -> dict[str, Position]:
        """Object id → position, inserted in sorted id order."""
        return {b.id: b.position for b in self.objects}

    @property
    def ids(self) -> tuple[str, ...]:
        return tuple(b.id for b in self.objects)


def describe(belief: Belief) -> str:
    """The spoken noun phrase for an object."""
    if belief.type == "tag" or not (belief.colour or belief.shape or belief.type):
        return belief.id.replace("_", " ")
    noun = belief.shape or belief.type
    return f"the {belief.colour} {noun}".replace("  ", " ")


class MoveObserved(msgspec.Struct, frozen=True, omit_defaults=True):
    """One segmented primitive move action, Move(object)."""

    object: str
    objectives: tuple[Relation, ...]
    displacement: float
    moved: tuple[str, ...] = ()


class Forget(msgspec.Struct, frozen=True, omit_defaults=True, tag="forget"):
    """"Forget about <object>"."""

    object: str

    def __str__(self) -> str:
        return f"forget({self.object})"


class AlsoConsider(msgspec.Struct, frozen=True, omit_defaults=True, tag="also_consider"):
    """"Also consider <object1> <relation> <object2>"."""

    relation: Relation

    def __str__(self) -> str:
        return f"also_consider({self.relation})"


class OnlyConsider(msgspec.Struct, frozen=True, omit_defaults=True, tag="only_consider"):
    """"Only consider <object>"."""

    object: str

    def __str__(self) -> str:
        return f"only_consider({self.object})"


class Retract(msgspec.Struct, frozen=True, omit_defaults=True, tag="retract"):
    """"No, not that one": takes back the task's clarification number `clarification` (from 1),
    which stays in the list, retracted, as said."""

    clarification: int


GoalEdit = Union[Forget, AlsoConsider, OnlyConsider, Retract]


IDLE = "idle"


DEMONSTRATING = "demonstrating"


MOVING = "moving"


EXECUTING = "executing"


class Demonstration(msgspec.Struct, frozen=True, omit_defaults=True):
    """One demonstration: its move actions in order and the relations the whole of it changed."""

    moves: tuple[MoveObserved, ...] = ()
    changed: tuple[Relation, ...] = ()

    @property
    def order(self) -> tuple[str, ...]:
        return tuple(m.object for m in self.moves)


class Task(msgspec.Struct, frozen=True, omit_defaults=True):
    """A task being learned: demonstrations and the clarifications (action object, edit)."""

    name: str
    demonstrations: tuple[Demonstration, ...] = ()
    clarifications: tuple[tuple[str, GoalEdit], ...] = ()


class Execution(msgspec.Struct, frozen=True, omit_defaults=True):
    """The robot showing a task: the linearised order and where it is in it."""

    task: str
    order: tuple[str, ...]
    index: int = 0
    phase: str = "pickup"  # "pickup" until "I did that", then "place" until "let's move on"


class LearningState(msgspec.Struct, frozen=True, omit_defaults=True):
    """Everything task learning knows; a value folded from the dialogue."""

    tasks: tuple[Task, ...] = ()
    current: str = ""
    mode: str = IDLE
    moves: tuple[MoveObserved, ...] = ()
    demo_start: Beliefs | None = None
    move_start: Beliefs | None = None
    execution: Execution | None = None
    threshold: float = DEFAULT_THRESHOLD
