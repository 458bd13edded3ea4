import msgspec
import numpy as np
import pytest

from engine.transparency import beliefs as bel
from engine.transparency import clarify, learning, relations as rel
from studies.tasks import spec as world
from studies.transparency.experiment import task_beliefs
from engine.transparency.relations import Relation

MODELS = rel.load_models()
SPEC = world.load_task("cleanup")


def _moved(positions, obj, xy):
    out = dict(positions)
    out[obj] = (xy[0], xy[1], positions[obj][2])
    return out


def _demonstrate(state, positions, first=True):
    """Yellow block to the right of the yellow arch, blue keystone to the right of the blue block."""
    start = task_beliefs(SPEC, positions)
    state = learning.start_task(state, "cleanup", start) if first else learning.show_again(state, start)
    for obj, near in (("yellow_block", "yellow_arch"), ("blue_keystone", "blue_block")):
        state = learning.begin_move(state, task_beliefs(SPEC, positions))
        nx, ny, _ = positions[near]
        positions = _moved(positions, obj, (nx + 0.1, ny))
        state, seen = learning.end_move(state, task_beliefs(SPEC, positions), MODELS)
        assert seen.object == obj
        assert Relation("Next_To", obj, near) in seen.objectives
    return learning.end_demonstration(state, task_beliefs(SPEC, positions), MODELS), positions


def test_a_demonstration_learns_each_move_and_its_changed_relations():
    state, _ = _demonstrate(learning.LearningState(), SPEC.initial_positions())
    goal = learning.learned_goal(state)
    assert Relation("Next_To", "yellow_block", "yellow_arch") in goal
    assert Relation("Top_Of", "blue_keystone", "yellow_arch") in goal  # too specific, as in chapter 2.2
    assert learning.plan(state).constraints == (("yellow_block", "blue_keystone"),)


def test_the_object_of_attention_is_the_one_that_changed_most():
    p = SPEC.initial_positions()
    state = learning.begin_move(learning.start_task(learning.LearningState(), "cleanup", task_beliefs(SPEC, p)), task_beliefs(SPEC, p))
    bumped = _moved(_moved(p, "yellow_block", (-0.05, -0.05)), "blue_block", (-0.27, 0.15))
    state, seen = learning.end_move(state, task_beliefs(SPEC, bumped), MODELS)
    assert seen.object == "yellow_block" and seen.moved == ("blue_block", "yellow_block")


def test_another_demonstration_drops_what_was_not_consistent():
    state, _ = _demonstrate(learning.LearningState(), SPEC.initial_positions())
    second = _moved(SPEC.initial_positions(), "yellow_arch", (-0.6, -0.05))  # the arch elsewhere this time
    second = _moved(second, "blue_block", (0.0, 0.4))
    state, _ = _demonstrate(state, second, first=False)
    goal = learning.learned_goal(state)
    assert Relation("Next_To", "yellow_block", "yellow_arch") in goal
    assert Relation("Top_Of", "blue_keystone", "yellow_arch") not in goal


def _executing(seed=3):
    state, _ = _demonstrate(learning.LearningState(), SPEC.initial_positions())
    state = learning.start_execution(state, seed=seed)
    while learning.current_action(state).object != "blue_keystone":
        state = learning.apply_clarification(state, clarify.MoveOn())
    return learning.apply_clarification(state, clarify.DidThat())


def test_forget_removes_every_objective_with_the_object():
    state = learning.apply_clarification(_executing(), clarify.Forget("yellow_arch"))
    objectives = learning.current_action(state).objectives
    assert objectives and all("yellow_arch" not in (r.a, r.b) for r in objectives)
    assert all("yellow_arch" not in (r.a, r.b) for r in learning.plan(state).action("blue_keystone").objectives)
    # the other action is untouched
    assert Relation("Next_To", "yellow_block", "yellow_arch") in learning.learned_goal(state)


def test_only_consider_keeps_only_objectives_with_the_object():
    state = learning.apply_clarification(_executing(), clarify.OnlyConsider("blue_block"))
    objectives = learning.current_action(state).objectives
    assert objectives and all("blue_block" in (r.a, r.b) for r in objectives)


def test_also_consider_adds_the_relation_said():
    extra = Relation("Bottom_Of", "blue_keystone", "blue_block")
    state = learning.apply_clarification(_executing(), clarify.AlsoConsider(extra))
    assert extra in learning.current_action(state).objectives


def test_lets_move_on_steps_through_the_plan_to_the_end():
    state = _executing()
    state = learning.apply_clarification(state, clarify.MoveOn())
    assert learning.current_action(state) is None and state.mode == learning.IDLE


def test_the_robot_says_at_most_five_sampled_objectives():
    state = _executing()
    text = learning.explain_current(state, seed=1, names=SPEC.names())
    assert text.startswith("I believe the objective is for ")
    assert text == learning.explain_current(state, seed=1, names=SPEC.names())
    many = tuple(Relation("Next_To", "a", f"o{i}") for i in range(9))
    said = clarify.sample_objectives(many, np.random.default_rng(0))
    assert len(said) == 5 and len(set(said)) == 5 and set(said) <= set(many)


def test_explain_goal_makes_the_thesis_sentence():
    goal = (Relation("Next_To", "blue_block", "blue_keystone"), Relation("Next_To", "yellow_arch", "yellow_block"))
    assert clarify.explain_goal(goal) == (
        "I believe the objective is for the blue block to be next to the blue keystone"
        " and the yellow arch to be next to the yellow block."
    )
    assert "tag 17" in clarify.explain_goal((Relation("Left_Of", "panel", "tag_17"),))


def test_commands_out_of_turn_are_rejected():
    with pytest.raises(learning.InvalidTransition):
        learning.begin_move(learning.LearningState(), task_beliefs(SPEC, SPEC.initial_positions()))
    with pytest.raises(learning.InvalidTransition):
        learning.apply_clarification(learning.LearningState(), clarify.MoveOn())


def test_the_state_is_a_plain_value_that_round_trips():
    state = learning.apply_clarification(_executing(), clarify.Forget("yellow_arch"))
    data = msgspec.json.encode(state)
    again = msgspec.json.decode(data, type=learning.LearningState)
    assert again == state and msgspec.json.encode(again) == data
    edits = msgspec.json.decode(msgspec.json.encode(clarify.Forget("x")), type=clarify.Clarification)
    assert edits == clarify.Forget("x")


def test_percepts_merge_into_beliefs_by_id():
    b = bel.merge(bel.Beliefs(), [bel.Percept("tag_5", type="tag", position=(0.1, 0.2, 0.0))])
    b = bel.merge(b, [bel.Percept("tag_5", position=(0.3, 0.2, 0.0), time=2.0),
                      bel.Percept("blue_block", type="block", colour="blue", shape="block")])
    assert b.ids == ("blue_block", "tag_5")
    assert b.get("tag_5").position == (0.3, 0.2, 0.0) and b.get("tag_5").type == "tag"
    assert b.get("blue_block").label == "the blue block" and b.get("tag_5").label == "tag 5"
