"""How the distance counts and where its floor comes from (issues 28.1, 28.2): the seed's metric
counts a relation and its converse once (7.2), the seed alphabet's converses are one fact, and
`floor_breakdown` sorts a perfect demonstration's relations by why they are there or not, checked
on a hand-made table. Mechanisms only: no study's outcome."""

from __future__ import annotations

import json

from hypothesis import given, strategies as st

from engine.transparency import relations
from studies.transparency.goal_distance import goal_distance
from engine.transparency.relations import Relation
from studies.transparency import experiment

SEED = relations.alphabet("models_seed")
EXPERT = {Relation("Next_To", "block", "arch")}


def test_the_seed_metric_counts_a_relation_and_its_converse_once_and_stored_counting_twice():
    learned = EXPERT | {Relation("Next_To", "arch", "block"), Relation("Right_Of", "block", "arch"),
                        Relation("Left_Of", "arch", "block")}
    assert goal_distance(EXPERT, learned) == 1  # Right_Of(block, arch) is Left_Of(arch, block)
    assert experiment.stored_goal_distance(EXPERT, learned) == 3  # each as stored, the expert's as written


coordinate = st.floats(-0.9, 0.9, allow_nan=False)


@given(coordinate, coordinate, coordinate, coordinate)
def test_under_the_seed_alphabet_a_direction_holds_exactly_when_its_converse_does(ax, ay, bx, by):
    at = {"a": (ax, ay, 0.02), "b": (bx, by, 0.0)}
    for name, converse in (("Left_Of", "Right_Of"), ("Top_Of", "Bottom_Of")):
        assert relations.holds(SEED, Relation(name, "a", "b"), at) == relations.holds(SEED, Relation(converse, "b", "a"), at)


def _table(tmp_path) -> str:
    """A block put 10 cm right of an arch (today's alphabet: a direction reaches 0.06-0.30 m); a tag
    10 cm above the block's spot, one far away and one the block stays 15-20 cm above of."""
    objects = [("arch", "arch", (0.0, 0.0), False), ("block", "block", (0.5, 0.3), False),
               ("tag_above", "tag", (0.10, 0.20), True), ("tag_far", "tag", (1.5, 1.5), True)]
    lines = ['name = "hand_made"', 'phrase = "tidy up"', 'goal = ["Next_To(block, arch)"]']
    for oid, kind, (x, y), fixed in objects:
        lines += ["[[objects]]", f'id = "{oid}"', f'type = "{kind}"', f"position = [{x}, {y}, 0.0]",
                  f"fixed = {json.dumps(fixed)}"]
    lines += ["[[steps]]", 'object = "block"', 'near = "arch"', "distance = 0.10", 'sides = ["right"]']
    path = tmp_path / "hand_made.toml"
    path.write_text("\n".join(lines) + "\n")
    return str(path)


def test_the_floor_breakdown_sorts_a_perfect_demonstrations_relations_by_why(tmp_path):
    task = _table(tmp_path)
    assert experiment.perfect_demonstration_distances(task) == [2]
    b = experiment.floor_breakdown(task)
    assert b["ways"] == 1 and b["expert_missing"] == 0
    # Right_Of(block, arch): the placement's own direction; Bottom_Of(block, tag_above): a fixed tag's.
    assert b["extraneous"] == {"with a fixed object": 1, "with the object it was put next to": 1}
    cov = b["coverage"]
    assert cov["pairs"] == 3 and cov["next_to_learned"] == 1 and cov["directions_learned"] == 2
    assert cov["along the other axis"] == 2  # arch: no top/bottom; tag_above: no left/right
    assert cov["beyond reach"] == 2 and cov["held before the move"] == 0  # tag_far, both axes


def test_a_direction_that_held_before_the_move_is_not_learned_and_is_said_so(tmp_path):
    task = _table(tmp_path)
    text = open(task).read().replace("position = [0.5, 0.3, 0.0]", "position = [0.12, -0.16, 0.0]")
    open(task, "w").write(text)  # the block starts below tag_above already (and below-right of the arch)
    cov = experiment.floor_breakdown(task)["coverage"]
    assert cov["held before the move"] >= 1
    assert sum(cov[k] for k in ("directions_learned", "held before the move", "along the other axis",
                                "beyond reach")) == 2 * cov["pairs"]
