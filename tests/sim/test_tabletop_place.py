"""The kinematic tabletop places as the SAPIEN world does: the robot only where its scene
says `places = true`, on the table or on another object, within its reach."""

import math

from hypothesis import given, settings
from hypothesis import strategies as st

from adapters import tabletop
from adapters.sim import support
from adapters.tabletop import TabletopWorld

SPEC = tabletop.load_scene("handover")
ROBOT = next(a for a in SPEC.agents if a.id == "self")


def _place(w: TabletopWorld, actor: str, obj: str, location: str):
    h = w.start(actor, "placeObject", [obj, location])
    w.step(tabletop.ACTION_STEPS)
    return w.result(h)


def _position(w: TabletopWorld, obj: str) -> tuple[float, float, float]:
    return next(o.pose[:3] for o in w.objects() if o.id == obj)


REASONS = ("there is no table there", "I cannot reach that place")


@settings(max_examples=80, deadline=None)
@given(x=st.floats(-0.4, 1.6), y=st.floats(-1.0, 1.0))
def test_the_robot_places_the_cup_wherever_it_reaches_on_the_table_with_room(x, y):
    w = TabletopWorld(SPEC)
    before = {o.id: o.pose for o in w.objects()}
    r = _place(w, "self", "cup", f"{x},{y}")
    if r.ok:
        assert _position(w, "cup")[:2] == (round(x, 6), round(y, 6))
        assert not w.observe("holding", ["self", "cup"])
        assert {o.id: o.pose for o in w.objects() if o.id != "cup"} == {k: v for k, v in before.items() if k != "cup"}
        return
    assert r.reason in REASONS or r.reason.startswith("I cannot put the cup there without knocking the ")
    assert {o.id: o.pose for o in w.objects()} == before
    far_from_all = all(math.dist((x, y), o.pose[:2]) > 0.2 for o in w.objects() if o.id != "cup")
    if far_from_all:  # with room around it, only the table and the reach can stop it
        on_table = SPEC.support_top(x, y) > -math.inf
        assert r.reason == ("I cannot reach that place" if on_table else "there is no table there")
        assert not (on_table and support.reaches_place(ROBOT, (x, y, 0.045)))


def test_a_place_without_room_for_the_object_or_the_gripper_is_refused():
    w = TabletopWorld(SPEC)
    assert _place(w, "self", "knife", "0.62,0.12").reason == "I cannot put the knife there without knocking the cup"
    assert _place(w, "self", "knife", "0.30,-0.30").reason == "I cannot put the knife there without knocking the red block"
    assert _place(w, "self", "cup", "0.45,-0.16").reason == "I cannot put the cup there without knocking the plate"
    assert _place(w, "self", "red_block", "0.60,-0.23").ok  # a 2 cm gap: fingers close the other way


def test_the_robot_puts_the_cup_on_the_plate_and_holds_nothing_after():
    w = TabletopWorld(SPEC)
    assert _place(w, "self", "cup", "plate").ok
    plate = _position(w, "plate")
    assert _position(w, "cup") == (plate[0], plate[1], round(0.02 + 0.045, 6))
    assert not w.observe("holding", ["self", "cup"])
    h = w.start("self", "graspObject", ["red_block"])
    w.step(tabletop.ACTION_STEPS)
    assert w.result(h).ok
    assert _place(w, "self", "red_block", "0.5,-0.2").ok
    assert _position(w, "red_block") == (0.5, -0.2, 0.025)


def test_refusals_match_the_sapien_world():
    w = TabletopWorld(SPEC)
    assert _place(w, "self", "cup", "1.2,0.0").reason == "I cannot reach that place"
    assert _place(w, "self", "cup", "0.1,0.0").reason == "I cannot reach that place"  # over its own base
    assert _place(w, "self", "cup", "-0.1,0.4").reason == "I cannot reach that place"  # behind it
    assert _place(w, "self", "cup", "spoon").reason == "the spoon is out of my reach"
    assert _place(w, "self", "spoon", "0.5,0.0").reason == "the spoon is out of my reach"
    assert _place(w, "self", "cup", "3,3").reason == "there is no table there"
    assert _place(w, "self", "cup", "cup").reason == "I cannot put the cup on itself"
    assert _place(w, "self", "mug", "0.5,0.0").reason == "unknown object mug"
    w.start("self", "graspObject", ["red_block"])
    assert _place(w, "self", "cup", "0.45,0.0").reason == "I am already holding the red block"
    w = TabletopWorld(SPEC)
    w.start("human", "graspObject", ["spoon"])
    assert _place(w, "self", "spoon", "0.5,0.0").reason == "I cannot put the spoon down while you are holding it"
    assert w.observe("places", ["self"]) and w.observe("places", ["human"])


def test_the_robot_asks_a_person_in_the_seed_002_scenes():
    for scene in ("cleanup", "door"):
        w = TabletopWorld.from_scene_file(scene)
        obj = w.objects()[0].id
        assert _place(w, "self", obj, "0,0").reason == "I ask a person to place objects"
        assert not w.observe("places", ["self"])


def test_the_robot_puts_the_cup_where_the_person_pointed():
    w = TabletopWorld(SPEC)
    w.start("human", "pointTo", ["xyz_0.500_m0.200_0.000"])
    assert _place(w, "self", "cup", "pointed").ok
    assert _position(w, "cup") == (0.5, -0.2, 0.045)
