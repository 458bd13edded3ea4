"""The thing most in the centre as people say it (engine/nlu/centre_words.py, docs/language/attribute_things.md
section 3): each phrasing is the thing closest to the middle of the things on the table. The five phrasings
were written for this test before the code (before: none parsed to the one in the middle; after: all five)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import centre_words, parse
from engine.nlu.lexicon import load
from engine.nlu.references import observe_agents, observe_objects, resolve
from schemas.references import ReferenceState

ROBOT = (0.2, 0.0, 0.0)
PERSON = (1.2, 0.0, 0.25)
# a row across the table, the middle one off the row's line a little (no "middle of an odd row" to lean on)
SCENE = [("west", "block", "red", (0.55, 0.25, 0.025)), ("centre", "cup", "blue", (0.57, 0.02, 0.04)),
         ("east", "block", "blue", (0.55, -0.25, 0.025)), ("far", "knife", "silver", (0.75, 0.2, 0.01))]
OWN_PHRASINGS = ["grab the one most in the middle", "point at the thing nearest the center", "take the most central object",
                 "point at the block that is most in the centre", "grab whatever is closest to the center"]


def _picked(text: str) -> str:
    """The percept the command's thing is bound to, on SCENE."""
    parsed = parse(text, "human")
    assert parsed.ok, f"{text!r}: {parsed.error}"
    seen = observe_agents(observe_objects(ReferenceState(), SCENE), [("self", ROBOT), ("human", PERSON)])
    state, res = resolve(seen, parsed.semantics, "human")
    assert res.status == "resolved" and len(res.bindings) == 1, f"{text!r}: {res.status} {res.question}"
    percepts = {e.ref_id: e.percept for e in state.entities}
    return percepts[next(iter(res.bindings.values()))]


def test_own_phrasings_pick_the_thing_nearest_the_middle():
    picked = [_picked(t) for t in OWN_PHRASINGS]
    # "the block that is most in the centre": of the blocks, the one nearer the middle of all four (the knife draws it west)
    assert picked == ["centre", "centre", "centre", "west", "centre"]


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["most in the middle", "most in the center", "closest to the centre", "nearest the middle",
                        "that is most in the center", "which is nearest to the middle"]),
       st.sampled_from(["one", "thing", "object"]))
def test_every_way_of_saying_the_centre_after_the_noun(phrase, noun):
    assert _picked(f"grab the {noun} {phrase}") == "centre"


@settings(max_examples=20, deadline=None)
@given(st.sampled_from(["most central", "centermost", "centremost", "middlemost"]))
def test_said_before_the_noun_it_moves_after_it(word):
    assert _picked(f"point at the {word} thing") == "centre"
    assert "tableSpot_middle" in str(parse(f"take the {word} blue block", "human").semantics)


def test_a_part_of_a_thing_or_a_place_is_left_as_said():
    lexicon = load()
    for text in ("put the cup in the middle of the plate", "grab the one in the center", "put it in the middle",
                 "grab the block closest to the middle of the table", "look at the centre of the group"):
        assert centre_words.as_nearest_the_middle(lexicon, text) == text


def test_an_unknown_noun_with_the_centre_is_no_longer_refused_as_a_word():
    assert "tableSpot_middle" in str(parse("grab the red cube that is most in the center", "human").semantics)
