"""What a set-down object rests on, and whether two footprints overlap (no SAPIEN)."""

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from adapters.sim.support import covers, rects_overlap, rest_height

coordinate = st.floats(-0.3, 0.3)
half = st.floats(0.005, 0.15)
angle = st.floats(-math.pi, math.pi)


def _rect(x, y, a, hu, hv):
    return np.array([x, y]), np.array([math.cos(a), math.sin(a)]), hu, hv


def _inside(rect, p) -> bool:
    c, u, hu, hv = rect
    v = np.array([-u[1], u[0]])
    return abs(float((p - c) @ u)) <= hu and abs(float((p - c) @ v)) <= hv


@settings(max_examples=200, deadline=None)
@given(a=st.tuples(coordinate, coordinate, angle, half, half), b=st.tuples(coordinate, coordinate, angle, half, half))
def test_footprints_overlap_exactly_when_they_share_a_point(a, b):
    ra, rb = _rect(*a), _rect(*b)
    assert rects_overlap(ra, rb) == rects_overlap(rb, ra)
    # a point of one inside the other proves an overlap; the test must then say so
    c, u, hu, hv = ra
    v = np.array([-u[1], u[0]])
    samples = [c + u * hu * i / 4 + v * hv * j / 4 for i in range(-4, 5) for j in range(-4, 5)]
    if any(_inside(rb, p) for p in samples):
        assert rects_overlap(ra, rb)
    # far apart, never
    if float(np.linalg.norm(ra[0] - rb[0])) > math.hypot(ra[2], ra[3]) + math.hypot(rb[2], rb[3]):
        assert not rects_overlap(ra, rb)


@settings(max_examples=100, deadline=None)
@given(x=coordinate, y=coordinate, a=angle, hx=half, hy=half, hz=half)
def test_a_place_over_a_box_rests_on_its_top_and_beside_it_on_the_table(x, y, a, hx, hy, hz):
    rot = np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0], [0.0, 0.0, 1.0]])
    box = (np.array([x, y, hz]), rot, np.array([hx, hy, hz]))
    assert covers(box, x, y)
    assert rest_height(0.0, [box], x, y) == 2 * hz
    away = np.array([x, y]) + rot[:2, 0] * (hx + 0.01)
    assert rest_height(0.0, [box], float(away[0]), float(away[1])) == 0.0
    assert rest_height(-math.inf, [], x, y) == -math.inf
