"""Commanders' and house users' shapes of the ninth session (docs/language/dialogue.md 17-21): a claim
about "it" with a place answering which one, the which-question asked again naming the word it lacks,
a number or a place said alone, a wish said before a request, where a thing goes said back whole."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.dialogue import remarks
from engine.language import numbers_alone
from engine.nlu import run_ons
from engine.nlu.parser import parse
from tests.nlu import corpus

HANDING_OVER = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
                "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.",
                "@human releaseObject knife")


def _done(text: str, before: tuple[str, ...] = (), after: tuple[str, ...] = ()):
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, before, text, after)
    assert settled, text
    return table.said(mark), [":".join((name, *args)) for name, args in table.requested(mark)]


@pytest.mark.parametrize("text, block", [
    ("It's next to the plate.", "red_block"), ("it is on the left side", "blue_block"),
    ("Its the one closest to the plate", "red_block"), ("Yes, it is beside the plate", "red_block"),
])
def test_a_claim_about_it_with_a_place_answers_which_one(text, block):
    said, asked = _done(text, ("Grab the block.",))
    assert said == ["Ok."] and asked[0].startswith(f"graspObject:{block}")


def test_an_answer_with_a_word_it_lacks_says_the_word_and_asks_again():
    said, asked = _done("It's on the top shelf.", ("Grab the block.",))
    assert asked == [] and len(said) == 1
    assert "'shelf'" in said[0] and said[0].endswith("Which block do you mean, the blue one or the red one?")


def test_a_negated_claim_is_not_read_as_the_one_described():
    said, asked = _done("No, it is not next to the plate", ("Grab the block.",))
    assert not any(a.startswith("graspObject:red_block") for a in asked)


@given(st.sampled_from(["two", "three", "four", "five", "ten", "4", "7"]), st.sampled_from(["", ".", "!"]))
def test_a_number_alone_counts_nothing(number, stop):
    result = parse(f"{number}{stop}", "human")
    assert result.ok and numbers_alone.counts_nothing(result.semantics.args[2])
    assert numbers_alone.of_what(f"{number}{stop}") == f"{number[:1].upper()}{number[1:]} of what?"


@pytest.mark.parametrize("text", ["two blocks", "the red block", "two red ones", "the other one"])
def test_a_count_of_a_kind_is_no_number_alone(text):
    result = parse(text, "human")
    assert not (result.ok and numbers_alone.counts_nothing(result.semantics.args[2]))


def test_four_alone_asks_what_is_counted_not_about_a_thing_in_sight():
    said, asked = _done("four")
    assert said == ["Four of what?"] and asked == []


def test_a_place_alone_asks_what_goes_there_and_the_answer_completes_the_placement():
    said, asked = _done("on the plate")
    assert said == ["What should I put on the plate?"] and asked == []
    said, asked = _done("The knife.", ("On the plate.",))
    assert said == ["Ok."] and len(asked) == 1 and asked[0].startswith("placeObject:knife:plate")


def test_a_place_alone_after_a_placement_still_corrects_its_place():
    said, asked = _done("on the plate", ("Put the cup on the knife.",))
    assert asked and asked[0].startswith("placeObject:cup:plate")


@pytest.mark.parametrize("wish", ["i want to watch tv", "i'd really like to read", "we need to leave soon",
                                  "i would like to drink something"])
@pytest.mark.parametrize("request_", ["bring me the cup", "get us the cup", "can you bring me the cup"])
def test_a_wish_said_first_is_the_reason_of_the_request_after_it(wish, request_):
    assert run_ons.marked(f"{wish} {request_}") == request_


@pytest.mark.parametrize("text, marked", [
    ("i want to see if you bring me the cup", "i want to see if you bring me the cup"),
    ("i want you to bring me the cup", "i want you to bring me the cup"),
    ("i want to go to bed", "i want to go to bed"),
    ("i would like to read a magazine can you bring me one", "i would like to read a magazine. can you bring me one"),
    ("i want to jump in the shower can you turn it on", "i want to jump in the shower. can you turn it on"),
])
def test_a_wish_whose_request_needs_it_or_is_no_request_is_kept(text, marked):
    assert run_ons.marked(text) == marked


def test_a_want_said_twice_is_one_handing_over():
    said, asked = _done("i would like a cup can you get me a cup", HANDING_OVER, ("@human graspObject cup",))
    assert [a.split(":")[0] for a in asked] == ["graspObject", "moveObject", "releaseObject"]


def test_a_wish_then_a_handing_over_hands_it_over():
    said, asked = _done("i want to watch tv bring me the cup", HANDING_OVER, ("@human graspObject cup",))
    assert asked[0].startswith("graspObject:cup") and [a.split(":")[0] for a in asked][1:] == ["moveObject", "releaseObject"]


def test_where_a_thing_goes_in_a_place_it_lacks_is_said_back_whole():
    said, _ = _done("The red block goes in in the cabinet.")
    assert said == ["I cannot put the red block in the cabinet: I do not know what a cabinet is."]


@pytest.mark.parametrize("text, back", [
    ("the module goes in in locker Z", "the module goes in locker Z"),
    ("I know that that is the cup", "I know that that is the cup"),
])
def test_a_remark_gives_a_word_typed_twice_back_once(text, back):
    assert " ".join(remarks.said_words(text)) == back


@pytest.mark.parametrize("text, kept", [
    ("move in front of the door i in front of you", "move in front of the door in front of you"),
    ("put the cup i into the plate", "put the cup into the plate"),
    ("can i insert the cup", "can i insert the cup"),
])
def test_an_i_broken_off_before_in_is_dropped(text, kept):
    from engine.nlu import utterances
    from engine.nlu.lexicon import load

    assert " ".join(utterances.words(text, load())) == kept


@pytest.mark.parametrize("text, back", [
    ("Capacitors don't have connectors", "I take it that capacitors do not have connectors; there is nothing for me to do."),
    ("emitters have a pattern on the front",
     "I take it that emitters have a pattern on the front; there is nothing for me to do."),
    ("yes, but there are three objects that look like remotes",
     "I take it that there are three objects that look like remotes; there is nothing for me to do."),
])
def test_what_is_said_of_every_thing_of_a_kind_it_lacks_is_taken_as_a_remark(text, back):
    said, asked = _done(text)
    assert said == [back] and asked == []


@pytest.mark.parametrize("text", ["always do it", "let's go to the doorway", "news is good"])
def test_a_word_ending_in_s_that_is_no_plural_opens_no_remark(text):
    assert remarks.reply(text) is None


@pytest.mark.parametrize("text", ["they are on the panel next to the cabinet", "it is the cabinet with brown doors",
                                  "its the top left shelf"])
def test_a_claim_about_a_pronoun_with_nothing_mentioned_is_a_remark(text):
    said, asked = _done(text)
    assert len(said) == 1 and said[0].startswith("I take it that ") and asked == []


@pytest.mark.parametrize("text", ["grab it", "is it red?"])
def test_a_command_or_question_with_such_a_pronoun_still_asks_what_it_is(text):
    said, _ = _done(text)
    assert said == ["Sorry, I do not know what you mean: nothing is in focus for 'it' to refer to."]


def test_what_the_robot_did_said_to_it_is_no_command():
    said, asked = _done("<X: you found ten doorways>")
    assert asked == [] and not said[0].startswith("I cannot you")
    said, _ = _done("you grab the doorway")
    assert said == ["I cannot grab the doorway: I do not know what a doorway is."]


@given(st.sampled_from(["", "and ", "okay ", "robot "]), st.sampled_from(["your", "the"]), st.sampled_from(["left", "right"]),
       st.sampled_from(["turn", "rotate", "pivot", "look"]), st.sampled_from(["", " thirty degrees", " a little"]))
def test_a_direction_said_before_a_turn_goes_after_it(opener, whose, side, verb, measure):
    from engine.nlu import fronted_turns

    said = f"{opener}to {whose} {side} {verb}{measure}"
    assert fronted_turns.turn_after(said) == f"{opener}{verb}{measure} to {whose} {side}"


@pytest.mark.parametrize("text", ["to your left turn right", "to the left of the cup put the knife", "turn to your left",
                                  "go to the left"])
def test_words_with_no_direction_said_first_are_kept(text):
    from engine.nlu import fronted_turns

    assert fronted_turns.turn_after(text) == text


def test_a_fronted_direction_turns_the_gaze_that_way():
    said, asked = _done("to your left turn thirty <pause> degrees")
    assert asked == ["look:left"]


@pytest.mark.parametrize("text, kept", [("can you um look left", "can you look left"),
                                        ("grab uh find the cup", "find the cup")])
def test_a_hesitation_after_you_repairs_no_verb(text, kept):
    from engine.nlu import utterances
    from engine.nlu.lexicon import load

    assert " ".join(utterances.words(text, load())) == kept
