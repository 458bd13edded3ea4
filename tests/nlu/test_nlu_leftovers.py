"""Parser properties for what a new user tripped over (issue 17's leftovers): a place said alone
answers "where?", a placement verb without a place, "again" after a command, the verb left out
of the second of two commands, and the other words for teaching, looking and stopping."""

from __future__ import annotations

import tomllib

from hypothesis import given, strategies as st

from engine import nlu
from engine.nlu import lexicon
from schemas.terms import Constant, Predicate, conjuncts
from tests.nlu.board_words import relation_read

with open(lexicon.DEFAULT_PATH, "rb") as _f:
    _DATA = tomllib.load(_f)
PLACEMENTS = sorted((relation, words) for relation, ws in _DATA["placements"].items() for words in ws)
NOUNS = ["knife", "plate", "cup", "spoon", "red block", "blue block"]
COMMANDS = ["Grab the knife", "Point at the cup", "Look up", "Find the plate", "Move it up", "Wave the knife",
            "Look at the red block"]


def _content(text: str):
    r = nlu.parse(text, "human")
    assert r.ok, (text, r.error)
    return r.semantics.args[2]


@given(st.sampled_from(PLACEMENTS), st.sampled_from(NOUNS))
def test_a_place_said_alone_is_a_reply_naming_the_relation_and_the_reference(placement, noun):
    relation, words = placement
    relation = relation_read(words, relation)  # "at the bottom left of": the board's left, the robot's
    r = nlu.parse(f"{words} the {noun}.", "human")
    assert r.ok and r.semantics.name == "REPLY", (words, r.error)
    core, *said = conjuncts(r.semantics.args[2])
    assert isinstance(core, Predicate) and core.name == "placeAt" and core.args[0] == Constant(relation)
    assert Predicate(noun.replace(" ", "_"), (core.args[1],)) in said


@given(st.sampled_from(["Put", "Place", "Set", "Lay", "Carry"]), st.sampled_from(NOUNS))
def test_a_placement_verb_without_a_place_is_a_put_with_no_place(verb, noun):
    core = conjuncts(_content(f"{verb} the {noun}."))[0]
    assert core.name == "putObject" and core.arity == 2


@given(st.sampled_from(COMMANDS), st.sampled_from(["again", "once more", "one more time", "once again"]))
def test_again_after_a_command_means_the_command(command, again):
    assert nlu.parse(f"{command} {again}.", "human").semantics == nlu.parse(f"{command}.", "human").semantics


@given(st.sampled_from(["look at", "point at", "look towards", "point to", "turn towards"]),
       st.sampled_from(NOUNS), st.sampled_from(NOUNS), st.sampled_from(["and then", "and", "then"]))
def test_the_second_command_takes_the_verb_of_the_first(verb, first, second, conjunction):
    preposition = verb.split()[-1]
    r = nlu.parse(f"{verb} the {first} {conjunction} {preposition} the {second}", "human")
    assert r.ok and len(r.parts) == 2 and not r.inferred_verbs, r.error
    one, two = (conjuncts(p.args[2])[0] for p in r.parts)
    assert one.name == two.name and one.arity == two.arity == 2


def test_other_words_for_teaching_looking_and_stopping():
    assert conjuncts(_content("I'm going to show you how to wave the knife."))[0].name == "startActionLearning"
    assert conjuncts(_content("Look towards the cup."))[0].name == "look"
    assert _content("Stop teaching.") == Constant("cancelActing")
    assert conjuncts(_content("Move it up high."))[0].args[2] == Constant("up")
    assert conjuncts(_content("Move it way up."))[0].args[2] == Constant("up")
    assert conjuncts(_content("Lift the cup."))[0].name == "pickUp"  # a verb to teach, as "pick up"


def test_a_verb_said_as_a_second_command_is_kept():
    r = nlu.parse("Look at the cup and then wave it", "human")
    assert [conjuncts(p.args[2])[0].name for p in r.parts] == ["look", "wave"]
