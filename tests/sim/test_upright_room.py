"""Room to set an upright object down: `upright_blocker` on floats answers as the oriented-box rule
(`crowded_by`, `gripper_blocker` on numpy boxes, which the SAPIEN world uses) for any upright scene."""

from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from common.placing_geometry import (PLACE_GAP, close_axes, crowded_by, gripper_blocker, tcp_above_centre,
                                     upright_blocker)

metres = st.floats(-0.3, 0.3, allow_nan=False)
sizes = st.tuples(st.floats(0.01, 0.2), st.floats(0.01, 0.2), st.floats(0.01, 0.2))
boxes = st.lists(st.tuples(st.tuples(metres, metres, st.floats(0.0, 0.2)), sizes), max_size=6)


def _by_oriented_boxes(size, centre, rest, others, forward, margin):
    """The rule as the oriented-box functions state it, every box upright."""
    upright = [(f"o{i}", (np.asarray(c, float), np.eye(3), np.asarray(s, float) / 2 + [margin, margin, 0.0]))
               for i, (c, s) in enumerate(others)]
    half = np.asarray(size, float) / 2
    mine = (np.asarray(centre, float), np.eye(3), half)
    blocker = crowded_by(mine, rest, upright)
    if blocker is not None:
        return blocker
    tcp = mine[0] + np.array([0.0, 0.0, PLACE_GAP + tcp_above_centre(float(half[2]))])
    for axis in close_axes(half, np.asarray(forward, float)):
        width = 2 * float(abs(axis[0]) * half[0] + abs(axis[1]) * half[1])
        blocker = gripper_blocker(tcp, axis, width, upright)
        if blocker is None:
            return None
    return blocker


@settings(max_examples=400, deadline=None)
@given(sizes, st.tuples(metres, metres, st.floats(0.0, 0.2)), st.floats(-0.05, 0.1), boxes,
       st.sampled_from([(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.6, 0.8, 0.0)]), st.sampled_from([0.0, 0.01]))
def test_upright_room_is_the_oriented_rule(size, centre, rest, others, forward, margin):
    named = [(f"o{i}", box) for i, box in enumerate(others)]
    assert upright_blocker(size, centre, rest, named, forward, margin) == _by_oriented_boxes(size, centre, rest, others, forward, margin)


def test_an_object_in_the_way_is_named():
    cup = ((0.0, 0.0, 0.05), (0.08, 0.08, 0.1))
    assert upright_blocker((0.06, 0.06, 0.1), (0.02, 0.0, 0.05), 0.0, [("cup", cup)], (1.0, 0.0, 0.0)) == "cup"
    assert upright_blocker((0.06, 0.06, 0.1), (0.3, 0.0, 0.05), 0.0, [("cup", cup)], (1.0, 0.0, 0.0)) is None
