"""Noun phrases modified by what a thing is not, how it compares with another, several modifiers
joined by 'and', and positions in a layout (issue 27.3/27.4, the reference family): resolved on
a layout of boxes, bowls and balls of different sizes with the agents placed as placing takes
them. Phrasings written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState
from schemas.terms import Predicate

ROBOT = (0.2, 0.0, 0.0)  # placing's spot in front of the robot's base
PERSON = (1.0, 0.0, 0.25)  # a hand across the table, looking back along -x
# (id, type, colour, position, size); the robot's left is +y, the far side of the table +x.
LAYOUT = [("box_near_left", "box", "green", (0.4, 0.2, 0.03), (0.06, 0.06, 0.06)),
          ("box_near_right", "box", "yellow", (0.4, -0.25, 0.04), (0.08, 0.08, 0.08)),
          ("box_far_left", "box", "green", (0.7, 0.25, 0.02), (0.04, 0.04, 0.04)),
          ("box_far_right", "box", "yellow", (0.7, -0.2, 0.05), (0.1, 0.1, 0.1)),
          ("bowl", "bowl", "white", (0.55, 0.0, 0.025), (0.12, 0.12, 0.05), "self"),
          ("ball", "ball", "orange", (0.4, 0.2, 0.08), (0.04, 0.04, 0.04))]  # on the near left box


def _state(objects=LAYOUT) -> ReferenceState:
    state = observe_objects(ReferenceState(), objects)
    return observe_agents(state, [("self", ROBOT), ("human", PERSON)])


def _resolved(text: str, state: ReferenceState | None = None):
    r = parse(text, "human")
    assert r.ok, f"{text!r}: {r.error}"
    return resolve(state or _state(), r.semantics, "human")


def _picked(text: str, state: ReferenceState | None = None) -> str:
    """The percept the command's object resolves to."""
    state, res = _resolved(text, state)
    assert res.status == "resolved", f"{text!r}: {res.status} {res.question or res.reason}"
    core = res.semantics.args[2]
    first = core.args[1] if isinstance(core, Predicate) else core
    return {e.ref_id: e.percept for e in state.entities}[str(first)]


@pytest.mark.parametrize("text, expected", [
    ("point at the box that is green and closest to you", "box_near_left"),  # a property said in a relative
    ("point at the box which is yellow and furthest from you", "box_far_right"),
    ("point at the box which is not green and closest to you", "box_near_right"),
    ("point at the box that isn't yellow and furthest to the left", "box_far_left"),
    ("point at the orange thing which is not a box", "ball"),
    ("point at the box not in your hand closest to me", "box_far_right"),
    ("point at the thing that is not a box and not in your hand", "ball"),
    ("point at the box that is not under the ball and nearest to you", "box_near_right"),
])
def test_a_negated_relative_keeps_what_is_not_so(text, expected):
    assert _picked(text) == expected


def test_what_is_not_so_of_several_still_asks_which():
    _, res = _resolved("point at the box which is not green")
    assert res.status == "ambiguous" and "box" in res.question


@pytest.mark.parametrize("text, expected", [
    ("point at the box bigger than the bowl", "box_far_right"),
    ("point at the box that is taller than the bowl and closest to you", "box_near_left"),
    ("point at the box further from you than the bowl and closest to me", "box_far_right"),
    ("point at the green box that is furthest from you and smaller than the bowl", "box_far_left"),
    ("point at the yellow box which is shorter than the tallest box", "box_near_right"),
    ("point at the green box wider than the green box furthest from you", "box_near_left"),
])
def test_a_comparative_compares_with_the_thing_it_names(text, expected):
    assert _picked(text) == expected


def test_a_comparative_that_nothing_fits_says_so():
    _, res = _resolved("point at the ball bigger than the bowl")
    assert res.status == "resolved" and "bigger than the bowl" in res.reason  # the only ball, and said so


def test_an_indefinite_in_a_command_takes_any_that_fits():
    assert _picked("point at a box which is taller than the bowl") in {"box_near_left", "box_near_right", "box_far_right"}


@pytest.mark.parametrize("text, expected", [
    ("point at the box closest to you and furthest to the right", "box_near_right"),
    ("point at the box that is furthest from me and furthest to your left", "box_near_left"),
    ("point at the box which is left of the bowl and behind the bowl", "box_near_right"),  # the person's view
    ("point at the box that is yellow but not closest to you", "box_far_right"),
    ("point at the box that has the bowl to its left and the ball on it", "box_near_left"),
])
def test_two_modifiers_joined_by_and_both_hold(text, expected):
    assert _picked(text) == expected


def test_an_and_between_two_commands_still_makes_two():
    r = parse("point at the bowl and look at the ball", "human")
    assert r.ok and len(r.parts) == 2


sizes = st.floats(0.02, 0.12).map(lambda v: round(v, 3))


@given(st.lists(sizes, min_size=2, max_size=5, unique=True), sizes)
@settings(max_examples=40, deadline=None)
def test_taller_than_keeps_exactly_the_taller_ones(heights, bowl_height):
    boxes = [(f"box{i}", "box", "green", (0.4 + 0.1 * i, 0.0, h / 2), (0.05, 0.05, h)) for i, h in enumerate(heights)]
    bowl = ("bowl", "bowl", "white", (0.3, 0.3, bowl_height / 2), (0.1, 0.1, bowl_height))
    state = _state(boxes + [bowl])
    taller = [b[0] for b in boxes if b[4][2] > bowl_height * 1.05]
    _, res = _resolved("point at the box taller than the bowl", state)
    if len(taller) == 1:
        assert _picked("point at the box taller than the bowl", state) == taller[0]
    elif taller:
        assert res.status == "ambiguous"
    else:
        assert "taller than the bowl" in res.question + res.reason  # none is: said, never another taken silently


# ---- positions in a layout: top and bottom, corners, rows (the robot's view, as "left" is) ----
GRID = [(f"ball_{row}{col}", "ball", colour, (0.35 + 0.15 * row, 0.3 - 0.2 * col, 0.02), (0.04, 0.04, 0.04))
        for row in range(3) for col, colour in enumerate(("orange", "white", "orange", "white"))]


@pytest.mark.parametrize("text, expected", [
    ("point at the top left ball", "ball_20"),  # the far side of the table, the robot's left
    ("point at the ball in the bottom right corner", "ball_03"),
    ("point at the ball at the upper right", "ball_23"),
    ("point at the lower left ball", "ball_00"),
    ("point at the white ball in the top right corner", "ball_23"),
    ("point at the ball on the far right, first row", "ball_03"),
    ("point at the orange ball in the back row on the left", "ball_20"),
    ("point at the white ball in the middle row closest to you", "ball_11"),
    ("point at the ball in the second row furthest to my left", "ball_13"),  # the person's left is the robot's right
    ("point at the orange ball in the front row and closest to the bowl", "ball_02"),
])
def test_a_position_in_the_layout_picks_that_one(text, expected):
    bowl = ("bowl", "bowl", "white", (0.3, -0.2, 0.025), (0.12, 0.12, 0.05))
    assert _picked(text, _state(GRID + [bowl])) == expected


def test_the_top_of_things_stacked_is_the_highest():
    stack = [("box_low", "box", "green", (0.5, 0.0, 0.02), (0.04, 0.04, 0.04)),
             ("box_high", "box", "yellow", (0.5, 0.0, 0.06), (0.04, 0.04, 0.04)),
             ("box_far", "box", "green", (0.8, 0.1, 0.02), (0.04, 0.04, 0.04))]
    assert _picked("point at the top box", _state(stack)) == "box_high"
    assert _picked("point at the lowest green box", _state(stack)) in {"box_low", "box_far"}


def test_a_corner_of_several_asks_which():
    _, res = _resolved("point at the corner ball", _state(GRID))
    assert res.status == "ambiguous"


def _rows_by_hand(xs: list[float], gap: float = 0.06) -> list[list[float]]:
    rows: list[list[float]] = []
    for x in sorted(xs):
        if not rows or x - rows[-1][-1] > gap:
            rows.append([])
        rows[-1].append(x)
    return rows


@given(st.lists(st.tuples(st.floats(0.3, 0.9), st.floats(-0.5, 0.5)), min_size=2, max_size=7, unique_by=lambda p: round(p[1], 2)))
@settings(max_examples=50, deadline=None)
def test_the_first_and_back_rows_hold_the_nearest_and_the_furthest(places):
    balls = [(f"ball{i}", "ball", "orange", (round(x, 2), round(y, 2), 0.02), (0.04, 0.04, 0.04))
             for i, (x, y) in enumerate(places)]
    rows = _rows_by_hand([b[3][0] for b in balls])
    for text, row in (("in the first row", rows[0]), ("in the back row", rows[-1])):
        rightmost = min((b for b in balls if b[3][0] in row), key=lambda b: b[3][1])  # the robot's right is -y
        assert _picked(f"point at the ball {text} furthest to the right", _state(balls)) == rightmost[0]


# ---- one of a group: "of the two boxes closest to me, the one ..." ----
@pytest.mark.parametrize("text, expected", [
    ("Of the two boxes closest to me, point at the one that is closest to you.", "box_far_right"),
    ("Out of the green boxes, point at the one furthest from you.", "box_far_left"),
    ("Among the yellow boxes, point at the smaller one.", "box_near_right"),
    ("point at the one nearest to me among the three boxes closest to you", "box_far_right"),
    ("Of the green boxes, point at the one closest to me.", "box_far_left"),
    ("point at the green one among the two boxes furthest from me", "box_near_left"),
])
def test_one_of_a_group_is_picked_among_the_group(text, expected):
    assert _picked(text) == expected


# ---- a relative with a verb of the past: what the robot did ----
from engine.nlu.references import observe_deeds  # noqa: E402

DEEDS = [("self", "pointTo", "box_far_left"), ("self", "graspObject", "bowl"), ("self", "moveObject", "bowl"),
         ("self", "pointTo", "ball")]


@pytest.mark.parametrize("text, expected", [
    ("point at the box that you pointed at", "box_far_left"),
    ("point at the thing you moved", "bowl"),
    ("point at the thing which you grabbed before", "bowl"),
    ("point at the orange thing you just pointed at", "ball"),
    ("point at the box which you pointed to earlier", "box_far_left"),
])
def test_a_relative_of_the_past_picks_what_the_robot_did_it_to(text, expected):
    assert _picked(text, observe_deeds(_state(), DEEDS)) == expected


def test_a_deed_nothing_was_done_to_is_said_not_guessed():
    _, res = _resolved("point at the yellow box you moved", observe_deeds(_state(), DEEDS))
    assert res.status == "ambiguous" and "that I moved" in res.question  # said, and which one asked
    _, res = _resolved("point at the box i put down", observe_deeds(_state(), DEEDS))
    assert res.status == "ambiguous" and "you" in res.question  # a person's deeds are not seen


@pytest.mark.parametrize("text, expected", [
    ("point at the green box that is on its own", "box_far_left"),  # its nearest neighbour is the furthest away
    ("point at the lone green box", "box_far_left"),
    ("point at the box sitting by itself nearest to you", "box_near_right"),  # of the two as far apart
    ("point at the box that is on its own and closest to you", "box_near_right"),  # both at once
    ("point at green box all by itself", "box_far_left"),  # a bare noun with its modifiers
])
def test_a_thing_standing_alone_is_the_furthest_from_the_others(text, expected):
    assert _picked(text) == expected


@pytest.mark.parametrize("text, expected", [
    ("point at the box which supports a ball", "box_near_left"),
    ("point at the green box that supports the ball", "box_near_left"),
    ("point at the thing supporting an orange ball", "box_near_left"),
    ("point at the box that is holding up the ball", "box_near_left"),
    ("point at the green box not under the ball", "box_far_left"),
])
def test_what_a_thing_holds_up_picks_it(text, expected):
    assert _picked(text) == expected
