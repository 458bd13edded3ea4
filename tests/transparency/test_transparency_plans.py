from hypothesis import given, strategies as st
import numpy as np

from engine.transparency import plans
from engine.transparency.relations import Relation

OBJ = {o: (Relation("Next_To", o, "x"),) for o in "abcd"}


def test_plan_learning_keeps_the_orders_every_demonstration_shares():
    plan = plans.learn_plan([["a", "b", "c"], ["b", "a", "c"]], {o: OBJ[o] for o in "abc"})
    assert plan.constraints == (("a", "c"), ("b", "c"))
    tree = dict(plan.tree)
    assert tree[plans.SINK] == ("c",)
    assert tree["c"] == ("a", "b")
    assert plans.linearise(plan)[-1] == "c"


def test_a_single_demonstration_is_a_total_order():
    plan = plans.learn_plan([["c", "a", "b"]], {o: OBJ[o] for o in "abc"})
    assert plans.linearise(plan) == ("c", "a", "b")
    assert dict(plan.tree)[plans.SINK] == ("b",)


def test_unordered_actions_are_siblings_of_the_sink():
    plan = plans.learn_plan([["a", "b"], ["b", "a"]], {o: OBJ[o] for o in "ab"})
    assert plan.constraints == ()
    assert dict(plan.tree)[plans.SINK] == ("a", "b")
    orders = {plans.linearise(plan, np.random.default_rng(s)) for s in range(20)}
    assert orders == {("a", "b"), ("b", "a")}


def test_the_goal_is_the_sum_of_the_objectives_and_exports_print():
    plan = plans.learn_plan([["a", "b"]], {"a": OBJ["a"], "b": OBJ["b"]})
    assert plan.goal() == tuple(sorted(OBJ["a"] + OBJ["b"]))
    text = plans.plan_text(plan)
    assert "Move(a)" in text and "Next_To(a,x)" in text and "a < b" in text
    dot = plans.plan_dot(plan)
    assert dot.startswith("digraph") and '"a" -> "b";' in dot and '"b" -> "done";' in dot


demos = st.lists(st.permutations(list("abcdef")).map(lambda p: p[:]), min_size=1, max_size=4)


@given(demos, st.integers(0, 2**16))
def test_linearisation_respects_every_order_constraint(ds, seed):
    plan = plans.learn_plan(ds, {o: OBJ.get(o, ()) for o in "abcdef"})
    order = plans.linearise(plan, np.random.default_rng(seed))
    assert sorted(order) == sorted("abcdef")
    for before, after in plan.constraints:
        assert order.index(before) < order.index(after)
