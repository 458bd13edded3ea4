"""A thing said by its colour alone beside another said so (docs/language/terse.md section 2): "put
red on blue", "stack blue on red", "add brown on middle blue". With a blue block and a blue cup in
sight, "blue" is asked about ("Which one do you mean, the block or the cup?") unless the other
thing of the same command, said the same way, is of one kind that a single one of them shares:
a person who names two things by colour alone in one command names two things of one kind
(SHRDLURN's blocks), so the red block goes on the blue block. A noun said for either keeps its own
reading ("put the red block on the blue cup")."""

from __future__ import annotations

from engine.language import acts
from schemas.terms import Predicate, Variable, conj, conjuncts

_MARKERS = frozenset({"definite", "indefinite", "familiar", "activated", "inFocus", "plural", "every", "seen"})


def settled(turn, before, refs, resolution, semantics):
    """The resolution with the ambiguous thing given the kind of the other thing said by colour
    alone, when that singles one out; the one given otherwise."""
    core = acts.core(semantics)
    if core is None or not isinstance(semantics, Predicate) or semantics.arity != 3:
        return refs, resolution
    objects = [a for a in core.args[1:] if isinstance(a, Variable)]
    if len(objects) != 2:
        return refs, resolution
    said = [p for p in conjuncts(semantics.args[2]) if isinstance(p, Predicate) and p.arity == 1
            and isinstance(p.args[0], Variable) and p.name not in _MARKERS]
    colours = {v: [p.name for p in said if p.args[0] == v] for v in objects}
    from engine.nlu.lexicon import load  # the NLU is imported to decide only

    if any(len(names) != 1 or names[0] not in load().colours for names in colours.values()):
        return refs, resolution  # a noun or more than a colour said for one of them
    unique = _alone_of_its_colour(turn, colours)
    if unique is None:
        return refs, resolution
    other, kind = unique
    narrowed = Predicate(semantics.name, semantics.args[:2] + (conj([*conjuncts(semantics.args[2]),
                                                                      Predicate(kind, (other,))]),))
    settled_refs, settled_resolution = turn.nlu.resolve(before, narrowed, turn.speaker)
    return (settled_refs, settled_resolution) if settled_resolution.status == "resolved" else (refs, resolution)


def _alone_of_its_colour(turn, colours: dict) -> tuple[Variable, str] | None:
    """(the variable still ambiguous, the kind of the other), when one of the two colours is
    a single thing's in sight and the other's several things'."""
    objects = turn.state.world.objects.values()
    by_colour = {v: [o for o in objects if o.colour == names[0]] for v, names in colours.items()}
    single = [v for v, found in by_colour.items() if len(found) == 1]
    several = [v for v, found in by_colour.items() if len(found) > 1]
    if len(single) != 1 or len(several) != 1:
        return None
    kind = by_colour[single[0]][0].type
    if sum(o.type == kind for o in by_colour[several[0]]) != 1:
        return None
    return several[0], kind
