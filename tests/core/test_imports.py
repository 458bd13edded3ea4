"""What the modules import, read with `ast` (never imported):

- no module imports a name it never uses (a re-export says so with `# noqa: F401` on the
  import, or lists the name in `__all__`; a package's `__init__` re-exports by nature);
- no package's `__init__` binds a name to anything but the submodule of that name, so
  `from engine.nlu import grounding` is the module `engine/nlu/grounding.py`, never a function
  the package re-exports under the same name.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("schemas", "common", "engine", "adapters", "replay", "studies", "tests")
FILES = [path for package in PACKAGES for path in sorted((ROOT / package).rglob("*.py"))]


def _statement_lines(source: str, node: ast.stmt) -> str:
    return "\n".join(source.splitlines()[node.lineno - 1: node.end_lineno])


def _imported(tree: ast.Module, source: str) -> dict[str, int]:
    """Name bound by an import -> its line, for the imports not marked as re-exports."""
    names: dict[str, int] = {}
    for node in ast.walk(tree):
        if not isinstance(node, (ast.Import, ast.ImportFrom)) or "noqa: F401" in _statement_lines(source, node):
            continue
        if isinstance(node, ast.ImportFrom) and node.module == "__future__":
            continue
        for alias in node.names:
            bound = alias.asname or (alias.name.split(".")[0] if isinstance(node, ast.Import) else alias.name)
            names.setdefault(bound, node.lineno)
    return names


def _used(tree: ast.Module) -> set[str]:
    used = {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)}
    for node in ast.walk(tree):  # names in string annotations and `__all__`
        if isinstance(node, ast.Constant) and isinstance(node.value, str):
            used |= set(re.findall(r"[A-Za-z_]\w*", node.value))
    return used


def unused_imports(path: Path) -> list[tuple[int, str]]:
    """(line, name) of each name `path` imports and never uses."""
    source = path.read_text()
    tree = ast.parse(source, str(path))
    used = _used(tree)
    return sorted((line, name) for name, line in _imported(tree, source).items() if name not in used)


def test_no_module_imports_a_name_it_never_uses():
    unused = [f"{path.relative_to(ROOT)}:{line} {name}" for path in FILES if path.name != "__init__.py"
              for line, name in unused_imports(path)]
    assert not unused, "imported and never used (mark a re-export `# noqa: F401`):\n" + "\n".join(unused)


def test_the_check_sees_an_unused_import(tmp_path):
    module = tmp_path / "m.py"
    module.write_text("import os\nimport sys  # noqa: F401\nfrom typing import Any, Mapping\n\ndef f(x: 'Mapping'):\n"
                      "    import json\n    return os.sep\n")
    assert unused_imports(module) == [(3, "Any"), (6, "json")]


# The console script's entry point, `teachbus = "engine.cli:main"` (pyproject.toml): installed
# environments call it by that name, so the package keeps the function under its module's name.
ENTRY_POINTS = {"engine/cli/__init__.py:3 main"}


def shadowed_submodules(init: Path) -> list[str]:
    """The names an `__init__.py` binds that are its own submodules' names but not those submodules."""
    package = init.parent
    submodules = {p.stem for p in package.glob("*.py") if p.name != "__init__.py"} | {
        p.name for p in package.iterdir() if (p / "__init__.py").is_file()}
    dotted = ".".join(package.relative_to(ROOT).parts)
    wrong = []
    for node in ast.parse(init.read_text()).body:
        if isinstance(node, ast.ImportFrom):
            base = node.module or ""
            is_package = (node.level == 1 and not node.module) or base == dotted
            for alias in node.names:
                bound = alias.asname or alias.name
                if bound in submodules and not (is_package and alias.name == bound):
                    wrong.append(f"{init.relative_to(ROOT)}:{node.lineno} {bound}")
        elif isinstance(node, (ast.FunctionDef, ast.ClassDef)) and node.name in submodules:
            wrong.append(f"{init.relative_to(ROOT)}:{node.lineno} {node.name}")
        elif isinstance(node, ast.Assign):
            wrong += [f"{init.relative_to(ROOT)}:{node.lineno} {t.id}" for t in node.targets
                      if isinstance(t, ast.Name) and t.id in submodules]
    return wrong


def test_no_package_shadows_its_own_modules():
    wrong = [found for path in FILES if path.name == "__init__.py" for found in shadowed_submodules(path)
             if found not in ENTRY_POINTS]
    assert not wrong, "a package binds a submodule's name to something else:\n" + "\n".join(wrong)


def test_the_nlu_grounding_is_its_module():
    from engine.nlu import grounding

    assert grounding.__name__ == "engine.nlu.grounding" and callable(grounding.by_size)
