""""It" prefers what is held when the verb acts on the held object: after "Grab the cup." "Point
at the knife.", "Move it up." moves the cup (moving needs it in the robot's hand), and "Put it on
the plate." puts the cup there (putting what it holds is what it can do at once), while "Find
it." finds the knife (the last thing mentioned); "Here, take it." takes what the speaker holds."""

from __future__ import annotations

import msgspec

from engine import world
from engine.goals import placing
from engine.language import acts, free_hand
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Term, Variable, conjuncts

PRONOUN_MARKERS = ("inFocus",)  # what the parser writes for "it"
HELD = Predicate("holding", (Variable("?actor"), Variable("?object")))  # a primitive's precondition: its object in the actor's hand
GRASP = "graspObject"


def held_instead(state, robot: str, said: Term, refs: ReferenceState, resolution, speaker: str,
                 will_hold=None):
    """The resolution with "it" taken for the one object held by whoever the action needs it
    from (the robot, for an action with a precondition holding(?actor,?object); the speaker, for
    a grasp: "here, take it"), when "it" was resolved to another one; as it was otherwise.
    `will_hold()`: what the robot's hand will hold when this command starts ("Grab the knife and
    put it on the plate." with the cup in hand: the knife, the cup put down first); what it
    holds now without it."""
    if resolution.status != "resolved":
        return resolution
    found = _pronoun_object(state, robot, said, speaker)
    if found is None:
        return resolution
    pronoun, holder = found
    held = will_hold() if holder == robot and will_hold is not None else free_hand.held(state.world, holder)
    bound = resolution.bindings.get(pronoun)
    if len(held) != 1 or bound is None:
        return resolution
    percepts = {e.ref_id: e.percept for e in refs.entities}
    if percepts.get(bound, bound) == held[0]:
        return resolution
    # the reference that names it, else the object itself (the goal manager takes object ids)
    held_ref = next((e.ref_id for e in refs.entities if e.percept == held[0]), held[0])
    core = acts.core(resolution.semantics)
    args = tuple(Constant(held_ref) if i == 1 and str(a) == bound else a for i, a in enumerate(core.args))
    act = resolution.semantics
    semantics = Predicate(act.name, act.args[:2] + (Predicate(core.name, args),))
    return msgspec.structs.replace(resolution, semantics=semantics, bindings={**resolution.bindings, pronoun: held_ref})


def _pronoun_object(state, robot: str, said: Term, speaker: str) -> tuple[str, str] | None:
    """(the variable of an action's object said as "it", whose hand it is wanted from)."""
    if not (isinstance(said, Predicate) and said.name == "INSTRUCT" and said.arity == 3):
        return None
    core, *refs = conjuncts(said.args[2])
    if not isinstance(core, Predicate) or core.arity < 2 or not isinstance(core.args[1], Variable):
        return None
    variable = core.args[1].name
    if not any(isinstance(r, Predicate) and r.name in PRONOUN_MARKERS and str(r.args[0]) == variable for r in refs):
        return None
    if core.name == GRASP:
        return variable, speaker
    if core.name == placing.PUT:  # "Put it on the plate.": putting takes what it holds, if it holds one
        return variable, robot
    found = world.primitive(state.world, core.name)
    if found is None or HELD not in found[1].preconditions:
        return None
    return variable, robot
