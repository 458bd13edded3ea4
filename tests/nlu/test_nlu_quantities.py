"""Plurals, quantities and groups (issue 27.3, engine/nlu/quantities.py): which things a plural,
a number, a plural pronoun and "the rest" stand for, resolved over scenes written for this test
(forks, bowls and mugs: none of them in the handover scene or an external corpus)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import parse, quantities
from engine.nlu.references import grounding, observe_objects, resolve
from schemas.references import ReferenceState

SCENE = [  # id, type, colour, position
    ("fork_a", "fork", "green", (0.40, 0.20, 0.01)),
    ("fork_b", "fork", "green", (0.45, -0.10, 0.01)),
    ("fork_c", "fork", "yellow", (0.50, 0.05, 0.01)),
    ("bowl", "bowl", "yellow", (0.60, 0.00, 0.03)),
    ("mug", "mug", "white", (0.35, -0.25, 0.05)),
]


def _said(state: ReferenceState, text: str):
    result = parse(text, "human")
    assert result.ok, f"{text!r}: {result.error}"
    return resolve(state, result.semantics, "human")


def _objects(state: ReferenceState, resolution) -> set[str]:
    """The objects the resolution's first reference stands for (each one of a group)."""
    var = sorted(resolution.bindings)[0]
    refs = resolution.each.get(var, (resolution.bindings[var],))
    return {grounding(state, r) for r in refs}


def _scene() -> ReferenceState:
    return observe_objects(ReferenceState(), SCENE)


@pytest.mark.parametrize("text, objects", [
    ("find the forks", {"fork_a", "fork_b", "fork_c"}),
    ("point at the green forks", {"fork_a", "fork_b"}),
    ("point at the yellow things", {"fork_c", "bowl"}),
    ("find the ones that are yellow", {"fork_c", "bowl"}),
    ("point at the forks that are green", {"fork_a", "fork_b"}),
])
def test_a_definite_plural_is_every_one_of_its_kind_that_fits(text, objects):
    state, res = _said(_scene(), text)
    assert res.status == "resolved" and _objects(state, res) == objects


@pytest.mark.parametrize("text, reason", [
    ("find the two forks", "I see three forks, not two"),
    ("point at the four green forks", "I see only two green forks, not four"),
    ("find the three mugs", "I see only one mug, not three"),
    ("point at the two yellow things", ""),
])
def test_a_number_with_the_must_match_what_is_seen(text, reason):
    state, res = _said(_scene(), text)
    assert res.reason == reason and res.status == ("failed" if reason else "resolved")


@pytest.mark.parametrize("text, how_many", [("find two forks", 2), ("point at two of the forks", 2),
                                            ("find one of the forks", 1), ("point at three forks", 3)])
def test_an_indefinite_number_takes_any_that_many(text, how_many):
    state, res = _said(_scene(), text)
    picked = _objects(state, res)
    assert res.status == "resolved" and len(picked) == how_many and picked <= {"fork_a", "fork_b", "fork_c"}


@pytest.mark.parametrize("text, objects", [
    ("find them", {"fork_a", "fork_b"}),
    ("point at those", {"fork_a", "fork_b"}),
    ("find all of them", {"fork_a", "fork_b"}),
    ("point at both of them", {"fork_a", "fork_b"}),
])
def test_a_plural_pronoun_refers_back_to_the_group_spoken_of(text, objects):
    state, _ = _said(_scene(), "point at the green forks")
    state, _ = _said(state, "find the bowl")  # a single thing since: "them" is still the forks
    state, res = _said(state, text)
    assert res.status == "resolved" and _objects(state, res) == objects


def test_one_of_them_is_one_of_the_group_and_a_count_of_them_is_checked():
    state, _ = _said(_scene(), "point at the green forks")
    after, res = _said(state, "find one of them")
    assert res.status == "resolved" and _objects(after, res) < {"fork_a", "fork_b"} and len(_objects(after, res)) == 1
    _, res = _said(state, "find three of them")
    assert res.status == "failed" and "not three" in res.reason


def test_them_with_nothing_spoken_of_fails_with_its_reason():
    _, res = _said(_scene(), "find them")
    assert res.status == "failed" and "them" in res.reason


@pytest.mark.parametrize("first, text, objects", [
    ("point at the yellow fork", "find the other forks", {"fork_a", "fork_b"}),
    ("point at the yellow fork", "point at the rest of the forks", {"fork_a", "fork_b"}),
    ("point at the yellow fork", "find the rest", {"fork_a", "fork_b"}),
    ("point at the green forks", "find the others", {"fork_c"}),
    ("point at the mug", "point at the rest", {"fork_a", "fork_b", "fork_c", "bowl"}),
])
def test_the_rest_is_the_kind_not_just_spoken_of(first, text, objects):
    state, _ = _said(_scene(), first)
    state, res = _said(state, text)
    assert res.status == "resolved" and _objects(state, res) == objects


def test_the_rest_of_a_kind_all_spoken_of_says_there_is_none():
    state, _ = _said(_scene(), "find the forks")
    _, res = _said(state, "point at the other forks")
    assert res.status == "failed" and res.reason == "I see no other forks"


@settings(max_examples=60, deadline=None)
@given(seen=st.lists(st.sampled_from("abcdefgh"), unique=True, max_size=8), n=st.integers(1, 9),
       any_of=st.booleans())
def test_a_count_takes_exactly_that_many_or_says_why(seen, n, any_of):
    props = ("fork", f"count_{n}", "every") + (("anyOf",) if any_of else ())
    picked, reason = quantities.counted(tuple(seen), props, "fork")
    if reason:
        assert not picked and f"not {quantities.number(n)}" in reason
        assert len(seen) < n or (not any_of and len(seen) != n)
    else:
        assert len(picked) == n and list(picked) == seen[:n]


@settings(max_examples=40, deadline=None)
@given(colours=st.lists(st.sampled_from(["red", "green", "yellow"]), min_size=1, max_size=6))
def test_the_plural_of_a_colour_is_every_thing_of_that_colour(colours):
    scene = [(f"fork_{i}", "fork", c, (0.3 + 0.05 * i, 0.0, 0.01)) for i, c in enumerate(colours)]
    state = observe_objects(ReferenceState(), scene)
    for colour in sorted(set(colours)):
        after, res = _said(state, f"find the {colour} forks")
        assert _objects(after, res) == {f"fork_{i}" for i, c in enumerate(colours) if c == colour}
