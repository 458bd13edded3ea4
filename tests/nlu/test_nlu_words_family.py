"""The function-word and plain-command families (issue 27.1/27.3/27.4): a request embedded in
another clause is the command it embeds; a reason after a command is set aside and said back; a
search until a thing is seen looks for it; a condition said first without a comma is read as one;
advice and conditional remarks are answered in one sentence; verbs the robot lacks are answered
by what they mean (turning round, opening and closing, the table itself, a pick and bring,
pictures)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.dialogue import remarks
from engine.language import pictures, places
from engine.nlu import clauses, dictionary, parse, requests
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table

COMMANDS = ("grab the knife", "point at the red block", "look at the cup", "find the plate", "look left",
            "grasp the blue block and then look up")
FRAMES = ("I would tell the robot to", "I'd ask you to", "we need you to", "I'm asking Simon to", "you have to",
          "you should", "the robot needs to", "your job is to", "the next step is to", "what I want you to do is",
          "all you have to do is", "try to", "try and", "make sure you", "don't forget to", "feel free to",
          "how about you", "why don't you", "would it be possible for you to", "can you help me",
          "it would be great if you could", "time to")
NEGATED = ("I don't want you to", "I would never ask you to", "try not to", "we do not need you to")


def _meaning(text: str):
    r = parse(text, "human")
    assert r.ok, (text, r.error)
    return r.parts or [r.semantics]


@settings(max_examples=80, deadline=None)
@given(st.sampled_from(FRAMES), st.sampled_from(COMMANDS))
def test_a_request_embedded_in_a_frame_means_the_command_it_embeds(frame, command):
    assert _meaning(f"{frame} {command}") == _meaning(command)


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(NEGATED), st.sampled_from(COMMANDS[:5]))
def test_a_negated_frame_asks_the_robot_not_to(frame, command):
    assert _meaning(f"{frame} {command}") == _meaning(f"do not {command}")


@pytest.mark.parametrize("said", ["you are to the left of the cup", "I want to teach you how to wave",
                                  "your job", "try the cup"])
def test_a_frame_without_a_verb_after_it_is_left_as_said(said):
    """'you are to the left of the cup' is a claim, not 'the left of the cup'; a lesson's start stays one."""
    verb = lambda w: w in load().verb_words or dictionary.is_verb(w)  # noqa: E731
    assert requests.without_frames(said.lower().split(), "Simon", verb)[:2] == said.lower().split()[:2]


REASONS = ("because I cannot see it", "as I do not know where it is", "so that I can take it",
           "since it is mine", "cause we need it")


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(COMMANDS[:5]), st.sampled_from(REASONS))
def test_a_reason_after_a_command_is_set_aside_and_kept_to_be_said(command, reason):
    r = parse(f"{command} {reason}", "human")
    assert r.ok and (r.parts or [r.semantics]) == _meaning(command)
    assert reason.lower() in r.ignored_words


def test_a_reason_is_said_back_from_the_robots_side():
    table = Table.after("Point at the plate because I cannot see it.")
    assert table.said()[0] == "I will point to the plate, because you cannot see it."
    assert [name for name, _ in table.requested()] == ["pointTo"]


@pytest.mark.parametrize("said, thing", [("Explore until you see the cup.", "cup"),
                                         ("Keep looking around till you spot the red block.", "red_block"),
                                         ("Stop turning when you see the plate.", "plate"),
                                         ("Scan the table until you find the knife.", "knife")])
def test_a_search_until_a_thing_is_seen_looks_for_it(said, thing):
    assert Table.after(said).requested() == [("findObject", (thing,))]


def test_a_verb_that_is_no_search_keeps_its_clause():
    """'wave until you see the cup': a condition it cannot watch for while it acts, not a search."""
    r = parse("wave until you see the cup", "human")
    assert "findObject" not in r.text_form


def test_looking_around_looks_one_way_then_the_other():
    assert [args for _, args in Table.after("Look around.").requested()] == [("left",), ("right",)]


def _verbs(w: str) -> bool:
    return w in load().verb_words or dictionary.is_verb(w)


def _command_verbs(w: str) -> bool:
    return w in load().verb_words or (dictionary.is_verb(w) and dictionary.NOUN not in dictionary.kinds(w))


@pytest.mark.parametrize("said, marked", [
    ("if you can't tell me go over to it", "if you can't tell me, go over to it"),
    ("when you see the cup grab it", "when you see the cup, grab it"),
    ("if the cup is on the plate point at it", "if the cup is on the plate, point at it"),
    ("if you want to grab it pick it up", "if you want to grab it, pick it up"),
    ("If you see the cup, grab it", "If you see the cup, grab it"),
    ("if you can grab it", "if you can grab it")])
def test_a_condition_said_first_without_a_comma_has_its_end_marked(said, marked):
    assert clauses.with_comma(said, _verbs, _command_verbs) == marked


@settings(max_examples=40, deadline=None)
@given(st.text(alphabet="abcdefghij ,'", max_size=40))
def test_marking_a_condition_only_ever_adds_one_comma(text):
    marked = clauses.with_comma("if " + text, _verbs, _command_verbs)
    assert marked.replace(", ", " ", 1).split() == ("if " + text).split() or marked == "if " + text


@pytest.mark.parametrize("said, reply", [
    ("Keep in mind that I can't see your screen.", "I take it that you can not see my screen; there is nothing for me to do."),
    ("If you don't see it, it might be in the box.",
     "I take it that if I do not see it, it might be in the box; there is nothing for me to do."),
    ("Just so you know, my sister will come later.", "I take it that your sister will come later; there is nothing for me to do.")])
def test_advice_and_a_conditional_remark_are_said_back_in_one_sentence(said, reply):
    assert remarks.reply(said) == reply


def test_a_conditional_step_in_a_lesson_is_no_remark():
    assert not remarks.is_remark("grab it") and remarks.is_remark("it might be in the box")


@pytest.mark.parametrize("kind, opens", [("box", True), ("jar", True), ("door", True), ("fridge", True),
                                         ("plate", False), ("cup", False), ("spoon", False), ("block", False)])
def test_what_opens_and_closes_is_wordnets_containers_doors_and_rooms_but_not_tableware(kind, opens):
    assert places.opens_and_closes(kind) is opens


def test_closing_what_does_not_close_is_refused_saying_so_and_the_thing_stays_in_focus():
    table = Table.after("Close the plate.")
    assert table.said() == ["I cannot close the plate: a plate does not open or close."]
    assert table.requested() == []
    table.line("Point at it.")
    assert table.requested()[-1] == ("pointTo", ("plate",))


@pytest.mark.parametrize("said, reply", [
    ("Set the table.", "I do not know how to set the table yet. You can teach me: say 'I will teach you to set the table'."),
    ("Grab the table.", "I cannot grasp the table: it is the table I work at; I can act on the things on it."),
    ("Turn around.", "I cannot turn around: I am an arm fixed to the table; I can look left, right, up, down or straight ahead.")])
def test_a_verb_it_lacks_is_answered_by_what_it_means(said, reply):
    table = Table.after(said)
    assert table.said() == [reply] and table.requested() == []


def test_a_pick_and_bring_before_a_hand_over_is_taught_offers_the_pick_and_does_it_on_yes():
    table = Table.after("Fetch a cup from the table.")
    assert table.said() == ["I have not learned to bring things to you yet. Shall I grasp the cup?"]
    assert table.requested() == []
    table.line("Yes.")
    assert table.requested() == [("graspObject", ("cup",))]


@pytest.mark.parametrize("said, asks", [("take a picture of that let's see what we've got", True),
                                        ("snap a quick photo of the cup", True), ("photograph the knife", True),
                                        ("take the cup", False), ("take a look at the cup", False)])
def test_a_picture_asked_for_is_found_by_wordnets_representations(said, asks):
    assert pictures.asked(said, "Simon") is asks


@pytest.mark.parametrize("said, first", [
    ("grab the red block if it is on the plate", "if the red block is on the plate, grab it"),
    ("find the spoon if you cannot see the knife", "if you cannot see the knife, find the spoon"),
    ("Look at me if you can", "Look at me if you can"),  # a courtesy, no condition
    ("grab it if possible", "grab it if possible")])
def test_a_condition_said_after_its_command_is_said_first(said, first):
    assert clauses.condition_first(said, load().is_function_word) == first


def test_a_condition_said_after_its_command_is_checked_not_left_out():
    table = Table.after("Point at the red block if it is on the plate.")
    assert table.said() == ["The red block is not on the plate, so I did not point at it."]
    assert table.requested() == []


@pytest.mark.parametrize("word, acted_on", [("kitchen", True), ("doorway", True), ("corridor", True),
                                            ("edge", False), ("side", False), ("corner", False)])
def test_a_thing_acted_on_is_a_place_only_when_built_not_a_part_of_a_thing(word, acted_on):
    assert places.is_place(word, places.BUILT_PLACES) is acted_on
