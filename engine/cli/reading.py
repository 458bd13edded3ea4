"""What the journal-reading commands share: reading a journal for a person (a message, never a
traceback, for a problem they can fix) and a progress bar over a large journal's entries.

`inspect` (replay, log, state, actions), `explain` and `plot` all import from here, so that
none of them needs another (they used to import each other)."""

from __future__ import annotations

import sys
from pathlib import Path

from engine.journal import Entry


class UserError(Exception):
    """A problem the user can fix (a missing file, a bad argument); printed without a traceback."""


def read(path: Path):
    """The journal at `path` (`replay.reader.read_journal`); damage is reported on stderr."""
    from replay.reader import JournalNotFound, JournalVersionMismatch, read_journal

    try:
        found = read_journal(path)
    except (JournalNotFound, JournalVersionMismatch) as err:
        raise UserError(str(err)) from None
    except OSError as err:
        raise UserError(f"cannot read {path}: {err.strerror or err}") from None
    except Exception as err:  # noqa: BLE001 - damage the reader did not foresee: still a message
        raise UserError(f"cannot read {path}: {type(err).__name__}: {err}") from None
    for damage in found.damage:
        dropped = f" ({damage.dropped_bytes} bytes dropped)" if damage.dropped_bytes else ""
        print(f"teachbus: {damage.path}: {damage.what}{dropped}", file=sys.stderr)
    return found


# --- progress on large journals ----------------------------------------------------------
PROGRESS_AFTER_S = 1.0  # a replay quicker than this needs no bar
PROGRESS_CHUNK = 1_000  # entries between looks at the clock


class Tracked(list):
    """The entries of a journal, showing a `rich` progress bar on stderr the first time they
    are iterated (folding, `replay --check`) once that has taken `after_s` seconds (at once
    when `after_s` is 0); later iterations are plain. A drop-in for the list
    `app.fold_entries` and `replay.check.check` take."""

    def __init__(self, entries, description: str, console=None, after_s: float = PROGRESS_AFTER_S) -> None:
        super().__init__(entries)
        self.description = description
        self.console = console
        self.after_s = after_s
        self._shown = False

    def __iter__(self):
        if self._shown:
            yield from super().__iter__()
            return
        self._shown = True
        import time

        started = time.monotonic()
        bar = task = None
        try:
            for i, entry in enumerate(super().__iter__(), 1):
                if i % PROGRESS_CHUNK == 0 or i == 1:
                    if bar is None and time.monotonic() - started >= self.after_s:
                        bar, task = self._start_bar()
                    if bar is not None:
                        bar.update(task, completed=i)
                yield entry
            if bar is not None:
                bar.update(task, completed=len(self))
        finally:
            if bar is not None:
                bar.stop()

    def _start_bar(self):
        from rich.console import Console
        from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeRemainingColumn

        console = self.console or Console(stderr=True)
        columns = (TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeRemainingColumn())
        bar = Progress(*columns, console=console, transient=True)
        bar.start()
        return bar, bar.add_task(self.description, total=len(self))


def tracked(entries: list[Entry], description: str = "replaying", force: bool = False, console=None) -> list[Entry]:
    """`entries` with a progress bar on stderr when going through them takes more than a
    second and stderr is a terminal; with `force`, at once and on any stderr (`--progress`)."""
    if force:
        return Tracked(entries, description, console, after_s=0.0)
    if sys.stderr.isatty():
        return Tracked(entries, description, console)
    return entries
