"""One-shot learning beyond the seed's session: roles, nesting, pronouns, failures, knowledge."""

from pathlib import Path

import pytest

HANDOVER = Path("adapters/sessions/handover.txt").read_text()
TEACH_PASS = HANDOVER.split("# the human puts the knife down")[0] + "@human releaseObject knife\n"
ROLE_SWAP = Path("tests/sessions/role_swap.txt").read_text()


def check_the_robot_took_the_second_role(s) -> None:
    assert s.result.completed, s.result.problem
    goal = s.state["goals"][-1]
    assert goal["goal"].startswith("pass(human,self,") and goal["status"] == "succeeded", goal
    robot_steps = [(e.record.name, e.record.args) for e in s.events("action_requested")]
    assert robot_steps == [("graspObject", ("spoon",))]  # the robot's own role: grasp what the human holds out
    assert "holding(self,spoon)" in s.state["facts"] and "holding(human,spoon)" not in s.state["facts"]
    observed = [str(e.record.predicate) for e in s.events("observation_requested") if e.record.mode == "until"]
    assert "touching(human,spoon)" in observed and "not(holding(human,spoon))" in observed
    assert s.replays_exactly()


def test_the_human_can_take_the_first_role_and_the_robot_ends_holding_the_spoon(run_session):
    taught = run_session(TEACH_PASS)
    check_the_robot_took_the_second_role(run_session(ROLE_SWAP, knowledge=taught.log))


def test_a_step_of_the_human_that_nothing_can_observe_is_assumed_and_explain_says_so(run_session):
    """Seed 000, 3.2: another agent's step is followed through its effects; the human's look(up)
    has none an observer can see (the table sees no gaze), so it is assumed, not observed."""
    from engine.cli import explain

    taught = run_session(TEACH_PASS)
    s = run_session(ROLE_SWAP, knowledge=taught.log)
    known = {e.record.step.text(): e.record.observed for e in s.events("step_succeeded") if str(e.record.step.actor) == "human"}
    assert known["human.look(up)"] is False
    assert known["human.graspObject(object_0)"] is True  # touching and holding were observed
    report = explain.explain(s.read.entries)
    shown = {step["step"]: step["known"] for step in report["steps_of_others"]}
    assert shown["human.look(up)"] == "assumed"
    assert shown["human.graspObject(object_0)"] == "observed"
    assert shown["human.pass(self,object_0)"] == "followed step by step"
    assert "human.look(up) assumed" in explain.text(report)
    assert s.replays_exactly()


@pytest.mark.slow
def test_the_role_swap_works_in_the_physical_simulation(run_session):
    taught = run_session(TEACH_PASS, physics=True)
    s = run_session(ROLE_SWAP, knowledge=taught.log, physics=True)
    check_the_robot_took_the_second_role(s)
    assert s.state["objects"]["spoon"]["position"][2] > 0.1  # in the robot's gripper, in the air


def test_learning_nests_three_levels_deep_and_the_result_runs_on_another_object(run_session):
    s = run_session("""
human: I will teach you how to pass me the cup.
human: I will teach you how to pick up the cup.
human: I will teach you how to raise the cup.
human: Grasp the cup.
human: Move it up.
human: That is how you raise the cup.
human: That is how you pick up the cup.
human: Move the cup forward.
human: I will grab the cup.
@human graspObject cup
human: Release the cup.
human: That is how you pass me the cup.
@human releaseObject cup
human: Pass me the knife
@human graspObject knife
""")
    assert s.result.completed, s.result.problem
    assert s.action("raise")["steps"] == ["graspObject ?actor ?object", "moveObject ?actor ?object up"]
    assert s.action("pickUp")["steps"] == ["raise ?actor ?object"]
    assert s.action("pass")["steps"][0] == "pickUp ?actor ?object"
    assert [d.record.depth for d in s.events("learning_started")] == [0, 1, 2]
    last = s.state["goals"][-1]
    assert last["goal"].startswith("pass(self,human,") and last["status"] == "succeeded"
    assert "holding(human,knife)" in s.state["facts"]
    assert s.replays_exactly()


def test_a_step_that_fails_while_teaching_is_not_learned_and_the_robot_says_so(run_session):
    s = run_session("""
human: I will teach you how to pick up the spoon.
human: Grasp the spoon.
human: That is how you pick up the spoon.
""")
    assert "the spoon is out of my reach" in s.replies[1]
    assert s.replies[2] == "I did not add that step to pick up."
    assert s.replies[3].startswith("You have not shown me any steps yet, so I have not learned how to pick up.")
    assert "pickUp" not in {a["name"] for a in s.state["actions"]}


def test_pronouns_follow_the_object_across_utterances(run_session):
    s = run_session("""
human: Find the cup.
human: Grasp it.
human: Move it up.
""")
    goals = [g["goal"] for g in s.state["goals"]]
    ref = goals[0].split(",")[1].rstrip(")")
    assert goals == [f"findObject(self,{ref})", f"graspObject(self,{ref})", f"moveObject(self,{ref},up)"]
    assert "holding(self,cup)" in s.state["facts"]


def test_an_unknown_word_gets_a_clear_reply_and_the_engine_goes_on(run_session):
    s = run_session("""
human: the of zibble wop
human: Grasp the cup.
""")
    assert s.replies[0] == "I did not understand 'zibble', 'wop'."  # 'of' is a function word, never unknown
    assert s.replies[1] == "Ok."


def test_a_later_session_starts_with_what_an_earlier_one_learned(run_session):
    taught = run_session(TEACH_PASS)
    s = run_session("human: Pass me the plate\n@human graspObject plate\n", knowledge=taught.log)
    assert s.replies == ["Ok."]
    assert s.state["goals"][-1]["status"] == "succeeded"
    assert {a["name"] for a in s.state["actions"]} == {"pass", "pickUp"}
    assert s.replays_exactly()


def test_with_two_knives_in_view_the_robot_asks_which_and_the_answer_settles_it(tmp_path):
    from adapters.session_script import parse_script
    from engine.cli import session
    from engine.settings import Settings
    from tests.goals.conftest import Session

    outcome = session.run_local("tests/scenes/two_knives.toml", parse_script("""
human: Grasp the knife.
human: the one on the right
"""), tmp_path / "j", Settings(), physics=False)
    s = Session(outcome)
    # the knives differ in colour, so the question names the colours; the side still answers it
    assert s.replies == ["Which knife do you mean, the black one or the silver one?", "Ok."]
    assert "holding(self,knife_2)" in s.state["facts"] and "holding(self,knife)" not in s.state["facts"]
    assert [e.record.status for e in s.events("references_resolved")] == ["ambiguous", "resolved"]
    assert s.replays_exactly()
