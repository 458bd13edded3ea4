"""`replay` and `state` show a progress bar on stderr once going through the journal takes
more than a second, on a terminal, or at once with `--progress` (issue 20.6)."""

from __future__ import annotations

import io

from rich.console import Console

from engine import app
from engine.cli import reading


def _terminal() -> tuple[Console, io.StringIO]:
    out = io.StringIO()
    return Console(file=out, force_terminal=True, width=100), out


def test_folding_a_tracked_journal_draws_the_bar_as_it_goes(handover_read):
    console, out = _terminal()
    entries = reading.Tracked(handover_read.entries, "replaying", console, after_s=0.0)
    app.fold_entries(entries)
    assert "replaying" in out.getvalue()
    assert f"{len(entries)}/{len(entries)}" in out.getvalue()


def test_a_quick_journal_shows_no_bar(handover_read):
    console, out = _terminal()
    entries = reading.Tracked(handover_read.entries, "replaying", console, after_s=3600.0)
    app.fold_entries(entries)
    assert out.getvalue() == ""


def test_state_and_replay_accept_progress_on_any_stderr(capsys, handover_log):
    import importlib

    cli = importlib.import_module("engine.cli.main")
    assert cli.main(["state", str(handover_log), "--progress"]) == 0
    assert cli.main(["replay", str(handover_log), "--check", "--progress"]) == 0
    assert "decided again identically" in capsys.readouterr().out
