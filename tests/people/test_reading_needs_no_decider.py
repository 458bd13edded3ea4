"""Reading a journal needs no decider (issues 16 and 26.4): `state`, `explain`, `plot`, `log`,
`actions`, `transcript` and `replay` without `--check` are folds of the journal's events, built
from the projections alone (`engine.subsystems.reading`), so they import no parser (NLTK), no
scipy, no goal interpreter and no language decider, run no decider,
and say what the journal says even when today's lexicon would parse its utterances otherwise;
only `replay --check` decides again, and it tells the difference."""

from __future__ import annotations

import contextlib
import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import pytest

from engine.cli.main import main

ROOT = Path(__file__).resolve().parents[2]

READING_COMMANDS = {
    "state": ["state", "{log}", "--json"],
    "explain": ["explain", "{log}", "--json"],
    "log": ["log", "{log}", "--json"],
    "actions": ["actions", "{log}"],
    "plot": ["plot", "{log}", "--what", "scene", "--out", "{out}"],
    "transcript": ["transcript", "{log}", "--json"],
    "replay": ["replay", "{log}", "--json"],
}
DECIDING = {  # what reading must not import: name -> module prefixes
    "nltk": ("nltk",), "scipy": ("scipy",), "parser": ("engine.nlu.parser",),
    "interpreter": ("engine.goals.interpreter",), "language decider": ("engine.language.decider",),
    "goal manager": ("engine.goals.manager",), "task learner": ("engine.tasks.subsystem",),
    "contexts decider": ("engine.contexts.subsystem",), "dialogue decider": ("engine.dialogue.subsystem",),
    # choosing where to put a thing: the relation models' Nelder-Mead search (issue 26.4's rest)
    "placing": ("engine.goals.placing", "engine.transparency.placement"),
    # the relations the state shows are judged by the journal's recorded models (common.relation_models)
    "relations library": ("engine.transparency.relations",),
}

PROBE = """
import json, sys
from engine.cli.main import main
code = main(json.loads(sys.argv[1]))
sys.stdout.flush()
deciding = json.loads(sys.argv[2])
print("\\nPROBE " + json.dumps({"code": code, "imported": sorted(
    name for name, prefixes in deciding.items()
    if any(m == p or m.startswith(p + ".") for m in sys.modules for p in prefixes))}))
"""


def _argv(command: str, log: Path, out: Path) -> list[str]:
    return [a.format(log=log, out=out) for a in READING_COMMANDS[command]]


@pytest.mark.parametrize("command", sorted(READING_COMMANDS))
def test_reading_a_journal_imports_no_decider(handover_log, tmp_path, command):
    """`teachbus <command> LOG` in a fresh interpreter: none of NLTK, the parser, scipy, the goal
    interpreter or the language decider is imported."""
    argv = _argv(command, handover_log, tmp_path / "scene.png")
    done = subprocess.run([sys.executable, "-c", PROBE, json.dumps(argv), json.dumps(DECIDING)], cwd=ROOT,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    probe = json.loads(done.stdout.rsplit("PROBE ", 1)[1])
    assert probe == {"code": 0, "imported": []}, done.stderr
    if command == "state":
        view = json.loads(done.stdout.rsplit("PROBE ", 1)[0])
        assert {a["name"] for a in view["actions"]} == {"pass", "pickUp"}


@pytest.fixture()
def no_deciders(monkeypatch):
    """Every decider of the registry, and every way into the engine, raises when called."""
    from engine import core, subsystems

    calls: list[str] = []

    def refusing(name):
        def refuse(*args, **kwargs):
            calls.append(name)
            raise AssertionError(f"{name} was called while reading a journal")

        return refuse

    built = subsystems.default_subsystems

    def without_deciders(settings):
        return [dataclasses.replace(sub, deciders={t: refusing(f"{sub.name} decider for {t.__name__}") for t in sub.deciders})
                for sub in built(settings)]

    monkeypatch.setattr(subsystems, "default_subsystems", without_deciders)
    for method in ("accept", "accept_input", "accept_batch", "replay_entry"):
        monkeypatch.setattr(core.Engine, method, refusing(f"Engine.{method}"))
    return calls


@pytest.mark.parametrize("command", sorted(READING_COMMANDS))
def test_reading_a_journal_runs_no_decider(handover_log, tmp_path, capsys, no_deciders, command):
    assert main(_argv(command, handover_log, tmp_path / "scene.png")) == 0
    assert no_deciders == []
    out = capsys.readouterr().out
    if command == "state":
        assert {a["name"] for a in json.loads(out)["actions"]} == {"pass", "pickUp"}


def test_the_fold_is_the_registry_fold_of_the_journal(handover_read, no_deciders):
    """`app.fold_entries` is `subsystems.build(settings).fold(...)` over the records, nothing more."""
    from engine import app, subsystems, views

    settings = app.settings_from_metadata(handover_read.metadata)
    registry = subsystems.build(settings)
    by_hand = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in handover_read.entries))
    assert views.state_json(app.fold_entries(handover_read.entries)) == views.state_json(by_hand)
    assert no_deciders == []


# --- an edited lexicon: the journal still says what was decided, `replay --check` differs ----
@contextlib.contextmanager
def edited_lexicon(directory: Path):
    """Today's lexicon with "grasp" moved from graspObject to findObject, while the block runs;
    the parser's caches are cleared before and after, so nothing else sees it."""
    from engine.nlu import lexicon, parser

    text = lexicon.DEFAULT_PATH.read_text()
    grasp = 'words = ["grab", "grasp", "grabbing",'
    find = 'words = ["find", "finding",'
    assert grasp in text and find in text
    edited = directory / "lexicon.toml"
    edited.write_text(text.replace(grasp, 'words = ["grab", "grabbing",').replace(find, 'words = ["find", "grasp", "finding",'))
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(lexicon, "DEFAULT_PATH", edited)
        lexicon.load.cache_clear()
        parser.clear_cache()
        try:
            yield edited
        finally:
            lexicon.load.cache_clear()
            parser.clear_cache()
    lexicon.load.cache_clear()
    parser.clear_cache()


def _state(log: Path, capsys) -> dict:
    assert main(["state", str(log), "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def test_an_edited_lexicon_leaves_the_state_of_a_journal_and_replay_check_finds_it(handover_log, handover_read,
                                                                                   tmp_path, capsys):
    from engine.nlu import parser
    from replay.check import check

    before = _state(handover_log, capsys)
    assert check(handover_read.entries, handover_read.metadata).divergence is None
    grasp = next(e for e in handover_read.entries if e.is_input and e.record.kind == "utterance"
                 and e.record.body.text == "Grasp the knife.")
    first_parse = next(e for e in handover_read.entries if e.seq > grasp.seq and not e.is_input)
    with edited_lexicon(tmp_path):
        assert "graspObject" not in parser.parse("Grasp the knife.", "human").text_form  # today it parses otherwise
        assert _state(handover_log, capsys) == before  # reading: the journal's events, as they are
        result = check(handover_read.entries, handover_read.metadata)
        assert result.divergence is not None  # deciding again: today's parser differs
        assert result.divergence.seq == first_parse.seq and '"utterance_parsed"' in result.divergence.original
        assert main(["replay", str(handover_log), "--check", "--json"]) == 1
        report = json.loads(capsys.readouterr().out)
        assert report["check"] == "diverged" and report["divergence"]["seq"] == first_parse.seq
        assert sorted(report["actions"]) == ["pass", "pickUp"]  # the fold still reads what was learned
    assert "graspObject" in parser.parse("Grasp the knife.", "human").text_form  # the lexicon is back
    assert check(handover_read.entries, handover_read.metadata).divergence is None
