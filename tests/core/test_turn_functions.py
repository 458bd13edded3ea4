"""26.9: one utterance's turn is plain functions over one context value (`engine/language/context.py`
`Turn`), not a class built from mixins. Read with `ast`, never imported."""

from __future__ import annotations

import ast
from pathlib import Path

LANGUAGE = Path(__file__).resolve().parents[2] / "engine" / "language"


def _classes(sources: dict[str, str]):
    for module, text in sources.items():
        for node in ast.parse(text).body:
            if isinstance(node, ast.ClassDef):
                yield module, node


def _methods(sources: dict[str, str]) -> set[str]:
    return {f"{module}.{c.name}.{f.name}" for module, c in _classes(sources)
            for f in c.body if isinstance(f, ast.FunctionDef)}


def _built_from_another(sources: dict[str, str]) -> list[str]:
    names = {c.name for _, c in _classes(sources)}
    return [f"{module}.{c.name}({ast.unparse(b)})" for module, c in _classes(sources) for b in c.bases
            if ast.unparse(b).split(".")[-1] in names]


def _language() -> dict[str, str]:
    return {path.stem: path.read_text() for path in sorted(LANGUAGE.glob("*.py"))}


def test_only_the_turns_context_has_methods_and_they_write_its_outbox():
    assert _methods(_language()) == {"context.Turn.say", "context.Turn.record"}


def test_no_class_of_the_language_subsystem_is_built_from_another():
    assert not _built_from_another(_language())


def test_a_mixin_is_seen():
    mixin = {"checks": "class Checks:\n    def unseen(self): ...\n",
             "turn": "from engine.language import checks\nclass Turn(checks.Checks): ...\n"}
    assert _methods(mixin) == {"checks.Checks.unseen"}
    assert _built_from_another(mixin) == ["turn.Turn(checks.Checks)"]
