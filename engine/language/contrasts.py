"""A colour said alone right after a command about a thing of another colour: the thing meant
instead ("Grab the red block." "Blue." / "The blue one." / "The blue block."), as "No, the blue one"
is. The colour contrasts with the one the command said, and the kind (if said) is the command's:
a thing of another kind said alone ("The knife.") is still asked about ("What should I do with
the knife?"), and a colour the command said ("Red.") is no contrast."""

from __future__ import annotations

from engine.language.corrections import noun_of
from schemas.terms import Predicate, Term, Variable, conjuncts

COLOURS = frozenset({"red", "blue", "green", "yellow", "white", "black", "orange", "purple", "grey", "brown", "silver",
                     "pink", "gray"})
MARKERS = frozenset({"definite", "indefinite", "familiar", "activated", "inFocus"})


def contrasts(last: Term | None, content: Term) -> bool:
    """Whether a description said alone (X ∧ blue(X) ∧ ...) names a colour other than the one the
    last instruction said of the thing it acted on, and no kind but that thing's."""
    if not (isinstance(last, Predicate) and last.name == "INSTRUCT" and last.arity == 3):
        return False
    core, *said = conjuncts(content)
    if not isinstance(core, Variable):
        return False
    colours, kinds = _described(said, core)
    if not colours:
        return False
    action, *refs = conjuncts(last.args[2])
    acted_on = next((a for a in getattr(action, "args", ())[1:] if isinstance(a, Variable)), None)
    if acted_on is None:
        return False
    were, kind = _described(refs, acted_on)
    return bool(were) and not colours & were and kinds <= kind and bool(kind)


def _described(parts: list, x: Variable) -> tuple[frozenset[str], frozenset[str]]:
    """The colours and kinds said of `x` ('blue_block' says both)."""
    colours, kinds = set(), set()
    for p in parts:
        if not (isinstance(p, Predicate) and p.arity == 1 and p.args[0] == x) or p.name in MARKERS:
            continue
        first, _, rest = p.name.partition("_")
        if first in COLOURS:
            colours.add(first)
        if noun_of(p.name) and (rest or first not in COLOURS):
            kinds.add(noun_of(p.name))
    return frozenset(colours), frozenset(kinds)
