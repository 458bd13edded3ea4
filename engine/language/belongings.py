"""Where a thing goes, said of it: "The cup goes on the plate.", "It belongs next to the knife.",
"the red block goes to the left of the plate". While the robot shows a task, such a sentence tells
it more of the task (seed 003's clarification, `alsoConsider`); with no task shown, a person who
says where a thing goes wants it put there (ARL HuRDL's Commanders: "The megaband module goes in
locker Z, top shelf."), so it is the placement the words name."""

from __future__ import annotations

from engine.language import acts
from schemas.terms import Predicate, Term, conj, conjuncts, pred

ALSO_CONSIDER = "alsoConsider"
PLACEMENTS = {"Top_Of": "on", "Next_To": "next_to", "Left_Of": "left_of", "Right_Of": "right_of"}  # relation -> placement


def as_placement(semantics: Term, showing_a_task: bool) -> Term:
    """`semantics` with "X goes REL Y" as putting X there when no task is shown; as it was otherwise
    (a relation no placement takes, "under", stays the clarification it was)."""
    if showing_a_task or acts.core_name(semantics) != ALSO_CONSIDER or not isinstance(semantics, Predicate):
        return semantics
    core, *said = conjuncts(semantics.args[2])
    relation = core.args[0] if isinstance(core, Predicate) and core.arity == 1 else None
    if not isinstance(relation, Predicate) or relation.name not in PLACEMENTS or relation.arity != 2:
        return semantics
    thing, place = relation.args
    put = pred("putObject", "self", thing, PLACEMENTS[relation.name], place)
    return Predicate(semantics.name, semantics.args[:2] + (conj([put, *said]),))
