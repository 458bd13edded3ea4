"""`--knowledge FILE`: the actions a session starts with, from an .asl file or a journal.

Checked before anything starts (`preflight.check_knowledge`: a file with no action in it is
refused in one line) and named when loaded (`loaded`: "2 actions: pass, pickUp"), so a
person always knows what the robot was given."""

from __future__ import annotations

from pathlib import Path


def load(path: Path) -> tuple[str, ...]:
    """Learned scripts from a file: action scripts in their text form (.asl), or a journal
    (the fold of its records: no decider runs)."""
    from engine import app
    from engine.goals.scripts import parse_scripts, to_text
    from replay.reader import read_journal

    path = Path(path)
    if path.suffix == ".asl":
        return tuple(to_text(s) for s in parse_scripts(path.read_text()))
    read = read_journal(path)
    return app.learned_scripts(app.fold_entries(read.entries))


def names(scripts: tuple[str, ...]) -> list[str]:
    """The actions' names, in the order the scripts come."""
    from engine.goals.scripts import parse_scripts

    return [s.name for s in parse_scripts("\n".join(scripts))]


def loaded(scripts: tuple[str, ...]) -> str:
    """What a knowledge file gave, for a person: "2 actions: pass, pickUp"."""
    found = names(scripts)
    return f"{len(found)} action{'' if len(found) == 1 else 's'}: {', '.join(found)}"
