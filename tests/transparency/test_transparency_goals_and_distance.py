from hypothesis import given, strategies as st

from common.relation_forms import normalise, normalised
from studies.transparency.goal_distance import goal_distance
from engine.transparency.goals import consistent_goals
from engine.transparency.relations import Relation

A = Relation("Next_To", "yellow_block", "yellow_arch")
B = Relation("Top_Of", "blue_keystone", "yellow_arch")
C = Relation("Left_Of", "yellow_arch", "yellow_block")


def test_consistent_relations_are_kept_and_inconsistent_ones_dropped():
    assert consistent_goals([{A, B, C}, {A, C}, {A, C}]) == tuple(sorted([A, C]))


def test_the_threshold_sets_how_consistent_a_relation_must_be():
    sets = [{A, B}, {A, B}, {A}]
    assert consistent_goals(sets, threshold=0.5) == tuple(sorted([A, B]))
    assert consistent_goals(sets, threshold=0.7) == (A,)
    assert consistent_goals([{A}, set(), set()], threshold=0.5) == ()


def test_a_single_demonstration_is_its_own_goal():
    assert consistent_goals([{A, B}]) == tuple(sorted([A, B]))
    assert consistent_goals([]) == ()


objects = st.sampled_from(["a", "b", "c", "d"])
relations = st.builds(Relation, st.sampled_from(["Left_Of", "Right_Of", "Top_Of", "Bottom_Of", "Next_To"]), objects, objects)
goals = st.sets(relations, max_size=8)


@given(goals, goals)
def test_distance_is_symmetric(g, h):
    assert goal_distance(g, h) == goal_distance(h, g)


@given(goals, goals)
def test_distance_is_zero_iff_equal_under_normalisation(g, h):
    assert (goal_distance(g, h) == 0) == (normalised(g) == normalised(h))


@given(relations)
def test_converse_relations_are_the_same_fact(r):
    converse = {"Left_Of": "Right_Of", "Right_Of": "Left_Of", "Top_Of": "Bottom_Of", "Bottom_Of": "Top_Of", "Next_To": "Next_To"}
    assert normalise(Relation(converse[r.name], r.b, r.a)) == normalise(r)


def test_distance_counts_the_symmetric_difference():
    expert = {Relation("Next_To", "yb", "ya"), Relation("Next_To", "bb", "bk")}
    learned = {Relation("Next_To", "ya", "yb"), Relation("Right_Of", "yb", "ya"), Relation("Left_Of", "ya", "yb")}
    assert goal_distance(expert, learned) == 2  # one extra (counted once), one missing


@given(goals, objects)
def test_forget_and_only_consider_split_the_objectives_by_referent(g, o):
    from engine.transparency import clarify

    forgot = clarify.edit_objectives(tuple(g), clarify.Forget(o))
    only = clarify.edit_objectives(tuple(g), clarify.OnlyConsider(o))
    assert set(forgot) | set(only) == set(g) and not set(forgot) & set(only)
    assert all(o not in (r.a, r.b) for r in forgot) and all(o in (r.a, r.b) for r in only)


@given(goals, relations)
def test_also_consider_adds_exactly_the_relation(g, r):
    from engine.transparency import clarify

    assert set(clarify.edit_objectives(tuple(g), clarify.AlsoConsider(r))) == set(g) | {r}
