"""The `tasks` projection's view and its subsystem for reading a journal: each task's plan and
goal derived from the demonstrations the snapshot holds (`engine.tasks.projection`), with the
pure plan queries of `engine.transparency.learning` (numpy only: no relation models, no data
file, no scipy)."""

from __future__ import annotations

import msgspec

from engine import fold
from engine.tasks.projection import FOLDS, NAME, Tasks, initial, relation_texts
from schemas.tasks import Relation


# The plan queries are imported where they are used: numpy alone takes a third of a second,
# and a journal with no task (the handover) is read without it.
def learned_goal(tasks: Tasks, name: str = "") -> tuple[Relation, ...]:
    """The learned goal of a task (the current one by default), after its clarifications."""
    from engine.transparency import learning

    return learning.learned_goal(tasks.learning, name)


def state_view(tasks: Tasks) -> dict:
    ls = tasks.learning
    out: dict = {"mode": ls.mode, "current": ls.current, "tasks": {}}
    if ls.execution is not None:
        ex = ls.execution
        out["execution"] = {"task": ex.task, "order": list(ex.order), "index": ex.index, "phase": ex.phase}
    for t in ls.tasks:
        entry = {
            "demonstrations": [{"order": list(d.order), "changed": list(relation_texts(d.changed))}
                               for d in t.demonstrations],
            "clarifications": [{"object": o, "edit": msgspec.to_builtins(e)} for o, e in t.clarifications],
        }
        if t.demonstrations:
            from engine.transparency import learning, plans

            p = learning.plan(ls, t.name)
            entry["goal"] = list(relation_texts(p.goal()))
            entry["plan"] = plans.plan_text(p)
        out["tasks"][t.name] = entry
    return {"tasks": out}


PROJECTION = fold.Subsystem(name=NAME, initial=initial, folds=FOLDS, state_view=state_view)
