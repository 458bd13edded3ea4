"""Every `teachbus` command answers `--help` with an example."""

from __future__ import annotations

import argparse
import importlib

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
