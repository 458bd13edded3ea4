"""What a blocks agent on a screen does that the robot at its table cannot, said in one sentence
(docs/language/terse.md):

- making a new thing ("add a red block", "add row of blue blocks", "create a new block"): it has
  only the things on its table. With a place said, "add" puts a thing it has there ("add the red
  block to the plate": the lexicon's putObject) and never comes here;
- putting a thing between two others ("put the red block between the cup and the plate"): each of
  its placements is by one thing (on, next to, left or right of, in front of, behind it)."""

from __future__ import annotations

from engine.goals import placing
from engine.language import acts
from engine.nlu import quantities
from engine.nlu.lexicon import load
from schemas.terms import Constant, Predicate, Term, Variable, conjuncts

MAKE = "makeObject"  # the lexicon's verbs of making a thing
ADD = "addObject"  # "add X to Y": a new X is made (refused), a thing it has is put (engine/nlu/partitives.py)
_NEW = frozenset({"indefinite", "plural"})  # "add a red block to the plate", "add red blocks on top"
BETWEEN = "between"  # the lexicon's relation of a thing between two others
# What a noun phrase's determiner and number add to its variable: not what the thing is.
_NOT_A_KIND = frozenset({"plural", "every", "definite", "indefinite", "familiar", "activated", "inFocus", "seen", "anyOf"})


def refusal(semantics: Term | None) -> str | None:
    """The sentence that refuses an instruction the robot cannot do for one of the reasons above;
    None for any other."""
    core = acts.core(semantics)
    if core is None:
        return None
    if core.name == MAKE or (core.name == ADD and _asked_new(semantics, core)):
        return f"I cannot make {_new(semantics, core)}: I can only move the things on this table."
    if core.name in (placing.PUT, ADD) and _put_between(semantics, core):
        return (f"I cannot put {_the(semantics, core)} between two things: I can put it on, next to, in front of, behind,"
                f" or to the left or right of one of them.")
    return None


def _asked_new(semantics: Term, core: Predicate) -> bool:
    """Whether the thing added is a new one: said as one ("a", "another", a number, a plural), or
    put at a place that names no thing ("add red to one, two, three": columns of a screen)."""
    _, names = _said_of(semantics, core)
    at = core.args[3] if len(core.args) > 3 else None
    place = Predicate(core.name, (core.args[0], at)) if isinstance(at, Variable) else None
    unnamed = place is not None and _said_of(semantics, place)[0] == "thing"
    return bool(names & _NEW) or any(n.startswith("count_") for n in names) or unnamed


def _put_between(semantics: Term, core: Predicate) -> bool:
    """putObject(self,X) ∧ related(between,X,Y) ...: the place of "put" said as "between" (its own
    reading, or the thing's description when the verb has no place of its own)."""
    if len(core.args) != 2:
        return len(core.args) > 2 and core.args[2] == Constant(BETWEEN)
    thing = core.args[1]
    return any(isinstance(c, Predicate) and c.name in ("related", "around") and c.arity == 3  # "between two blocks": around
               and c.args[0] == Constant(BETWEEN) and c.args[1] == thing for c in conjuncts(semantics.args[2]))


def _said_of(semantics: Term, core: Predicate) -> tuple[str, set[str]]:
    """The kind said of the thing acted on ('red_block'; 'thing' when none) and its markers."""
    thing = core.args[1] if len(core.args) > 1 else None
    said = [p for p in conjuncts(semantics.args[2]) if isinstance(p, Predicate) and p.args == (thing,)]
    names = {p.name for p in said}
    kind = next((p.name for p in said if p.name not in _NOT_A_KIND and not p.name.startswith("count_")), "thing")
    return (f"{kind} one" if kind in load().adjectives else kind.replace("_", " ")), names


def _new(semantics: Term, core: Predicate) -> str:
    """'a new red block', 'new blue blocks'."""
    noun, names = _said_of(semantics, core)
    return f"new {quantities.plural_of(noun)}" if "plural" in names else f"a new {noun}"


def _the(semantics: Term, core: Predicate) -> str:
    """'the red block', 'the blocks', 'it'."""
    noun, names = _said_of(semantics, core)
    if "inFocus" in names or noun == "thing":
        return "them" if "plural" in names else "it"
    return f"the {quantities.plural_of(noun)}" if "plural" in names else f"the {noun}"
