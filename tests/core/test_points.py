"""A point has one name (`common.points`): every writer names it so and every world reads it back to the
millimetre, whichever subsystem chose it (the placing frames, the task learner's pointing, seed 001's strolls)."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from common.points import is_point, name_of, point_name, point_of
from common.term_syntax import parse_term
from schemas.terms import Constant, pred

_metres = st.floats(-99.0, 99.0, allow_nan=False)


@given(_metres, _metres, _metres)
def test_a_points_name_reads_back_to_the_millimetre_and_names_it_again_the_same(x, y, z):
    name = point_name(x, y, z)
    back = point_of(name)
    assert back == pytest.approx((x, y, z), abs=0.0005 + 1e-9)
    assert point_name(*back) == name and is_point(name)


@given(_metres, _metres)
def test_a_ground_point_is_a_point_at_height_zero(x, y):
    assert point_name(x, y) == point_name(x, y, 0.0) == name_of((x, y)) and point_of(point_name(x, y))[2] == 0.0


@given(_metres, _metres, _metres)
def test_a_points_name_is_a_constant_in_a_goal_and_reads_back_as_one(x, y, z):
    goal = pred("pointTo", "self", point_name(x, y, z))
    assert parse_term(str(goal)) == goal and isinstance(goal.args[1], Constant)


def test_the_names_read_and_the_names_that_are_not_points():
    assert point_name(0.45, -0.12, 0.01) == "xyz_0.45_m0.12_0.01"
    assert point_name(8.2, -3.0) == "xyz_8.2_m3_0"
    assert point_name(-0.0004, 0.0, 1.0) == "xyz_0_0_1"  # no minus before a zero
    assert point_of("xyz_0.450_m0.120_0.020") == (0.45, -0.12, 0.02)  # trailing zeros are read too
    for other in ("cup", "xyz_1_2", "xyz_1_2_3_4", "xyz_a_2_3", "xyz_1__3", "xyz_m_2_3", "xy_8.200_m3.000", "xyz_1.2.3_0_0"):
        assert point_of(other) is None and not is_point(other), other


def test_every_world_reads_the_name_the_engine_writes():
    from adapters.sim.specs import parse_location

    assert tuple(parse_location(point_name(0.45, -0.12, 0.01))) == (0.45, -0.12, 0.01)
    assert parse_location("0.5,-0.1") is not None and parse_location("cup") is None
