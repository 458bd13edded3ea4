"""Every command of docs/guide.md works as written (issue 20.6): the guide's ```sh blocks run,
in order, in an empty directory, as a reader on a fresh clone would type them, and each does
what the guide says it does (issue 29.6): `OUTCOMES` holds, for a text of a block, what its
output says, and `test_every_quick_command_of_the_guide_works_as_written` reads the journals
for what the robot did.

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


# a text in the block -> texts its output (stdout and stderr) holds, as the guide describes it
OUTCOMES = {
    "--help": ["example:", "teachbus scenes"],
    "--script present.txt": ["robot: Sorry, I don't know how to do that.", "human: Present me the knife",
                             "journal: runs/present"],
    "explain runs/present present": ["action present: learned at seq", "Learning State", "Name:    present",
                                     "?actor", "?var_0"],
    "--script other.txt": ["teachbus: knowledge from runs/present: 1 action: present", "journal: runs/other"],
    "--script spoon.txt": ["robot: I cannot grasp the spoon because the spoon is out of my reach."],
    "parser.parse('Clutch the knife.'": ["INSTRUCT(human,self,clutch(self,X) ∧ knife(X) ∧ definite(X))"],
    "--script bowl.txt": ["teachbus: knowledge from runs/handover-0: 2 actions: pass, pickUp", "human: Pass me the bowl"],
    "teachbus transcript runs/present": ["human: Present me the knife", "  [robot releaseObject knife]",
                                         "@human graspObject knife", "relations (by the relation models recorded in the journal",
                                         "check: every one of", "wrote scene.png"],
    "--script tests/sessions/cleanup.txt": ["wrote left_of.png", "wrote plan.png"],
    "iter_metadata": ["'lexicon_version'", "'git_revision'", "scene/handover.toml", "script/present.txt"],
}


def robot_did(log: Path, after: str) -> list[str]:
    """The robot's actions (`transcript` lines `[robot ...]`) after the line `after`, read in this
    process (the transcript command's own function: the guide's blocks already run the command)."""
    from engine.cli.transcript import turns
    from replay.reader import read_journal

    lines = [turn["text"] for turn in turns(read_journal(log).entries)]
    return [line.strip() for line in lines[lines.index(after):] if line.startswith("  [robot ")]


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


def test_every_outcome_names_one_block_that_is_run():
    for text in OUTCOMES:
        [block] = [b for b in BLOCKS if text in b]
        assert not skipped(block), text


def test_every_quick_command_of_the_guide_works_as_written(tmp_path):
    fresh_clone(tmp_path)
    for block in BLOCKS:
        if skipped(block):
            continue
        done = subprocess.run(["bash", "-e", "-c", runnable(block)], cwd=tmp_path, capture_output=True,
                              text=True, timeout=300)
        assert done.returncode == 0, f"the guide's\n{block}\nfailed ({done.returncode}):\n{done.stderr[-2000:]}"
        assert "Traceback" not in done.stderr, done.stderr
        said = done.stdout + done.stderr
        for text, expected in OUTCOMES.items():
            if text in block:
                missing = [e for e in expected if e not in said]
                assert not missing, f"the guide's\n{block}\nsaid\n{said[-3000:]}\nwithout {missing}"
    # what the robot did, as the guide tells it
    present = ["findObject knife", "graspObject knife", "moveObject knife up", "moveObject knife forward", "look up",
               "releaseObject knife"]
    assert robot_did(tmp_path / "runs" / "present", "human: Present me the knife") == [f"[robot {a}]" for a in present]
    assert robot_did(tmp_path / "runs" / "other", "human: Present me the plate") == \
        [f"[robot {a.replace('knife', 'plate')}]" for a in present]
    assert robot_did(tmp_path / "runs" / "spoon", "human: Present me the spoon") == ["[robot findObject spoon]"]
    [breakfast] = sorted((tmp_path / "runs").glob("breakfast-*"))
    assert "[robot releaseObject bowl]" in robot_did(breakfast, "human: Pass me the bowl")
    assert (tmp_path / "runs" / "present").is_dir() and (tmp_path / "scene.png").is_file()
    assert (tmp_path / "left_of.png").is_file() and (tmp_path / "plan.png").is_file()
    assert (tmp_path / "breakfast.toml").is_file() and not (ROOT / "adapters" / "sim" / "scenes" / "breakfast.toml").exists()


@pytest.mark.parametrize("name", ["present.txt", "other.txt"])
def test_the_guide_makes_every_file_it_uses(name):
    """A script the guide runs is written by one of its commands first."""
    text = "\n".join(BLOCKS)
    use = text.index(f"--script {name}")
    assert f"> {name}" in text[:use]


def test_the_guide_s_lexicon_edit_makes_the_new_verb_understood(tmp_path, monkeypatch):
    """Section 3: the verb added as the guide shows (its `words` line in place of today's) is
    then parsed as graspObject."""
    from engine.nlu import lexicon, parser

    toml = re.search(r"```toml\n(\[\[verb\]\]\naction = \"graspObject\"\n(words = .*?)\n.*?)```", GUIDE.read_text(), re.S)
    words_line = toml[2]
    text = lexicon.DEFAULT_PATH.read_text()
    today = re.search(r'action = "graspObject"\n(words = .*)\n', text)[1]
    edited = tmp_path / "lexicon.toml"
    edited.write_text(text.replace(today, words_line))
    monkeypatch.setattr(lexicon, "DEFAULT_PATH", edited)
    lexicon.load.cache_clear()
    parser.clear_cache()
    try:
        assert "graspObject(self,X)" in parser.parse("Clutch the knife.", "human").text_form
    finally:
        monkeypatch.undo()
        lexicon.load.cache_clear()
        parser.clear_cache()
