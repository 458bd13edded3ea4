"""The rubble scenario beyond its scripts: seeded variations (tests/contexts/rubble_variations.toml,
drawn by tests/contexts/variations.py) of the layout, of the tutor (a demonstration cut short, a
wrong step undone, demonstrations in another order, one fewer, two tutors who disagree) and of
goal inference (weak priming, a goal name the robot does not know, a victim out of reach).

Each test checks a mechanism on every variation; what the robot learns or selects in a
variation is an outcome, never asserted (no F, p-value or winner is fixed here)."""

from __future__ import annotations

import functools
import math
import warnings

import msgspec
import numpy as np
import pytest
from hypothesis import given, settings, strategies as st
from scipy.stats import f_oneway

from engine import app, fold
from engine.cli import main as teachbus
from engine.contexts import learning as learning_, subsystem as contexts
from engine.contexts import projection as contexts_view
from studies.rubble import experiment
from engine.contexts.learning import goal_shape, learn_context, learn_goals
from engine.contexts.network import initial_state
from engine.contexts.rfid import ReaderModel
from studies.rubble.world import make_world
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from common.term_syntax import parse_term
from schemas import events, inputs
from schemas.contexts import Carrying

from tests.contexts import variations as V

DECIDERS = contexts.subsystem(Settings()).deciders  # as the engine's, acting as "self"

VARIATIONS = V.variations()
IDS = [f"seed{v.seed}-{v.fault}" for v in VARIATIONS]


@pytest.fixture(scope="module")
def taught():
    """Every variation taught through the engine in the kinematic world, by seed."""
    return {v.seed: V.teach(v) for v in VARIATIONS}


def _records(t, kind) -> list:
    return [e.record for e in t.journal.entries if isinstance(e.record, kind)]


def _learned(t) -> events.ContextsLearned | None:
    found = _records(t, events.ContextsLearned)
    return found[-1] if found else None


def _learning(t):
    return t.engine.state[contexts.NAME].learning


def _dense(seg) -> np.ndarray:
    return learning_._dense_samples(contexts.semantic_network(), seg)


def _by_variation(fault: str):
    return [v for v in VARIATIONS if v.fault == fault]


# --- learning -----------------------------------------------------------------------------------
def _every_context(learning):
    """Every context of every goal demonstrated at least twice whose demonstrations agree, with the
    demonstrations that showed it (numbered in the goal's order) and their samples."""
    by_goal: dict[str, list] = {}
    for d in learning.demonstrations:
        by_goal.setdefault(d.goal, []).append(d)
    for goal, demos in sorted(by_goal.items()):
        shape, reason = goal_shape(goal, demos)
        if len(demos) < 2 or reason:
            continue
        for k, (name, action) in enumerate(shape):
            showing = [(n, d) for n, d in enumerate(demos, start=1) if len(d.segments) > k and len(d.segments[k].samples) >= 2]
            if len(showing) >= 2:
                yield goal, name, action, [n for n, _ in showing], [_dense(d.segments[k]) for _, d in showing]


def _assert_scipys_f(table: dict, groups: list[np.ndarray]) -> None:
    index = contexts.semantic_network().index
    for row in table["rows"]:
        columns = [g[:, index[row["node"]]] for g in groups]
        assert (row["BDF"], row["WDF"]) == (len(groups) - 1, sum(g.shape[0] for g in groups) - len(groups))
        if all(np.ptp(c) == 0.0 for c in columns):  # no spread within: scipy's F is undefined
            assert row["F"] in (0.0, math.inf), row
            continue
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            expected = float(f_oneway(*columns).statistic)
        assert math.isclose(row["F"], expected, rel_tol=1e-7, abs_tol=1e-12), (table["context"], row)


@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_every_contexts_f_is_scipys_on_the_demonstrations_that_showed_it(taught, v):
    t = taught[v.seed]
    checked = 0
    for goal, name, action, used, groups in _every_context(_learning(t)):
        _, table = learn_context(contexts.semantic_network(), name, action, groups)
        _assert_scipys_f(table, groups)
        checked += 1
    assert checked  # every variation has a goal whose demonstrations agree
    learned = _learned(t)
    for table in msgspec.json.decode(msgspec.json.encode(learned.tables)) if learned is not None else []:
        # what the engine journaled is that ANOVA, on the demonstrations that showed the context
        groups = next(g for goal, name, _, used, g in _every_context(_learning(t))
                      if (goal, name, used) == (table["goal"], table["context"], table["demonstrations_used"]))
        assert table["samples"] == [g.shape[0] for g in groups]
        _assert_scipys_f({**table, "rows": [{**r, "F": math.inf if r["F"] == "inf" else r["F"]} for r in table["rows"]]},
                         groups)


@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_a_context_learns_only_from_demonstrations_that_showed_it(taught, v):
    t = taught[v.seed]
    learned = _learned(t)
    if learned is None:  # nothing could be learned: the robot said why
        assert [s.text for s in _records(t, events.Said)][-1].startswith("I cannot learn yet: ")
        return
    recorded = _records(t, events.DemonstrationRecorded)
    tables = msgspec.json.decode(msgspec.json.encode(learned.tables))
    for table in tables:
        showed = [n for n, r in enumerate((r for r in recorded if r.goal == table["goal"]), start=1)
                  if table["context"] in r.contexts]
        assert table["demonstrations_used"] == showed
    for context in learned.learned:
        table = next(tb for tb in tables if tb["context"] == context.name)
        assert context.demonstrations == len(table["demonstrations_used"])


@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_a_context_learned_without_an_object_of_attention_is_said_and_never_carried_out(taught, v):
    t = taught[v.seed]
    learned = _learned(t)
    blind = [c for c in (learned.learned if learned is not None else ()) if c.attention is None]
    said = [s.text for s in _records(t, events.Said)]
    for c in blind:
        assert any(f"{c.name} kept" in text and "I will not carry out a goal with such a context" in text
                   for text in said), said
        goal = next(g for g in learned.sequences if c.name in g.contexts)
        run = experiment.reproduce(contexts.semantic_network(), _learning(t), goal.name, make_world(v.reproduction.positions),
                                   initial_state(contexts.semantic_network()), np.random.default_rng(0), ReaderModel())
        assert c.name in run["pending"]  # never taken as done already
        assert not run["completed"] and run["ticks"] == 0 and run["gave_up"], run
        robot = _asked_with_an_adapter(_learning(t), goal.name)
        assert [type(e) for e in robot] == [events.GoalSelected, events.CarryingAbandoned, events.Said]  # no "Ok."
        assert robot[-1].text.startswith("I could not carry out ") and "without anything to attend to" in robot[-1].text


def test_a_running_goal_is_not_given_up_for_one_that_would_not_run():
    learning = _learning(_plain_teaching())
    report = next(g for g in learning.goals if g.name == V.REPORT_GOAL)
    blinded = tuple(msgspec.structs.replace(c, attention=None) if c.name == report.contexts[0] else c
                    for c in learning.contexts)
    learning = msgspec.structs.replace(learning, contexts=blinded)
    rubble = next(g for g in learning.goals if g.name == V.GOAL)
    running = Carrying(goal=V.GOAL, remaining=rubble.contexts, phase="stroll", goal_id=5,
                       step=parse_term("goToLocation(self,xyz_3_0_0)"))
    robot = _asked_with_an_adapter(learning, V.REPORT_GOAL, running)
    assert robot == [events.Said(cause=1, text=f"I learned {report.contexts[0]} without anything to attend to; show it "
                                               "to me again.", to="tutor")]  # no preemption of the running goal


def _asked_with_an_adapter(learning, goal: str, running: Carrying | None = None) -> list:
    """What the engine decides when `goal` is asked for while an adapter offers the rubble primitives."""
    from adapters import rubble_adapter
    from engine import world

    offered = inputs.Capabilities(adapter=rubble_adapter.ADAPTER, primitives=rubble_adapter.PRIMITIVES)
    value = msgspec.structs.replace(contexts_view.initial(), learning=learning, carrying=running)
    state = fold.state_type([world.SUBSYSTEM, contexts.PROJECTION])(
        contexts=value, world=world.World(adapters={rubble_adapter.ADAPTER: offered}), next_seq=1)
    record = inputs.Input(source="tutor", input_id=1, time_ns=0, body=inputs.TutorCommand(command="pursue",
                                                                                        args=(V.words(goal),)))
    return DECIDERS[inputs.TutorCommand](state, 1, 0, record)


@pytest.mark.parametrize("v", _by_variation("cut_short"), ids=lambda v: f"seed{v.seed}")
def test_a_demonstration_cut_short_still_teaches_what_it_showed(taught, v):
    t = taught[v.seed]
    recorded = [r for r in _records(t, events.DemonstrationRecorded) if r.goal == V.GOAL]
    assert recorded[v.faulty].contexts == V.CONTEXTS[:2]
    learned = _learned(t)
    assert (V.GOAL, V.CONTEXTS) in [(g.name, g.contexts) for g in learned.sequences]
    tables = {tb["context"]: tb for tb in msgspec.json.decode(msgspec.json.encode(learned.tables))}
    assert v.faulty + 1 in tables["Get Rubble"]["demonstrations_used"]
    assert v.faulty + 1 not in tables["Move Rubble"]["demonstrations_used"]


def _cut(state, demo: int, segment: int, keep: int):
    """`state` with one demonstration of the rubble goal ending `keep` samples into its `segment`."""
    demos = list(state.demonstrations)
    goal_demos = [i for i, d in enumerate(demos) if d.goal == V.GOAL]
    i = goal_demos[demo % len(goal_demos)]
    segs = demos[i].segments[: segment + 1]
    last = msgspec.structs.replace(segs[-1], samples=segs[-1].samples[:keep])
    demos[i] = msgspec.structs.replace(demos[i], segments=segs[:-1] + (last,))
    return msgspec.structs.replace(state, demonstrations=tuple(demos), contexts=(), goals=()), i


@settings(max_examples=25, deadline=None)
@given(demo=st.integers(0, 9), segment=st.integers(0, 2), keep=st.integers(0, 40))
def test_a_demonstration_cut_anywhere_adds_no_context_step_it_did_not_show(demo, segment, keep):
    t = _plain_teaching()
    state, cut = _cut(_learning(t), demo, segment, keep)
    learned = learn_goals(contexts.semantic_network(), state)
    segments = state.demonstrations[cut].segments
    shown = segments if len(segments[-1].samples) >= 2 else segments[:-1]  # too short to teach anything
    shown_names = [s.context for s in shown]
    goal_demos = [d for d in state.demonstrations if d.goal == V.GOAL]
    number = next(n for n, d in enumerate(goal_demos, start=1) if d is state.demonstrations[cut])
    for table in learned.tables:
        if table["goal"] == V.GOAL and number in table["demonstrations_used"]:
            assert table["context"] in shown_names
    refused = dict(learned.refused)
    if V.GOAL in refused:
        assert refused[V.GOAL]  # not learned, and why


@functools.cache
def _plain_teaching() -> V.KinematicTeleop:
    """The first variation without a fault, taught once (for the tests that change its learning)."""
    return V.teach(next(v for v in VARIATIONS if v.fault == "none"))


@pytest.mark.parametrize("v", _by_variation("undo"), ids=lambda v: f"seed{v.seed}")
def test_a_wrong_step_the_tutor_undoes_begins_no_context(taught, v):
    t = taught[v.seed]
    recorded = [r for r in _records(t, events.DemonstrationRecorded) if r.goal == V.GOAL]
    assert all(r.contexts == V.CONTEXTS for r in recorded)
    undone = [r for r in _records(t, events.Teleoperated) if r.undoes]
    assert [r.undoes for r in undone] == [f"release of {v.demos[v.faulty].rubble}"]


@pytest.mark.parametrize("v", _by_variation("reorder"), ids=lambda v: f"seed{v.seed}")
def test_demonstrations_in_another_order_learn_the_same_goals(taught, v):
    in_order = V.teach(_unfaulted(v))
    shuffled = _learned(taught[v.seed])
    assert [(g.name, g.contexts) for g in shuffled.sequences] == [(g.name, g.contexts) for g in _learned(in_order).sequences]
    assert [(c.name, c.action, c.demonstrations) for c in shuffled.learned] == \
        [(c.name, c.action, c.demonstrations) for c in _learned(in_order).learned]


def _unfaulted(v: V.Variation) -> V.Variation:
    from dataclasses import replace

    return replace(v, fault="none")


@pytest.mark.parametrize("v", _by_variation("one_fewer"), ids=lambda v: f"seed{v.seed}")
def test_a_goal_shown_once_is_not_learned_and_the_others_are(taught, v):
    t = taught[v.seed]
    learned = _learned(t)
    assert V.GOAL in learned.goals and V.REPORT_GOAL not in learned.goals
    assert [n.goal for n in learned.not_learned] == [V.REPORT_GOAL]
    said = [s.text for s in _records(t, events.Said) if s.cause == _seq_of(t, learned)]
    assert said and V.REPORT_GOAL in said[0] and "two demonstrations" in said[0]


def _seq_of(t, record) -> int:
    return next(e.record.cause for e in t.journal.entries if e.record is record)


@pytest.mark.parametrize("v", _by_variation("disagree"), ids=lambda v: f"seed{v.seed}")
def test_tutors_who_disagree_are_told_where_and_nothing_is_merged(taught, v):
    t = taught[v.seed]
    learned = _learned(t)
    assert V.GOAL not in learned.goals and V.REPORT_GOAL in learned.goals
    (why,) = [n.reason for n in learned.not_learned if n.goal == V.GOAL]
    assert "disagree" in why and v.other_names[0] in why and V.CONTEXTS[0] in why
    names = {c.name for c in _learning(t).contexts}
    assert not names & (set(V.CONTEXTS) | set(v.other_names))


def test_a_demonstration_begun_with_something_in_the_gripper_is_said():
    v = next(v for v in VARIATIONS if v.fault == "none")
    t = V.KinematicTeleop(v.seed)
    t.scene(v.demos[0])
    t.tutor("demonstrate", V.words(V.GOAL))
    t.tutor("go_to", v.demos[0].human)
    t.tutor("grip", v.demos[0].rubble)  # no world told the engine otherwise: it believes it holds it
    t.tutor("end")
    t.tutor("demonstrate", V.words(V.GOAL))
    said = [s.text for s in _records(t, events.Said)]
    assert said == [f"I am holding {v.demos[0].rubble}: the demonstration begins with it in my gripper."]


# --- goal inference -----------------------------------------------------------------------------
@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_weak_priming_selects_the_goal_its_recorded_scores_rank_first(taught, v):
    t = V.teach(v)  # its own engine: priming changes the network
    t.tutor("prime", v.unused_rubble, f"{v.priming:.4f}")
    (selected,) = _records(t, events.GoalSelected)
    scores = selected.scores
    top = max(scores.values(), default=0.0)
    if top <= 0.0:
        assert selected.goal == ""
    else:
        assert scores[selected.goal] == top
        assert selected.goal == min(g for g, s in scores.items() if s == top)  # ties by name
    primed = dict(zip((contexts.semantic_network().names[i] for i in selected.network.nodes), selected.network.activation))
    assert primed[v.unused_rubble] > 0.0  # shown, however weakly (spreading may add to it)
    assert check(t.journal.entries, {}).divergence is None


def test_a_priming_strength_out_of_range_is_refused():
    t = V.KinematicTeleop(1)
    t.tutor("prime", "Concrete", "1.5")
    t.tutor("prime", "0.5")
    assert [s.text for s in _records(t, events.Said)] == ["A priming strength is more than 0 and at most 1, not 1.5.",
                                                          "Prime with what?"]
    assert not _records(t, events.GoalSelected)


@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_a_goal_the_robot_does_not_know_is_refused_with_what_it_knows(taught, v):
    t = taught[v.seed]
    before = len(_records(t, events.GoalSelected))
    t.tutor("pursue", V.words(v.unknown_goal))
    said = _records(t, events.Said)[-1].text
    known = ", ".join(g.name for g in _learning(t).goals)
    assert said == f"I have not learned to {v.unknown_goal}. I know: {known}."
    assert len(_records(t, events.GoalSelected)) == before


@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_carrying_out_ends_done_or_says_why(taught, v):
    """With rubble the tutor never used, and with the victim out of reach: the kinematic world."""
    learning = _learning(taught[v.seed])
    goals = {g.name for g in learning.goals}
    runs = []
    if V.GOAL in goals:
        scene = v.reproduction
        world = make_world(scene.positions, offers=((scene.human, scene.rubble),))
        runs.append(experiment.reproduce(contexts.semantic_network(), learning, V.GOAL, world, initial_state(contexts.semantic_network()),
                                         np.random.default_rng([v.seed, 2]), ReaderModel(), max_ticks=1500))
    if V.REPORT_GOAL in goals:
        world = make_world(v.unreachable.positions)
        run = experiment.reproduce(contexts.semantic_network(), learning, V.REPORT_GOAL, world, initial_state(contexts.semantic_network()),
                                   np.random.default_rng([v.seed, 3]), ReaderModel(), max_ticks=600)
        assert not run["completed"]  # 30 m away: nothing the reader picks up on the way leads there
        runs.append(run)
    assert runs
    for run in runs:
        assert run["completed"] != bool(run["gave_up"])
        if run["gave_up"]:
            context = run["gave_up"].removeprefix("I could not carry out ").split(": ")[0]
            assert context in run["checked"], run["gave_up"]


@settings(max_examples=60, deadline=None)
@given(strength=st.floats(allow_nan=True, allow_infinity=True, width=32), things=st.integers(0, 2))
def test_a_priming_strength_is_taken_or_refused_never_raised(strength, things):
    args = ("Concrete", "Brick")[:things] + (repr(strength),)
    if things == 0 or not 0.0 < strength <= 1.0:
        with pytest.raises(contexts.Refusal):
            contexts._priming(args)
    else:
        assert contexts._priming(args) == (args[:-1], float(repr(strength)))
    assert contexts._priming(("Concrete",)) == (("Concrete",), 1.0)


# --- replay ---------------------------------------------------------------------------------
@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_every_generated_journal_folds_to_the_live_state(taught, v):
    t = taught[v.seed]
    registry = t.engine.registry
    folded = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in t.journal.entries))
    assert folded[contexts.NAME] == t.engine.state[contexts.NAME]



@pytest.mark.parametrize("v", VARIATIONS, ids=IDS)
def test_every_generated_session_replays_with_check(taught, v):
    t = taught[v.seed]
    result = check(t.journal.entries, {})
    assert result.divergence is None, result.divergence
    assert result.inputs == sum(1 for e in t.journal.entries if e.is_input)


def test_a_generated_session_journaled_as_mcap_passes_teachbus_replay_check(tmp_path):
    from replay.mcap_journal import McapJournal

    v = next(v for v in VARIATIONS if v.fault == "cut_short")
    journal = McapJournal(tmp_path / "journal", metadata=app.settings_metadata(Settings(), {"scene": "rubble"}))
    t = V.teach(v, journal)
    t.tutor("prime", v.unused_rubble, f"{v.priming:.4f}")
    journal.close()
    assert teachbus(["replay", str(tmp_path / "journal"), "--check"]) == 0
    read = read_journal(tmp_path / "journal")
    assert any(isinstance(e.record, events.GoalSelected) for e in read.entries)


# --- the SAPIEN rubble world, through the bus adapter (slow: a few seeds) -------------------
SAPIEN_SEEDS = [int(s) for s in V.PARAMS["sets"]["sapien_seeds"]]


@pytest.fixture(scope="module", params=SAPIEN_SEEDS, ids=lambda s: f"seed{s}")
def sapien_session(request, tmp_path_factory):
    from adapters.session_script import load_script
    from engine.cli import session

    v = V.variation(request.param)
    directory = tmp_path_factory.mktemp(f"rubble{v.seed}")
    scene, script = V.session_files(v, directory)
    outcome = session.run_local(str(scene), load_script(script), directory / "journal", Settings(), physics=True,
                                script=script)
    return v, outcome, read_journal(outcome.log)


def test_a_generated_sapien_session_replays_and_every_request_ends_done_or_says_why(sapien_session):
    v, outcome, read = sapien_session
    assert outcome.result.completed, outcome.result.problem
    assert check(read.entries, read.metadata).divergence is None
    records = [e.record for e in read.entries]
    said = [r.text for r in records if isinstance(r, events.Said)]
    selected = [r for r in records if isinstance(r, events.GoalSelected)]
    ended = [r for r in records if isinstance(r, (events.CarryingDone, events.CarryingAbandoned))]
    refused = [t for t in said if t.startswith("I have not learned to ") and v.unknown_goal not in t]
    assert len(selected) + len(refused) == 2  # the request, and the request far from everyone
    assert len(ended) == len(selected)
    for end in ended:
        if isinstance(end, events.CarryingAbandoned):
            assert end.reason and any(s.startswith(f"I could not carry out {end.context}: ") for s in said)
    learned = [r for r in records if isinstance(r, events.ContextsLearned)]
    known = ", ".join(learned[-1].goals) if learned else "nothing yet"
    assert f"I have not learned to {v.unknown_goal}. I know: {known}." in said


def test_a_scene_reset_empties_what_the_engine_believes_the_gripper_holds(sapien_session):
    _, _, read = sapien_session
    records = [e.record for e in read.entries]
    learned = next(i for i, r in enumerate(records) if isinstance(r, events.ContextsLearned))
    believed = [r.holding for r in records[:learned] if isinstance(r, (events.HoldingBelieved, events.Teleoperated))]
    assert believed and believed[-1] is None  # the last demonstration's scene was reset
    for first in [r for r in records if isinstance(r, events.GoalSelected)][:1]:
        assert first.skipped == ()  # a fresh scene, the robot at its start: nothing of the goal holds yet


def test_the_faulty_tutors_session_learns_what_was_shown_and_replays(tmp_path):
    """tests/sessions/rubble_faults.txt, as `teachbus run --scene rubble` runs it (SAPIEN)."""
    from pathlib import Path

    from adapters.session_script import load_script
    from engine.cli import session

    script = Path(__file__).resolve().parents[1] / "sessions" / "rubble_faults.txt"
    outcome = session.run_local("rubble", load_script(script), tmp_path / "journal", Settings(), physics=True,
                                script=script)
    assert outcome.result.completed, outcome.result.problem
    read = read_journal(outcome.log)
    assert check(read.entries, read.metadata).divergence is None
    records = [e.record for e in read.entries]
    recorded = [r.contexts for r in records if isinstance(r, events.DemonstrationRecorded) and r.goal == V.GOAL]
    assert recorded == [V.CONTEXTS, V.CONTEXTS, V.CONTEXTS[:2], V.CONTEXTS]  # the undo began nothing; after the cut, a fresh start
    assert [r.undoes for r in records if isinstance(r, events.Teleoperated) and r.undoes] == ["release of Stone1"]
    (learned,) = [r for r in records if isinstance(r, events.ContextsLearned)]
    assert learned.goals == (V.GOAL,) and [n.goal for n in learned.not_learned] == [V.REPORT_GOAL]
    tables = {tb["context"]: tb for tb in msgspec.json.decode(msgspec.json.encode(learned.tables))}
    assert tables["Get Rubble"]["demonstrations_used"] == [1, 2, 3, 4]
    assert tables["Move Rubble"]["demonstrations_used"] == [1, 2, 4]
    said = [line for line in outcome.result.transcript if line.startswith("robot: ")]
    assert said[0].startswith(f"robot: I learned {V.GOAL}, but not {V.REPORT_GOAL}: ")
    assert said[1] == f"robot: {V.GOAL}: done." or said[1].startswith("robot: I could not carry out ")
    assert said[-1] == f"robot: I have not learned to Rescue the Cat. I know: {V.GOAL}."
