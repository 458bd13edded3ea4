"""Every command of docs/guide.md works as written (issue 20.6): the guide's ```sh blocks run,
in order, in an empty directory, as a reader on a fresh clone would type them.

Sessions run with `--local --world tabletop` added (one process, the kinematic world) to stay
quick; the blocks in `SKIPPED` are not run, each for the reason given."""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
GUIDE = ROOT / "docs" / "guide.md"
BIN = Path(sys.executable).parent
QUICK = " --local --world tabletop"

# a text in the block -> why it is not run here
SKIPPED = {
    "make demo": "creates the venv and runs the SAPIEN demo: that is `make demo` itself",
    "--log runs/mine": "the keyboard console: a person types there (tests/people/test_console.py)",
    "--scene rubble": "the rubble world is always SAPIEN (about 15 s); tests/goals and tests/contexts run it",
}


def sh_blocks(text: str) -> list[str]:
    return [textwrap.dedent(m["body"]) for m in re.finditer(r"^(?P<pad> *)```sh\n(?P<body>.*?)^(?P=pad)```", text, re.M | re.S)]


def runnable(block: str) -> str:
    """The block as this test runs it: the venv's commands, sessions in one quick process."""
    block = block.replace(".venv/bin/", f"{BIN}/")
    return "\n".join(line + QUICK if re.match(rf"{re.escape(str(BIN))}/teachbus run ", line) else line
                     for line in block.splitlines()) + "\n"


BLOCKS = sh_blocks(GUIDE.read_text())


def skipped(block: str) -> str | None:
    return next((why for text, why in SKIPPED.items() if text in block), None)


def test_the_guide_has_commands_and_skips_only_the_listed_blocks():
    assert len(BLOCKS) >= 6
    assert sum(1 for b in BLOCKS if skipped(b)) == len(SKIPPED), "a SKIPPED entry matches no block (or two)"


def fresh_clone(tmp_path: Path) -> Path:
    """A directory like the clone's root after `make demo`: the sources the guide's commands
    read (linked, not copied: no command of the guide writes into them) and the demo's journal."""
    for name in ("adapters", "tests"):
        (tmp_path / name).symlink_to(ROOT / name)
    demo = ROOT / "adapters" / "sessions" / "handover.txt"
    subprocess.run([str(BIN / "teachbus"), "run", "--scene", "handover", "--script", str(demo),
                    "--log", "runs/handover-0", *QUICK.split()], cwd=tmp_path, check=True, capture_output=True, timeout=300)
    return tmp_path


def test_every_quick_command_of_the_guide_works_as_written(tmp_path):
    fresh_clone(tmp_path)
    for block in BLOCKS:
        if skipped(block):
            continue
        done = subprocess.run(["bash", "-e", "-c", runnable(block)], cwd=tmp_path, capture_output=True,
                              text=True, timeout=300)
        assert done.returncode == 0, f"the guide's\n{block}\nfailed ({done.returncode}):\n{done.stderr[-2000:]}"
        assert "Traceback" not in done.stderr, done.stderr
    assert (tmp_path / "runs" / "present").is_dir() and (tmp_path / "scene.png").is_file()
    assert (tmp_path / "left_of.png").is_file() and (tmp_path / "plan.png").is_file()
    assert (tmp_path / "breakfast.toml").is_file() and not (ROOT / "adapters" / "sim" / "scenes" / "breakfast.toml").exists()


@pytest.mark.parametrize("name", ["present.txt", "other.txt"])
def test_the_guide_makes_every_file_it_uses(name):
    """A script the guide runs is written by one of its commands first."""
    text = "\n".join(BLOCKS)
    use = text.index(f"--script {name}")
    assert f"> {name}" in text[:use]
