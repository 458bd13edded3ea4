"""No fold parses a string (issue 26.3): every fold, run fold and state view of every projection
(`engine.subsystems.projections`, what reading a journal builds) is listed here one by one, and
its code, with every function of the engine's own it calls (followed through calls), splits,
partitions, matches or parses no text: events and inputs carry terms, and a fold reads their fields
as they are. A test of the checker shows that it finds a fold that does."""

from __future__ import annotations

import ast
import inspect
import textwrap
import types

import pytest

from engine import subsystems

# what reads structure out of text: a string's methods, the parsers of terms and scripts, regular
# expressions and JSON
TEXT_METHODS = frozenset({"split", "rsplit", "splitlines", "partition", "rpartition", "startswith", "endswith",
                          "removeprefix", "removesuffix", "strip", "lstrip", "rstrip", "find", "rfind"})
TEXT_MODULES = frozenset({"re", "json"})
OWN_PACKAGES = ("engine", "schemas", "common", "tests")  # tests: for the test of the check below


def _folds() -> list[tuple[str, object]]:
    """(projection: what it folds, function) for every fold, run fold and view of every projection."""
    found = []
    for sub in subsystems.projections():
        for record_type, fn in [*sub.folds.items(), *sub.run_folds.items()]:
            found.append((f"{sub.name}: {record_type.__name__}", fn))
        if sub.state_view is not None:
            found.append((f"{sub.name}: view", sub.state_view))
    return found


def _called(fn: types.FunctionType, tree: ast.AST) -> list[types.FunctionType]:
    """The functions of the engine's own packages `fn` calls by name or as module.name."""
    names = fn.__globals__
    out = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        target = None
        if isinstance(node.func, ast.Name):
            target = names.get(node.func.id)
        elif isinstance(node.func, ast.Attribute) and isinstance(node.func.value, ast.Name):
            base = names.get(node.func.value.id)
            if isinstance(base, types.ModuleType):
                target = getattr(base, node.func.attr, None)
        if isinstance(target, types.FunctionType) and target.__module__.startswith(OWN_PACKAGES):
            out.append(target)
    return out


def _text_reading(tree: ast.AST) -> list[str]:
    """What in a function's code reads text: a call of a string method, of re/json, of a parser."""
    out = []
    for node in ast.walk(tree):
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        if isinstance(func, ast.Attribute):
            base = func.value.id if isinstance(func.value, ast.Name) else None
            if func.attr in TEXT_METHODS or base in TEXT_MODULES or func.attr.startswith(("parse", "try_parse")):
                out.append(ast.unparse(func))
        elif isinstance(func, ast.Name) and func.id.startswith(("parse", "try_parse")):
            out.append(func.id)
    return out


def text_read_by(fn: types.FunctionType) -> dict[str, list[str]]:
    """Each function reached from `fn` that reads text, and what it calls to read it."""
    seen: set = set()
    found: dict[str, list[str]] = {}
    todo = [fn]
    while todo:
        f = todo.pop()
        if f in seen:
            continue
        seen.add(f)
        tree = ast.parse(textwrap.dedent(inspect.getsource(f)))
        reading = _text_reading(tree)
        if reading:
            found[f"{f.__module__}.{f.__qualname__}"] = reading
        todo.extend(_called(f, tree))
    return found


FOLDS = _folds()


@pytest.mark.parametrize("fold", [f for _, f in FOLDS], ids=[name for name, _ in FOLDS])
def test_a_fold_reads_no_text(fold):
    assert text_read_by(fold) == {}


def test_every_projection_has_its_folds_listed():
    listed = {name.split(":")[0] for name, _ in FOLDS}
    assert listed == {sub.name for sub in subsystems.projections() if sub.folds or sub.state_view}
    assert len(FOLDS) > 60  # each fold apart, not one per projection


def _splits_a_fact(value, seq, time_ns, record):
    return _fact_name(record.text)


def _fact_name(text: str) -> str:
    return text.partition("(")[0]


def _parses_a_term(value, seq, time_ns, record):
    from common.term_syntax import try_parse_term

    return try_parse_term(record.text)


def test_the_check_finds_a_fold_that_reads_text_in_a_function_it_calls():
    assert text_read_by(_splits_a_fact) == {f"{__name__}._fact_name": ["text.partition"]}
    assert text_read_by(_parses_a_term) == {f"{__name__}._parses_a_term": ["try_parse_term"]}
