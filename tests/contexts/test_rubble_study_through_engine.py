"""The rubble study through the engine's inputs (`studies.rubble.through_engine`): the protocol is
one session script, every part of it reaches the engine as a bus input from a client, the study's
results are what the journal's events say, and the journal replays exactly."""

from __future__ import annotations

import argparse

import msgspec
import numpy as np
import pytest

from adapters.session_script import parse_script
from engine.cli import experiments
from replay.check import check
from replay.mcap_journal import FSYNC_ENV
from replay.reader import read_journal
from schemas import events, inputs
from studies.rubble import scenes, through_engine


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("rubble-through-engine")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(FSYNC_ENV, "0")  # a throw-away journal: no fdatasync before each tick's ack
        result = through_engine.run(out, demos=2, seed=0, other_goals=False)
    return result, read_journal(result["journal"])


def test_every_part_of_the_protocol_reaches_the_engine_as_an_input_of_a_client(study):
    _, read = study
    sources = {e.record.source for e in read.entries if isinstance(e.record, inputs.Input)}
    assert sources == {"teacher", "sim_rubble"}
    bodies = [e.record.body for e in read.entries if isinstance(e.record, inputs.Input)]
    commands = [b.command for b in bodies if isinstance(b, inputs.TutorCommand)]
    assert commands.count("demonstrate") == 2 and "learn" in commands and "prime" in commands
    assert [b.text for b in bodies if isinstance(b, inputs.Utterance)] == [through_engine.REQUEST]


def test_the_tables_and_goals_are_the_journals_contexts_learned(study):
    result, read = study
    (learned,) = [e.record for e in read.entries if isinstance(e.record, events.ContextsLearned)]
    assert result["tables"] == [msgspec.to_builtins(t) for t in learned.tables]
    assert result["goals"] == {g.name: list(g.contexts) for g in learned.sequences}


def test_each_selection_is_the_journals_goal_selected(study):
    result, read = study
    selected = [e.record for e in read.entries if isinstance(e.record, events.GoalSelected)]
    primed = next(s for s in selected if not s.explicit)
    asked = next(s for s in selected if s.explicit)
    assert (result["outcome"]["selected"], result["outcome"]["skipped"]) == (primed.goal, list(primed.skipped))
    assert (result["explicit"]["selected"], result["explicit"]["pending"]) == (asked.goal, list(asked.pending))


def test_the_study_journal_replays_exactly(study):
    _, read = study
    assert check(read.entries, read.metadata).divergence is None


def test_the_script_lays_out_the_library_runs_scenes():
    """The same seed gives the library run's scenes (`scenes.plan_demos`, `competing_scenes`,
    `reproduction_scene`, drawn in its order), each laid out by a script line before it is used."""
    named, lines = through_engine.plan(demos=3, seed=5, protocol="varied")
    rng = np.random.default_rng(5)
    demos = scenes.plan_demos(rng, 3, "varied")
    signs, victims = scenes.competing_scenes(rng, "varied")
    shown = scenes.reproduction_scene(rng)
    expected = [*demos, *signs, *victims, shown, scenes.explicit_scene(shown)]
    assert list(named.values()) == [through_engine.scenery(s) for s in expected]
    laid = [line.args[0] for line in parse_script("\n".join(lines)) if line.primitive == "lay_out"]
    assert laid == list(named)


def test_a_carrying_out_given_up_is_reported_with_why():
    table = events.ContextsLearned(cause=1, goals=("G",), contexts=("C",))
    chosen = events.GoalSelected(cause=2, goal="G", explicit=False, contexts=("C",), pending=("C",))
    given_up = events.CarryingAbandoned(cause=3, goal="G", context="C", reason="I could not find anything")
    final = {"holding": None, "bodies": {"Concrete": [0.0, 0.0], "Safe Sign": [0.5, 0.0]}}
    found = through_engine.findings([table, chosen, given_up], [("reproduction", final)])
    assert found["outcome"]["completed"] is False and found["outcome"]["gave_up"] == "I could not find anything"
    assert found["outcome"]["rubble_at_safe_sign"] is False  # the rubble is by the sign, but the goal was not done
    assert found["explicit"] == {"request": through_engine.REQUEST, "selected": None}


def test_a_journal_without_learning_is_refused():
    with pytest.raises(ValueError, match="nothing was learned"):
        through_engine.findings([], [])


@pytest.mark.parametrize("option", [{"tutor": "explore"}, {"network": "seed"}])
def test_the_command_refuses_what_only_the_library_run_has(option, capsys):
    args = argparse.Namespace(demos=4, seed=0, protocol="seed", tutor=None, network="ours", through_engine=True,
                              journals=None, json=False)
    for key, value in option.items():
        setattr(args, key, value)
    assert experiments.rubble(args) == 2
    assert "leave out --through-engine" in capsys.readouterr().err


def test_journals_without_through_engine_is_refused(tmp_path, capsys):
    args = argparse.Namespace(demos=4, seed=0, protocol="seed", tutor=None, network="ours", through_engine=False,
                              journals=tmp_path, json=False)
    assert experiments.rubble(args) == 2
    assert "give both" in capsys.readouterr().err
