"""What is taught with one object works with the others, wherever they lie (issue 18, points 1
and 2), and what cannot be handed over is refused at once with the true reason (its bad input)."""

import math
from pathlib import Path

import pytest
from hypothesis import given
from hypothesis import strategies as st

from adapters.session_script import parse_script
from adapters.sim import handover
from adapters.sim.scene import load_scene
from engine.cli import session
from engine.settings import Settings
from tests.goals.conftest import Session

HANDOVER = Path("adapters/sessions/handover.txt").read_text()
TEACH_PASS = HANDOVER.split("# the human puts the knife down")[0] + "@human releaseObject knife\n"
TEACH_WITH_THE_CUP = """
human: I will teach you how to pass me the cup.
human: I will teach you how to pick up the cup.
human: Grasp the cup.
human: Move it up.
human: That is how you pick up the cup.
human: Move the cup forward.
human: I will grab the cup.
@human graspObject cup
human: Release the cup.
human: That is how you pass me the cup.
@human releaseObject cup
"""
CUP_SWAP = """
human: I will pass you the cup.
@human graspObject cup
@human moveObject cup up
@human moveObject cup forward
@human releaseObject cup
"""
SCENE = load_scene("handover")
ROBOT, HUMAN = (next(a for a in SCENE.agents if a.kind == k) for k in ("robot", "human"))


def _run(scene: str, text: str, log: Path, knowledge: Path | None = None, physics: bool = False) -> Session:
    return Session(session.run_local(scene, parse_script(text), log, Settings(), knowledge=knowledge, physics=physics))


def _goal(s: Session) -> dict:
    return s.state["goals"][-1]


def _seconds_to_fail(s: Session) -> float:
    return (s.events("goal_failed")[-1].time_ns - s.events("goal_submitted")[-1].time_ns) / 1e9


def test_taught_with_the_cup_the_robot_holds_the_red_block_out_where_the_human_reaches_it(run_session):
    s = run_session(TEACH_WITH_THE_CUP + "human: Pass me the red block.\n@human graspObject red_block\n")
    assert _goal(s)["goal"].startswith("pass(self,human,") and _goal(s)["status"] == "succeeded"
    assert "holding(human,red_block)" in s.state["facts"]
    block = s.state["objects"]["red_block"]["position"]
    assert handover.within_reach(HUMAN, block) and handover.within_reach(ROBOT, block)
    assert s.replays_exactly()


def test_the_human_can_pass_the_cup_and_the_robot_ends_holding_it(run_session):
    taught = run_session(TEACH_PASS)
    s = run_session(CUP_SWAP, knowledge=taught.log)
    assert _goal(s)["goal"].startswith("pass(human,self,") and _goal(s)["status"] == "succeeded", _goal(s)
    assert [(e.record.name, e.record.args) for e in s.events("action_requested")] == [("graspObject", ("cup",))]
    assert "holding(self,cup)" in s.state["facts"] and "holding(human,cup)" not in s.state["facts"]


@pytest.mark.slow
def test_the_cup_and_the_red_block_change_hands_in_the_physical_simulation(tmp_path):
    s = _run("handover", TEACH_WITH_THE_CUP + "human: Pass me the red block.\n@human graspObject red_block\n",
             tmp_path / "give", physics=True)
    assert _goal(s)["status"] == "succeeded" and "holding(human,red_block)" in s.state["facts"]
    assert s.state["objects"]["red_block"]["position"][2] > 0.1  # in the human's hand, in the air
    swapped = _run("handover", CUP_SWAP, tmp_path / "take", knowledge=s.log, physics=True)
    assert _goal(swapped)["goal"].startswith("pass(human,self,") and _goal(swapped)["status"] == "succeeded"
    assert "holding(self,cup)" in swapped.state["facts"]
    assert swapped.replays_exactly()


@given(st.floats(0.32, 1.0), st.floats(-0.45, 0.45), st.floats(0.1, 0.3))
def test_a_move_forward_ends_inside_both_reaches_wherever_the_object_started(x, y, z):
    start = (x, y, z)
    if not handover.within_reach(ROBOT, start, handover.MARGIN_M):
        return
    straight = (x + 0.15, y, z)
    end = handover.forward_destination(SCENE, "self", "cup", start, straight)
    if isinstance(end, str):  # at the far edge of the robot's reach, where no move forward stays in it
        assert not handover.within_reach(ROBOT, (x + 0.045, y, z), handover.GIVER_MARGIN_M)
        assert end == "I cannot hold the cup out where you can reach it"
        return
    assert handover.within_reach(HUMAN, end, handover.MARGIN_M - 1e-9)
    assert handover.within_reach(ROBOT, end, handover.GIVER_MARGIN_M - 1e-9)
    assert end[0] - x >= 0.045  # and it is a move forward


def test_agents_too_far_apart_have_no_handover_point_and_the_request_is_refused_at_once(tmp_path):
    far = load_scene("tests/scenes/far_apart.toml")
    assert handover.handover_point(far.agents[0], far.agents[1]) is None
    taught = _run("handover", TEACH_PASS, tmp_path / "taught")
    s = _run("tests/scenes/far_apart.toml", "human: Pass me the cup\n@human graspObject cup\n", tmp_path / "far", taught.log)
    assert _goal(s)["status"] == "failed"
    assert "I cannot hold the cup out where you can reach it" in _goal(s)["reason"]
    assert _seconds_to_fail(s) < 5  # a reason, not a 30 s wait


def test_a_scene_with_an_object_out_of_every_reach_loads_and_requests_on_it_are_refused(tmp_path):
    scene = load_scene("tests/scenes/out_of_reach.toml")
    bowl = next(o for o in scene.objects if o.id == "bowl")
    assert not any(handover.within_reach(a, bowl.pose[:3]) for a in scene.agents)
    taught = _run("handover", TEACH_PASS, tmp_path / "taught")
    given_ = _run("tests/scenes/out_of_reach.toml", "human: Pass me the bowl\n@human graspObject bowl\n", tmp_path / "give",
                  taught.log)
    assert _goal(given_)["status"] == "failed" and "the bowl is out of my reach" in _goal(given_)["reason"]
    assert _seconds_to_fail(given_) < 5
    taken = _run("tests/scenes/out_of_reach.toml", "human: I will pass you the bowl.\n@human graspObject bowl\n",
                 tmp_path / "take", taught.log)
    assert _goal(taken)["status"] == "failed" and _seconds_to_fail(taken) < 5  # not the 30 s an observation may wait
    assert "(@human graspObject bowl failed: the bowl is out of my reach)" in taken.result.transcript
    # the cup, which both reach, still changes hands in that scene
    cup = _run("tests/scenes/out_of_reach.toml", "human: Pass me the cup\n@human graspObject cup\n", tmp_path / "cup",
               taught.log)
    assert _goal(cup)["status"] == "succeeded"
    assert math.isfinite(cup.state["objects"]["cup"]["position"][2])


def test_reach_is_observed_and_said_as_a_sentence_for_the_robot_and_for_the_human(tmp_path):
    taught = _run("handover", TEACH_PASS, tmp_path / "taught")
    given_ = _run("tests/scenes/out_of_reach.toml", "human: Pass me the bowl\n@human graspObject bowl\n", tmp_path / "give",
                  taught.log)
    taken = _run("tests/scenes/out_of_reach.toml", "human: I will pass you the bowl.\n@human graspObject bowl\n",
                 tmp_path / "take", taught.log)
    for s, condition in ((given_, "reachable(self,bowl)"), (taken, "reachable(human,bowl)")):
        checked = [(e.record.how, e.record.holds) for e in s.events("condition_checked") if str(e.record.condition) == condition]
        assert checked == [("observed", False)], condition  # not assumed: the simulation was asked
    assert given_.replies[-1] == "I cannot grasp the bowl because the bowl is out of my reach."
    assert taken.replies[-1] == "I cannot wait for you to grasp the bowl: the bowl is out of your reach."
    # no "Ok." first: an announced action is acknowledged once the robot waits for it
    grab = _run("tests/scenes/out_of_reach.toml", "human: I will grab the bowl.\n", tmp_path / "grab")
    assert grab.replies == ["I cannot wait for you to grasp the bowl: the bowl is out of your reach."]
    cup = _run("tests/scenes/out_of_reach.toml", CUP_SWAP, tmp_path / "cup", taught.log)
    assert cup.replies[0] == "Ok." and _goal(cup)["status"] == "succeeded"
