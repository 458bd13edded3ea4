"""The robot has one hand in both worlds, and the SAPIEN world and the kinematic tabletop agree
on who holds what: after a refused second grasp, after a place cancelled before or after its
grasp ("Wait!" while it carries the cup), and after each step of seeded sequences of grasps,
releases, places, handovers and cancelled places on the handover and cleanup scenes
(tests/sim/hands.py, vocabulary in tests/sim/hands_steps.toml)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from adapters.sim import World
from adapters.tabletop import TabletopWorld
from engine import world as beliefs
from common.term_syntax import parse_term
from engine.goals import hands as one_hand
from tests.nlu import corpus
from tests.sim import hands

VOCABULARIES = hands.vocabularies()
QUICK_SEEDS = (1, 2, 3)
MANY_SEEDS = range(4, 34)


def _both(scene: str, steps: tuple[hands.Step, ...]) -> tuple[list[hands.Outcome], list[hands.Outcome]]:
    v = VOCABULARIES[scene]
    return (hands.run_sapien(World.from_scene_file(scene), v, steps),
            hands.run_tabletop(TabletopWorld.from_scene_file(scene), v, steps))


def _assert_agree(scene: str, steps: tuple[hands.Step, ...]) -> None:
    sapien, kinematic = _both(scene, steps)
    for i, (step, a, b) in enumerate(zip(steps, sapien, kinematic)):
        assert a == b, f"{scene}, step {i} ({step}): SAPIEN {a} but the tabletop {b}; steps {[str(s) for s in steps]}"


def test_a_second_grasp_is_refused_in_both_worlds_with_the_same_reason():
    steps = (hands.Step("grasp", "self", "knife"), hands.Step("grasp", "self", "cup"))
    sapien, kinematic = _both("handover", steps)
    assert sapien == kinematic
    assert sapien[1] == hands.Outcome(((False, "I am already holding the knife"),), ("self:knife",))


def test_a_person_has_one_hand_in_both_worlds_too():
    steps = (hands.Step("grasp", "human", "spoon"), hands.Step("grasp", "human", "cup"),
             hands.Step("place", "human", "cup", "0.8,-0.1"))
    sapien, kinematic = _both("handover", steps)
    assert sapien == kinematic
    assert [o.results[0][1] for o in sapien[1:]] == ["I am already holding the spoon"] * 2


def test_a_person_does_not_place_what_the_robot_holds_in_either_world():
    steps = (hands.Step("grasp", "self", "knife"), hands.Step("place", "human", "knife", "0.8,-0.1"))
    sapien, kinematic = _both("handover", steps)
    assert sapien == kinematic
    assert sapien[1] == hands.Outcome(((False, "the knife is held"),), ("self:knife",))


@pytest.mark.parametrize("when, held", [("before", ()), ("after", ("self:cup",))])
def test_a_place_cancelled_while_carrying_leaves_the_object_in_the_gripper_in_both_worlds(when, held):
    steps = (hands.Step("cancel", "self", "cup", "0.45,0.0", when),)
    sapien, kinematic = _both("handover", steps)
    assert sapien == kinematic == [hands.Outcome(((True, ""),), held)]


def test_a_place_cancelled_after_its_grasp_can_be_finished_by_another_place():
    steps = (hands.Step("cancel", "self", "cup", "0.45,0.0", "after"), hands.Step("grasp", "self", "knife"),
             hands.Step("place", "self", "cup", "0.45,0.0"), hands.Step("grasp", "self", "knife"))
    sapien, kinematic = _both("handover", steps)
    assert sapien == kinematic
    assert [o.held for o in sapien] == [("self:cup",), ("self:cup",), (), ("self:knife",)]


@pytest.mark.parametrize("scene", sorted(VOCABULARIES))
@pytest.mark.parametrize("seed", QUICK_SEEDS)
def test_both_worlds_agree_step_by_step_on_a_few_seeded_sequences(scene, seed):
    _assert_agree(scene, hands.sequence(VOCABULARIES[scene], seed, 8))


@pytest.mark.slow
@pytest.mark.parametrize("scene", sorted(VOCABULARIES))
def test_both_worlds_agree_step_by_step_on_many_seeded_sequences(scene):
    for seed in MANY_SEEDS:
        _assert_agree(scene, hands.sequence(VOCABULARIES[scene], seed, 10))


def test_the_sequences_draw_every_kind_of_step_and_both_outcomes():
    drawn = [s for scene in sorted(VOCABULARIES) for seed in QUICK_SEEDS + tuple(MANY_SEEDS)
             for s in hands.sequence(VOCABULARIES[scene], seed, 10)]
    assert {(s.kind, s.when) for s in drawn} >= {("grasp", ""), ("release", ""), ("place", ""), ("give", ""),
                                                ("cancel", "before"), ("cancel", "after")}
    v = VOCABULARIES["handover"]
    outcomes = [o for seed in QUICK_SEEDS + tuple(MANY_SEEDS) for o in
                hands.run_tabletop(TabletopWorld.from_scene_file("handover"), v, hands.sequence(v, seed, 10))]
    reasons = {r for o in outcomes for ok, r in o.results if not ok}
    assert any(ok for o in outcomes for ok, _ in o.results) and "I am already holding the knife" in reasons
    assert any(o.held == ("human:cup",) for o in outcomes)  # a handover went through


def test_the_same_seed_draws_the_same_sequence():
    v = VOCABULARIES["handover"]
    assert hands.sequence(v, 5, 10) == hands.sequence(v, 5, 10) != hands.sequence(v, 6, 10)


# --- the engine believes what the world reports ----------------------------------------------
def _placing(table: corpus.Table, text: str) -> None:
    """Say text and run until the world has started the robot's place (not stepped yet)."""
    table.say(text)
    for _ in range(corpus.MAX_PERIODS):
        if any(name == "placeObject" for name, _ in table.requested()):
            break
        table.sim.period()
    assert table.sim.settled() is not None  # takes the request: the place starts


def test_after_wait_while_carrying_the_robot_says_it_holds_the_cup_and_puts_it_down_for_a_second_grasp():
    table = corpus.Table()
    _placing(table, "Put the cup on the plate.")
    table.sim.world.step(hands.tabletop.PLACE_GRASPED_STEPS)  # it has grasped the cup, and carries it
    table.line("Wait!")
    table.sim.period()  # the world goes on ticking, and reports what it holds
    assert beliefs.held_by(table.engine.state[beliefs.NAME], "self") == ("cup",)
    mark = len(table.journal.entries)
    table.line("What are you holding?")
    table.line("Grab the knife.")
    assert table.said(mark) == ["I am holding the blue cup.", "I will put the cup down first.", "Ok."]
    assert table.replays()


def test_after_wait_before_the_grasp_the_robot_holds_nothing():
    table = corpus.Table()
    _placing(table, "Put the cup on the plate.")
    table.line("Wait!")
    table.sim.period()
    assert beliefs.held_by(table.engine.state[beliefs.NAME], "self") == ()
    mark = len(table.journal.entries)
    table.line("Grab the knife.")
    assert table.said(mark) == ["Ok."]


# --- the engine's rule for one utterance -----------------------------------------------------
_OBJECTS = ("knife", "cup", "plate")
_GOAL = st.one_of(
    st.builds("graspObject(self,{})".format, st.sampled_from(_OBJECTS)),
    st.builds("releaseObject(self,{})".format, st.sampled_from(_OBJECTS)),
    st.builds("placeObject(self,{},plate)".format, st.sampled_from(_OBJECTS)),
    st.builds("moveObject(self,{},up)".format, st.sampled_from(_OBJECTS)),
    st.builds("graspObject(human,{})".format, st.sampled_from(_OBJECTS)),
    st.just("look(self,up)"), st.just("pickUp(self,cup)"),
)


def _declared(goals: list[str]) -> one_hand.SecondHold | None:
    """The rule said another way: a grasp of B whose last earlier grasp (of A, not B) was not
    followed by a let-go of A or a learned action (which may let go) before it."""
    def obj(goal: str) -> str:
        return goal.split(",")[1].rstrip(")")

    for j, goal in enumerate(goals):
        if not goal.startswith("graspObject(self,"):
            continue
        earlier = [i for i in range(j) if goals[i].startswith("graspObject(self,")]
        if not earlier or obj(goals[earlier[-1]]) == obj(goal):
            continue
        held = obj(goals[earlier[-1]])
        between = goals[earlier[-1] + 1:j]
        if not any(g.startswith("pickUp(") or (g.startswith(("releaseObject(self,", "placeObject(self,")) and obj(g) == held)
                   for g in between):
            return one_hand.SecondHold(held, obj(goal))
    return None


@settings(max_examples=300, deadline=None)
@given(st.lists(_GOAL, max_size=8))
def test_a_second_hold_is_a_grasp_of_another_object_before_the_first_is_let_go(goals):
    assert one_hand.second_hold([parse_term(g) for g in goals], "self") == _declared(goals)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.sampled_from(_OBJECTS), min_size=1, max_size=6), st.sampled_from(("releaseObject", "placeObject")))
def test_letting_go_before_each_grasp_is_never_refused(objects, let_go):
    goals = []
    for held in objects[:-1]:
        goals += [f"graspObject(self,{held})", "look(self,up)", f"{let_go}(self,{held}" + (",plate)" if let_go == "placeObject" else ")")]
    goals.append(f"graspObject(self,{objects[-1]})")
    assert one_hand.second_hold([parse_term(g) for g in goals], "self") is None
