"""The contexts subsystem in the engine: the rubble scenario tele-operated in the SAPIEN world,
demonstrations as tutor_command inputs, RFID read-outs as percepts inputs, learning by ANOVA,
explicit goal selection from "Take the rubble from the human", and exact replay."""

from __future__ import annotations

import json

import numpy as np
import pytest

from engine import views
from engine.cli import main as teachbus
from engine.contexts import subsystem as contexts
from engine.contexts.experiment import GOAL, reproduce, rubble_outcome
from engine.contexts.rfid import ReaderModel
from replay.check import check
from replay.reader import read_journal
from schemas import events, inputs

from tests.contexts.rubble_engine import GOAL_WORDS, contexts_in_engine, new_engine, record_session, setups, teach


@pytest.fixture(scope="module")
def scenario(tmp_path_factory):
    """Four demonstrations (varied people and rubble), learning, then the explicit request next to Mary."""
    log = tmp_path_factory.mktemp("rubble") / "journal"
    engine, teleop = record_session(log, seed=6)
    with contexts_in_engine():
        read = read_journal(engine.journal.path)
        result = check(read.entries, read.metadata)
        code = teachbus(["replay", str(log), "--check", "--json"])
    # What the engine learned and selected, carried out in the same SAPIEN scene.
    value = engine.state[contexts.NAME]
    run = rubble_outcome(reproduce(contexts.NET, value.learning, value.selected.goal, teleop.world,
                                   value.learning.network, np.random.default_rng(5), ReaderModel(), explicit=True), "Brick")
    yield engine, read, result, code, run


def test_learned_contexts_show_in_the_state(scenario):
    engine, read, _, _, _ = scenario
    view = views.state_json(engine.state)
    assert view["seed001_goals"]["learned"] == {GOAL: ["Find Human", "Get Rubble", "Move Rubble"]}
    assert view["seed001_goals"]["demonstrations"] == {GOAL: 4}
    ctx = view["contexts"]
    assert sorted(ctx) == ["Find Human", "Get Rubble", "Move Rubble"]
    assert ctx["Find Human"]["action"] == "Explore and Reach" and ctx["Find Human"]["attention"] == "Human"
    assert ctx["Get Rubble"]["action"] == "Grab" and ctx["Get Rubble"]["attention"] == "Rubble"
    assert ctx["Move Rubble"]["action"] == "Move to Safe Location"
    for c in ctx.values():
        assert c["demonstrations"] == 4 and len(c["samples"]) == 4
        assert abs(sum(c["kept"].values()) - 1.0) < 1e-9
        for node, row in c["anova"].items():
            assert row["BDF"] == 3 and row["TDF"] == row["BDF"] + row["WDF"]
            assert row["kept"] == (node in c["kept"])
    # Different people in different demonstrations: the concept stays, the individuals go.
    assert "Human" in ctx["Find Human"]["kept"]
    kinds = [type(e.record).__name__ for e in read.entries if not e.is_input]
    assert kinds.count("DemonstrationStarted") == 4 and kinds.count("DemonstrationRecorded") == 4
    assert kinds.count("ContextDemonstrated") == 12 and kinds.count("ContextsLearned") == 1


def test_explicit_goal_skips_the_satisfied_context(scenario):
    engine, read, _, _, _ = scenario
    understood = [e.record for e in read.entries if isinstance(e.record, events.CommandUnderstood)]
    assert understood and understood[-1].command == "pursueGoal(take_the_rubble_from_human)"
    chosen = [e.record for e in read.entries if isinstance(e.record, events.GoalSelected)]
    assert len(chosen) == 1
    sel = chosen[0]
    assert sel.goal == GOAL and sel.explicit and sel.by == "human"
    assert sel.skipped == ("Find Human",) and sel.pending == ("Get Rubble", "Move Rubble")
    view = views.state_json(engine.state)["seed001_goals"]["selected"]
    assert view == {"goal": GOAL, "explicit": True, "by": "human", "pending": ["Get Rubble", "Move Rubble"],
                    "skipped": ["Find Human"]}


def test_replay_check_finds_no_divergence(scenario):
    _, read, result, code, _ = scenario
    assert result.divergence is None, result.divergence
    assert result.inputs > 300
    assert code == 0  # `teachbus replay <journal> --check` on the same journal


def test_bystander_in_one_demonstration_is_disconnected_by_the_f_test():
    with contexts_in_engine():
        engine = new_engine()
        teleop = teach(engine, setups(seed=7, demos=4, same_person=True, bystander_in=1), seed=7)
        teleop.tutor("prime", "Concrete")  # implicit goal determination after priming
        learned = [e.record for e in engine.journal.entries if isinstance(e.record, events.ContextsLearned)]
        assert len(learned) == 1
        tables = {tb["context"]: tb for tb in json.loads(learned[0].tables)}
        for name in ("Find Human", "Get Rubble", "Move Rubble"):
            kate = next(r for r in tables[name]["rows"] if r["node"] == "Kate")
            assert kate["F"] == "inf" or kate["F"] > kate["F_crit"], name
            assert not kate["kept"] and f"{name}: Kate" in learned[0].disconnected
        view = views.state_json(engine.state)["contexts"]
        assert "Kate" in view["Find Human"]["disconnected"] and "Kate" not in view["Find Human"]["kept"]
        assert "John" in view["Find Human"]["kept"]  # the same person every time stays connected
        implicit = [e.record for e in engine.journal.entries if isinstance(e.record, events.GoalSelected)]
        assert [(g.goal, g.explicit) for g in implicit] == [(GOAL, False)]
        assert json.loads(implicit[0].scores)[GOAL] > 0
        assert check(engine.journal.entries, {}).divergence is None


def test_tutor_mistakes_are_said_not_raised():
    with contexts_in_engine():
        engine = new_engine()
        n = 0

        def tutor(command, *args):
            nonlocal n
            n += 1
            engine.accept_input(inputs.Input(source="tutor", input_id=n, body=inputs.TutorCommand(command=command, args=args)))

        tutor("end")
        tutor("learn")
        tutor("grip", "Unicorn")
        tutor("dance")
        tutor("demonstrate", GOAL_WORDS)
        tutor("demonstrate", GOAL_WORDS)
        said = [e.record.text for e in engine.journal.entries if isinstance(e.record, events.Said)]
        assert said == ["I am not recording a demonstration.", "I have seen no demonstration yet.",
                        "I do not know 'Unicorn'.", "I do not know the tele-operation command 'dance'.",
                        f"I am already recording a demonstration of {GOAL}."]
        started = [e.record for e in engine.journal.entries if isinstance(e.record, events.DemonstrationStarted)]
        assert [(s.goal, s.number, s.by) for s in started] == [(GOAL, 1, "tutor")]


def test_snapshot_round_trips():
    with contexts_in_engine():
        engine = new_engine()
        engine.accept_input(inputs.Input(source="tutor", input_id=1, body=inputs.TutorCommand(command="demonstrate", args=("G",))))
        reg = engine.registry
        assert reg.snapshot(reg.restore(reg.snapshot(engine.state))) == reg.snapshot(engine.state)
        assert engine.state[contexts.NAME].learning.current.goal == "G"


def test_the_selected_goal_is_carried_out_in_the_sapien_scene(scenario):
    run = scenario[4]
    assert run["simulation"] == "SAPIEN 3 (PhysX CPU)"
    assert run["skipped"] == ["Find Human"]  # the same skip as the engine's selection
    assert run["completed"] and run["settled"] and run["rubble_at_safe_sign"]
