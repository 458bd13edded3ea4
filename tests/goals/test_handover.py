"""Seed 000, section 4: the knife-handover dialogue, learned in one shot, then used."""

from pathlib import Path

import pytest

HANDOVER = Path("adapters/sessions/handover.txt").read_text()
SEED_REPLIES = [
    "Sorry, I don't know how to do that.",  # Pass me the knife
    "Ok.",  # I will teach you how to pass me the knife.
    "Sorry, I do not know how to do that.",  # Pick up the knife.
] + ["Ok."] * 11  # ... and "Pass me the plate", done


def check_learned_as_the_seed_shows(s) -> None:
    pick_up = s.action("pickUp")
    assert pick_up["args"] == ["?actor", "?object"]
    assert pick_up["steps"] == ["findObject ?actor ?object", "graspObject ?actor ?object", "moveObject ?actor ?object up"]
    assert pick_up["effects"] == ["did(pickUp(?actor,?object))"]
    passing = s.action("pass")
    assert passing["args"] == ["?actor", "?object", "?var_0"]
    assert passing["steps"] == ["pickUp ?actor ?object", "moveObject ?actor ?object forward", "look ?actor up",
                                "graspObject ?var_0 ?object", "releaseObject ?actor ?object"]
    assert passing["effects"] == ["did(pass(?actor,?var_0,?object))"]


def test_the_robot_learns_pass_and_pick_up_as_the_seed_shows(run_session):
    s = run_session(HANDOVER)
    assert s.result.completed, s.result.problem
    assert s.replies == SEED_REPLIES
    check_learned_as_the_seed_shows(s)
    assert s.state["learning"] == []
    assert s.replays_exactly()


def test_pass_me_the_plate_releases_only_after_the_human_touches_it(run_session):
    s = run_session(HANDOVER)
    records = [e for e in s.read.entries if not e.is_input]
    plate = [e for e in records if "plate" in str(getattr(e.record, "args", "")) + str(getattr(e.record, "predicate", ""))]
    touch = next(e for e in plate if str(getattr(e.record, "predicate", "")) == "touching(human,plate)")
    release = next(e for e in plate if getattr(e.record, "name", "") == "releaseObject")
    holds = next(e for e in s.read.entries if e.is_input and getattr(e.record.body, "request_id", None) == touch.record.request_id)
    assert touch.seq < holds.seq < release.seq  # asked to observe, saw it hold, and only then let go
    assert "holding(human,plate)" in s.state["facts"] and "holding(self,plate)" not in s.state["facts"]
    assert s.state["goals"][-1]["goal"].startswith("pass(self,human,") and s.state["goals"][-1]["status"] == "succeeded"


def test_if_the_human_never_grasps_the_robot_holds_on_until_it_times_out(run_session):
    s = run_session(HANDOVER.rsplit("@human graspObject plate", 1)[0])
    last = s.state["goals"][-1]
    assert last["status"] == "failed" and "did not see the human grasp the plate" in last["reason"]
    assert s.replies[-1] == last["reason"]
    releases = [e for e in s.events("action_requested") if e.record.name == "releaseObject" and e.record.args == ("plate",)]
    assert releases == []
    assert "holding(self,plate)" in s.state["facts"]
    timed_out = s.events("goal_failed")[-1]
    asked = next(e for e in s.events("observation_requested") if str(e.record.predicate) == "touching(human,plate)")
    assert timed_out.time_ns - asked.time_ns >= 30_000_000_000  # the deadline is in simulated time


@pytest.mark.slow
def test_the_whole_handover_runs_in_the_physical_simulation(run_session):
    s = run_session(HANDOVER, physics=True)
    assert s.result.completed, s.result.problem
    assert s.replies == SEED_REPLIES
    check_learned_as_the_seed_shows(s)
    assert "holding(human,plate)" in s.state["facts"]
    plate = s.state["objects"]["plate"]["position"]
    assert plate[2] > 0.05  # in the human's hand above the table, not dropped
    assert s.replays_exactly()
