"""A place said alone with nothing asked and no placement to correct ("On the plate.", "away from
the knife", "next to the cup"): a placement whose thing was not said, so the robot asks what to put
there ("What should I put on the plate?") and keeps the question open; the answer ("The cup.") is
the thing, and the placement goes on as if said whole. Said after a placement, the same words
correct its place (`corrections.placed_again`) as before."""

from __future__ import annotations

import msgspec

from engine.goals import placing
from engine.language import corrections
from engine.language.context import Turn
from schemas.references import Pending, ReferenceState
from schemas.terms import Constant, Predicate, Variable, conj, conjuncts

_MOVED = frozenset({"away_from"})  # a place one moves a thing from, not puts it at
THING = "X9"


def asked_what(turn: Turn, refs: ReferenceState, content) -> bool:
    """Ask what to put at the place `content` says (placeAt(on,Y) ∧ plate(Y) ∧ definite(Y)); False
    when it says no place of that kind."""
    core, *ground = conjuncts(content)
    if not (isinstance(core, Predicate) and core.name == corrections.PLACE and core.arity == 2
            and isinstance(core.args[0], Constant)):
        return False
    relation, where = core.args
    placement = Predicate(placing.PUT, (Constant("self"), Variable(THING), relation, where))
    incomplete = Predicate("INSTRUCT", (Constant(turn.speaker), Constant("self"), conj([placement, *ground])))
    candidates = tuple(sorted(turn.state.world.objects))
    asked = Pending(incomplete, turn.speaker, THING, (), candidates)
    question = f"What should I {'move' if relation.name in _MOVED else 'put'} {_place_words(turn.heard.text)}?"
    refs = msgspec.structs.replace(refs, pending=asked)
    turn.record(refs, turn.nlu.Resolution("ambiguous", semantics=incomplete, question=question,
                                          reason="a place said alone: what goes there is missing"))
    turn.say(question)
    return True


def _place_words(text: str) -> str:
    """The place as said, without its opening 'and' or 'then' and its closing stop."""
    words = text.strip().rstrip(".!").split()
    while words and words[0].lower().strip(",") in ("and", "then", "so", "um", "uh"):
        words = words[1:]
    return " ".join(words).lower()
