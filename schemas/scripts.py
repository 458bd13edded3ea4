"""Action scripts as values: steps with their actor, control elements, conditions, effects.

Printed here (`to_text`, the text form; `steps_seed_form`, the seed's notation); the text
form's parser is `engine.goals.scripts`."""

from __future__ import annotations

from typing import Annotated, Union

import msgspec

from schemas.terms import Name, Term, atom

# Bounds every script holds, so that an input carrying scripts (a knowledge input) is bounded as every
# input is (tests/reliability/test_bounds.py): far above any script the engine writes.
_MOST = msgspec.Meta(max_length=4096)


class Step(msgspec.Struct, frozen=True, omit_defaults=True, array_like=True, tag="step"):
    """A script's step, `?actor.graspObject(?object)`: its actor and arguments are terms (a
    script's variables, constants, a condition told back: `tellCan`'s), bound by substitution."""

    actor: Term
    name: Name
    args: Annotated[tuple[Term, ...], _MOST] = ()

    def text(self) -> str:
        return f"{self.actor}.{self.name}({','.join(map(str, self.args))})"

    def seed_form(self) -> str:
        """'graspObject ?var_0 ?object': the seed's Learning State notation."""
        return " ".join((self.name, str(self.actor), *map(str, self.args)))

    def values(self) -> tuple[str, ...]:
        """The actor and the arguments in their text forms: a bound step's values, names and ids."""
        return (str(self.actor), *map(str, self.args))


def step(actor: Term | str, name: str, *args: Term | str) -> Step:
    """A step; a name given as a string is the atom it is written as (?object a variable, cup a constant)."""
    def term(value: Term | str) -> Term:
        return atom(value) if isinstance(value, str) else value
    return Step(term(actor), name, tuple(map(term, args)))


class IfElse(msgspec.Struct, frozen=True, omit_defaults=True, array_like=True, tag="if"):
    condition: Term
    then: Annotated[tuple["Node", ...], _MOST] = ()
    otherwise: Annotated[tuple["Node", ...], _MOST] = ()


class RepeatUntil(msgspec.Struct, frozen=True, omit_defaults=True, array_like=True, tag="repeat"):
    body: Annotated[tuple["Node", ...], _MOST]
    until: Term


Node = Union[Step, IfElse, RepeatUntil]


class Script(msgspec.Struct, frozen=True, omit_defaults=True):
    name: Name
    params: Annotated[tuple[Name, ...], _MOST]
    args: Annotated[tuple[Name, ...], _MOST] = ()
    pre: Annotated[tuple[Term, ...], _MOST] = ()  # conditions and effects over the parameters: holding(?actor,?object)
    overall: Annotated[tuple[Term, ...], _MOST] = ()
    effects: Annotated[tuple[Term, ...], _MOST] = ()
    body: Annotated[tuple[Node, ...], _MOST] = ()

    def signature(self) -> str:
        return f"{self.name}({','.join(self.params)})"


# --- printing ----------------------------------------------------------------------------
def to_text(script: Script) -> str:
    lines = [f"action {script.signature()}"]
    if script.args:
        lines.append("  args " + " ".join(script.args))
    lines += [f"  pre {c}" for c in script.pre]
    lines += [f"  overall {c}" for c in script.overall]
    lines += [f"  effect {e}" for e in script.effects]
    lines += _nodes_text(script.body, 1)
    lines.append("end")
    return "\n".join(lines) + "\n"


def node_text(node: Node) -> str:
    """One node in the script's text form: a step's line, or a block's lines (unindented at its head)."""
    return "\n".join(_nodes_text((node,), 0))


def _nodes_text(nodes: tuple[Node, ...], depth: int) -> list[str]:
    pad = "  " * depth
    out: list[str] = []
    for node in nodes:
        if isinstance(node, Step):
            out.append(pad + node.text())
        elif isinstance(node, IfElse):
            out.append(f"{pad}if {node.condition}")
            out += _nodes_text(node.then, depth + 1)
            if node.otherwise:
                out.append(f"{pad}else")
                out += _nodes_text(node.otherwise, depth + 1)
            out.append(f"{pad}end")
        else:
            out.append(f"{pad}repeat")
            out += _nodes_text(node.body, depth + 1)
            out.append(f"{pad}until {node.until}")
    return out


def steps_seed_form(nodes: tuple[Node, ...]) -> list[str]:
    """Steps as the seed prints them; control elements as 'if C' / 'else' / 'end' lines."""
    out: list[str] = []
    for node in nodes:
        if isinstance(node, Step):
            out.append(node.seed_form())
        elif isinstance(node, IfElse):
            out.append(f"if {node.condition}")
            out += ["  " + s for s in steps_seed_form(node.then)]
            if node.otherwise:
                out.append("else")
                out += ["  " + s for s in steps_seed_form(node.otherwise)]
            out.append("end")
        else:
            out.append("repeat")
            out += ["  " + s for s in steps_seed_form(node.body)]
            out.append(f"until {node.until}")
    return out
