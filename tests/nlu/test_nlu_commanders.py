"""Commanders in a dialogue (ARL SCOUT, ARL HuRDL; docs/language/dialogue.md, "Commanders"): a
transcript's marks read as what they stand for, a call for attention answered "Yes?", an okay to
what the robot said taken, a yes to "What should I do with X?" asking again, a turn toward a
compass point refused in one sentence, and "X goes on Y" as a placement when no task is shown."""

from __future__ import annotations

from hypothesis import given, strategies as st

from engine.nlu import transcripts
from tests.nlu.corpus import Table
from tests.nlu.test_nlu_dialogue_family import _requested, _said

SOUNDS = ("<pause>", "<pause .49>", "<long pause>", "<throat clear>", "<notification noise>", "<laughter>",
          "<unintelligible>", "<xxx unintelligible>", "<lip smack>", "<cut off>")
WORDS = ("grab", "the", "cup", "look", "left", "point", "at", "knife", "red", "block", "okay")


@given(st.lists(st.sampled_from(WORDS), min_size=1, max_size=6), st.lists(st.sampled_from(SOUNDS), max_size=4),
       st.randoms(use_true_random=False))
def test_a_sound_or_a_pause_anywhere_leaves_the_words_as_said(words, sounds, rnd):
    marked = list(words)
    for sound in sounds:
        marked.insert(rnd.randrange(len(marked) + 1), sound)
    assert transcripts.spoken(" ".join(marked)) == " ".join(words)


@given(st.text(alphabet="ab <>:.,x", max_size=30))
def test_any_text_is_read_without_a_bracket_left(text):
    spoken = transcripts.spoken(text)
    assert "<" not in spoken and (">" not in spoken or "<" not in text)


def test_a_broken_off_word_and_a_word_said_aside_are_read_as_said():
    assert transcripts.spoken("tak<disfl> take a picture") == "take a picture"
    assert transcripts.spoken("<X: how many doorways were there>") == "how many doorways were there"
    assert transcripts.spoken("on the left <lef>") == "on the left"
    assert transcripts.spoken("<X: okay <unintelligible>") == "okay"
    assert transcripts.spoken("grab the cup") == "grab the cup"


def test_a_command_with_pauses_and_a_broken_off_word_is_done():
    assert _requested(Table(), "<pause> poi<disfl> point at the <pause .4> knife") == [("pointTo", ("knife",))]


def test_a_call_for_attention_or_a_sound_alone_is_answered_yes():
    for line in ("Simon?", "robot", "hey robot", "<throat clear>", "um"):
        assert _said(Table(), line) == ["Yes?"], line
    assert _said(Table(), "Hello Simon!")[0].startswith("Hello")


def test_an_okay_to_what_the_robot_said_is_taken_and_a_bare_yes_still_asked_nothing():
    table = Table()
    table.line("Look left.")
    assert _said(table, "okay") == ["Ok."]
    assert _said(table, "Yes.") == ["I did not ask anything."]


def test_a_yes_to_what_should_i_do_with_a_thing_asks_again_and_the_question_stays_open():
    table = Table()
    assert _said(table, "The red block.") == ["What should I do with the red block?"]
    again = _said(table, "Yes.")
    assert len(again) == 1 and again[0].startswith("Yes, but what should I do with the red block") and again[0].endswith("?")
    assert _requested(table, "Grab it.") == [("graspObject", ("red_block",))]


def test_a_no_to_what_should_i_do_with_a_thing_lets_it_go():
    table = Table()
    table.line("The red block.")
    assert _said(table, "No.") == ["Ok, I will leave it."]


def test_a_turn_toward_a_compass_point_is_refused_in_one_sentence_and_nothing_moves():
    for line in ("face west", "turn ten degrees south", "pivot northeast <pause .44>", "turn to the north east"):
        table = Table()
        said = _said(table, line)
        assert len(said) == 1 and said[0].startswith("I cannot tell which way"), (line, said)
        assert table.requested(0) == []
    assert _said(Table(), "go north")[0].startswith("I cannot move myself")


def test_where_a_thing_goes_is_where_it_is_put_when_no_task_is_shown():
    assert _requested(Table(), "The cup goes on the plate.") == [("placeObject", ("cup", "plate"))]
    table = Table()
    table.line("Find the knife.")
    assert _requested(table, "It belongs on the plate.") == [("placeObject", ("knife", "plate"))]
    assert _said(Table(), "The cup goes in the locker")[0].startswith("Sorry, I cannot do that: there is no locker")


def test_an_answer_to_which_one_that_does_not_say_which_asks_the_same_question_again():
    table = Table()
    asked = _said(table, "Grab the block.")
    again = _said(table, "it has a dot on the side")
    assert len(again) == 1 and again[0].endswith(asked[0]) and again[0] != asked[0]
    assert _requested(table, "the red one") == [("graspObject", ("red_block",))]


@given(st.sampled_from(("Are you done?", "Do you know the way?", "Can you see the shelf?", "Is it done?")))
def test_a_question_asked_back_to_which_one_is_no_answer_that_fails_to_say_which(question):
    table = Table()
    asked = _said(table, "Grab the block.")
    again = _said(table, question)
    assert not any(asked[0] in s for s in again), again
    assert _requested(table, "the red one") == [("graspObject", ("red_block",))]


def test_a_number_said_with_hundred_and_is_one_measure_and_the_look_is_done():
    table = Table()
    said = _said(table, "pivot one hundred and eighty degrees right")
    assert "'one hundred and eighty degrees'" in said[0]
    assert table.requested(0) == [("look", ("right",))]
