"""Checks before acting on a resolved command: an object nothing in sight fits, an action the
robot does not know, an argument not said (the question to ask for it)."""

from __future__ import annotations

from engine import world
from engine.dialogue import descriptions, ownership, perception, rules
from engine.goals import descriptions as object_descriptions
from engine.goals import placing
from engine.language import acts, aliases, context, known, quantified
from engine.language.context import Turn
from engine.wording import generate
from schemas.references import Pending, ReferenceState
from schemas.terms import Predicate, Term, Variable


def unseen(turn: Turn, refs: ReferenceState, resolution) -> tuple[str, ...] | None:
    """The description of a hypothesised object nothing in sight fits, for a robot's action or a question."""
    w: world.World = turn.state.world
    if not w.objects or not resolution.hypothesised or not acts.acts_or_asks(resolution.semantics, turn.commands):
        return None
    if not known_or_asked(turn, resolution.semantics):
        return None  # "stack the blocks": that it cannot stack is the answer, not what it sees
    for rid in resolution.hypothesised:
        e = next((x for x in refs.entities if x.ref_id == rid), None)
        if e is None or not e.properties:
            continue
        if not any(object_descriptions.fits_words(o, e.properties) for o in w.objects.values()):
            return tuple(e.properties)
    return None


def known_or_asked(turn: Turn, semantics: Term) -> bool:
    if semantics.name != "INSTRUCT" or not isinstance(semantics, Predicate) or semantics.arity != 3:
        return True
    content = semantics.args[2]
    if isinstance(content, Predicate) and content.name == "and" and content.args:  # the action, then its descriptions
        content = content.args[0]
    if not isinstance(content, Predicate) or content.name in acts.LEARNING_GOALS or content.name in turn.commands:
        return True
    scripts = turn.state.goals.scripts
    if content.name == placing.PUT:  # the engine's own action (engine/goals/placing.py)
        return True
    return content.name in scripts or world.primitive(turn.state.world, content.name) is not None


def told_as_a_whole(turn: Turn, refs: ReferenceState, semantics: Term) -> bool:
    """A statement taken before its references are resolved: a kind defined ("a mug is a white
    object": what a kind is, not a claim about one in sight), or what the person saw or counted
    ("I counted two blocks": checked against all it sees, not one block)."""
    reported = perception.report(semantics, turn.speaker)
    if reported is not None:
        told = perception.checked(turn.seq, turn.speaker, *reported, turn.state.world.objects)
    else:
        told = descriptions.generic(turn.seq, turn.speaker, semantics, turn.heard.text, turn.heard.ignored)
    if told is None:
        return False
    turn.record(refs, turn.nlu.Resolution("resolved", semantics=semantics, reason="told as a whole"))
    turn.out.extend(told)
    return True


def settled_by_owner(turn: Turn, refs: ReferenceState, resolution):
    """'Give me my cup' with two cups in sight: the one the person said is theirs, when one is."""
    pending = refs.pending
    owner = ownership.possessor(turn.heard.text, turn.speaker, turn.settings.robot)
    if pending is None or owner is None:
        return refs, resolution
    owned = ownership.owned_candidate(turn.state.dialogue, tuple(pending.candidates), owner)
    return (refs, resolution) if owned is None else turn.nlu.settle(refs, owned)


def robot_does(turn: Turn, name: str) -> bool:
    """Whether an action is the robot's own: learned, a primitive of the world, or placing."""
    scripts = turn.state.goals.scripts
    return name == placing.PUT or name in scripts or world.primitive(turn.state.world, name) is not None


def ruled(turn: Turn, refs: ReferenceState, semantics: Term) -> bool:
    """A prohibition kept, a permission that lifts one, or a request a kept rule forbids (said
    why, nothing done): True when the command was taken here. A permission that lifts no rule
    is a request ("you can grab the cup now")."""
    memory = turn.state.dialogue
    entity, describe = context.entity(refs), context.describer(turn, refs)
    core = rules.rule_core(semantics)
    if core is not None and core.name == rules.PROHIBIT:
        action, args = rules.action_of(core, entity)
        turn.out.extend(rules.kept(turn.seq, turn.speaker, action, args, describe, memory))
        return True
    if core is not None:
        action, args = rules.action_of(core, entity)
        lifted = rules.lifted(turn.seq, turn.speaker, action, args, describe, memory, lambda name: robot_does(turn, name))
        if lifted is not None:
            turn.out.extend(lifted)
            return True
        return False
    request = acts.core(semantics)
    if request is None or not memory.rules:
        return False
    args = tuple(entity(str(a)) for a in request.args[1:])
    broken = rules.broken(memory, request.name, args, lambda name: robot_does(turn, name))
    if broken is None:
        return False
    turn.say(rules.refusal(rules.words(request.name, args, describe), broken[1], turn.speaker))
    return True


def answered_by_failure(turn: Turn, resolution) -> str | None:
    """'Is there a fork on the plate?', 'are there two red blocks?': a question whose description
    fits nothing in sight is answered no, with what the robot sees ("I see no fork on the plate")."""
    if not turn.asking or not resolution.reason.startswith("I see "):
        return None
    return generate.ended(f"No, {resolution.reason}")


def refused_by_failure(turn: Turn, resolution) -> str | None:
    """'Find the four spoons', 'point at the blocks on the plate', 'grab the other cup': a request whose
    description fits nothing in sight is refused with what the robot sees ("I cannot do that: I see only one
    spoon, not four."), never answered as a question nobody asked; a statement's is said as what it sees."""
    seen = quantified.seen_otherwise(resolution.reason)
    return f"I cannot do that: {seen}" if seen is not None and turn.requesting else seen


def unseen_reply(turn: Turn, semantics: Term, description: tuple[str, ...]) -> str:
    w: world.World = turn.state.world
    similar = _similar(w, description)
    if isinstance(semantics, Predicate) and semantics.name == "QUESTION":
        return generate.not_seen(description, similar)
    return generate.not_found(description, similar)


def missing(turn: Turn, refs: ReferenceState, semantics: Term):
    """A robot's action named with fewer arguments than it takes: the pending question to ask."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return None
    content = semantics.args[2]
    if not isinstance(content, Predicate) or content.name in turn.commands or not content.args:
        return None
    if content.name == placing.PUT and content.arity == 2:  # "Put the cup.": where?
        return Pending(semantics, turn.speaker, "P9", (acts.PLACEMENT,), ()), where_question(turn, refs, content)
    w: world.World = turn.state.world
    params = known.action_params(turn.state, content.name) or ()
    if len(params) <= content.arity:
        return None
    param = params[content.arity]
    variable = "X9" if param != "?direction" else "D9"
    asked = Predicate(content.name, content.args + (Variable(variable),))
    incomplete = Predicate(semantics.name, semantics.args[:2] + (asked,))
    verb = aliases.said_verb(aliases.words_of(turn.heard.text), content.name) or generate.verb(content.name)
    if param == "?direction":
        pending = Pending(incomplete, turn.speaker, variable, (acts.DIRECTION,), ())
        return pending, direction_question(pending)
    candidates = tuple(sorted(w.objects))
    return Pending(incomplete, turn.speaker, variable, (), candidates), generate.what_question(verb)


def where_question(turn: Turn, refs: ReferenceState, put: Predicate) -> str:
    """'Put the cup.': where?"""
    return f"Where should I {generate.verb(put.name)} {context.describer(turn, refs)(str(put.args[1]))}?"


def direction_question(pending) -> str:
    action = pending.semantics.args[2] if isinstance(pending.semantics, Predicate) else None
    name = action.name if isinstance(action, Predicate) else ""
    return generate.which_way_question(generate.verb(name) if name else "move", name == "look")


def _similar(w: world.World, description: tuple[str, ...]) -> list[tuple[str, str]]:
    """(colour, type) of the objects of the described type, when the rest of the description does not fit."""
    return [(o.colour, o.type) for _, o in sorted(w.objects.items()) if o.type in description or
            any(d.endswith("_" + o.type) for d in description)]
