"""The kinematic tabletop's actions take simulated time and change the world as they end, so a
cancelled action leaves the world as it was at the cancel (a grasp not completed holds nothing),
as the SAPIEN arm that stops holds nothing."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from adapters import tabletop
from adapters.tabletop import TabletopWorld

SPEC = tabletop.load_scene("handover")


def _position(w: TabletopWorld, obj: str) -> tuple[float, ...]:
    return next(o.pose[:3] for o in w.objects() if o.id == obj)


def _grasped(w: TabletopWorld, actor: str, obj: str) -> None:
    h = w.start(actor, "graspObject", [obj])
    w.step(tabletop.ACTION_STEPS)
    assert w.result(h).ok


def test_a_grasp_holds_only_once_it_ends():
    w = TabletopWorld(SPEC)
    h = w.start("self", "graspObject", ["red_block"])
    w.step(tabletop.ACTION_STEPS - 1)
    assert w.result(h) is None and not w.observe("holding", ["self", "red_block"])
    w.step()
    assert w.result(h).ok and w.observe("holding", ["self", "red_block"])


def test_a_cancelled_grasp_holds_nothing():
    w = TabletopWorld(SPEC)
    h = w.start("self", "graspObject", ["red_block"])
    w.step()
    w.cancel(h)
    assert w.result(h).reason == "cancelled"
    w.step(10 * tabletop.ACTION_STEPS)
    assert w.result(h).reason == "cancelled"
    assert not w.observe("holding", ["self", "red_block"])
    assert [a.pose for a in w.agents()] == [a.pose for a in TabletopWorld(SPEC).agents()]  # the hand never went


def test_a_cancelled_move_leaves_the_object_where_it_was():
    w = TabletopWorld(SPEC)
    _grasped(w, "self", "red_block")
    before = _position(w, "red_block")
    h = w.start("self", "moveObject", ["red_block", "up"])
    w.cancel(h)
    w.step(10 * tabletop.ACTION_STEPS)
    assert _position(w, "red_block") == before and w.observe("holding", ["self", "red_block"])


def test_a_cancelled_place_leaves_the_object_where_it_was():
    w = TabletopWorld(SPEC)
    before = _position(w, "cup")
    h = w.start("self", "placeObject", ["cup", "0.45,0.0"])
    w.step()
    w.cancel(h)
    w.step(10 * tabletop.ACTION_STEPS)
    assert w.result(h).reason == "cancelled" and _position(w, "cup") == before


def test_a_finished_action_is_not_undone_by_a_late_cancel():
    w = TabletopWorld(SPEC)
    h = w.start("self", "graspObject", ["red_block"])
    w.step(tabletop.ACTION_STEPS)
    w.cancel(h)
    assert w.result(h).ok and w.observe("holding", ["self", "red_block"])


def test_actions_ending_together_take_effect_in_the_order_they_started():
    w = TabletopWorld(SPEC)
    grasp = w.start("self", "graspObject", ["red_block"])
    place = w.start("self", "placeObject", ["cup", "0.45,0.0"])
    w.step(tabletop.ACTION_STEPS)
    assert w.result(grasp).ok
    assert w.result(place).reason == "I am already holding the red block"


def test_an_unknown_handle_says_so():
    assert TabletopWorld(SPEC).result(7).reason == "unknown action 7"


_OBJECTS = ("red_block", "cup", "spoon", "knife")
_ACTION = st.one_of(
    st.tuples(st.sampled_from(("self", "human")), st.just("graspObject"), st.tuples(st.sampled_from(_OBJECTS))),
    st.tuples(st.sampled_from(("self", "human")), st.just("releaseObject"), st.tuples(st.sampled_from(_OBJECTS))),
    st.tuples(st.just("self"), st.just("moveObject"), st.tuples(st.sampled_from(_OBJECTS), st.sampled_from(("up", "left")))),
    st.tuples(st.just("self"), st.just("placeObject"), st.tuples(st.sampled_from(_OBJECTS), st.sampled_from(("0.45,0.0", "plate")))),
)


def _seen(w: TabletopWorld) -> tuple:
    held = tuple(w.observe("holding", [a, o]) for a in ("self", "human") for o in _OBJECTS)
    return tuple(w.objects()), tuple(w.agents()), held


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(_ACTION, st.booleans(), st.integers(0, tabletop.ACTION_STEPS + 1)), max_size=8))
def test_a_cancelled_action_is_as_if_it_never_started(turns):
    """Each turn starts an action, perhaps cancels it before it ends, then steps a while: the world
    is the one where only the actions not cancelled ran, and they ended alike."""
    with_cancels, without = TabletopWorld(SPEC), TabletopWorld(SPEC)
    ran: list[tuple[int, int]] = []
    for (actor, primitive, args), cancelled, steps in turns:
        h = with_cancels.start(actor, primitive, list(args))
        if cancelled:
            with_cancels.cancel(h)
        else:
            ran.append((h, without.start(actor, primitive, list(args))))
        with_cancels.step(steps)
        without.step(steps)
    with_cancels.step(tabletop.ACTION_STEPS)
    without.step(tabletop.ACTION_STEPS)
    assert _seen(with_cancels) == _seen(without)
    assert [with_cancels.result(a) for a, _ in ran] == [without.result(b) for _, b in ran]
