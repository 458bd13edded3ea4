"""The frames around a command that add nothing to what is done (docs/language/words.md section 8): a
sequence phrase ("after that", "and afterwards", "and also"), a clause of purpose ("so as to free some
space", "to make space, ..."), a wanted state ("ensure that the cup ends up next to the plate", "the end
result should be the knife on the plate"), a degree in any words ("a touch", "ever so slightly", "all the
way"), and the closed class checked complete: no function word of English is ever an unknown word."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import (block_moves, degree_phrases, paths, reasons, restatements, sequence_words, utterances,
                        wanted_states)
from engine.nlu.lexicon import load
from schemas import events
from tests.nlu import leaks
from tests.nlu.corpus import Table


def _requested(table: Table) -> list[tuple[str, tuple[str, ...]]]:
    return [(name, tuple(args[:2])) for name, args in table.requested()]


def _verb(word: str) -> bool:
    return word in load().verb_words


def _in_order(ws: list[str]) -> list[str]:
    return sequence_words.in_order(ws, _verb, lambda words: words in load().phrases)


# --- sequence phrases ----------------------------------------------------------------------------
@pytest.mark.parametrize("text", ["Grab the knife and afterwards point at the plate.",
                                  "Grab the knife, and then also point at the plate.",
                                  "Grab the knife and next point at the plate.",
                                  "Grab the knife and after that, point at the plate."])
def test_a_sequence_phrase_after_and_joins_two_commands_done_in_order(text):
    table = Table.after(text)
    assert _requested(table) == [("graspObject", ("knife",)), ("pointTo", ("plate",))]
    assert not any("leaving out" in r or "did not understand" in r for r in table.said())


@pytest.mark.parametrize("text", ["Once that is done, point at the knife.", "After this, point at the knife.",
                                  "As a first step, point at the knife.", "To begin, point at the knife.",
                                  "When you are done, point at the knife."])
def test_a_sequence_phrase_said_first_is_dropped_unsaid(text):
    table = Table.after(text)
    assert _requested(table) == [("pointTo", ("knife",))]
    assert table.said() == ["Ok."]


def test_a_pointing_said_again_with_also_points_at_both():
    table = Table.after("Point at the cup and also at the knife.")
    assert _requested(table) == [("pointTo", ("cup",)), ("pointTo", ("knife",))]


def test_next_before_a_place_stays_a_place():
    ws = "put the cup and next to the plate".split()
    assert _in_order(ws) == ws
    assert _in_order("grab the cup and next find the plate".split()) == \
        "grab the cup and then find the plate".split()


@given(st.lists(st.sampled_from(["grab", "the", "cup", "and", "then", "next", "after", "that", "also", ",", "point",
                                 "at", "knife", "once", "done", "is", "to", "begin"]), max_size=12))
def test_sequence_words_only_drop_sequence_phrases_or_say_and_then(ws):
    out = _in_order(ws)
    def verbs(words):
        return [w for w in words if _verb(w) and w not in sequence_words.ORDER_WORDS]

    assert verbs(out) == verbs(ws)  # every command's verb kept, in order
    assert set(out) <= set(ws) | {"and", "then"}


# --- purposes --------------------------------------------------------------------------------------
@pytest.mark.parametrize("text, said", [
    ("Move the cup to the right of the plate so as to free some space.", "so as to free some space"),
    ("Put the knife beside the plate to keep the area neat.", "to keep the area neat"),
    ("In order to tidy up, put the knife on the plate.", "in order to tidy up"),
    ("To make space, push the red block left.", "to make space"),
    ("Grab the knife so as not to leave it lying around.", "so as not to leave it lying around")])
def test_a_clause_of_purpose_is_set_aside_and_given_back(text, said):
    table = Table.after(text)
    assert table.requested(), table.said()
    assert any(said in r and r.startswith("I will") for r in table.said()), table.said()


def test_a_bare_to_of_a_place_or_a_state_is_no_purpose():
    lex = load()
    for text in ("move the cup next to the plate", "give the cup to ada", "i want the cup to be on the plate"):
        ws = text.split()
        assert reasons.without_purpose(ws, lex) == (ws, [])


# --- wanted states ---------------------------------------------------------------------------------
@pytest.mark.parametrize("text, thing", [
    ("Ensure that the cup ends up next to the plate.", "cup"),
    ("See to it that the knife is on the plate.", "knife"),
    ("What I would like is for the cup to be beside the plate.", "cup"),
    ("Preferably the blue block would sit left of the cup.", "blue_block"),
    ("Have the blue block next to the knife.", "blue_block"),
    ("The end result should be the knife on the plate.", "knife"),
    ("The plan is to have the red block in front of the plate.", "red_block"),
    ("The idea is that the cup sits on the plate.", "cup")])
def test_a_wanted_state_is_brought_about(text, thing):
    table = Table.after(text)
    assert [(n, a[:1]) for n, a in _requested(table)] == [("placeObject", (thing,))], table.said()


def test_a_frame_around_no_place_is_left_as_said():
    places = block_moves.placement_pattern(load().placement_words)
    for text in ("ensure that you are careful", "have a look at the cup", "what i want is the cup"):
        assert wanted_states.as_wanted(text.split(), places) == text.split()


# --- degrees -----------------------------------------------------------------------------------------
@pytest.mark.parametrize("said", ["a touch", "ever so slightly", "just a tiny bit", "a smidge", "a tad", "a hair"])
def test_a_small_degree_in_any_words_is_a_bit(said):
    said_as = degree_phrases.as_named(f"move the cup {said} to the left".split(), load().degrees)
    assert said_as == "move the cup a bit to the left".split()


def test_a_degree_word_before_a_noun_is_no_degree():
    ws = "grab a little block and a tiny cup".split()
    assert degree_phrases.as_named(ws, load().degrees) == ws


def test_all_the_way_is_a_long_way():
    table = Table.after("Slide the red block all the way forward.")
    assert [n for n, _ in _requested(table)] == ["placeObject"] and "a lot" in table.said()[0]


# --- the closed class, checked complete ----------------------------------------------------------
# English's closed classes as grammars list them (the Penn Treebank's closed tags: DT, PDT, PRP, PRP$, WDT,
# WP, WP$, WRB, MD, IN, TO, CC, EX, RP, UH; and the closed adverbs), written here apart from the lexicon
CLOSED = """a an the this that these those all both each every either neither some any no another such what which
whose whichever whatever half i me my mine myself you your yours yourself yourselves he him his himself she her hers
herself it its itself we us our ours ourselves they them their theirs themselves one ones who whom whoever someone
somebody something anyone anybody anything everyone everybody everything nobody nothing none can could may might must
shall should will would ought need dare be am is are was were been being have has had do does did about above across
after against along alongside amid amidst among amongst around as at before behind below beneath beside besides
between beyond by despite down during except for from in inside into like near of off on onto out outside over past
per since than through throughout till to toward towards under underneath unlike until up upon via with within
without and or but nor so yet because although though while whilst whereas if unless whether once lest where when
why how wherever whenever whereby there here not never please sorry oh okay ok well yes yeah no hey thanks
then now also too again already still ever just only even very quite rather almost nearly enough else instead
otherwise anyway however therefore thus hence afterwards later soon meanwhile always often sometimes somewhere
anywhere everywhere elsewhere nowhere away back together apart""".split()


def test_every_closed_class_word_of_english_is_in_the_grammar():
    lex = load()
    missing = [w for w in CLOSED if not lex.is_function_word(w) and not lex.knows(w)]
    assert not missing, f"closed-class words the lexicon lacks: {missing}"


def test_a_reply_that_says_it_does_not_know_what_a_function_word_means_is_a_leak():
    assert leaks.leak("I will grasp the knife, leaving out 'afterwards': I don't know what 'afterwards' means.")
    assert leaks.leak("I will grasp the knife, leaving out 'shiny': I don't know what 'shiny' means.") is None
    assert not any(leaks.leak(r) for r in Table.after("Grab the knife and afterwards point at the plate.").said())


@pytest.mark.parametrize("text", ["hello i don t like robots", "it s on the plate", "you re holding the cup",
                                  "i can t see the cup"])
def test_a_contraction_typed_with_a_space_for_its_apostrophe_is_the_contraction(text):
    ws = utterances.words(text, load())
    assert "t" not in ws and "s" not in ws and "re" not in ws


@pytest.mark.parametrize("text", ["Grab the knife anyway.", "Grab the knife meanwhile.", "Grab the knife though."])
def test_a_closed_adverb_said_last_is_set_aside_unsaid(text):
    table = Table.after(text)
    assert _requested(table) == [("graspObject", ("knife",))]
    assert table.said() == ["Ok."]
    assert not table.records(events.WordJudged)


# --- a wanted move said of the thing, the way there, a sentence of result --------------------------------------
@pytest.mark.parametrize("said, command", [
    ("the red block should be taken from above the blue block and placed next to the plate",
     "place the red block next to the plate"),
    ("the red block has to move down from the blue block", "move the red block down from the blue block"),
    ("the cup should be put on the plate", "put the cup on the plate")])
def test_a_move_wanted_of_the_thing_is_the_command_of_its_last_verb(said, command):
    lex = load()
    assert wanted_states.as_moved(said.split(), lambda w: utterances._moving_verb(w, lex)) == command.split()


def test_a_move_told_in_the_past_stays_a_report():
    lex = load()
    ws = "the red block was moved next to the plate".split()
    assert wanted_states.as_moved(ws, lambda w: utterances._moving_verb(w, lex)) == ws


@pytest.mark.parametrize("said", ["move the red block up and place it beneath the blue block",
                                  "slide the red block up left beside the blue block",
                                  "push the red block right and then put it beneath the blue block"])
def test_the_way_said_before_the_place_is_left_to_the_robot(said):
    places = block_moves.placement_pattern(load().placement_words)
    assert paths.as_placed(said.split(), places)[:4] == "put the red block".split()


@pytest.mark.parametrize("said", ["move the cup left", "slide the cup left until it touches the plate",
                                  "move the cup left of the plate"])
def test_a_direction_alone_or_until_a_place_is_as_said(said):
    assert paths.as_placed(said.split(), block_moves.placement_pattern(load().placement_words)) == said.split()


def test_a_sentence_of_result_after_a_move_is_joined_to_it_and_others_are_not():
    assert restatements.joined(("Move X right of Y.", "Their sides should touch.")) == (
        "Move X right of Y, so that their sides should touch.",)
    kept = ("Move X right of Y.", "It should then be moved left.")  # a move of its own
    assert restatements.joined(kept) == kept
    told = ("The cup is blue.", "It should be on the plate.")  # no move before it
    assert restatements.joined(told) == told
