""""No, I meant the blue one": the last command re-targeted by a correction."""

from __future__ import annotations

from schemas.terms import Predicate, Term, Variable, conj, conjuncts, substitute


def corrected(last: Term | None, correction: Term) -> Term | None:
    """The last command with its reference re-described: 'grab the block' + 'the blue one' ->
    'grab the blue block' (the kind is kept, the other properties replaced); 'grab the plate' +
    'the knife' -> 'grab the knife' (a kind said replaces the kind)."""
    term = last
    if not isinstance(term, Predicate) or term.arity != 3:
        return None
    core, *refs = conjuncts(term.args[2])
    said = [p for p in conjuncts(correction)[1:] if isinstance(p, Predicate) and p.arity == 1]
    words = [p.name for p in said if p.name not in ("definite", "indefinite", "familiar", "activated", "inFocus")]
    variables_ = [r.args[0] for r in refs if isinstance(r, Predicate) and r.arity == 1]
    if not variables_ or not words:
        return None
    target = _corrected_reference(core, refs, variables_, words)
    kinds = [r for r in refs if isinstance(r, Predicate) and r.args[0] == target and r.name not in ADJECTIVE_LIKE
             and r.name not in ("definite", "indefinite", "familiar", "activated", "inFocus")]
    if any(w not in ADJECTIVE_LIKE for w in words):
        kinds = []
    elif kinds and "_" in kinds[0].name and kinds[0].name.split("_", 1)[0] in ADJECTIVE_LIKE:
        kinds = [Predicate(kinds[0].name.split("_", 1)[1], (target,))]  # "red_block" + "the blue one": a block
    kept = [r for r in refs if not (isinstance(r, Predicate) and r.args[0] == target)]
    new = kept + kinds[:1] + [Predicate(w, (target,)) for w in words if w not in {k.name for k in kinds}] + [
        Predicate("definite", (target,))]
    return Predicate(term.name, term.args[:2] + (conj([core, *new]),))


def _corrected_reference(core: Term, refs: list, variables_: list, words: list[str]):
    """The reference a correction re-describes: the one of the kind it names ("put the red block on
    the plate" + "no, the knife": a kind of neither, so the thing acted on; + "the other block": the
    block), else the thing the action is done to (its first argument after the actor), else the last."""
    named = [w for w in words if noun_of(w)]
    kinds = {r.args[0]: noun_of(r.name) for r in refs if isinstance(r, Predicate) and r.arity == 1 and noun_of(r.name)}
    of_kind = [v for v in variables_ if named and kinds.get(v) in named]
    if of_kind:
        return of_kind[-1]
    acted_on = [a for a in getattr(core, "args", ())[1:] if isinstance(a, Variable) and a in variables_]
    return acted_on[0] if acted_on else variables_[-1]


PUT = "putObject"  # the placement a place said alone re-targets (engine/goals/placing.py)
PLACE = "placeAt"  # a place said alone, "on the plate" (acts.PLACE_ANSWER)


def placed_again(last: Term | None, place: Term) -> Term | None:
    """'Put the cup next to the plate.' + 'No, on the knife.': the last placement with its place
    said again (the relation and the thing it is taken from replaced, the object kept); None
    when the last command placed nothing or the words are no place."""
    term = last
    said = conjuncts(place)
    if not (isinstance(term, Predicate) and term.arity == 3 and isinstance(said[0], Predicate)
            and said[0].name == PLACE and said[0].arity == 2):
        return None
    core, *refs = conjuncts(term.args[2])
    if not (isinstance(core, Predicate) and core.name == PUT and core.arity == 4):
        return None
    old = core.args[3]
    taken = {str(a) for r in refs if isinstance(r, Predicate) for a in r.args} | {str(a) for a in core.args}
    fresh = next(Variable(f"P{i}") for i in range(len(taken) + 1) if f"P{i}" not in taken)
    relation, reference = said[0].args
    renamed = [substitute(p, {reference.name: fresh}) if isinstance(reference, Variable) else p for p in said[1:]]
    kept = [r for r in refs if not (isinstance(r, Predicate) and old in r.args)]
    put = Predicate(PUT, core.args[:2] + (relation, fresh if isinstance(reference, Variable) else reference))
    return Predicate(term.name, term.args[:2] + (conj([put, *kept, *renamed]),))


VACUOUS = ("one", "thing", "item")  # the lexicon's vacuous properties ("the blue one")


def claim_as_answer(semantics: Term) -> Term | None:
    """'It is the blue one.' said to the robot's question which one: a claim about "it" made of
    what describes a thing, as the answer 'the blue one'; None for anything else."""
    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    claim, *refs = conjuncts(semantics.args[2])
    if not (isinstance(claim, Predicate) and claim.name == "claim" and claim.arity == 1) or len(refs) != 1:
        return None
    it = refs[0]
    if not (isinstance(it, Predicate) and it.name == "inFocus" and isinstance(it.args[0], Variable)):
        return None
    x = it.args[0]
    said = [p for p in conjuncts(claim.args[0]) if isinstance(p, Predicate) and x in p.args and p.name != "negated"]
    if len(said) != len(conjuncts(claim.args[0])):
        return None
    kept = [p for p in said if not (p.arity == 1 and p.name in VACUOUS)]
    return Predicate("REPLY", semantics.args[:2] + (conj([x, *kept, Predicate("definite", (x,))]),))


def correction_first(content: Term) -> Term:
    """A reply's content with its correction(X) conjunct first, where a parse put it."""
    parts = conjuncts(content)
    marked = [p for p in parts if isinstance(p, Predicate) and p.name == "correction"]
    return conj(marked[:1] + [p for p in parts if p is not (marked[0] if marked else None)]) if marked else content


def says_other(content: Term) -> bool:
    """'The other one.': a description said alone whose words include 'other'."""
    core, *said = conjuncts(content)
    return isinstance(core, Variable) and any(isinstance(p, Predicate) and p.name == "other" for p in said)


def as_correction(content: Term) -> Term:
    """X ∧ other(X) ∧ definite(X) -> correction(X) ∧ other(X) ∧ definite(X)."""
    core, *said = conjuncts(content)
    return conj([Predicate("correction", (core,)), *said])


ADJECTIVE_LIKE = ("red", "blue", "green", "yellow", "white", "black", "orange", "purple", "grey", "brown", "silver",
                   "left", "right", "middle", "big", "small", "large", "one", "thing", "other")


def with_last_kind(last: Term | None, semantics: Term) -> Term | None:
    """'Grab the red block.' ... 'Point at the blue one.': a command whose object is said with
    'one' and no noun, given the noun of the last command's object (one-anaphora); None when it
    has a noun, or the last command had none."""
    term = last
    core = _instructed(semantics)
    if not isinstance(term, Predicate) or term.arity != 3 or core is None:
        return None
    _, *last_refs = conjuncts(term.args[2])
    targets = [r.args[0] for r in last_refs if isinstance(r, Predicate) and r.arity == 1]
    kinds = [noun_of(r.name) for r in last_refs if isinstance(r, Predicate) and r.arity == 1 and targets
             and r.args[0] == targets[-1] and noun_of(r.name)]
    said = [p for p in conjuncts(semantics.args[2])[1:] if isinstance(p, Predicate) and p.arity == 1]
    objects = [a for a in core.args[1:] if isinstance(a, Variable)]
    if not kinds or not objects:
        return None
    x = objects[0]
    about = [p.name for p in said if p.args[0] == x and p.name not in ("definite", "indefinite", "familiar",
                                                                         "activated", "inFocus")]
    if not about or any(noun_of(name) for name in about):
        return None
    return Predicate(semantics.name, semantics.args[:2] + (conj([*conjuncts(semantics.args[2]),
                                                                    Predicate(kinds[0], (x,))]),))


def _instructed(semantics: Term) -> Predicate | None:
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return None
    core = conjuncts(semantics.args[2])[0]
    return core if isinstance(core, Predicate) else None


def noun_of(name: str) -> str:
    """The noun a property names ('block' of red_block, block), or '' for an adjective or a marker."""
    if name in ADJECTIVE_LIKE or name in ("definite", "indefinite", "familiar", "activated", "inFocus", "correction"):
        return ""
    first, _, rest = name.partition("_")
    return rest if rest and first in ADJECTIVE_LIKE else name
