"""Action scripts as values: steps with their actor, control elements, conditions, effects.

The text form and its parser are `engine.goals.scripts`."""

from __future__ import annotations

from typing import Union

import msgspec


class Step(msgspec.Struct, frozen=True, omit_defaults=True, tag="step"):
    actor: str
    name: str
    args: tuple[str, ...] = ()

    def text(self) -> str:
        return f"{self.actor}.{self.name}({','.join(self.args)})"

    def seed_form(self) -> str:
        """'graspObject ?var_0 ?object': the seed's Learning State notation."""
        return " ".join((self.name, self.actor) + self.args)


class IfElse(msgspec.Struct, frozen=True, omit_defaults=True, tag="if"):
    condition: str
    then: tuple["Node", ...] = ()
    otherwise: tuple["Node", ...] = ()


class RepeatUntil(msgspec.Struct, frozen=True, omit_defaults=True, tag="repeat"):
    body: tuple["Node", ...]
    until: str


Node = Union[Step, IfElse, RepeatUntil]


class Script(msgspec.Struct, frozen=True, omit_defaults=True):
    name: str
    params: tuple[str, ...]
    args: tuple[str, ...] = ()
    pre: tuple[str, ...] = ()
    overall: tuple[str, ...] = ()
    effects: tuple[str, ...] = ()
    body: tuple[Node, ...] = ()

    def signature(self) -> str:
        return f"{self.name}({','.join(self.params)})"
