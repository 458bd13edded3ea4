"""Session scripts: one line per turn.

    human: Pass me the knife          an agent of the scene says it
    @human graspObject plate          the agent's body does it in the world
    @tutor explore_and_reach stone1   a tutor's tele-operation command (seed 001)
    @scene reset                      the world itself acts (the rubble world: a fresh scene)
    # a comment; blank lines are ignored
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import NamedTuple

_SAY = re.compile(r"^(?P<agent>[A-Za-z][A-Za-z0-9_]*)\s*:\s*(?P<text>.+)$")
_ACT = re.compile(r"^@(?P<agent>[A-Za-z][A-Za-z0-9_]*)\s+(?P<primitive>[A-Za-z][A-Za-z0-9_]*)(?P<args>(\s+\S+)*)\s*$")


class Line(NamedTuple):
    number: int
    kind: str  # say | act
    agent: str
    text: str = ""  # for say
    primitive: str = ""  # for act
    args: tuple[str, ...] = ()

    def transcript(self) -> str:
        if self.kind == "say":
            return f"{self.agent}: {self.text}"
        return " ".join([f"@{self.agent}", self.primitive, *self.args])


class ScriptError(ValueError):
    """Raised for a line that is neither an utterance, an action, a comment nor blank."""


def parse_line(number: int, raw: str) -> Line | None:
    line = raw.strip()
    if not line or line.startswith("#"):
        return None
    act = _ACT.match(line)
    if act:
        return Line(number, "act", act["agent"], primitive=act["primitive"], args=tuple(act["args"].split()))
    say = _SAY.match(line)
    if say:
        return Line(number, "say", say["agent"], text=say["text"].strip())
    raise ScriptError(f"line {number}: {raw.strip()!r} is neither 'agent: words' nor '@agent primitive args'")


def parse_script(text: str) -> list[Line]:
    lines = (parse_line(n + 1, raw) for n, raw in enumerate(text.splitlines()))
    return [line for line in lines if line is not None]


def load_script(path: Path | str) -> list[Line]:
    return parse_script(Path(path).read_text())
