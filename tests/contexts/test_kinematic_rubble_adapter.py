"""The kinematic rubble world on the bus (`studies.rubble.kinematic_adapter`): the rubble session
script (`tests/sessions/rubble.txt`) runs through the engine's inputs with the study's kinematic
world as the simulation, in seconds and without SAPIEN; the world answers the bus adapter's
requests as the SAPIEN rubble world does; the journal replays exactly."""

from __future__ import annotations

import math
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings, strategies as st

from adapters.session_script import load_script, parse_script
from replay.check import check
from replay.mcap_journal import FSYNC_ENV
from replay.reader import read_journal
from schemas import events, inputs
from studies.rubble.kinematic_adapter import KinematicRubbleWorld, Outcome, Scenery
from studies.rubble.sessions import run_session

SCRIPT = Path(__file__).resolve().parents[1] / "sessions" / "rubble.txt"
CONTEXTS = ("Find Human", "Get Rubble", "Move Rubble")


@pytest.fixture(scope="module")
def session(tmp_path_factory):
    world = KinematicRubbleWorld.from_scene_file()
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv(FSYNC_ENV, "0")  # a throw-away journal: no fdatasync before each tick's ack
        outcome = run_session(world, load_script(SCRIPT), tmp_path_factory.mktemp("kinematic") / "journal")
    return outcome, read_journal(outcome.log), world


def _records(read, kind):
    return [e.record for e in read.entries if isinstance(e.record, kind)]


def test_the_tutors_commands_reach_the_engine_as_inputs_and_the_world_carries_them_out(session):
    outcome, read, _ = session
    assert outcome.result.completed, outcome.result.problem
    commands = [r.body for r in _records(read, inputs.Input) if isinstance(r.body, inputs.TutorCommand)]
    assert [c.command for c in commands].count("demonstrate") == 4
    requested = _records(read, events.ActionRequested)
    assert {r.adapter for r in requested} == {"sim_rubble"}
    assert {r.name for r in requested} >= {"goToLocation", "grip", "release"}
    results = [r.body for r in _records(read, inputs.Input) if isinstance(r.body, inputs.ActionResult)]
    assert results and all(r.ok for r in results), [r.reason for r in results if not r.ok]


def test_the_learned_goal_is_carried_out_in_the_kinematic_world(session):
    _, read, world = session
    learned = _records(read, events.ContextsLearned)
    assert learned and set(CONTEXTS) <= set(learned[-1].contexts)
    assert _records(read, events.CarryingDone)
    final = world.snapshot()
    (sx, sy), (gx, gy) = final["bodies"]["Stone1"], final["bodies"]["Safe Sign"]
    assert final["holding"] is None and math.hypot(sx - gx, sy - gy) <= 1.5


def test_the_kinematic_world_loads_no_sapien():
    code = ("import sys; from studies.rubble import kinematic_adapter, sessions; "
            "kinematic_adapter.KinematicRubbleWorld.from_scene_file(); print('sapien' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=Path(__file__).resolve().parents[2])
    assert out.stdout.strip() == "False"


def test_the_journal_replays_exactly(session):
    _, read, _ = session
    result = check(read.entries, read.metadata)
    assert result.divergence is None, result.divergence
    assert read.metadata.get("world") == "kinematic 2-D"


# --- the world itself, as the bus adapter uses it ------------------------------------------
SCENERY = Scenery({"John": (3.0, 0.0), "Stone1": (2.6, 0.0), "Safe Sign": (0.0, 4.0)}, offers=(("John", "Stone1"),))


def _run(world: KinematicRubbleWorld, handle: int, ticks: int = 400):
    for _ in range(ticks):
        if world.result(handle) is not None:
            break
        world.step()
    return world.result(handle)


def test_go_to_a_point_ends_there_and_at_holds():
    world = KinematicRubbleWorld(SCENERY)
    assert _run(world, world.start("self", "goToLocation", ["self", "xyz_1.5_m2_0"])).ok
    assert world.robot_xy == pytest.approx((1.5, -2.0))
    assert world.observe("at", ["self", "xyz_1.5_m2_0"]) and not world.observe("at", ["self", "safe_sign"])


def test_grip_takes_what_a_person_holds_out_and_release_lets_it_go():
    world = KinematicRubbleWorld(SCENERY)
    assert _run(world, world.start("self", "goToLocation", ["john"])).ok
    assert _run(world, world.start("self", "grip", ["stone1"])).ok
    assert world.holding == "stone1" and world.observe("holding", ["self", "stone1"])
    assert _run(world, world.start("self", "release", ["stone1"])).ok
    assert world.holding is None


@pytest.mark.parametrize("actor, primitive, args, reason", [
    ("self", "grip", ["stone1"], "Stone1 is out of my reach"),
    ("self", "release", [], "I am not holding anything"),
    ("self", "goToLocation", ["mary"], "I do not know where mary is"),
    ("john", "grip", ["stone1"], "john takes no commands here"),
    ("scene", "lay_out", ["nowhere"], "the scene has no layout nowhere; it has victim"),
])
def test_a_request_the_world_cannot_do_fails_at_once_with_why(actor, primitive, args, reason):
    world = KinematicRubbleWorld(Scenery({"Stone1": (9.0, 0.0), "John": (9.5, 0.0)}), named={"victim": SCENERY})
    assert world.result(world.start(actor, primitive, args)) == Outcome(False, reason)


def test_a_cancelled_action_stops_where_it_is():
    world = KinematicRubbleWorld(SCENERY)
    handle = world.start("self", "goToLocation", ["safe_sign"])
    world.step(3)
    where = world.robot_xy
    world.cancel(handle)
    world.step(3)
    assert world.result(handle).reason == "cancelled" and world.robot_xy == where


def test_lay_out_puts_the_named_scene_in_place_with_time_going_on():
    world = KinematicRubbleWorld(SCENERY, named={"far": Scenery({"John": (20.0, 0.0)}, robot=(19.0, 0.0))})
    world.step(5)
    before = world.time_ns
    handle = world.start("scene", "lay_out", ["far"])
    assert world.bodies() == {"John": (20.0, 0.0)} and world.robot_xy == (19.0, 0.0)
    assert _run(world, handle).ok and world.time_ns > before
    world.start("scene", "reset", [])
    assert world.bodies() == {"John": (20.0, 0.0)}  # reset: the scene as it is laid out now


def test_a_read_tag_is_perceived_at_the_read_distance_along_its_bearing():
    world = KinematicRubbleWorld(SCENERY)

    class Read:
        tag, distance_m = "E200-0001", 2.5  # John's bracelet, 3 m away, read as 2.5 m

    body = world.percepts_body([Read()])
    (seen,) = body.objects
    assert seen.id == "E200-0001" and seen.pose[:2] == pytest.approx((2.5, 0.0))
    assert body.agents[0].id == "self"


def test_a_script_line_lays_out_a_scene():
    (line,) = parse_script("@scene lay_out victim")
    assert (line.agent, line.primitive, line.args) == ("scene", "lay_out", ("victim",))


@settings(max_examples=60, deadline=None)
@given(actor=st.sampled_from(["self", "Simon", "scene", "john", ""]),
       primitive=st.sampled_from(["goToLocation", "grip", "release", "reset", "lay_out", "fly", ""]),
       args=st.lists(st.sampled_from(["self", "john", "stone1", "Safe Sign", "xyz_1_2_0", "xyz_a_b_0", "", "far"]),
                     max_size=3))
def test_any_request_starts_without_raising_and_a_failure_says_why(actor, primitive, args):
    world = KinematicRubbleWorld(SCENERY, named={"far": Scenery({"John": (20.0, 0.0)})})
    handle = world.start(actor, primitive, args)
    world.step(2)
    result = world.result(handle)
    assert result is None or result.ok or result.reason


def test_the_world_takes_the_engines_primitive_calls():
    """The library run drives the kinematic world with the engine's own calls (`PrimitiveCall`):
    the seed's primitive names, the gripper's reach and the stopping distance are the same in both."""
    from engine.contexts import actions
    from studies.rubble import world

    assert (world.GO_TO, world.GRIP, world.REACH_M, world.STOP_M) == (actions.GO_TO, actions.GRIP, actions.REACH_M,
                                                                      actions.STOP_M)
    assert world.Call._fields == tuple(actions.PrimitiveCall.__struct_fields__)
    assert world.Call(world.GO_TO).stop_m == actions.PrimitiveCall(actions.GO_TO).stop_m
