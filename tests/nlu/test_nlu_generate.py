"""Replies the seeds show, generated from terms and a describe callback."""

from __future__ import annotations

from common.term_syntax import parse_term
from engine.wording.generate import (
    ambiguity_question,
    describe_agent,
    failure,
    ing,
    not_understood,
    objective,
    ok,
    unknown_action,
    verb,
)

NAMES = {"object_0": "the knife", "object_1": "the plate"}


def describe(ref_id: str) -> str:
    return NAMES.get(ref_id, "the " + ref_id.replace("_", " "))


def test_acknowledgement_and_unknown_actions():
    assert ok() == "Ok."
    assert unknown_action("pass") == "Sorry, I don't know how to do that."
    assert unknown_action("pickUp", "do not") == "Sorry, I do not know how to do that."


def test_failures_with_their_reason():
    assert failure(parse_term("findObject(self,object_0)"), "not_found", describe) == "I could not find the knife."
    assert failure(parse_term("graspObject(self,object_1)"), "not_able", describe) == "I was not able to grasp the plate."
    assert failure(parse_term("graspObject(human,object_1)"), "not_observed", describe) == "I did not see you grasp the plate."
    assert (failure(parse_term("moveObject(self,object_0,up)"), "simulation_lost", describe)
            == "The simulation went away while I was moving the knife.")
    assert failure(parse_term("pickUp(self,object_0)"), "not_able", describe) == "I was not able to pick up the knife."
    assert failure(parse_term("pass(self,human,object_1)"), "not_able", describe) == "I was not able to pass the plate."
    assert failure(parse_term("pass(self,human,object_1)"), "unknown_action", describe) == "Sorry, I don't know how to do that."


def test_the_objective_sentence():
    rels = [parse_term("Next_To(blue_block,blue_keystone)"), parse_term("Next_To(yellow_arch,yellow_block)")]
    assert objective(rels, describe) == (
        "I believe the objective is for the blue block to be next to the blue keystone "
        "and the yellow arch to be next to the yellow block."
    )
    assert objective([parse_term("Top_Of(blue_block,yellow_block)")], describe) == (
        "I believe the objective is for the blue block to be on top of the yellow block."
    )


def test_the_ambiguity_question_names_what_tells_the_candidates_apart():
    """Colour first, then type, then side, saying whose side it is (the robot's)."""
    colours = [("red", (0.5, 0.3, 0.8)), ("blue", (0.5, -0.3, 0.8))]
    assert ambiguity_question("block", colours) == "Which block do you mean, the blue one or the red one?"
    types = [("silver", (0.5, 0.3, 0.8), "knife"), ("silver", (0.6, -0.3, 0.8), "spoon")]
    assert ambiguity_question("one", types) == "Which one do you mean, the knife or the spoon?"
    sides = [("silver", (0.5, 0.3, 0.8), "knife"), ("silver", (0.5, -0.3, 0.8), "knife")]
    assert ambiguity_question("knife", sides) == "Which knife do you mean, the one on my left or the one on my right?"
    three = sides + [("silver", (0.5, 0.0, 0.8), "knife")]
    assert ambiguity_question("knife", three) == (
        "Which knife do you mean, the one on my left, the one in the middle or the one on my right?"
    )
    alike = [("silver", (0.5, 0.0, 0.8), "knife"), ("silver", (0.6, 0.0, 0.8), "knife")]
    assert ambiguity_question("knife", alike) == "Which knife do you mean? I can see 2 of them."


def test_not_understood_and_agents():
    assert not_understood("pass") == "I did not understand 'pass'."
    assert describe_agent("self", "human", "Simon") == "I"
    assert describe_agent("human", "human", "Simon") == "you"
    assert describe_agent("Simon", "human", "Simon") == "Simon"


def test_ing_forms():
    assert [ing(v) for v in ["move", "grasp", "grab", "pick up", "find", "release", "point to", "look"]] == [
        "moving", "grasping", "grabbing", "picking up", "finding", "releasing", "pointing to", "looking"]


def test_the_robot_names_each_action_of_the_lexicon_by_a_word_a_person_may_use():
    """The wording is below the parser, so it keeps its own verbs: an action added to the
    lexicon needs its verb in `engine.wording.generate._VERBS` (else it is said as its name's
    words, 'put object')."""
    from engine.nlu.lexicon import load

    lexicon = load()
    unnamed = {a: verb(a) for a in sorted(lexicon.action_words) if verb(a) not in [*lexicon.verb_phrases(a), a]}
    assert not unnamed, unnamed


def test_an_action_the_robot_learned_is_said_as_the_words_of_its_name():
    assert verb("goToLocation") == "go to location" and verb("tidy") == "tidy"
