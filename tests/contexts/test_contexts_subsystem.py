"""The contexts subsystem in the engine: the rubble scenario tele-operated in the SAPIEN world,
demonstrations as tutor_command inputs, RFID read-outs as percepts inputs, learning by ANOVA,
explicit goal selection from "Take the rubble from the human", and exact replay."""

from __future__ import annotations


import msgspec
import numpy as np
import pytest

from engine import fold, views
from engine.cli import main as teachbus
from engine.contexts import projection as contexts_view
from engine.contexts import subsystem as contexts
from studies.rubble.experiment import GOAL, reproduce, rubble_outcome
from engine.contexts.rfid import ReaderModel
from replay.check import check
from replay.reader import read_journal
from schemas.terms import pred
from schemas import events, inputs
from schemas.contexts import Disconnected
from schemas.execution import Teleoperation

from tests.contexts.rubble_engine import GOAL_WORDS, contexts_in_engine, new_engine, record_session, setups, teach
from engine.settings import Settings

DECIDERS = contexts.subsystem(Settings()).deciders  # as the engine's, acting as "self"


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
    run = rubble_outcome(reproduce(contexts.semantic_network(), value.learning, value.selected.goal, teleop.world,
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
    assert understood and str(understood[-1].command) == "pursueGoal(take_the_rubble_from_human)"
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
        tables = {tb.context: tb for tb in learned[0].tables}
        for name in ("Find Human", "Get Rubble", "Move Rubble"):
            kate = next(r for r in tables[name].rows if r.node == "Kate")
            assert kate.F == "inf" or kate.F > kate.F_crit, name
            assert not kate.kept and Disconnected(name, "Kate") in learned[0].disconnected
        view = views.state_json(engine.state)["contexts"]
        assert "Kate" in view["Find Human"]["disconnected"] and "Kate" not in view["Find Human"]["kept"]
        assert "John" in view["Find Human"]["kept"]  # the same person every time stays connected
        implicit = [e.record for e in engine.journal.entries if isinstance(e.record, events.GoalSelected)]
        assert [(g.goal, g.explicit) for g in implicit] == [(GOAL, False)]
        assert implicit[0].scores[GOAL] > 0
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


def test_the_journal_folds_to_the_engines_value_without_the_learner(scenario, monkeypatch):
    engine, read, _, _, _ = scenario
    from engine.contexts import anova, inference, learning, network

    def forbidden(*args, **kwargs):
        raise AssertionError("a fold ran the learner")

    for module, name in ((anova, "one_way"), (learning, "one_way"), (network, "activate"), (learning, "activate"),
                         (inference, "activate"), (contexts, "activate"), (network, "spread")):
        monkeypatch.setattr(module, name, forbidden)
    registry = engine.registry
    folded = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in read.entries))
    assert folded[contexts.NAME] == engine.state[contexts.NAME]
    kinds = [type(e.record).__name__ for e in read.entries if not e.is_input]
    readouts = [e for e in read.entries if e.is_input and isinstance(e.record.body, inputs.Percepts)]
    assert kinds.count("NetworkActivated") == len(readouts) and kinds.count("ContextNamed") == 12
    assert kinds.count("Teleoperated") == 16  # go_to, grip, go_to, release in each demonstration
    learned = next(e.record for e in read.entries if isinstance(e.record, events.ContextsLearned))
    assert [c.name for c in learned.learned] == list(learned.contexts)
    assert [(g.name, g.contexts) for g in learned.sequences] == [(GOAL, ("Find Human", "Get Rubble", "Move Rubble"))]


# --- deciders on a hand-built state -----------------------------------------------------------
def _state(value=None, offered: bool = True):
    from adapters import rubble_adapter
    from engine import world

    adapters = {}
    if offered:
        adapters[rubble_adapter.ADAPTER] = inputs.Capabilities(adapter=rubble_adapter.ADAPTER, primitives=rubble_adapter.PRIMITIVES)
    state = fold.state_type([world.SUBSYSTEM, contexts.PROJECTION])
    return state(contexts=value if value is not None else contexts_view.initial(), world=world.World(adapters=adapters), next_seq=1)  # next_seq: no fold met here reads it


def _tutor(state, seq, time_ns, command, *args):
    record = inputs.Input(source="tutor", input_id=seq, time_ns=time_ns, body=inputs.TutorCommand(command=command, args=args))
    return DECIDERS[inputs.TutorCommand](state, seq, time_ns, record)


def _fold(value, seq, time_ns, event):
    fn = contexts_view.FOLDS.get(type(event))
    return value if fn is None else fn(value, seq, time_ns, event)


def test_tele_operation_decides_events_and_the_folds_record_them():
    state = _state()
    out = _tutor(state, 1, 1_000, "demonstrate", GOAL_WORDS)
    assert out == [events.DemonstrationStarted(cause=1, goal=GOAL, number=1, by="tutor")]
    value = _fold(state[contexts.NAME], 2, 1_000, out[0])
    assert value.learning.current.goal == GOAL and value.learning.network.time_ns == 1_000
    out = _tutor(_state(value), 3, 2_000, "context", "Find_Human")
    assert out == [events.ContextNamed(cause=3, name="Find Human")]
    value = _fold(value, 4, 2_000, out[0])
    assert value.label == "Find Human"
    out = _tutor(_state(value), 5, 3_000, "go_to", "John")
    assert out == [
        events.ContextDemonstrated(cause=5, goal=GOAL, context="Find Human", action="Explore and Reach", primitive="Go to Location"),
        events.Teleoperated(cause=5, primitive="Go to Location", holding=None),
        events.GoalSubmitted(cause=5, goal=pred("goToLocation", "self", "john"), by="engine", announce="never", requester="contexts",
                             purpose=Teleoperation("tutor")),
    ]
    for seq, event in enumerate(out, start=6):
        value = _fold(value, seq, 3_000, event)
    assert value.label is None and value.teleop == ((8, pred("goToLocation", "self", "john"), "tutor"),)
    seg = value.learning.current.segments
    assert [(s.context, s.action, s.start_ns, s.end_ns) for s in seg] == [("Find Human", "Explore and Reach", 3_000, None)]
    # The goal failed: the fold takes it out of the running ones, the decider says why.
    failed = events.GoalFailed(cause=9, goal_id=8, reason="I could not get to John in time.")
    value = _fold(value, 10, 4_000, failed)
    assert value.teleop == ()
    said = DECIDERS[events.GoalFailed](_state(value), 10, 4_000, failed)
    assert said == [events.Said(cause=10, text="I could not do that: I could not get to John in time.", to="tutor")]
    # Without an adapter offering the primitive, nothing is submitted.
    out = _tutor(_state(value, offered=False), 11, 5_000, "grip", "Stone1")
    assert [type(e) for e in out] == [events.ContextDemonstrated, events.Teleoperated]
    assert out[1].holding == "Stone1"


def test_read_outs_activate_the_network_and_are_samples_while_a_context_is_taught():
    state = _state()
    value = _fold(state[contexts.NAME], 1, 0, events.DemonstrationStarted(cause=0, goal=GOAL, number=1, by="tutor"))
    value = _fold(value, 2, 0, events.ContextDemonstrated(cause=0, goal=GOAL, context="Find Human", action="Explore and Reach"))
    tag = next(t for t, node in contexts.semantic_network().tags.items() if node == "John")
    pose = lambda x, y: (x, y, 0.0, 1.0, 0.0, 0.0, 0.0)  # noqa: E731
    body = inputs.Percepts(objects=(inputs.ObjectPercept(id=tag, type="tag", colour="none", size=(0.05, 0.05, 0.01),
                                                         pose=pose(1.0, 0.5)),),
                           agents=(inputs.AgentPercept(id="self", kind="robot", name="Simon", pose=pose(0.5, 0.5)),))
    record = inputs.Input(source=contexts.READER_SOURCE, input_id=1, time_ns=200_000_000, body=body)
    assert contexts.DECIDES_WHEN[inputs.Percepts](record)
    assert not contexts.DECIDES_WHEN[inputs.Percepts](msgspec.structs.replace(record, source="camera"))
    (event,) = DECIDERS[inputs.Percepts](_state(value), 3, 200_000_000, record)
    assert isinstance(event, events.NetworkActivated) and event.robot == (0.5, 0.5)
    assert [(s.node, s.x, s.y) for s in event.sightings] == [("John", 1.0, 0.5)]
    names = [contexts.semantic_network().names[i] for i in event.network.nodes]
    assert "John" in names and "Human" in names
    value = _fold(value, 4, 200_000_000, event)
    assert value.learning.network == event.network and value.robot == (0.5, 0.5)
    assert value.learning.current.segments[-1].samples == ((event.network.nodes, event.network.activation),)


def test_holding_is_believed_only_when_it_changes():
    decide = DECIDERS[events.FactsChanged]
    when = contexts.DECIDES_WHEN[events.FactsChanged]
    got = events.FactsChanged(cause=1, added=(pred("holding", "self", "stone1"),))
    assert when(got) and not when(events.FactsChanged(cause=1, added=(pred("at", "self", "john"),)))
    assert decide(_state(), 2, 0, got) == [events.HoldingBelieved(cause=2, holding="Stone1")]
    value = _fold(contexts_view.initial(), 3, 0, events.HoldingBelieved(cause=2, holding="Stone1"))
    assert decide(_state(value), 4, 0, got) == []
    assert decide(_state(value), 5, 0, events.FactsChanged(cause=1, added=(pred("holding", "self", "knife"),))) == []
    assert decide(_state(value), 6, 0, events.FactsChanged(cause=1, removed=(pred("holding", "self", "stone1"),))) == [
        events.HoldingBelieved(cause=6, holding=None)]


def test_carrying_out_is_typed_events_and_the_goal_id_is_the_submission_seq():
    from studies.rubble.experiment import teach_rubble

    taught = teach_rubble(2, 0)
    value = msgspec.structs.replace(contexts_view.initial(), learning=taught.state)
    out = _tutor(_state(value), 1, 10, "pursue", GOAL_WORDS)
    kinds = [type(e) for e in out]
    assert kinds == [events.GoalSelected, events.Said, events.ContextStarted, events.ContextStepChosen,
                     events.CarryingUpdated, events.GoalSubmitted]
    assert out[1].text == "Ok." and out[2].context == "Find Human" and out[3].phase == "stroll"
    assert (out[5].requester, out[5].purpose, out[5].goal) == ("contexts", "carry", out[3].step)
    for seq, event in enumerate(out, start=2):
        value = _fold(value, seq, 10, event)
    assert value.selected.goal == GOAL and value.selected.seq == 1
    assert value.carrying.step == out[3].step and value.carrying.goal_id == 7
    failed = events.GoalFailed(cause=8, goal_id=7, reason="stuck")
    out = DECIDERS[events.GoalFailed](_state(value), 9, 20, failed)
    assert out == [events.CarryingAbandoned(cause=9, goal=GOAL, context="Find Human", reason="stuck"),
                   events.CarryingUpdated(cause=9, carrying=None),
                   events.Said(cause=9, text="I could not carry out Find Human: stuck.", to="tutor")]
