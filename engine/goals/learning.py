"""Learning states and the seed's Tables 1-3: one-shot learning of actions with actors.

A learning state is opened by `startActionLearning(goal)`; every action done while it is open
becomes a step whose arguments are generalised (Table 3): a value already named keeps its
name; the actor is `?actor`; a value equal to an input argument is named after the step's
parameter, or, if that name is taken by another value, gets a fresh `?var_N`; a different
agent always becomes a variable; anything else stays a constant, written as the decider
says (a session's reference id as the object's description: `engine.goals.descriptions`).
"""

from __future__ import annotations

from typing import Callable, NamedTuple

import msgspec

from engine.goals.projection import ACTOR, LearningState  # noqa: F401 - the learning state is the projection's value
from engine.goals.scripts import IfElse, Node, Script, Step
from schemas.execution import Purpose, TaughtStep
from schemas.scripts import RepeatUntil
from schemas.terms import Predicate, Term, atom, atoms, pred


def _fresh_variable(ls: LearningState, names: list[tuple[str, str]]) -> str:
    taken = {n for n, _ in names}
    i = 0
    while f"?var_{i}" in taken:
        i += 1
    return f"?var_{i}"


class Generalised(NamedTuple):
    """A learned step, the learning state after it, and the Table 3 rule that wrote each value."""

    state: LearningState
    step: Step
    rules: tuple[tuple[str, str, str, bool], ...]  # (value seen, as written, rule, fresh), actor first


def generalise(ls: LearningState, actor: str, name: str, args: tuple[str, ...],
               params: tuple[str, ...], agents: frozenset[str],
               constant: Callable[[str], str] = lambda value: value) -> Generalised:
    """Tables 2 and 3: the step for an action done while learning, and the state after it.

    Rules: known (the value already has a name), agent or input (named after the step's
    parameter or, when another value has that name, fresh: a new ?var_N), constant (kept,
    written as `constant` gives it)."""
    names = list(ls.names)
    values = (actor,) + args
    params = params if len(params) == len(values) else (ACTOR,) + tuple(f"?arg_{i}" for i in range(len(args)))
    written: list[str] = []
    rules: list[tuple[str, str, str, bool]] = []
    for param, value in zip(params, values):
        existing = next((n for n, v in names if v == value), None)
        if existing is not None:
            written.append(existing)
            rules.append((value, existing, "known", False))
            continue
        if value not in agents and value not in ls.inputs:
            kept = constant(value)
            written.append(kept)
            rules.append((value, kept, "constant", False))
            continue
        holder = next((v for n, v in names if n == param), None)
        new = param if holder is None else _fresh_variable(ls, names)
        names.append((new, value))
        written.append(new)
        rules.append((value, new, "agent" if value in agents else "input", holder is not None))
    step = Step(actor=atom(written[0]), name=name, args=tuple(map(atom, written[1:])))
    return Generalised(msgspec.structs.replace(ls, names=tuple(names), steps=ls.steps + (step,)), step, tuple(rules))


def to_script(ls: LearningState) -> Script:
    """Table 1, line 10: the learned action; its effect is did(name(params))."""
    names = list(ls.names)
    params: list[str] = []
    for i, value in enumerate(ls.inputs):
        name = next((n for n, v in names if v == value), None)
        if name is None or name in params:
            name = f"?arg_{i}"
            names.append((name, value))
        params.append(name)
    effect = pred("did", pred(ls.name, *params))
    return Script(
        name=ls.name,
        params=tuple(params),
        args=tuple(n for n, _ in names),
        effects=(effect,),
        body=ls.steps,
    )


def without_last_step(ls: LearningState) -> LearningState:
    """The learning state with its last step taken back: the names no remaining step uses are
    dropped too (the actor's and the inputs' names stay; they are named again when met)."""
    steps = ls.steps[:-1]
    used = {ACTOR} | {w for node in steps for w in _words(node)}
    names = tuple((n, v) for n, v in ls.names if n in used)
    return msgspec.structs.replace(ls, steps=steps, names=names)


def _words(node: Node) -> set[str]:
    """The names a node uses: a step's actor and arguments; a block's condition's and steps'."""
    if isinstance(node, Step):
        return set(node.values())
    if isinstance(node, IfElse):
        inner = node.then + node.otherwise
        return {str(a) for a in atoms(node.condition)} | {w for n in inner for w in _words(n)}
    return {str(a) for a in atoms(node.until)} | {w for n in node.body for w in _words(n)}


def first_step(node: Node) -> Step:
    """The step a taught node does: itself, or the first step under its condition."""
    while not isinstance(node, Step):
        node = (node.then + node.otherwise)[0] if isinstance(node, IfElse) else node.body[0]
    return node


# --- steps taught under a condition ("the goal is that ...", "if ..., then ...") ------------------
GOAL, IF, SAID = "goal", "if", "said"  # a goal's step, an if's step, quoted words (learned, not spoken now)
WAIT = "wait"  # "wait until C": learned as waiting while C does not hold (not waited for while taught)
WAIT_STEP = ("wait", ("1",))  # the engine's operator, a second at a time, as the waiting's step


def taught(purpose: Purpose) -> TaughtStep | None:
    """A goal's purpose as a step taught under a condition; None for any other goal's purpose."""
    return purpose if isinstance(purpose, TaughtStep) else None


def negation(term: Term) -> Term:
    """not(C), or C of not(C): a goal's step runs when the goal does not hold yet."""
    if isinstance(term, Predicate) and term.name == "not" and term.arity == 1:
        return term.args[0]
    return Predicate("not", (term,))


# A condition's argument named as a step's parameter would be (the role it has), when it has no name yet.
CONDITION_ROLES = {"related": (None, "?object", "?reference"), "hasProperty": ("?object",), "isA": ("?object",),
                   "holding": ("?agent", "?object")}


def under_condition(ls: LearningState, step: Step, condition: Term, agents: frozenset[str],
                    constant: Callable[[str], str] = lambda value: value) -> tuple[LearningState, IfElse]:
    """The step (already generalised into `ls`) under its condition, the condition's values named
    as a step's are (Table 3): a value with a name keeps it; an agent or an input gets a new name;
    anything else is a constant as `constant` writes it (a relation word stays as it is)."""
    names = list(ls.names)
    written = _writer(ls, names, agents, constant)
    node = IfElse(condition=written(condition), then=(step,))
    steps = ls.steps[:-1] if ls.steps and ls.steps[-1] == step else ls.steps
    return msgspec.structs.replace(ls, names=tuple(names), steps=steps + (node,)), node


def waiting_until(ls: LearningState, step: Step, condition: Term, agents: frozenset[str],
                  constant: Callable[[str], str] = lambda value: value) -> tuple[LearningState, IfElse]:
    """'Wait until the cup is on the plate.': the waiting step (already generalised into `ls`)
    gone round until the condition holds, when it does not hold yet (if not C: repeat step until
    C), the condition's values named as `under_condition` names them."""
    names = list(ls.names)
    written = _writer(ls, names, agents, constant)
    until = written(condition)
    node = IfElse(condition=negation(until), then=(RepeatUntil(body=(step,), until=until),))
    steps = ls.steps[:-1] if ls.steps and ls.steps[-1] == step else ls.steps
    return msgspec.structs.replace(ls, names=tuple(names), steps=steps + (node,)), node


def waited_for(node: Node) -> Term | None:
    """The condition a waiting step waits for (`waiting_until`), or None for any other node."""
    if isinstance(node, IfElse) and len(node.then) == 1 and isinstance(node.then[0], RepeatUntil) \
            and not node.otherwise:
        return node.then[0].until
    return None


def _writer(ls: LearningState, names: list[tuple[str, str]], agents: frozenset[str],
            constant: Callable[[str], str]) -> Callable[..., Term]:
    """How a condition's values are written in a step (`under_condition`), naming new ones in `names`."""

    def written(term: Term, role: str | None = None) -> Term:
        if isinstance(term, Predicate):
            roles = CONDITION_ROLES.get(term.name, ())
            return Predicate(term.name, tuple(written(a, roles[i] if i < len(roles) else None)
                                              for i, a in enumerate(term.args)))
        value = str(term)
        existing = next((n for n, v in names if v == value), None)
        if existing is not None:
            return atom(existing)
        if value in agents or value in ls.inputs:
            taken = {n for n, _ in names}
            new = role if role is not None and role not in taken else _fresh_variable(ls, names)
            names.append((new, value))
            return atom(new)
        return atom(constant(value))

    return written


def unconditional_calls(nodes) -> list[str]:
    """The actions a script body always calls: its steps, and those of its repeat bodies (which
    run at least once); a branch of an `if` may not run, so it is a way to stop."""
    calls: list[str] = []
    for node in nodes:
        if isinstance(node, Step):
            calls.append(node.name)
        elif isinstance(node, RepeatUntil):
            calls.extend(unconditional_calls(node.body))
    return calls


def endless_call(script: Script, scripts: dict[str, Script]) -> tuple[str, ...]:
    """The chain of calls by which `script`, learned beside `scripts` (its own old version
    replaced), would call itself with no way to stop: (name, ..., name), or () when none does."""
    known = {**scripts, script.name: script}
    path: list[str] = [script.name]
    seen: set[str] = set()

    def down(name: str) -> bool:
        for called in sorted(dict.fromkeys(unconditional_calls(known[name].body))):
            if called == script.name:
                path.append(called)
                return True
            if called in known and called not in seen:
                seen.add(called)
                path.append(called)
                if down(called):
                    return True
                path.pop()
        return False

    return tuple(path) if down(script.name) else ()
