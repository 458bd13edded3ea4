"""Placing (issue 17, point 5): the point chosen with the relation models and Nelder-Mead, the
placement_chosen event, placeObject asked of the world, learning with two object parameters,
"it" after a placement, and a journal of such a session replaying as it was decided."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings, strategies as st

from adapters import tabletop
from adapters.tabletop import TabletopWorld
from common.points import name_of
from engine.goals import placing
from engine.transparency import relations as rel
from schemas.tasks import Relation

MODELS = rel.load_models()
HUMAN = placing.Body((0.95, -0.2, 0.25), (0.0, 0.0, 0.0), agent=True)
ROBOT = placing.Body(placing.ROBOT_SPOT, (0.0, 0.0, 0.0), agent=True, robot=True)


def _bodies(cup=(0.62, 0.05, 0.045), plate=(0.45, -0.12, 0.01)) -> dict[str, placing.Body]:
    return {"cup": placing.Body(cup, (0.06, 0.06, 0.09)), "plate": placing.Body(plate, (0.16, 0.06, 0.02)),
            "human": HUMAN, "self": ROBOT}


def _in_person_frame(p) -> tuple[float, float, float]:
    """Scene (x toward the person, y the robot's left) -> the person's table frame (right, away)."""
    return (p[1], -p[0], 0.0)


def test_on_lands_on_the_plates_xy_resting_on_it():
    choice = placing.choose("cup", placing.ON, "plate", _bodies(), "human")
    assert choice.position[:2] == (0.45, -0.12)
    assert choice.position[2] == pytest.approx(0.01 + 0.01 + 0.045)  # the plate's top plus half the cup
    assert choice.location == "plate" and choice.satisfied  # the world is asked to put it on the plate


@pytest.mark.parametrize("relation, model", [(placing.LEFT_OF, rel.LEFT_OF), (placing.RIGHT_OF, rel.RIGHT_OF),
                                             (placing.NEXT_TO, rel.NEXT_TO), (placing.IN_FRONT_OF, rel.BOTTOM_OF),
                                             (placing.BEHIND, rel.TOP_OF)])
def test_the_point_satisfies_the_relation_by_its_model_in_the_persons_frame(relation, model):
    bodies = _bodies()
    choice = placing.choose("cup", relation, "plate", bodies, "human")
    assert choice.satisfied
    positions = {"cup": _in_person_frame(choice.position), "plate": _in_person_frame(bodies["plate"].position)}
    assert rel.holds(MODELS, Relation(model, "cup", "plate"), positions)
    assert name_of(choice.position) == choice.location


def test_left_is_the_persons_left_unless_the_robot_is_the_viewer():
    bodies = _bodies()
    persons = placing.choose("cup", placing.LEFT_OF, "plate", bodies, "human")
    robots = placing.choose("cup", placing.LEFT_OF, "plate", bodies, "self")
    assert persons.position[1] < -0.12 < robots.position[1]  # the person faces the robot: sides mirror
    assert persons.side == "human" and robots.side == "self"
    assert "as you see it" in placing.announcement(lambda v: f"the {v}", "cup", "plate", persons, "self")
    assert "as I see it" in placing.announcement(lambda v: f"the {v}", "cup", "plate", robots, "self")


def test_in_front_of_is_toward_the_person_and_in_front_of_an_agent_is_from_its_own_side():
    bodies = _bodies()
    front = placing.choose("cup", placing.IN_FRONT_OF, "plate", bodies, "human")
    assert front.position[0] > bodies["plate"].position[0] + 0.05  # closer to the person (larger x)
    to_person = placing.choose("cup", placing.IN_FRONT_OF, "human", bodies, "human")
    assert 0.6 < to_person.position[0] < HUMAN.position[0] and to_person.satisfied
    assert np.hypot(*to_person.position[:2]) < 0.8  # pulled inside the robot's reach
    to_robot = placing.choose("cup", placing.IN_FRONT_OF, "self", bodies, "human")
    assert to_robot.position[0] > ROBOT.position[0] and abs(to_robot.position[1]) < 0.05


@pytest.mark.parametrize("relation", [placing.IN_FRONT_OF, "in_front_left_of", "in_front_right_of"])
def test_a_place_on_a_things_side_away_from_the_robot_is_as_near_it_as_the_relation_holds(relation):
    # a block near the robot's reach, as the handover scene's blue block: the model's mean is past it
    bodies = {**_bodies(), "plate": placing.Body((0.6, -0.3, 0.025), (0.05, 0.05, 0.05))}
    choice = placing.choose("cup", relation, "plate", bodies, "human")
    mean = np.asarray(placing.models().get(relation if relation in placing.DIAGONALS else "Bottom_Of").mean[:2])
    assert choice.position[0] - 0.6 < -mean[1] - 0.02  # nearer the robot than the model's mean (x toward the person)
    moved = {**bodies, "cup": bodies["cup"]._replace(position=choice.position)}
    assert all(placing.holds("cup", side, "plate", moved, "human") for side in placing.DIAGONALS.get(relation, (relation,)))
    behind = placing.choose("cup", placing.BEHIND, "plate", bodies, "human")
    assert behind.position[0] < 0.6 - 0.12  # toward the robot already: the model's own distance


def test_a_degree_word_scales_a_move_from_where_the_object_is():
    bodies = _bodies()
    full = placing.choose("cup", placing.LEFT_OF, "cup", bodies, "human", 1.0)
    half = placing.choose("cup", placing.LEFT_OF, "cup", bodies, "human", 0.5)
    start = np.array(bodies["cup"].position[:2])
    assert np.linalg.norm(np.array(half.position[:2]) - start) == pytest.approx(
        0.5 * np.linalg.norm(np.array(full.position[:2]) - start), abs=0.002)
    assert full.position[1] < start[1]  # the person's left is the robot's right (-y)


def test_next_to_keeps_clear_of_other_objects_and_of_the_reference_itself():
    bodies = _bodies()
    first = placing.choose("cup", placing.NEXT_TO, "plate", bodies, "human")
    blocker = placing.Body(first.position, (0.06, 0.06, 0.06))  # something where the first choice was
    crowded = {**bodies, "box": blocker}
    choice = placing.choose("cup", placing.NEXT_TO, "plate", crowded, "human")
    assert choice.satisfied and choice.position != first.position
    assert placing._has_room("cup", np.array(choice.position[:2]), crowded)
    # a knife 20 cm long coming from beyond the plate's end would lie across the plate: it goes beside it
    knife = {**bodies, "knife": placing.Body((0.75, -0.12, 0.01), (0.20, 0.024, 0.02))}
    beside = placing.choose("knife", placing.NEXT_TO, "plate", knife, "human")
    assert beside.satisfied and placing._has_room("knife", np.array(beside.position[:2]), knife)


@pytest.mark.parametrize("relation, reference, words", [
    (placing.ON, "cup", "itself"), (placing.ON, "human", "someone"), (placing.NEXT_TO, "cup", "itself"),
])
def test_impossible_placements_are_refused_in_words(relation, reference, words):
    reason = placing.choose("cup", relation, reference, _bodies(), "human")
    assert isinstance(reason, str) and words in reason and reason.startswith("I cannot")



# --- room for the robot's gripper (the world refuses a place where it would knock something) ---
def _blocks(red=(0.35, -0.32, 0.025), plate=(0.45, -0.12, 0.01)) -> dict[str, placing.Body]:
    """The handover table's blocks and plate: right of the red block, as the person sees it, is
    toward the plate, whose edge the gripper's finger would catch at the model's best point."""
    return {"red_block": placing.Body(red, (0.05, 0.05, 0.05)), "blue_block": placing.Body((0.60, -0.30, 0.025), (0.05, 0.05, 0.05)),
            "plate": placing.Body(plate, (0.16, 0.06, 0.02)), "human": HUMAN, "self": ROBOT}


def _world_accepts(world, obj: str, choice) -> bool:
    h = world.start("self", "placeObject", [obj, choice.location])
    world.step(tabletop.ACTION_STEPS)
    return world.result(h).ok


def test_a_point_where_the_gripper_would_knock_a_neighbour_gives_way_to_one_with_room():
    bodies = _blocks()
    spacious = {k: v for k, v in bodies.items() if k != "plate"}
    best = placing.choose("blue_block", placing.RIGHT_OF, "red_block", spacious, "human")
    assert not placing._has_room("blue_block", np.array(best.position[:2]), bodies)  # the plate is in the way
    choice = placing.choose("blue_block", placing.RIGHT_OF, "red_block", bodies, "human")
    assert choice.satisfied and choice.position != best.position
    assert placing._has_room("blue_block", np.array(choice.position[:2]), bodies)
    assert placing.choose("blue_block", placing.RIGHT_OF, "red_block", bodies, "human") == choice  # deterministic
    assert _world_accepts(TabletopWorld(tabletop.load_scene("handover")), "blue_block", choice)


def test_a_move_with_a_neighbour_in_the_way_ends_where_the_world_accepts_it():
    world = TabletopWorld(tabletop.load_scene("handover"))
    bodies = placing.bodies({o.id: o for o in world.objects()}, {a.id: a for a in world.agents()}, "self")
    choice = placing.choose("red_block", placing.RIGHT_OF, "red_block", bodies, "human")
    assert choice.satisfied and _world_accepts(world, "red_block", choice)


def test_no_room_anywhere_the_relation_holds_is_said_before_anything_is_asked():
    tray = placing.Body((0.35, -0.32, 0.005), (1.2, 1.2, 0.01))  # covers every point around the block
    bodies = {**_blocks(), "tray": tray}
    assert placing.choose("blue_block", placing.RIGHT_OF, "red_block", bodies, "human",
                          describe=lambda e: "the " + e.replace("_", " ")) == "There is no room to the right of the red block."
    assert placing.choose("red_block", placing.LEFT_OF, "red_block", bodies, "human",
                          describe=lambda e: "the " + e.replace("_", " ")) == "There is no room to move the red block to the left."


@settings(max_examples=60, deadline=None)
@given(st.floats(0.32, 0.75), st.floats(-0.45, 0.45))
def test_where_placing_sees_room_the_tabletop_world_finds_nothing_to_knock(x, y):
    world = TabletopWorld(tabletop.load_scene("handover"))
    bodies = placing.bodies({o.id: o for o in world.objects()}, {a.id: a for a in world.agents()}, "self")
    for obj in ("cup", "blue_block", "knife"):
        point = (round(x, 3), round(y, 3), bodies[obj].position[2])
        if placing._has_room(obj, np.array(point[:2]), bodies):
            reason = world._place_point("self", obj, name_of(point))
            assert not (isinstance(reason, str) and "knocking" in reason), (obj, point, reason)


_coordinate = st.floats(-0.4, 0.4, allow_nan=False).map(lambda v: round(v, 3))


@settings(max_examples=60, deadline=None)
@given(st.tuples(st.floats(0.3, 0.7), _coordinate), st.tuples(st.floats(0.3, 0.7), _coordinate),
       st.sampled_from([placing.LEFT_OF, placing.RIGHT_OF, placing.NEXT_TO, placing.IN_FRONT_OF, placing.BEHIND]),
       st.sampled_from(["human", "self"]))
def test_wherever_the_objects_are_the_point_chosen_satisfies_the_relation(cup, plate, relation, side):
    bodies = _bodies((cup[0], cup[1], 0.045), (plate[0], plate[1], 0.01))
    choice = placing.choose("cup", relation, "plate", bodies, side)
    assert choice.satisfied
    again = placing.choose("cup", relation, "plate", bodies, side)
    assert again == choice  # the same inputs choose the same point (replay)


# --- sessions on the kinematic handover table ---------------------------------------------
def _placements(s):
    return [e.record for e in s.events("placement_chosen")]


def _requests(s):
    return [(e.record.name, e.record.args) for e in s.events("action_requested")]


def test_put_the_cup_on_the_plate_asks_for_place_object_on_the_plate_and_replays(run_session):
    s = run_session("human: Put the cup on the plate.\n")
    assert s.result.completed, s.result.problem
    (chosen,) = _placements(s)
    assert (chosen.object, chosen.relation, chosen.reference, chosen.satisfied) == ("cup", "on", "plate", True)
    assert _requests(s) == [("placeObject", ("cup", "plate"))]
    assert s.replies == ["Ok."]
    assert s.state["objects"]["cup"]["position"][:2] == pytest.approx([0.45, -0.12], abs=1e-6)
    assert s.state["placements"][0]["relation"] == "on"  # folded into the state
    assert s.replays_exactly()


def test_a_side_is_said_and_a_moved_object_ends_where_the_model_puts_it(run_session):
    s = run_session("human: Put the knife to the left of the plate.\nhuman: Move the cup a bit closer to me.\n")
    assert s.result.completed, s.result.problem
    left, closer = _placements(s)
    assert left.side == "human" and left.satisfied and closer.scale == 0.5
    assert s.replies[0] == "I will put the knife to the left of the plate, as you see it."
    assert [name for name, _ in _requests(s)] == ["placeObject", "placeObject"]
    assert s.state["objects"]["knife"]["position"][1] < -0.12  # the person's left of the plate
    assert s.replays_exactly()


def test_it_after_carrying_the_knife_to_the_plate_is_the_knife(run_session):
    s = run_session("human: Carry the knife to the plate.\nhuman: Grab it.\n")
    assert s.result.completed, s.result.problem
    assert _requests(s)[-1] == ("graspObject", ("knife",))


def test_an_action_taught_with_two_objects_generalises_both(run_session):
    s = run_session("""
human: I will teach you how to tidy the cup on the plate.
human: Put the cup on the plate.
human: That is how you tidy the cup on the plate.
human: Tidy the knife on the red block.
""")
    assert s.result.completed, s.result.problem
    tidy = s.action("tidy")
    assert tidy["params"] == ["?actor", "?object", "?reference"]
    assert tidy["steps"] and "putObject(?object,on,?reference)" in tidy["script"]
    last = _placements(s)[-1]
    assert (last.object, last.reference) == ("knife", "red_block")
    assert _requests(s)[-1] == ("placeObject", ("knife", "red_block"))
    assert s.replays_exactly()


def test_an_action_taught_with_one_object_keeps_the_other_as_its_description(run_session):
    s = run_session("""
human: I will teach you how to clear the cup.
human: Put the cup next to the knife.
human: That is how you clear the cup.
human: Clear the red block.
""")
    assert s.result.completed, s.result.problem
    assert "putObject(?object,next_to,the_silver_knife)" in s.action("clear")["script"]
    last = _placements(s)[-1]
    assert (last.object, last.reference, last.relation) == ("red_block", "knife", "next_to")


def test_a_person_taught_as_me_is_whoever_asks_later(run_session):
    s = run_session("""
human: I will teach you how to serve the cup.
human: Put the cup in front of me.
human: That is how you serve the cup.
human: Serve the knife.
""")
    assert s.result.completed, s.result.problem
    last = _placements(s)[-1]
    assert (last.object, last.reference, last.relation) == ("knife", "human", "in_front_of")
    assert _requests(s)[-1][0] == "placeObject"


def test_a_placement_of_an_object_that_matches_nothing_is_answered_and_forgotten(run_session):
    s = run_session("human: Put the red cup on the plate.\nhuman: Put the cup on the plate.\n")
    assert s.result.completed, s.result.problem
    assert s.replies[0].startswith("I could not find a red cup")
    assert _requests(s) == [("placeObject", ("cup", "plate"))]


_events = st.builds(
    lambda goal, rel_, x: placing.events.PlacementChosen(cause=goal, goal_id=goal, object="cup", reference="plate",
                                                         relation=rel_, position=(x, 0.0, 0.0), satisfied=True),
    st.integers(1, 10_000), st.sampled_from(placing.RELATIONS), st.floats(-1, 1, allow_nan=False))


@settings(max_examples=50, deadline=None)
@given(st.lists(_events, max_size=150))
def test_the_placements_fold_keeps_the_newest_in_order(chosen):
    from engine.goals import projection

    value = projection.PLACEMENTS.initial()
    for e in chosen:
        value = projection.PLACEMENTS.folds[placing.events.PlacementChosen](value, e.cause, 0, e)
    assert value.chosen == tuple(chosen[-projection.PLACEMENTS_KEPT:])
    view = projection.placements_view(value)["placements"]
    assert [p["relation"] for p in view] == [e.relation for e in chosen[-projection.PLACEMENTS_KEPT:]]


@pytest.mark.slow
def test_placing_in_the_physical_simulation(run_session):
    s = run_session("human: Put the cup on the plate.\nhuman: Move the knife a bit to the left.\n", physics=True)
    assert s.result.completed, s.result.problem
    assert s.replies == ["Ok.", "I will move the knife a bit to the left, as you see it.", "Ok."]
    cup = s.state["objects"]["cup"]["position"]
    assert cup[:2] == pytest.approx([0.45, -0.12], abs=0.03) and cup[2] > 0.05  # resting on the plate
    assert s.state["objects"]["knife"]["position"][1] < 0.2 - 0.04  # the person's left: toward -y
    assert s.replays_exactly()


def test_a_held_object_moved_a_bit_stays_a_primitive_move_with_its_degree(run_session):
    s = run_session("human: Grab the knife.\nhuman: Move it a bit to the left.\n")
    assert s.result.completed, s.result.problem
    assert _requests(s) == [("graspObject", ("knife",)), ("moveObject", ("knife", "left_a_bit"))]
    assert not _placements(s)


def test_an_action_with_two_objects_loaded_into_another_session_runs_there(run_session):
    taught = run_session("""
human: I will teach you how to tidy the cup on the plate.
human: Put the cup on the plate.
human: That is how you tidy the cup on the plate.
""")
    s = run_session("human: Tidy the knife on the blue block.\n", knowledge=taught.log)
    assert s.result.completed, s.result.problem
    assert _requests(s) == [("placeObject", ("knife", "blue_block"))]
    assert s.replays_exactly()
