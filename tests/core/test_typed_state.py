"""Issue 26.5: the engine reads another subsystem's value as a typed field of `engine.state.State`
(`state.goals.scripts`), never by its name with a default (`state["goals"]`,
`getattr(state.get("goals"), "scripts", {})`), which hides a misspelt name or a missing
subsystem behind an empty value. Read with `ast`, never imported."""

from __future__ import annotations

import ast
from pathlib import Path

import msgspec

from engine.state import State

ROOT = Path(__file__).resolve().parents[2]
SUBSYSTEMS = frozenset(f.name for f in msgspec.structs.fields(State) if f.name != "next_seq")


def _is_state(node: ast.AST) -> bool:
    return (isinstance(node, ast.Name) and node.id == "state") or (isinstance(node, ast.Attribute) and node.attr == "state")


def _names_a_subsystem(node: ast.AST) -> bool:
    """A subsystem's name as a string, or a module's `NAME` constant (`world.NAME`)."""
    return (isinstance(node, ast.Constant) and node.value in SUBSYSTEMS) or (
        isinstance(node, ast.Attribute) and node.attr == "NAME")


def by_name(source: str) -> list[int]:
    """The lines that read a subsystem's value from a state by its name."""
    lines = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Subscript) and _is_state(node.value) and _names_a_subsystem(node.slice):
            lines.append(node.lineno)
        elif (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "get"
              and _is_state(node.func.value) and node.args and _names_a_subsystem(node.args[0])):
            lines.append(node.lineno)
    return lines


def test_the_engine_reads_subsystems_as_typed_fields():
    found = [f"{path.relative_to(ROOT)}:{line}" for package in ("engine", "adapters", "replay", "studies")
             for path in sorted((ROOT / package).rglob("*.py")) for line in by_name(path.read_text())]
    assert not found, "a subsystem's value read by its name (read the field: state.goals):\n" + "\n".join(found)


def test_the_check_sees_a_read_by_name():
    assert by_name('g = state["goals"]\nw = self.state[world.NAME]\nx = turn.state.get("tasks")\n'
                   'ok = state.goals\nsteps = state["steps"]\n') == [1, 2, 3]
