"""Layering (DESIGN.md, Layout): schemas <- common <- engine <- adapters, replay <- cli <- studies <- commands;
nothing points up.

The modules are read with `ast`, never imported. The layers, from the bottom:

- `schemas/` imports nothing from any layer above;
- `common/` (what the engine and the adapters both use: placing geometry, the term syntax)
  imports `schemas` only;
- `engine/` (but `engine/cli/`) imports nothing from `adapters` or `replay`;
- `adapters/` imports nothing from `engine` or `replay` (they talk to the engine through the
  bus only), and `replay/` nothing from `adapters`;
- the command line, `engine/cli/`, wires the engine to a bus, a world and a journal (`session`)
  and reads journals (`reading`, `explain`, `plot`, ...): it may import the layers below, never
  `studies/`;
- `studies/` (the seeds' study harnesses: simulated teachers, tutors and their worlds) drive
  the engine through the CLI's wiring, and sit below the commands only;
- the commands (`engine.cli.main` and `engine.cli.experiments`, which runs the studies) may
  import every layer, and nothing imports them.
These hold for imports at any level, inside functions too.

- No import cycle among the engine's packages (`engine.goals`, `engine.language`, ...; each
  module loose in `engine/` counts as one of its own), counting imports inside functions too:
  a package that imports another only inside a function still needs it. From the bottom:
  `engine.wording` (schemas only), `engine.nlu`, `engine.goals`, `engine.dialogue`,
  `engine.language`, then the subsystems that use them. The same holds among the studies' packages:
  `studies.tasks`, `studies.teachers`, then the studies that run them.
- No import cycles among the project's modules, counting module-level imports only (class
  bodies and `try` blocks included; imports inside functions and under `if TYPE_CHECKING:`
  are not, since they run after every module has loaded). `from p import x` imports the module
  `p.x` when there is one, else `p`; a module importing its own parent package is no cycle
  (Python initialises parents first, whatever the module imports).

- Each subsystem's projection module (`engine/<subsystem>/projection.py`, the dialogue's
  `engine/dialogue/memory.py`: its value type and folds) imports `schemas` and the kernel's `engine.fold` only, at any level, and `engine.fold`
  imports `schemas` only: a projection needs no decider, no parser and no data file.

- Studies and benches sit outside the subsystems (26.7): the seeds' study harnesses and their
  simulated worlds in `studies/`, bench code under `tests/bench`; no module of the product
  (`schemas`, `common`, `engine`, `adapters`, `replay`, `studies`) imports `tests`, and none is
  named for a bench or an experiment but the command that runs the studies
  (`engine/cli/experiments.py`). `schemas/` holds types and codecs only: it imports msgspec and
  the standard library, nothing else (geometry is `common/placing_geometry.py`, the term parser
  `common/term_syntax.py`).

- The studies drive the engine through its inputs (26.7): a study module takes from the engine
  only `engine.cli.session`, `engine.settings` and `engine.shell` (an engine with its journal and
  shell on a bus), directly or through other study modules; the modules that still call the
  engine's libraries (the library runs of seeds 001 and 002) are listed with
  why in `LIBRARY_RUNS`, and each must still need it.

- The robot's words become a `said` event in one module only, `engine.wording.said`: no other
  module builds `events.Said`.

And the kinematic tabletop world, which the engine's own tests use, never loads SAPIEN.
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("schemas", "common", "engine", "adapters", "replay", "studies")
FORBIDDEN = {  # layer -> layers it must not import
    "schemas": {"common", "engine", "adapters", "replay", "cli", "studies", "commands"},
    "common": {"engine", "adapters", "replay", "cli", "studies", "commands"},
    "engine": {"adapters", "replay", "cli", "studies", "commands"},
    "adapters": {"engine", "replay", "cli", "studies", "commands"},
    "replay": {"adapters", "cli", "studies", "commands"},
    "cli": {"studies", "commands"},
    "studies": {"commands"},
    "commands": set(),
}
COMMANDS = ("engine.cli", "engine.cli.__main__", "engine.cli.main", "engine.cli.experiments")


def layer(module: str) -> str:
    if module in COMMANDS:
        return "commands"
    if module.startswith("engine.cli."):
        return "cli"
    return module.split(".")[0]


def _module_of(path: Path) -> str:
    parts = path.relative_to(ROOT).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _modules() -> dict[str, Path]:
    return {_module_of(path): path for package in PACKAGES for path in sorted((ROOT / package).rglob("*.py"))}


MODULES = _modules()


def _project_module(name: str) -> str | None:
    while name and name not in MODULES:
        name = name.rpartition(".")[0]
    return name or None


def _is_type_checking(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return isinstance(node, ast.If) and (
        (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING")
        or (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"))


def imports(module: str) -> dict[str, tuple[int, bool]]:
    """The project modules `module` imports: name -> (line, at module level)."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found: dict[str, tuple[int, bool]] = {}

    def add(name: str, line: int, top: bool) -> None:
        target = _project_module(name)
        if target and target != module and not module.startswith(target + "."):
            old = found.get(target)
            if old is None or (top and not old[1]):
                found[target] = (line, top)

    def visit(node: ast.AST, top: bool) -> None:
        for child in ast.iter_child_nodes(node):
            if _is_type_checking(child):
                continue
            if isinstance(child, ast.Import):
                for alias in child.names:
                    add(alias.name, child.lineno, top)
            elif isinstance(child, ast.ImportFrom):
                base = child.module or ""
                if child.level:
                    parts = package.split(".")
                    parts = parts[: len(parts) - child.level + 1]
                    base = ".".join(parts + ([child.module] if child.module else []))
                for alias in child.names:
                    sub = f"{base}.{alias.name}"
                    add(sub if sub in MODULES else base, child.lineno, top)
            visit(child, top and not isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef, ast.Lambda)))

    visit(ast.parse(path.read_text(), str(path)), True)
    return found


GRAPH = {module: imports(module) for module in MODULES}


def test_no_layer_imports_one_above_it():
    wrong = []
    for module, targets in sorted(GRAPH.items()):
        banned = FORBIDDEN[layer(module)]
        for target, (line, _) in sorted(targets.items()):
            if layer(target) in banned:
                wrong.append(f"{MODULES[module].relative_to(ROOT)}:{line} imports {target}")
    assert not wrong, "\n".join(wrong)


def test_the_command_line_has_its_layers():
    """The CLI is checked too: its wiring and reading sit below the studies, its commands on top."""
    assert layer("engine.cli.session") == "cli" and layer("engine.cli.reading") == "cli"
    assert layer("engine.cli.main") == layer("engine.cli.experiments") == "commands"
    assert "studies" in FORBIDDEN["cli"] and "cli" in FORBIDDEN["engine"]
    assert any(t.startswith("studies.") for t in GRAPH["engine.cli.experiments"])  # the commands run the studies


def test_no_import_cycles_at_module_level():
    edges = {m: sorted(t for t, (_, top) in targets.items() if top) for m, targets in GRAPH.items()}
    cycles, state, path = [], {}, []  # state: 1 on the path, 2 done

    def walk(module: str) -> None:
        state[module] = 1
        path.append(module)
        for target in edges[module]:
            if state.get(target) == 1:
                cycles.append(" -> ".join(path[path.index(target):] + [target]))
            elif target not in state:
                walk(target)
        path.pop()
        state[module] = 2

    for module in sorted(edges):
        if module not in state:
            walk(module)
    assert not cycles, "\n".join(cycles)


def _unit(module: str) -> str:
    """The engine package a module belongs to, or the module itself when it is loose in engine/."""
    parts = module.split(".")
    if len(parts) == 2 and MODULES[module].name != "__init__.py":
        return module
    return ".".join(parts[:2])


def _package_edges(root: str = "engine") -> dict[tuple[str, str], list[str]]:
    """The imports between the packages under `root` (engine, studies), at any level."""
    edges: dict[tuple[str, str], list[str]] = {}
    for module, targets in GRAPH.items():
        if not module.startswith(root + "."):
            continue
        for target, (line, _) in targets.items():
            if target.startswith(root + ".") and _unit(module) != _unit(target):
                edges.setdefault((_unit(module), _unit(target)), []).append(f"{MODULES[module].relative_to(ROOT)}:{line}")
    return edges


def _cycle_edges(edges) -> set[tuple[str, str]]:
    """The edges inside a strongly connected component of more than one package."""
    nodes = sorted({a for a, _ in edges} | {b for _, b in edges})
    reach = {n: {b for a, b in edges if a == n} for n in nodes}
    changed = True
    while changed:  # transitive closure; a few dozen packages
        changed = False
        for n in nodes:
            more = set().union(*(reach[m] for m in reach[n])) - reach[n]
            if more:
                reach[n] |= more
                changed = True
    return {(a, b) for a, b in edges if a in reach[b]}


def test_no_cycle_among_the_engines_packages():
    edges = _package_edges()
    cycles = sorted(_cycle_edges(edges))
    assert not cycles, "imports that close a cycle among the engine's packages:\n" + "\n".join(
        f"{a} -> {b}: {', '.join(edges[(a, b)])}" for a, b in cycles)


def test_no_cycle_among_the_studies_packages():
    """The studies' packages layer as the engine's do, from the bottom: `studies.tasks` (a task file and
    how it reads), `studies.teachers` (the simulated teachers who carry a task out), then the studies
    that run them (`studies.transparency`, `studies.rubble`)."""
    edges = _package_edges("studies")
    assert ("studies.teachers", "studies.tasks") in edges and ("studies.transparency", "studies.teachers") in edges
    cycles = sorted(_cycle_edges(edges))
    assert not cycles, "imports that close a cycle among the studies' packages:\n" + "\n".join(
        f"{a} -> {b}: {', '.join(edges[(a, b)])}" for a, b in cycles)


# every subsystem's projection module; the dialogue's memory is its projection under its own name
PROJECTIONS = sorted(m for m in MODULES if m.startswith("engine.") and m.endswith(".projection")) + ["engine.dialogue.memory"]


def test_each_projection_imports_schemas_and_the_fold_only():
    assert {"engine.goals.projection", "engine.language.projection", "engine.tasks.projection",
            "engine.contexts.projection"} <= set(PROJECTIONS)
    beyond = [f"{MODULES[m].relative_to(ROOT)}:{line} imports {t}" for m in PROJECTIONS + ["engine.fold"]
              for t, (line, _) in sorted(GRAPH[m].items())
              if not (t == "schemas" or t.startswith("schemas.") or (t == "engine.fold" and m != "engine.fold"))]
    assert not beyond, "\n".join(beyond)


def test_the_wording_is_a_leaf():
    """What the robot says is built below every subsystem: engine.wording imports schemas and common only."""
    wording = [m for m in MODULES if m == "engine.wording" or m.startswith("engine.wording.")]
    assert SAID_BUILDER in wording
    upward = [f"{MODULES[m].relative_to(ROOT)}:{line} imports {t}" for m in wording for t, (line, _) in GRAPH[m].items()
              if not t.startswith(("schemas", "common", "engine.wording"))]
    assert not upward, "\n".join(upward)


def test_the_package_walk_sees_cycles():
    assert _cycle_edges({("a", "b"): [], ("b", "c"): [], ("c", "a"): [], ("c", "d"): []}) == {
        ("a", "b"), ("b", "c"), ("c", "a")}
    assert _unit("engine.goals.manager") == "engine.goals" and _unit("engine.fold") == "engine.fold"


def test_the_walk_sees_imports():
    """The rules above pass only if the walk finds imports: check it on known ones."""
    assert GRAPH["engine.core"]["schemas.keys"][1]
    assert GRAPH["adapters.sim.world"]["adapters.sim.primitives"][1]
    assert not GRAPH["engine.cli.session"]["replay.reader"][1]  # inside a function


SAID_BUILDER = "engine.wording.said"


def external_imports(path: Path) -> dict[str, int]:
    """The top-level names of everything `path` imports, at any level: package -> first line."""
    found: dict[str, int] = {}
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom) and not node.level:
            names = [node.module or ""]
        else:
            continue
        for name in names:
            found.setdefault(name.split(".")[0], node.lineno)
    return found


def test_schemas_hold_types_and_codecs_only():
    allowed = set(sys.stdlib_module_names) | {"msgspec", "schemas"}
    beyond = [f"{path.relative_to(ROOT)}:{line} imports {name}" for path in sorted((ROOT / "schemas").rglob("*.py"))
              for name, line in sorted(external_imports(path).items()) if name not in allowed]
    assert not beyond, "\n".join(beyond)


def test_studies_and_benches_sit_outside_the_subsystems():
    product = list(MODULES.values())
    into_tests = [f"{path.relative_to(ROOT)}:{line}" for path in product
                  for name, line in external_imports(path).items() if name == "tests"]
    assert not into_tests, "product code imports the tests:\n" + "\n".join(into_tests)
    named = [str(path.relative_to(ROOT)) for path in product if path.parts[len(ROOT.parts)] != "studies"
             and ("bench" in path.stem or "experiment" in path.stem) and layer(_module_of(path)) != "commands"]
    assert not named, "a bench or a study outside tests/bench and studies/:\n" + "\n".join(named)
    assert any(m.startswith("studies.") for m in MODULES) and (ROOT / "tests" / "bench" / "run.py").is_file()


# 26.7: the studies drive the engine through its inputs, as a client of the bus. From the engine a
# study module takes only what starts an engine with its journal and shell on a bus; everything
# else goes in as inputs and comes back as journaled events. The modules that still call the
# engine's libraries directly, and why (each must still need it: the list only shrinks).
ENGINE_FOR_STUDIES = ("engine.cli.session", "engine.settings", "engine.shell")
LIBRARY_RUNS = {
    "studies.rubble.experiment": "the library run: thousands of demonstrations with contexts.learning, "
                                 "network and inference, no bus or journal (its figures are in docs/studies.md)",
    "studies.rubble.execution": "the library run's own carrying out (contexts.actions, carrying, learning)",
    "studies.rubble.diagnosis": "the library run's disconnected-node diagnosis over its Network",
    "studies.transparency.experiment": "the library run of seed 002 (engine.transparency's learning, clarification, "
                                       "placement), the harness of both its runs: the calibration grid and the "
                                       "sensitivity table run about 4,000 sessions a grid, each with its table's floor, "
                                       "0.06 s a session in the library against 0.36 s and a journal each through the "
                                       "engine (docs/studies.md); through the engine (--through-engine) the sessions "
                                       "and the floor's 19 perfect demonstrations (studies.transparency.floor) are "
                                       "taught as journaled sessions, the figures the same",
}
THROUGH_ENGINE = ("studies.rubble.through_engine", "studies.rubble.sessions", "studies.rubble.kinematic_adapter",
                  "studies.transparency.sessions", "studies.transparency.measures", "studies.transparency.floor",
                  "studies.teachers.spoken",
                  "studies.teachers.model")


def _engine_internals(module: str) -> list[str]:
    """The engine modules beyond ENGINE_FOR_STUDIES that `module` reaches through study modules
    (at any level, inside functions too), as "study module -> engine module"."""
    seen, todo, found = set(), [module], []
    while todo:
        current = todo.pop()
        if current in seen:
            continue
        seen.add(current)
        for target in sorted(GRAPH[current]):
            if target.startswith("studies."):
                todo.append(target)
            elif layer(target) == "engine" and target not in ENGINE_FOR_STUDIES:
                found.append(f"{current} -> {target}")
    return sorted(found)


def test_the_studies_drive_the_engine_through_its_inputs():
    studies = sorted(m for m in MODULES if m.startswith("studies."))
    assert set(THROUGH_ENGINE) <= set(studies)
    wrong = {m: _engine_internals(m) for m in studies if m not in LIBRARY_RUNS and _engine_internals(m)}
    assert not wrong, "a study calls the engine's deciders or libraries, not its inputs:\n" + "\n".join(
        line for lines in wrong.values() for line in lines)
    stale = [m for m in LIBRARY_RUNS if m not in MODULES or not _engine_internals(m)]
    assert not stale, f"no longer calls the engine's libraries: drop it from LIBRARY_RUNS: {stale}"


def _builds_said(module: str) -> list[int]:
    """The lines where `module` calls `Said(...)` or `<anything>.Said(...)`."""
    tree = ast.parse(MODULES[module].read_text())
    return [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Call) and (
        (isinstance(node.func, ast.Name) and node.func.id == "Said")
        or (isinstance(node.func, ast.Attribute) and node.func.attr == "Said"))]


def test_only_the_wording_builds_said_events():
    assert _builds_said(SAID_BUILDER), "the walk finds no Said(...) where one is built"
    elsewhere = [f"{MODULES[m].relative_to(ROOT)}:{line}" for m in sorted(MODULES) if m != SAID_BUILDER
                 for line in _builds_said(m)]
    assert not elsewhere, "events.Said built outside engine/wording/said.py (call `say`):\n" + "\n".join(elsewhere)


@pytest.mark.parametrize("code", [
    "import adapters.tabletop",
    "from adapters.sim import load_scene, specs, states",
    "from adapters.session_script import load_script; from adapters.runner import SessionRunner",
])
def test_the_tabletop_world_does_not_load_sapien(code):
    check = f"{code}\nimport sys\nassert 'sapien' not in sys.modules, 'sapien was imported'"
    done = subprocess.run([sys.executable, "-c", check], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr[-2000:]


def test_a_tabletop_session_in_one_process_does_not_load_sapien(tmp_path):
    """`run_local(physics=False)`, the world of `teachbus run --world tabletop --local`."""
    check = (
        "import sys\nfrom pathlib import Path\n"
        "from adapters.session_script import load_script\n"
        "from engine.cli.main import DEMO_SCRIPT\nfrom engine.cli.session import run_local\n"
        "from engine.settings import Settings\n"
        "lines = load_script(str(DEMO_SCRIPT))[:3]\n"
        f"run_local('handover', lines, Path({str(tmp_path / 'j')!r}), Settings(), physics=False)\n"
        "assert 'sapien' not in sys.modules, 'sapien was imported'\n")
    done = subprocess.run([sys.executable, "-c", check], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]


def test_the_demo_script_is_package_data():
    from importlib import resources

    from adapters.session_script import load_script

    script = resources.files("adapters") / "sessions" / "handover.txt"
    assert script.is_file() and load_script(str(script))
    pyproject = (ROOT / "pyproject.toml").read_text()
    assert '"*.txt"' in pyproject  # [tool.setuptools.package-data] ships it
