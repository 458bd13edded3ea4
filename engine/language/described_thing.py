"""A thing named by a noun the robot has no kind for, with a description that picks out one thing in
sight: "Grab the red gizmo." -> "I do not see a red gizmo. Do you mean the red block?"
(docs/language/attribute_things.md section 4). The noun is left out and the rest of the
description resolved as any is (the colours, sizes, places and superlatives of engine/nlu/references.py);
asked about only when that leaves one thing and the description says more than the noun: "grab the
gizmo" alone picks out nothing, and is said as a thing it lacks. The step after meant_thing's kind
close to the noun (a "mug", the cup): a noun close to no kind in sight."""

from __future__ import annotations

from schemas.references import ReferenceState
from schemas.terms import Predicate, conj, conjuncts

_MARKERS = frozenset({"definite", "indefinite", "familiar", "activated", "inFocus", "plural", "every"})


def picked(turn, before: ReferenceState, semantics: Predicate, noun: Predicate):
    """(the command without the noun, the references, the thing's percept) when the
    rest of the description picks out one thing; (None, before, None) when it does not."""
    x = noun.args[0]
    described = [p for p in conjuncts(semantics.args[2])[1:] if p is not noun and _of(p, x)]
    if not described:
        return None, before, None
    meant = Predicate(semantics.name, semantics.args[:2] + (conj([p for p in conjuncts(semantics.args[2]) if p is not noun]),))
    refs, resolution = turn.nlu.resolve(before, meant, turn.speaker)
    if resolution.status != "resolved" or resolution.hypothesised:
        return None, before, None
    return meant, refs, resolution.bindings.get(str(x))


def after_a_failure(turn, lexicon, semantics: Predicate, noun: Predicate) -> bool:
    """Whether a description that fitted nothing ("the red doodad closest to you") is asked about:
    its action is one the robot knows, its noun was said, and a colour or a size of it was (not only
    "other", a part or a count: "the other side of the cup", "three of them")."""
    from engine.language import checks

    x = noun.args[0]
    said = turn.heard.text.lower().split() if turn.heard is not None else ()
    attributes = [p for p in conjuncts(semantics.args[2]) if isinstance(p, Predicate) and p.args == (x,)
                  and (p.name in lexicon.colours or p.name in lexicon.sizes)]
    return bool(attributes) and noun.name in said and checks.known_or_asked(turn, semantics)


def a_new_word(turn, lexicon, word: str) -> bool:
    """A word the lexicon and the dictionary do not know, said where a noun is ("the red gizmo"):
    a thing's name of the person's own (not a term of the parser's: "anyOf")."""
    from engine.nlu import dictionary

    said = turn.heard.text.lower().split() if turn.heard is not None else ()
    return word in said and not lexicon.knows(word) and not dictionary.kinds(word)


def _of(p, x) -> bool:
    """Whether a conjunct describes x (a property, a relation or a superlative of it), not a marker."""
    return isinstance(p, Predicate) and p.name not in _MARKERS and x in p.args
