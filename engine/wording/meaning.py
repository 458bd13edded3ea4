"""What the robot says when it took a word for another it knows: a verb by its meaning
("acquire" as "get"), a noun by its kind ("cube" as "block"), a misspelt word as the word meant."""

from __future__ import annotations

from typing import Sequence


def taking(taken: Sequence[tuple[str, str]]) -> str:
    """"taking 'acquire' to mean 'get'" / "... 'acquire' to mean 'get' and 'cube' to mean 'block'"."""
    pairs = [f"'{said}' to mean '{known}'" for said, known in taken]
    return "taking " + (pairs[0] if len(pairs) == 1 else ", ".join(pairs[:-1]) + " and " + pairs[-1])


def will(done: str) -> str:
    """The command as it will be done, with what was taken for what: "I will grasp the blue cup,
    taking 'acquire' to mean 'get'."."""
    return f"I will {done}."


def grasp_instead(grasping: str) -> str:
    """A pick and bring it can only pick ("fetch the cup" before "pass" is taught): the pick offered."""
    return f"I have not learned to bring things to you yet. Shall I {grasping}?"
