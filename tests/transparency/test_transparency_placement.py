import numpy as np

from engine.transparency import placement, relations as rel
from engine.transparency.beliefs import from_positions
from engine.transparency.plans import PlanAction

MODELS = rel.load_models()
TABLE = from_positions({"o": (0.5, 0.4, 0.0), "b": (0.0, 0.0, 0.0), "c": (-0.3, -0.2, 0.0)})


def test_placement_satisfies_every_relation_of_a_satisfiable_set():
    action = PlanAction("o", (rel.Relation("Left_Of", "o", "b"), rel.Relation("Top_Of", "o", "c"),
                              rel.Relation("Next_To", "b", "o")))
    where = placement.placement(action, TABLE, MODELS)
    assert where.satisfiable and len(where.satisfied) == 3
    positions = TABLE.positions() | {"o": where.position}
    assert all(rel.holds(MODELS, r, positions) for r in action.objectives)
    assert where.position[2] == 0.0  # height kept


def test_an_unsatisfiable_set_gives_a_compromise_and_a_flag():
    action = PlanAction("o", (rel.Relation("Left_Of", "o", "b"), rel.Relation("Right_Of", "o", "b")))
    where = placement.placement(action, TABLE, MODELS)
    assert not where.satisfiable and where.unsatisfied
    assert abs(where.position[0]) < 0.1  # between the two, near b


def test_relations_not_involving_the_object_are_ignored():
    action = PlanAction("o", (rel.Relation("Left_Of", "c", "b"),))
    where = placement.placement(action, TABLE, MODELS)
    assert where.position == (0.5, 0.4, 0.0) and where.satisfiable


def test_the_search_starts_at_the_average_of_the_first_two_relations_means():
    left, top = MODELS.get("Left_Of"), MODELS.get("Top_Of")
    action = PlanAction("o", (rel.Relation("Left_Of", "o", "b"), rel.Relation("Top_Of", "o", "c"),
                              rel.Relation("Right_Of", "o", "c")))
    expected = ((np.array(left.mean) + (0.0, 0.0, 0.0)) + (np.array(top.mean) + (-0.3, -0.2, 0.0))) / 2
    assert np.allclose(placement.start_position(action, TABLE, MODELS), expected)
