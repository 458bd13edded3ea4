"""Parsing and resolving two-object and placement commands (issue 17, point 5)."""

from __future__ import annotations

import pytest
from hypothesis import example, given, settings, strategies as st

from common.term_syntax import parse_term
from engine.nlu import parse, resolve
from schemas.terms import Constant, Predicate, conjuncts
from tests.nlu.board_words import relation_read



def _placements() -> list[tuple[str, str]]:
    """(phrase, relation) for every placement word of the lexicon's [placements] table."""
    import tomllib

    from engine.nlu.lexicon import DEFAULT_PATH

    with open(DEFAULT_PATH, "rb") as f:
        data = tomllib.load(f)
    return [(w, rel) for rel, words in sorted(data["placements"].items()) for w in words]


PLACEMENTS = _placements()
VERBS = ["put", "place", "set", "carry", "move", "take", "lay", "push", "slide"]
OBJECTS = ["knife", "cup", "plate", "spoon", "red block", "blue block"]


@pytest.mark.parametrize("text, semantics", [
    ("Put the cup on the plate.",
     "INSTRUCT(human,self,putObject(self,X,on,Y) ∧ cup(X) ∧ definite(X) ∧ plate(Y) ∧ definite(Y))"),
    ("Carry the knife to the plate.",  # on or next to: decided by the goal's size (engine/language/destinations.py)
     "INSTRUCT(human,self,putObject(self,X,to,Y) ∧ knife(X) ∧ definite(X) ∧ plate(Y) ∧ definite(Y))"),
    ("Put the red block to the left of the blue block.",
     "INSTRUCT(human,self,putObject(self,X,left_of,Y) ∧ red_block(X) ∧ definite(X) ∧ blue_block(Y) ∧ definite(Y))"),
    ("Place the spoon in front of you.", "INSTRUCT(human,self,putObject(self,X,in_front_of,self) ∧ spoon(X) ∧ definite(X))"),
    ("Put the cup in front of me.", "INSTRUCT(human,self,putObject(self,X,in_front_of,human) ∧ cup(X) ∧ definite(X))"),
    ("Put it behind the plate.",
     "INSTRUCT(human,self,putObject(self,X,behind,Y) ∧ inFocus(X) ∧ plate(Y) ∧ definite(Y))"),
    ("Move the knife a little to the left.", "INSTRUCT(human,self,moveObject(self,X,left_a_bit) ∧ knife(X) ∧ definite(X))"),
    ("Move the cup a bit closer to me.", "INSTRUCT(human,self,moveObject(self,X,forward_a_bit) ∧ cup(X) ∧ definite(X))"),
    ("Move the cup a lot to the right.", "INSTRUCT(human,self,moveObject(self,X,right_a_lot) ∧ cup(X) ∧ definite(X))"),
    # a vertical move keeps its plain direction: the primitive moves a fixed distance
    ("Move it a bit higher.", "INSTRUCT(human,self,moveObject(self,X,up_a_bit) ∧ inFocus(X))"),
    # an unknown verb with a placement: a learnable action of two objects
    ("I will teach you how to tidy the cup on the plate.",
     "INSTRUCT(human,self,startActionLearning(tidy(self,X,Y)) ∧ cup(X) ∧ definite(X) ∧ plate(Y) ∧ definite(Y))"),
    ("That is how you tidy the cup on the plate.",
     "INSTRUCT(human,self,endActionLearning(tidy(self,X,Y)) ∧ cup(X) ∧ definite(X) ∧ plate(Y) ∧ definite(Y))"),
    # the seed 002 relations of "also consider" are untouched
    ("Also consider the cup on top of the plate.",
     "INSTRUCT(human,self,alsoConsider(Top_Of(X,Y)) ∧ cup(X) ∧ definite(X) ∧ plate(Y) ∧ definite(Y))"),
    ("Put the knife down.", "INSTRUCT(human,self,releaseObject(self,X) ∧ knife(X) ∧ definite(X))"),
])
def test_placement_commands_parse_to_put_object_with_the_relation(text, semantics):
    r = parse(text, "human")
    assert r.ok, r.error
    assert r.semantics == parse_term(semantics)


def test_a_named_agent_is_a_reference_of_a_placement():
    r = parse("Put the knife in front of Ada.", "human", agents=(("Ada", "human"),))
    assert r.semantics == parse_term("INSTRUCT(human,self,putObject(self,X,in_front_of,human) ∧ knife(X) ∧ definite(X))")


@settings(max_examples=150, deadline=None)
@given(st.sampled_from(VERBS), st.sampled_from(OBJECTS), st.sampled_from(PLACEMENTS), st.sampled_from(OBJECTS),
       st.sampled_from(["", "please ", "Simon, "]))
@example("push", "knife", ("on the north side of", "in_front_of"), "knife", "")  # a slide's "north" is no direction here
def test_any_verb_object_placement_and_reference_parse_in_order(verb, obj, placement, reference, prefix):
    phrase, relation = placement
    relation = relation_read(phrase, relation)  # "below and to the left of": the board's left, the robot's
    r = parse(f"{prefix}{verb} the {obj} {phrase} the {reference}.", "human")
    assert r.ok, (r.error, verb, obj, phrase, reference)
    core = conjuncts(r.semantics.args[2])[0]
    assert core == Predicate("putObject", (Constant("self"), parse_term("X"), Constant(relation), parse_term("Y")))
    assert f"{obj.replace(' ', '_')}(X)" in r.text_form and f"{reference.replace(' ', '_')}(Y)" in r.text_form


def test_it_after_a_placement_is_the_object_put_not_the_reference(scene):
    state, first = resolve(scene, parse("Carry the knife to the plate.", "human").semantics, "human")
    assert first.status == "resolved"
    knife = first.bindings["X"]
    state, then = resolve(state, parse("Grab it.", "human").semantics, "human")
    assert then.status == "resolved" and then.bindings["X"] == knife
