"""Plurals, groups and size, fifth session (issue 27.3): a domain said for the commands after it
(engine/nlu/partitives.py `restricted`), ordinal superlatives, superlatives against a part of the
table (positions.toward_table_spot), size words as a class (grounding.of_that_size) and "one"
standing for the noun of the thing spoken of. The referents each picks, on the handover table and
on a row of mugs and boxes written for this test."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import parse, partitives
from engine.nlu.grounding import SAME_SIZE, by_size, of_that_size
from engine.nlu.references import observe_agents, observe_objects
from schemas.references import Agent, Percept, ReferenceState
from schemas.terms import Predicate, conjuncts, variables
from tests.nlu.corpus import Table
from tests.nlu.test_nlu_reference_phrases import _picked as picked_in

# A row of mugs across the table and two boxes of different sizes (id, type, colour, position, size);
# the robot at the origin looking along +x, its left +y, as the scene frame has it.
SCENE = [
    ("mug_a", "mug", "green", (0.40, 0.30, 0.05), (0.08, 0.08, 0.10)),
    ("mug_b", "mug", "green", (0.45, 0.10, 0.05), (0.08, 0.08, 0.10)),
    ("mug_c", "mug", "white", (0.70, -0.10, 0.05), (0.08, 0.08, 0.10)),
    ("mug_d", "mug", "green", (0.90, -0.30, 0.05), (0.08, 0.08, 0.10)),
    ("box_big", "box", "grey", (0.30, -0.40, 0.10), (0.30, 0.30, 0.20)),
    ("box_small", "box", "grey", (0.95, 0.40, 0.02), (0.05, 0.05, 0.04)),
]


def _scene() -> ReferenceState:
    state = observe_objects(ReferenceState(), SCENE)
    state = observe_agents(state, [("self", (0.1, 0.0, 0.0)), ("human", (1.2, 0.0, 0.2))])
    return ReferenceState(percepts=state.percepts, places=state.places,
                          agents=(Agent("self", ("robot", "agent")), Agent("human", ("human", "agent"))))


def _picked(text: str) -> set[str]:
    return set(picked_in(text, _scene()))


@pytest.mark.parametrize("text, objects", [
    ("Point at the second mug from the left.", {"mug_b"}),  # left: +y in the robot's view
    ("Point at the third mug from the right.", {"mug_b"}),
    ("Point at the second-closest mug.", {"mug_a"}),  # mug_b nearest the robot
    ("Point at the second furthest from you.", {"mug_d"}),  # no noun: of all in sight (box_small furthest)
    ("Point at the mug closest to the far end of the table.", {"mug_d"}),
    ("Point at the mug nearest the left edge of the table.", {"mug_a"}),
    ("Point at the thing closest to your end of the table.", {"box_big"}),
    ("Point at the green mug furthest from the middle of the table.", {"mug_d"}),
    ("Point at the mug nearest the far right corner of the table.", {"mug_d"}),
    ("Point at the small boxes.", {"box_small"}),
    ("Point at the big things.", {"box_big"}),  # far bigger than every mug
    ("Point at the smallest of the boxes.", {"box_small"}),
    ("Point at the closest of the green mugs.", {"mug_b"}),
    ("Point at the only white mug.", {"mug_c"}),
    ("Point at the larger of the boxes.", {"box_big"}),
    ("Point at the smaller one of the boxes.", {"box_small"}),
    ("Point at the second mug in front of the big box.", {"mug_d"}),  # of those in front of it as the person sees it, the second nearest
])
def test_ordinals_table_parts_and_size_classes_pick_the_thing_a_person_means(text, objects):
    assert _picked(text) == objects


def test_a_size_word_of_things_of_one_size_fits_them_all():
    """'The green mugs that are tall': all three are one size, so the size word leaves every one."""
    assert _picked("Point at the tall green mugs.") == {"mug_a", "mug_b", "mug_d"}


@pytest.mark.parametrize("before, text, wanted", [
    ((), "Narrow your search to the silver things. Point at the one nearest to me.", [("pointTo", "spoon")]),
    ((), "Focus on the blocks and grab the one furthest from you.", [("graspObject", "blue_block")]),
    ((), "Only look at the silver things. Find the one closest to you.", [("findObject", "knife")]),
    ((), "Concentrate on the blocks. Look for the one nearest the far end of the table. Point at it.",
     [("findObject", "blue_block"), ("pointTo", "blue_block")]),
    ((), "Look at the silver things and point at the one furthest from you.", [("pointTo", "spoon")]),
    # a group the command's object cannot be one of is looked at, as said
    ((), "Look at the blocks. Grab the cup.", [("look", "blue_block"), ("look", "red_block"), ("graspObject", "cup")]),
    (("Look at the silver things.",), "Of those, point at the one nearest to you.", [("pointTo", "knife")]),
    (("Grab the red block.",), "Put a small one on the plate.", [("placeObject", "red_block")]),  # one: a block; the held one
    (("Look at the red block.",), "Point at a big one.", [("pointTo", "blue_block")]),  # a block; another one
    # a description of "it" said after the command picks the command's object
    ((), "Grab the block closest to you. It is behind the blue block.", [("graspObject", "red_block")]),
    ((), "Look at the silver thing. It's the one furthest from you.", [("look", "spoon")]),
    ((), "Grab the block. It is in front of the red block.", [("graspObject", "blue_block")]),
    ((), "Point at the silver thing. It is the one closest to the plate.", [("pointTo", "knife")]),
])
def test_a_domain_and_one_said_for_the_noun_pick_on_the_table(before, text, wanted):
    table = Table.after(*before)
    mark = len(table.journal.entries)
    table.line(text)
    assert [(name, args[0]) for name, args in table.requested(mark)] == wanted


def test_looking_at_a_group_before_a_command_is_the_commands_domain_not_a_look():
    result = parse("Look at the cups on the left and grab the tall one.", "human")
    assert result.ok and len(result.parts) == 1
    content = str(result.parts[0])
    assert content.startswith("INSTRUCT(human,self,graspObject(") and "part(among," in content


_WORDS = st.sampled_from(["grab the cup", "point at the knife", "look at the blocks", "find the silver things",
                          "focus on the blocks", "narrow the search to the cups", "grab the one on the left",
                          "point at it", "look up", "grab the red one"])


@settings(max_examples=40, deadline=None)
@given(st.lists(_WORDS, min_size=1, max_size=4))
def test_a_domain_only_ever_narrows_the_commands_after_it(said):
    """Over any commands in a row: none is added, each kept command keeps all it said (the domain
    only added after it), and a domain's variables never take a name the command's own use."""
    parts = [p for p in (parse(s, "human").semantics for s in said) if p is not None]
    out = partitives.restricted(parts)
    assert len(out) <= len(parts)
    rest = list(parts)
    for after in out:
        added = conjuncts(after.args[2])
        while rest and conjuncts(rest[0].args[2]) != added[:len(conjuncts(rest[0].args[2]))]:
            assert partitives.restricts(rest.pop(0))  # only a domain is left out
        before = rest.pop(0)
        own = conjuncts(before.args[2])
        assert after.args[:2] == before.args[:2]
        assert not {v.name for t in added[len(own):] for v in variables(t)} & {v.name for v in variables(before)} - {
            v.name for v in variables(own[0])}


@settings(max_examples=60, deadline=None)
@given(st.lists(st.floats(0.01, 1.0), min_size=1, max_size=8), st.booleans())
def test_a_size_class_is_the_end_of_the_order_beyond_a_gap(sides, more):
    percepts = [Percept(f"thing_{i}", "box", "grey", (0.5, 0.0, 0.0), (s, s, s)) for i, s in enumerate(sides)]
    fit = of_that_size(percepts, "volume", more)
    ordered = by_size(percepts, "volume", more)
    assert fit == ordered[:len(fit)] and fit  # the biggest (smallest) first, never none
    if len(fit) < len(ordered):  # it ends where the sizes part
        a, b = fit[-1].size[0] ** 3, ordered[len(fit)].size[0] ** 3
        assert max(a, b) / min(a, b) > 1 + SAME_SIZE


def test_restricting_a_single_thing_stays_the_task_learners_clarification():
    """'Only consider the blue block' (seed 002's clarification while a task is shown) is no domain."""
    part = parse("only consider the blue block", "human").semantics
    assert isinstance(part, Predicate) and not partitives.restricts(part)


@pytest.mark.parametrize("text, reply", [
    ("Is the red block bigger than the cup?", "No, it is smaller than the blue cup."),
    ("Is the knife longer than the spoon?", "Yes, the silver knife is longer than the silver spoon."),
    ("The plate is taller than the cup.", "No, it is shorter than the blue cup."),
    ("Is the blue block smaller than the red block?", "No, it is about as big as the red block."),
])
def test_a_comparative_of_two_things_is_judged_by_their_dimensions(text, reply):
    table = Table()
    mark = len(table.journal.entries)
    table.line(text)
    assert table.said(mark) == [reply]
