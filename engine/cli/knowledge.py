"""`--knowledge FILE`: the actions a session starts with, from an .asl file or a journal.

Checked before anything starts (`preflight.check_knowledge`: a file with no action in it is
refused in one line) and named when loaded (`loaded`: "2 actions: pass, pickUp"), so a
person always knows what the robot was given."""

from __future__ import annotations

from pathlib import Path

from schemas.scripts import Script


def load(path: Path) -> tuple[Script, ...]:
    """Learned scripts from a file: action scripts in their text form (.asl), or a journal
    (the fold of its records: no decider runs)."""
    from engine import app
    from engine.goals.scripts import parse_scripts
    from replay.reader import read_journal

    path = Path(path)
    if path.suffix == ".asl":
        return tuple(parse_scripts(path.read_text()))
    read = read_journal(path)
    return app.learned_definitions(app.fold_entries(read.entries))


def loaded(scripts: tuple[Script, ...]) -> str:
    """What a knowledge file gave, for a person: "2 actions: pass, pickUp"."""
    found = [s.name for s in scripts]
    return f"{len(found)} action{'' if len(found) == 1 else 's'}: {', '.join(found)}"
