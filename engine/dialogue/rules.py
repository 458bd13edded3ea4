"""A person's prohibitions, kept as rules ("don't use the cup", "do not touch the red block",
"never put anything on the plate", "don't break anything"), respected when the robot takes a
request, and lifted by the person ("you may use the cup again").

A rule is the prohibited action with its arguments after the actor (`events.RuleKept`): object
ids where a thing was named, ANYTHING where none was. Which requests it forbids depends on its verb:
- a placement with its place (putObject(anything,on,plate)): placing there, of what it names;
- a way of looking (findObject, look, pointTo): that same action on what it names;
- any other verb (use, touch, grasp, move): any request that handles what it names (all of
  them when it names nothing: "don't touch anything"); a verb that is no action of the robot's
  and is not a way of handling ("break", "spill") forbids none: nothing the robot does is that.
"""

from __future__ import annotations

from engine.goals import placing
from engine.wording import generate
from schemas import events
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

PROHIBIT, PERMIT = "dontDo", "allowDo"  # the cores the lexicon gives "don't ..." and "you may ..."
ANYTHING = "anything"
LOOKING = frozenset({"findObject", "look", "pointTo", "lookAt", "watch", "see"})
PLACING = frozenset({placing.PUT, placing.PLACE, placing.MOVE})
# Verbs people use for handling a thing, whatever the action: a rule with one forbids every request that handles it.
HANDLING = frozenset({"use", "touch", "handle", "move", "grab", "graspObject", "take", "hold", "lift", "carry",
                      "pickUp", "pick", "moveObject", "putObject", "placeObject", "releaseObject", "pass", "give",
                      "disturb", "bother", "shift", "push", "pull", "play", "mess"})
MARKS = frozenset({"indefinite", "definite", "familiar", "activated", "inFocus"})


def rule_core(semantics: Term) -> Predicate | None:
    """dontDo(V) or allowDo(V) of an instruction, or None."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3):
        return None
    core = conjuncts(semantics.args[2])[0]
    return core if isinstance(core, Predicate) and core.name in (PROHIBIT, PERMIT) and core.arity == 1 else None


def with_anything(semantics: Term) -> Term:
    """'Don't break anything': a thing said with no words of its own (only 'indefinite') in a
    prohibition or a permission is any thing, not one to look for: ANYTHING takes its place."""
    if rule_core(semantics) is None:
        return semantics
    core, *said = conjuncts(semantics.args[2])
    described = {p.args[0] for p in said if isinstance(p, Predicate) and p.arity == 1 and p.name not in MARKS}
    loose = {p.args[0] for p in said if isinstance(p, Predicate) and p.arity == 1 and p.name == "indefinite"
             and isinstance(p.args[0], Variable)} - described
    if not loose:
        return semantics
    kept = [p for p in said if not (isinstance(p, Predicate) and p.args and p.args[0] in loose)]
    inner = _replaced(core.args[0], {v: Constant(ANYTHING) for v in loose})
    return Predicate(semantics.name, semantics.args[:2] + (conj([Predicate(core.name, (inner,)), *kept]),))


def permitted(semantics: Term) -> Term:
    """'You can grab the cup now' with no rule about it: the request allowDo(V) stands for, V."""
    core = rule_core(semantics)
    if core is None or core.name != PERMIT or not isinstance(core.args[0], Predicate):
        return semantics
    rest = conjuncts(semantics.args[2])[1:]
    return Predicate(semantics.name, semantics.args[:2] + (conj([core.args[0], *rest]),))


def _replaced(term: Term, values: dict) -> Term:
    if term in values:
        return values[term]
    if isinstance(term, Predicate):
        return Predicate(term.name, tuple(_replaced(a, values) for a in term.args))
    return term


def action_of(core: Predicate, entity) -> tuple[str, tuple[str, ...]]:
    """(action name, its arguments after the actor as entities) of a resolved dontDo(V)/allowDo(V)."""
    action = core.args[0]
    if not isinstance(action, Predicate):
        return str(action), ()
    return action.name, tuple(entity(str(a)) for a in action.args[1:])


def words(action: str, args: tuple[str, ...], describe) -> str:
    """A rule in words: 'use the blue cup', 'put anything on the white plate', 'break anything'."""
    said = []
    for arg in args:
        if arg == ANYTHING:
            said.append(ANYTHING)
        elif arg in placing.RELATIONS:
            said.append(arg.replace("_", " "))
        else:
            said.append(describe(arg))
    return " ".join([generate.verb(action)] + said)


def _named(args: tuple[str, ...]) -> set[str]:
    return {a for a in args if a != ANYTHING and a not in placing.RELATIONS}


def _fits(rule_args: tuple[str, ...], args: tuple[str, ...]) -> bool:
    return len(rule_args) <= len(args) and all(r == ANYTHING or r == a for r, a in zip(rule_args, args))


def forbids(rule: events.RuleKept, action: str, args: tuple[str, ...], known) -> bool:
    """Whether a rule forbids the request action(args) (arguments after the actor, as entities).
    `known(name)`: whether the robot has that action."""
    if rule.action in PLACING and any(a in placing.RELATIONS for a in rule.args):
        return action in PLACING and _fits(rule.args, args)
    if rule.action in LOOKING:
        return action == rule.action and _fits(rule.args, args)
    if action in LOOKING or not (rule.action in HANDLING or known(rule.action)):
        return False
    named = _named(rule.args)
    return not named or bool(named & set(args))


def broken(memory, action: str, args: tuple[str, ...], known) -> tuple[int, events.RuleKept] | None:
    """The oldest rule that forbids the request, if one does."""
    return next(((seq, rule) for seq, rule in memory.rules if forbids(rule, action, args, known)), None)


def refusal(request: str, rule: events.RuleKept, speaker: str) -> str:
    """'I will not grasp the blue cup: you told me not to use the blue cup (say 'you may use the
    blue cup' to lift that).'"""
    who = "you" if rule.speaker == speaker else rule.speaker
    return f"I will not {request}: {who} told me not to {rule.said} (say 'you may {rule.said}' to lift that)."


def kept(seq: int, speaker: str, action: str, args: tuple[str, ...], describe, memory) -> list:
    """The events of a prohibition: the rule kept (once: a rule said again is said to be kept already)."""
    from engine.wording.said import say

    said = words(action, args, describe)
    if any(r.action == action and r.args == args for _, r in memory.rules):
        return [say(seq, f"I know: I will not {said}.", speaker)]
    return [events.RuleKept(cause=seq, speaker=speaker, action=action, args=args, said=said),
            say(seq, f"Ok, I will not {said} until you say I may.", speaker)]


def lifted(seq: int, speaker: str, action: str, args: tuple[str, ...], describe, memory, known) -> list | None:
    """The events of a permission that lifts rules ("you may use the cup again"); None when no rule
    is about it (then it is a request: "you can grab the cup now")."""
    from engine.wording.said import say

    named = _named(args)
    matching = [(s, r) for s, r in memory.rules
                if (r.action == action and _fits(r.args, args)) or (named and named & _named(r.args))
                or (not named and not _named(r.args) and forbids(r, action, args, known))]
    if not matching:
        return None
    out: list = [events.RuleLifted(cause=seq, speaker=speaker, rule=s, said=r.said) for s, r in matching]
    lifted_words = " or ".join(r.said for _, r in matching)
    out.append(say(seq, f"Ok, I may {lifted_words} again.", speaker))
    return out
