"""Every `teachbus` command answers `--help` with an example."""

from __future__ import annotations

import argparse
import importlib
import subprocess
import sys

import pytest

cli = importlib.import_module("engine.cli.main")  # the package re-exports `main`, the function


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = cli._parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return dict(sub.choices)


def test_the_top_level_help_shows_examples(capsys):
    with pytest.raises(SystemExit) as done:
        cli.main(["--help"])
    assert done.value.code == 0
    assert "teachbus run --scene handover" in capsys.readouterr().out


@pytest.mark.parametrize("name", sorted(_commands()))
def test_each_command_has_help_with_an_example(name, capsys):
    with pytest.raises(SystemExit) as done:
        cli.main([name, "--help"])
    assert done.value.code == 0
    out = capsys.readouterr().out
    assert "example:" in out and f"teachbus {name}" in out


def _parsers(parser: argparse.ArgumentParser, name: str = "teachbus"):
    """Every parser under `parser` (subcommands and their subcommands), by its command line."""
    yield name, parser
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub_name, sub in action.choices.items():
                yield from _parsers(sub, f"{name} {sub_name}")


def test_every_option_of_every_command_says_what_it_does():
    missing = [f"{name} {' / '.join(a.option_strings) or a.dest}"
               for name, parser in _parsers(cli._parser()) for a in parser._actions
               if not isinstance(a, (argparse._HelpAction, argparse._SubParsersAction))
               and a.help != argparse.SUPPRESS and not (a.help or "").strip()]
    assert not missing, f"options without help text: {missing}"


def test_an_option_with_a_default_shows_it(capsys):
    with pytest.raises(SystemExit):
        cli.main(["run", "--help"])
    out = " ".join(capsys.readouterr().out.split())
    assert "the simulation's random seed (default: 0)" in out
    assert "(default: handover)" in out and "(default: sapien)" in out


HEAVY = ("sapien", "zenoh", "numpy", "scipy", "nltk", "mcap")
IMPORTS_OF_HELP = """
import sys
from engine.cli import main
try:
    main(["--help"])
except SystemExit:
    pass
print("IMPORTED", " ".join(sorted(m for m in {heavy!r} if m in sys.modules)))
"""


@pytest.mark.parametrize("argv", [["--help"], ["run", "--help"], ["engine", "--help"], ["sim", "--help"], ["scenes"]])
def test_help_and_scenes_import_no_simulation_bus_or_numerics(argv):
    """`teachbus --help` is quick because it loads none of the heavy libraries (measured by
    what is imported, not by time)."""
    code = IMPORTS_OF_HELP.format(heavy=HEAVY).replace('["--help"]', repr(argv))
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    line = next(ln for ln in done.stdout.splitlines() if ln.startswith("IMPORTED"))
    assert line.split()[1:] == [], f"{' '.join(argv)} imported {line.split()[1:]}"


def test_a_run_over_zenoh_prints_no_warning(tmp_path):
    """`teachbus run` starts its engine process without runpy's "found in sys.modules" warning
    (nor any other) on stderr."""
    script = tmp_path / "hi.txt"
    script.write_text("human: hello\n")
    done = subprocess.run([sys.executable, "-m", "engine.cli", "run", "--script", str(script), "--world", "tabletop",
                           "--log", str(tmp_path / "j")], capture_output=True, text=True, timeout=120, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "Warning" not in done.stderr, done.stderr
    assert "robot:" in done.stdout
