"""The clarification dialogue of table 1 and section 6.2.1, and the robot's belief sentence.

Forget <object> drops every objective of the current action with <object> as a referent;
Also consider <o1> <relation> <o2> adds relation(o1, o2); Only consider <object> keeps only
the objectives with <object> as a referent. "I did that" and "let's move on" step the
execution. The robot states at most five objectives, sampled with an explicit rng.
"""

from __future__ import annotations

from typing import Callable, Mapping, Sequence, Union

import msgspec
import numpy as np

from common.relation_forms import RELATION_PHRASES, normalise
from engine.transparency.relations import Relation
from schemas.tasks import AlsoConsider, Forget, GoalEdit, OnlyConsider, Retract

SAID_AT_MOST = 5


class DidThat(msgspec.Struct, frozen=True, tag="did_that"):
    """"Okay Simon, I did that": the object is picked up; the robot says where it goes."""


class MoveOn(msgspec.Struct, frozen=True, tag="move_on"):
    """"Okay Simon, let's move on": next action of the linearised plan."""


Clarification = Union[Forget, AlsoConsider, OnlyConsider, Retract, DidThat, MoveOn]


def edit_objectives(objectives: Sequence[Relation], edit: GoalEdit) -> tuple[Relation, ...]:
    """The objectives after one forget / also-consider / only-consider, sorted."""
    if isinstance(edit, Forget):
        kept = [r for r in objectives if edit.object not in (r.a, r.b)]
    elif isinstance(edit, OnlyConsider):
        kept = [r for r in objectives if edit.object in (r.a, r.b)]
    elif isinstance(edit, AlsoConsider):
        kept = list(objectives) + [edit.relation]
    else:
        raise TypeError(f"not a goal edit: {edit!r}")
    return tuple(sorted(set(kept)))


def distinct(objectives: Sequence[Relation]) -> tuple[Relation, ...]:
    """One relation of each set that says the same (Left_Of(a,b) is Right_Of(b,a)), in order."""
    seen: set[Relation] = set()
    out = []
    for r in objectives:
        if normalise(r) not in seen:
            seen.add(normalise(r))
            out.append(r)
    return tuple(out)


def sample_objectives(objectives: Sequence[Relation], rng: np.random.Generator, k: int = SAID_AT_MOST) -> tuple[Relation, ...]:
    """Up to k objectives drawn without replacement, in the order drawn."""
    pool = sorted(set(objectives))
    if len(pool) <= k:
        return tuple(pool)
    return tuple(pool[i] for i in rng.choice(len(pool), size=k, replace=False))


def object_name(object_id: str) -> str:
    """Default spoken name of an id: 'tag_17' → 'tag 17', 'blue_block' → 'the blue block'."""
    if object_id.startswith("tag_"):
        return object_id.replace("_", " ")
    return "the " + object_id.replace("_", " ")


def relation_word(name: str) -> str:
    """'Next_To' -> 'next to', as the belief sentence says it."""
    return RELATION_PHRASES.get(name, name)


def relation_phrase(r: Relation, name: Callable[[str], str] = object_name) -> str:
    """'the blue block to be next to the blue keystone'."""
    return f"{name(r.a)} to be {relation_word(r.name)} {name(r.b)}"


def explain_goal(goal: Sequence[Relation], names: Mapping[str, str] | None = None) -> str:
    """The robot's sentence 'I believe the objective is for ... and ...' for the given objectives."""
    def name(oid: str) -> str:
        return names[oid] if names and oid in names else object_name(oid)

    parts = [relation_phrase(r, name) for r in goal]
    if not parts:
        return "I don't believe there is any objective."
    body = parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " and " + parts[-1]
    return f"I believe the objective is for {body}."
