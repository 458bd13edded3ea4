"""A group said before the command that picks one of it (issue 27.3, the reference family): "Of the
two blue blocks closest to me, pick up the one that is closest to you." The grammar reads the
group said first as `amongGroup(GROUP, ACT)` around the command (lexicon: "of", "out of", "among"
as (S/S)/NP); here it becomes the command with its object picked among the group,
part(among,x,GROUP), as "the one ... among the two blue blocks" reads (positions.in_part)."""

from __future__ import annotations

from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

AROUND_THE_COMMAND = "amongGroup"
ACTS = ("INSTRUCT", "STATEMENT", "REPLY", "QUESTION", "SOCIAL")


def attached(top: Term, refs: list[Term]) -> Term | None:
    """ACT(speaker, self, content ∧ part(among,OBJECT,GROUP) ∧ refs) for amongGroup(GROUP, ACT(...)),
    OBJECT the command's object; None when `top` is no such group, or the command has no object."""
    if not (isinstance(top, Predicate) and top.name == AROUND_THE_COMMAND and top.arity == 2):
        return None
    group, act = top.args
    if not (isinstance(act, Predicate) and act.name in ACTS and act.arity == 3 and isinstance(group, Variable)):
        return None
    core = conjuncts(act.args[2])[0]
    picked = core.args[1] if isinstance(core, Predicate) and core.arity >= 2 else core
    if not isinstance(picked, Variable):
        return None
    among = Predicate("part", (Constant("among"), picked, group))
    return Predicate(act.name, (act.args[0], act.args[1], conj([act.args[2], among, *refs])))
