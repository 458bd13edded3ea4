"""`teachbus run --scene rubble --script tests/sessions/rubble.txt`, in one process: the tutor
tele-operates four demonstrations through the engine (the goal manager carries each command out
in the SAPIEN rubble world over the bus adapter), the contexts are learned, and "Take the rubble
from the human" is carried out, context by context, as goal-manager goals, until the rubble lies
at the safe sign; a stroll is cut short when what it looks for is read. The journal replays exactly."""

from __future__ import annotations

import math
import re
import time
from pathlib import Path

import pytest

from adapters import rubble_adapter
from adapters.session_script import load_script
from engine import app, subsystems
from engine.cli import session
from engine.contexts import carrying
from engine.contexts.actions import NEAR_M
from engine.settings import Settings
from replay.check import check
from replay.reader import read_journal
from schemas import events, inputs
from schemas.terms import pred
from common.points import point_name
from common.term_syntax import parse_term
from tests.contexts.rubble_engine import asked_after_learning

SCRIPT = Path(__file__).resolve().parents[1] / "sessions" / "rubble.txt"
GOAL = "Take the Rubble from Human"
CONTEXTS = ("Find Human", "Get Rubble", "Move Rubble")
STONE1, SAFE_SIGN = "E200-0101", "E200-0201"  # the tags of Stone1 and of the safe sign


EPOCH = re.compile(rb',"epoch":\d+')  # an input's epoch in its journaled bytes


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    worlds, engines = [], []
    load, engine_for_log = session.load_world, session.engine_for_log
    with pytest.MonkeyPatch.context() as mp:  # keep the world and the engine, to check them too
        mp.setattr(session, "load_world", lambda *a, **k: worlds.append(load(*a, **k)) or worlds[-1])
        mp.setattr(session, "engine_for_log", lambda *a, **k: engines.append(engine_for_log(*a, **k)) or engines[-1])
        started = time.monotonic()
        outcome = session.run_local("rubble", load_script(SCRIPT), tmp_path_factory.mktemp("rubble") / "journal",
                                    Settings(), physics=True, script=SCRIPT)
        wall_s = time.monotonic() - started
    read = read_journal(outcome.log)
    registry = subsystems.build(app.settings_from_metadata(read.metadata))
    state = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in read.entries))
    return outcome, read, state, worlds[0], wall_s, engines[0]


def _events(read, kind):
    return [e for e in read.entries if isinstance(e.record, kind)]


def _records(read, kind):
    return [e.record for e in _events(read, kind)]


def test_the_session_completes_in_the_physical_simulation(run):
    outcome, _, _, world, wall_s, _ = run
    assert outcome.result.completed, outcome.result.problem
    assert world.kind == "SAPIEN 3 (PhysX CPU)"

    said = [line for line in outcome.result.transcript if line.startswith("robot: ")]
    assert said == ["robot: Ok.", f"robot: {GOAL}: done."]


def test_demonstrations_are_carried_out_through_the_goal_manager(run):
    _, read, state, _, _, _ = run
    recorded = [e.record for e in _events(read, events.DemonstrationRecorded)]
    assert [(d.number, d.contexts) for d in recorded] == [(n, CONTEXTS) for n in (1, 2, 3, 4)]
    assert all(min(d.samples) >= 5 for d in recorded)
    learned = _events(read, events.ContextsLearned)
    assert len(learned) == 1 and learned[0].record.contexts == CONTEXTS
    teleop = [e for e in _events(read, events.GoalSubmitted) if e.seq < learned[0].seq]
    assert [str(e.record.goal) for e in teleop] == ["goToLocation(self,john)", "grip(self,stone1)",
                                               "goToLocation(self,safe_sign)", "release(self,stone1)"] * 4
    succeeded = {e.record.goal_id for e in _events(read, events.GoalSucceeded)}
    assert {e.seq for e in teleop} <= succeeded
    view = state["contexts"]
    assert [(c.name, c.action, c.attention) for c in view.learning.contexts] == [
        ("Find Human", "Explore and Reach", "Human"), ("Get Rubble", "Grab", "Rubble"),
        ("Move Rubble", "Move to Safe Location", view.learning.contexts[2].attention)]
    assert view.learning.goals[0].contexts == CONTEXTS


def test_the_goals_contexts_run_in_order_as_goal_manager_goals(run):
    _, read, state, _, _, _ = run
    selected = _events(read, events.GoalSelected)
    assert len(selected) == 1 and selected[0].record.goal == GOAL and selected[0].record.explicit
    assert selected[0].record.pending == CONTEXTS  # nobody in view at the start: nothing skipped
    started = [r.context for r in _records(read, events.ContextStarted)]
    done = [r.context for r in _records(read, events.ContextDone)]
    assert started == list(CONTEXTS) and done == list(CONTEXTS)
    assert [(r.goal, r.done) for r in _records(read, events.CarryingDone)] == [(GOAL, CONTEXTS)]
    # Every step chosen is a goal_submitted right after it, which the goal manager carried out or,
    # cut short by the contexts subsystem, cancelled.
    submitted = {(e.record.cause, str(e.record.goal)): e for e in _events(read, events.GoalSubmitted)}
    outcome = {e.record.goal_id: "succeeded" for e in _events(read, events.GoalSucceeded)}
    preempted = {r.goal_id: r for r in _records(read, events.ContextPreempted)}
    outcome.update((r.goal_id, "cut short") for r in _records(read, events.GoalFailed)
                   if r.code == "cancelled" and r.goal_id in preempted)
    requested = {e.record.goal_id: e.record for e in _events(read, events.ActionRequested)}
    steps = []
    for e in _events(read, events.ContextStepChosen):
        p = e.record
        goal = submitted[(p.cause, str(p.step))]
        assert (goal.record.requester, goal.record.purpose) == ("contexts", "carry") and goal.seq > e.seq
        goal_id = goal.seq
        assert outcome.get(goal_id) == ("cut short" if goal_id in preempted else "succeeded"), p
        action = requested[goal_id]
        assert action.adapter == rubble_adapter.ADAPTER and f"{action.name}(self,{','.join(action.args)})" == str(p.step)
        steps.append((goal_id, p.context, p.phase, str(p.step)))
    assert [s[0] for s in steps] == sorted(s[0] for s in steps)  # one after the other
    by_context = {c: [(phase, step) for _, ctx, phase, step in steps if ctx == c] for c in CONTEXTS}
    assert by_context["Find Human"][-1] == ("reach", "goToLocation(self,john)")
    assert by_context["Get Rubble"] == [("grab", "grip(self,stone1)")]
    assert by_context["Move Rubble"][-2:] == [("carry", "goToLocation(self,safe_sign)"), ("release", "release(self,stone1)")]
    for context in CONTEXTS:
        assert all(phase == "stroll" for phase, _ in by_context[context][:-2 if context == "Move Rubble" else -1])
    assert state["contexts"].carrying is None and state["contexts"].holding is None
    assert len(_events(read, events.GoalFailed)) == len(preempted)  # nothing failed; only steps cut short
    # Each context's stroll ends once what it looks for is read (John; the safe sign), not at its waypoint.
    cut = [(r.context, r.because, r.attention, str(r.step).startswith("goToLocation(self,xyz_")) for r in preempted.values()]
    assert cut == [("Find Human", "attention_found", "John", True), ("Move Rubble", "attention_found", "Safe Sign", True)]
    for goal_id, r in preempted.items():
        after = [p for (cause, _), p in submitted.items() if cause > goal_id and p.record.purpose == "carry"]
        assert after and str(min(after, key=lambda p: p.seq).record.goal) == f"goToLocation(self,{carrying.entity(r.attention)})"


def test_the_rubble_ends_at_the_safe_sign(run):
    _, read, state, world, _, _ = run
    objects = state["world"].objects  # the world projection: each tag where it was last read
    stone, sign = objects[STONE1].pose, objects[SAFE_SIGN].pose
    assert math.hypot(stone[0] - sign[0], stone[1] - sign[1]) <= NEAR_M + 0.5
    assert pred("holding", "self", "stone1") not in state["world"].facts
    # ... and in the SAPIEN world itself: lying on the ground by the sign, in nobody's hand
    final = world.snapshot()
    (sx, sy), (gx, gy) = final["bodies"]["Stone1"], final["bodies"]["Safe Sign"]
    assert math.hypot(sx - gx, sy - gy) <= NEAR_M
    assert final["holding"] is None and final["heights"]["Stone1"] == pytest.approx(0.06, abs=0.01)
    assert world.at_rest("Stone1")


def test_replay_check_finds_no_divergence(run):
    _, read, _, _, _, _ = run
    result = check(read.entries, read.metadata)
    assert result.divergence is None, result.divergence
    assert result.inputs > 500


def test_the_contexts_value_is_the_fold_of_the_journals_events(run, monkeypatch):
    """The journal's events are the state: folding the journal's records alone gives the live
    engine's `contexts` value, and folding runs no ANOVA and no spreading activation."""
    _, read, _, _, _, engine = run
    from engine.contexts import anova, inference, learning, network
    from engine.contexts import subsystem as contexts

    def forbidden(*args, **kwargs):
        raise AssertionError("a fold ran the learner")

    for module, name in ((anova, "one_way"), (learning, "one_way"), (network, "activate"), (learning, "activate"),
                         (inference, "activate"), (contexts, "activate"), (learning, "learn_contexts"),
                         (learning, "learn_goals"), (network, "spread")):
        monkeypatch.setattr(module, name, forbidden)
    registry = subsystems.build(app.settings_from_metadata(read.metadata))
    folded = registry.fold(registry.initial(), ((e.seq, e.time_ns, e.record) for e in read.entries))
    live = engine.state[contexts.NAME]
    assert folded[contexts.NAME] == live
    assert len(live.learning.demonstrations) == 4 and live.learning.contexts and live.selected is not None
    kinds = {type(e.record) for e in read.entries}
    assert events.NetworkActivated in kinds and events.CarryingUpdated in kinds
    assert not any(type(e.record).__name__ == "SubsystemChanged" for e in read.entries)


def test_implicit_selection_after_priming_carries_the_goal_out_too(run, tmp_path):
    """The same session with `@tutor prime Concrete` for the request: concrete was never shown,
    but generalisation activates the rubble contexts, so the goal is selected and carried out;
    up to that line the journal is the first run's, record for record."""
    from adapters.session_script import parse_line

    lines = load_script(SCRIPT)
    lines = lines[:-1] + [parse_line(lines[-1].number, "@tutor prime Concrete")]
    outcome = session.run_local("rubble", lines, tmp_path / "journal", Settings(), physics=True, script=SCRIPT)
    assert outcome.result.completed, outcome.result.problem
    read = read_journal(outcome.log)
    selected = [e.record for e in _events(read, events.GoalSelected)]
    assert [(g.goal, g.explicit, g.pending) for g in selected] == [(GOAL, False, CONTEXTS)]
    assert selected[0].scores[GOAL] > 0
    assert [(r.goal, r.done) for r in _records(read, events.CarryingDone)] == [(GOAL, CONTEXTS)]
    assert outcome.result.transcript[-1] == f"robot: {GOAL}: done."
    first = run[1].entries
    learned = _events(read, events.ContextsLearned)[0].seq
    # the adapters' epochs left out: each adapter picks its id space at random when it starts
    assert [(e.seq, EPOCH.sub(b"", e.data)) for e in read.entries[:learned + 1]] == \
        [(e.seq, EPOCH.sub(b"", e.data)) for e in first[:learned + 1]]


def test_a_failed_step_is_said_with_its_reason_and_ends_the_goal(run):
    """The session's inputs up to the learning, again through a fresh engine; then the request,
    and the first step's action fails in the world."""
    _, read, _, _, _, _ = run
    engine, learned, ids, now = asked_after_learning(read)
    asked = [e.record for e in engine.journal.entries if isinstance(e.record, events.ActionRequested)][-1]
    assert asked.name == "goToLocation" and engine.state["contexts"].carrying.goal_id == asked.goal_id
    engine.accept_input(inputs.Input(source=rubble_adapter.ADAPTER, input_id=ids[rubble_adapter.ADAPTER] + 1, time_ns=now,
                                     body=inputs.ActionResult(request_id=asked.request_id, ok=False,
                                                              reason="I could not get to there in time")))
    tail = [e.record for e in engine.journal.entries if e.seq > learned]
    said = [r.text for r in tail if isinstance(r, events.Said)]
    assert said == ["Ok.", "I could not carry out Find Human: I could not get to there in time."]
    abandoned = [(r.goal, r.context, r.reason) for r in tail if isinstance(r, events.CarryingAbandoned)]
    assert abandoned == [(GOAL, "Find Human", "I could not get to there in time")]
    updates = [r.carrying for r in tail if isinstance(r, events.CarryingUpdated)]
    assert updates[-1] is None and all(c is not None for c in updates[:-1])
    assert engine.state["contexts"].carrying is None and engine.registry.idle(engine.state)


def _read_out(ids, time_ns, robot, tags):
    """One read-out of the rubble adapter's reader: the robot's pose and each tag where it was read."""
    pose = lambda x, y: (x, y, 0.0, 1.0, 0.0, 0.0, 0.0)  # noqa: E731
    ids[rubble_adapter.ADAPTER] += 1
    objects = tuple(inputs.ObjectPercept(id=tag, type="tag", colour="none", size=(0.05, 0.05, 0.01), pose=pose(*xy))
                    for tag, xy in sorted(tags.items()))
    body = inputs.Percepts(objects=objects, agents=(inputs.AgentPercept(id="self", kind="robot", name="Simon",
                                                                        pose=pose(*robot)),))
    return inputs.Input(source=rubble_adapter.ADAPTER, input_id=ids[rubble_adapter.ADAPTER], time_ns=time_ns, body=body)


def test_a_step_whose_effect_comes_to_hold_mid_way_is_cut_short_and_the_next_context_starts(run):
    """The session's inputs up to the learning through a fresh engine, then the request: the robot
    strolls; John walks up with the stone and is read within a metre at three read-outs in a row.
    The stroll's goal is cancelled (the adapter stops the robot), Find Human is done, and Get
    Rubble's grip is asked for, at the same read-out; the journal replays exactly."""
    _, read, _, _, _, _ = run
    engine, learned, ids, now = asked_after_learning(read)
    stroll = [e.record for e in engine.journal.entries if isinstance(e.record, events.ActionRequested)][-1]
    assert engine.state["contexts"].carrying.phase == "stroll" and stroll.name == "goToLocation"
    start = len(engine.journal.entries)
    john, stone = "E200-0001", STONE1
    for k in range(1, 4):
        engine.accept_input(_read_out(ids, now + k * 200_000_000, (0.5, 0.0), {john: (1.3, 0.0), stone: (1.2, 0.2)}))
    tail = [e.record for e in engine.journal.entries[start:] if not isinstance(e.record, (inputs.Input, events.NetworkActivated))]
    kinds = [type(r).__name__ for r in tail]
    cut = kinds.index("ContextPreempted")
    assert kinds[cut:cut + 2] == ["ContextPreempted", "GoalCancelRequested"]
    assert tail[cut].because == "effect_holds" and tail[cut].goal_id == stroll.goal_id
    cancelled = next(r for r in tail if isinstance(r, events.ActionCancelled))
    failed = next(r for r in tail if isinstance(r, events.GoalFailed))
    assert cancelled.request_id == stroll.request_id and (failed.goal_id, failed.code) == (stroll.goal_id, "cancelled")
    done = next(r for r in tail if isinstance(r, events.ContextDone))
    started = next(r for r in tail if isinstance(r, events.ContextStarted))
    asked = [r for r in tail if isinstance(r, events.ActionRequested)]
    assert (done.context, started.context) == ("Find Human", "Get Rubble")
    assert [(a.name, a.args) for a in asked] == [("grip", ("stone1",))]
    assert kinds.index("ActionCancelled") < kinds.index("GoalFailed") < kinds.index("ContextDone") < kinds.index("ActionRequested")
    said = [r.text for r in tail if isinstance(r, events.Said)]
    assert said == []  # a step cut short is not a failure to tell anyone about
    assert engine.state["goals"].records[str(stroll.goal_id)].status == "cancelled"
    assert check(engine.journal.entries, read.metadata).divergence is None


def test_a_cancel_stops_the_robot_where_it_is_and_no_result_is_reported():
    class Client:
        def send(self, body, time_ns=0):
            pass

    world = session.load_world("rubble")
    adapter = rubble_adapter.RubbleAdapter(world, Client())
    from schemas import codec

    adapter._queue(codec.encode(events.ActionRequested(cause=1, request_id=5, goal_id=1, adapter="sim_rubble",
                                                       actor="self", name="goToLocation", args=("xyz_5_0_0",))))
    adapter.apply_requests()
    for _ in range(3):
        world.tick()
    moved = world.robot_xy
    assert moved[0] > 0.3
    adapter._queue(codec.encode(events.ActionCancelled(cause=2, request_id=5, reason="cut short")))
    adapter.apply_requests()
    for _ in range(5):
        world.tick()
    assert world.robot_xy == moved and adapter._finished_actions() == []
    h = world.start("self", "goToLocation", ["xyz_0_0_0"])  # free for the next step at once
    assert world.result(h) is None


# --- pieces ------------------------------------------------------------------------------
def test_the_rubble_scene_is_recognised_and_its_world_acts():
    assert rubble_adapter.is_rubble_scene("rubble") and not rubble_adapter.is_rubble_scene("handover")
    world = session.load_world("rubble", physics=False)  # the rubble world has no kinematic twin
    from adapters.sim.rubble import parse_point

    assert parse_point(point_name(-1.25, 3.0)) == (-1.25, 3.0) and parse_point("stone1") is None
    bad = world.start("self", "grip", ["safe_sign"])
    assert world.result(bad).ok is False and "cannot grip" in world.result(bad).reason
    h = world.start("self", "goToLocation", [point_name(2.0, -1.0)])
    assert world.result(world.start("self", "grip", ["stone1"])).reason == "I am still doing goToLocation"
    while world.result(h) is None:
        world.tick()
    assert world.result(h).ok and world.observe("at", ["self", "xyz_2_m1_0"])
    far = world.start("self", "grip", ["stone1"])
    assert world.result(far) == type(world.result(far))(False, "Stone1 is out of my reach")
    assert world.result(world.start("self", "release", [])).reason == "I am not holding anything"
    reset = world.start("scene", "reset", [])
    assert world.result(reset) is None and world.robot_xy == (0.0, 0.0)
    for _ in range(10):
        world.tick()
    assert world.result(reset).ok


def test_a_failed_tele_operation_is_said_with_its_reason():
    engine = app.fresh_engine(Settings())
    caps = inputs.Capabilities(adapter=rubble_adapter.ADAPTER, primitives=rubble_adapter.PRIMITIVES,
                               observers=tuple(inputs.ObserverSpec(predicate=o) for o in rubble_adapter.OBSERVERS))
    engine.accept_input(inputs.Input(source=rubble_adapter.ADAPTER, input_id=1, body=caps))
    engine.accept_input(inputs.Input(source="tutor", input_id=1, body=inputs.TutorCommand(command="go_to", args=("John",))))
    asked = [e.record for e in engine.journal.entries if isinstance(e.record, events.ActionRequested)]
    assert [(a.name, a.args) for a in asked] == [("goToLocation", ("john",))]
    engine.accept_input(inputs.Input(source=rubble_adapter.ADAPTER, input_id=2, body=inputs.ActionResult(
        request_id=asked[0].request_id, ok=False, reason="I could not get to John in time")))
    said = [e.record.text for e in engine.journal.entries if isinstance(e.record, events.Said)]
    assert said == ["I could not do that: I could not get to John in time."]
    assert engine.state["contexts"].teleop == ()


def test_a_failed_step_ends_the_goal_with_its_reason():
    c = carrying.Carrying(goal=GOAL, remaining=("Get Rubble", "Move Rubble"), done=("Find Human",), phase="grab",
                          step=parse_term("grip(self,stone1)"), goal_id=7)
    plan = carrying.on_failed(c, "I could not get hold of Stone1")
    assert plan.carrying is None and plan.step is None
    assert plan.said == "I could not carry out Get Rubble: I could not get hold of Stone1."
    assert plan.notes == (events.CarryingAbandoned(cause=0, goal=GOAL, context="Get Rubble",
                                                   reason="I could not get hold of Stone1"),)


def test_the_adapter_answers_observations_in_each_mode():
    from schemas import codec

    class Client:  # stands in for the bus: what the adapter sends
        def __init__(self):
            self.sent = []

        def send(self, body, time_ns=0):
            self.sent.append(body)

    world = session.load_world("rubble")
    adapter = rubble_adapter.RubbleAdapter(world, Client())
    caps = adapter.capabilities()
    assert [p.name for p in caps.primitives] == ["goToLocation", "grip", "release"] and caps.adapter == "sim_rubble"

    def ask(event):
        adapter._queue(codec.encode(event))

    ask(events.ObservationRequested(cause=1, request_id=1, goal_id=1, adapter="sim_rubble", predicate=parse_term("at(self,john)"),
                                    mode="now", deadline_ns=0))
    ask(events.ObservationRequested(cause=1, request_id=2, goal_id=1, adapter="sim_rubble", predicate=parse_term("at(self,john)"),
                                    mode="until", deadline_ns=30_000_000_000))
    ask(events.ObservationRequested(cause=1, request_id=3, goal_id=1, adapter="sim_rubble",
                                    predicate=parse_term("not(holding(self,stone1))"), mode="while", deadline_ns=0))
    ask(events.ObservationRequested(cause=1, request_id=4, goal_id=1, adapter="sim", predicate=parse_term("at(self,john)"),
                                    mode="now", deadline_ns=0))  # another adapter's
    ask(events.ActionRequested(cause=1, request_id=5, goal_id=1, adapter="sim_rubble", actor="self",
                               name="goToLocation", args=("john",)))
    adapter.apply_requests()
    assert sorted(adapter._watches) == [1, 2, 3]
    assert adapter._answered_watches(world.time_ns) == [inputs.ObservationResult(request_id=1, holds=False)]
    answers = []
    for _ in range(100):
        world.tick()
        answers += adapter._finished_actions() + adapter._answered_watches(world.time_ns)
        if len(answers) == 2:
            break
    # within a metre of John (until) before the drive stops 0.8 m short of him
    assert answers == [inputs.ObservationResult(request_id=2, holds=True), inputs.ActionResult(request_id=5, ok=True)]
    assert sorted(adapter._watches) == [3]  # still not holding the stone
    assert adapter.percepts().agents[0].id == "self"
