"""What the robot says it will do when one utterance asks for several things: one sentence over
every goal of the utterance, in the order they are done. A group's plan ("I will point to the blue
block, then point to the red block.") is said while its part is resolved; when the utterance goes
on with other things ("Point at the blocks and the cup."), that plan would say only part of what
is done, so it becomes the whole: "I will point to the blue block, then point to the red block,
then point to the cup."."""

from __future__ import annotations

from collections.abc import Callable

import msgspec

from engine.language import quantified
from schemas import events
from schemas.terms import Predicate


def cover_every_goal(out: list, mark: int, plans: list, phrase: Callable[[Predicate], str],
                     does: Callable[[str], bool]) -> None:
    """In `out` from `mark`: the plans said (`plans`) replaced by one that names every goal
    submitted, in order, where a plan names only some of them; nothing when no plan was said or a
    goal is not one the robot does (its refusal says why)."""
    said = [i for i in range(mark, len(out)) if any(out[i] is p for p in plans)]
    goals = [e.goal for e in out[mark:] if isinstance(e, events.GoalSubmitted) and isinstance(e.goal, Predicate)]
    if not said:
        return
    whole = quantified.planned(goals, phrase, does)
    if whole is None or whole == out[said[0]].text:
        return
    first = msgspec.structs.replace(out[said[0]], text=whole)
    plans[:] = [p for p in plans if not any(p is out[i] for i in said)] + [first]
    out[said[0]] = first
    for i in reversed(said[1:]):
        del out[i]
