"""Task definitions (studies/tasks/*.toml): a task's table, its expert goal and the teacher's steps.
Nothing of the engine: the library run gives a task's table to the task learner as beliefs
(`studies.transparency.experiment.task_beliefs`), the engine is told its relation alphabet."""

from __future__ import annotations

import tomllib
from pathlib import Path

import msgspec

from common.relation_forms import parse_relation
from schemas.tasks import Belief, Relation, describe

TASKS_DIR = Path(__file__).parent


class ObjectSpec(msgspec.Struct, frozen=True):
    """One tagged object of a task's table."""

    id: str
    type: str
    position: tuple[float, float, float]
    colour: str = ""
    shape: str = ""
    fixed: bool = False  # an immutable table fiducial


class Step(msgspec.Struct, frozen=True):
    """How a teacher carries out one move: to an absolute target, or next to another object."""

    object: str
    target: tuple[float, float] | None = None
    near: str = ""
    distance: float = 0.10
    sides: tuple[str, ...] = ()


class TaskSpec(msgspec.Struct, frozen=True):
    """A task of section 7.3: its table, the expert goal (table 3) and the teacher's steps."""

    name: str
    phrase: str
    goal: tuple[str, ...]
    objects: tuple[ObjectSpec, ...]
    steps: tuple[Step, ...]
    relations: str = ""  # the relation models, a file of relations_data/ without .json ("": models.json)
    seed_task: str = ""  # the seed's task this one stands for (cleanup | door): its values, group and teachers
    ntt_group: str = ""  # the seed's design: which group ("A" or "B") teaches this task without transparency

    def expert_goal(self) -> tuple[Relation, ...]:
        """The expert goal as relations, sorted."""
        return tuple(sorted(parse_relation(g) for g in self.goal))

    def initial_positions(self) -> dict[str, tuple[float, float, float]]:
        """Object id → the expert's starting arrangement."""
        return {o.id: o.position for o in sorted(self.objects, key=lambda o: o.id)}

    def movable(self) -> tuple[str, ...]:
        """Ids a teacher can pick up, sorted."""
        return tuple(sorted(o.id for o in self.objects if not o.fixed))

    def names(self) -> dict[str, str]:
        """Id → spoken name."""
        return {o.id: describe(Belief(o.id, o.type, o.colour, o.shape)) for o in self.objects}


def task_path(name: str | Path, directory: str | Path = TASKS_DIR) -> Path:
    """studies/tasks/<name>.toml for a name, or the file itself for a path ending in .toml."""
    text = str(name)
    return Path(text) if text.endswith(".toml") else Path(directory) / f"{text}.toml"


def load_task(name: str | Path, directory: str | Path = TASKS_DIR) -> TaskSpec:
    """Read studies/tasks/<name>.toml, or a task file (a path ending in .toml); a clear error for a bad one."""
    path = task_path(name, directory)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        known = ", ".join(sorted(p.stem for p in Path(directory).glob("*.toml")))
        raise ValueError(f"no task {str(name)!r} (tasks: {known}, or a FILE.toml)") from None
    except tomllib.TOMLDecodeError as err:
        raise ValueError(f"{path}: {err}") from None
    try:
        return msgspec.convert(data, TaskSpec)
    except msgspec.ValidationError as err:
        raise ValueError(f"{path}: {err}") from None
