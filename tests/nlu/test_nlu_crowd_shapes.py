"""Shapes of HuRIC's spoken house-robot commands and SHRDLURN's typed block commands (issue 27.3;
docs/language/terse.md sections 2 and 4, docs/language/words.md section 7): a place on a screen's
grid refused, a request run on after a want, the recipient of a handing over said after the thing,
a rank or a plural typed without its determiner, a shade of a colour, two things said by colour
alone, meeting said as a pleasure. On the kinematic handover table (tests/nlu/corpus.py)."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.language import grid_places
from engine.nlu import run_ons, typed_noun_phrases
from engine.nlu.lexicon import load
from tests.nlu import corpus

HANDING_OVER = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.", "I will grab the knife.",
                "@human graspObject knife", "Release the knife.", "That is how you pass me the knife.",
                "@human releaseObject knife")
_WORDS = st.sampled_from(["grab", "the", "cup", "red", "block", "on", "plate", "put", "it", "please", "blue", "knife",
                          "next", "to", "and", "then", "point", "at", "a", "spoon", "left", "of"])


def _done(text: str, before: tuple[str, ...] = (), after: tuple[str, ...] = ()):
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, before, text, after)
    assert settled, text
    return table.said(mark), table.requested(mark)


# ---- a place on a screen's grid ------------------------------------------------------------------

@pytest.mark.parametrize("text, place", [
    ("add red blocks on row two column one", "row two column one"), ("remove the red block from column 2", "column 2"),
    ("add blue block to columns 2 and 3", "columns 2 and 3"), ("remove two brown from first layer.", "the first layer"),
    ("add a red block to the last stack", "the last stack"), ("add orange block level two position 1", "level two position 1"),
    ("add orange to even", "the even columns"), ("put the cup in the third column", "the third column"),
])
def test_a_grid_place_is_refused_naming_it_and_nothing_is_done(text, place):
    said, requested = _done(text)
    assert requested == []
    assert said == [f"I cannot find {place}: the things on this table are not in rows, columns or levels."]


@pytest.mark.parametrize("text", [
    "the block in the second row", "Move the red block one space to the left", "put it on top of the stack",
    "stack 1 red block on the blue block", "put the red block on the plate", "stack the blocks",
    "with both the top and bottom level with the blue block", "rem blk pos 1",
])
def test_words_of_a_grid_that_name_no_grid_place_are_left_to_the_grammar(text):
    assert grid_places.named(text) is None


@given(st.lists(_WORDS, min_size=1, max_size=10).map(" ".join))
def test_words_with_no_grid_word_name_no_grid_place(text):
    assert grid_places.named(text) is None


@given(st.sampled_from(["row", "column", "level", "position"]), st.integers(1, 40), st.lists(_WORDS, max_size=5))
def test_a_grid_word_with_its_number_is_named_as_said(grid, n, rest):
    text = " ".join(["put", "the", "cup", "in", grid, str(n), *rest])
    assert grid_places.named(text).startswith(f"{grid} {n}")


# ---- a request run on after a want, the recipient said after the thing -----------------------------

@pytest.mark.parametrize("text", [
    "i would like the cup can you bring me one", "i need a cup can you get me one",
    "there 's a cup on the table can you bring it to me", "we need the cup would you bring it",
    "i am thirsty can you bring me the cup", "robot go get a cup for me", "carry me the cup please",
])
def test_a_run_on_request_hands_the_thing_over_once(text):
    said, requested = _done(text, HANDING_OVER, ("@human graspObject cup",))
    assert [name for name, _ in requested] == ["graspObject", "moveObject", "releaseObject"]
    assert requested[0][1][0] == "cup" and said == ["Ok."]


@given(st.sampled_from(["cup", "knife", "red block", "plate"]), st.sampled_from(["a", "the", "some"]),
       st.sampled_from(["i need", "i would like", "we want", "there is"]), st.sampled_from(["can", "could", "would"]))
def test_the_wanted_thing_takes_the_place_of_the_requests_pronoun(noun, det, want, modal):
    text = f"{want} {det} {noun} {modal} you get me one"
    assert run_ons.marked(text) == f"{modal} you get me {det} {noun}"


@given(st.lists(_WORDS, min_size=1, max_size=12).map(" ".join))
def test_words_with_no_request_after_a_statement_are_kept(text):
    assert run_ons.marked(text) == text
    assert run_ons.for_me(text) == text


@given(st.sampled_from(["get", "bring", "fetch"]), st.sampled_from(["the cup", "a red block", "my knife"]),
       st.sampled_from(["me", "us"]))
def test_the_recipient_said_after_the_thing_is_said_before_it(verb, thing, whom):
    assert run_ons.for_me(f"please {verb} {thing} for {whom}") == f"please {verb} {whom} {thing}"


def test_what_a_statement_says_of_what_is_not_wanted_is_its_own_sentence():
    assert run_ons.marked("i would like to read a magazine can you bring me one") == (
        "i would like to read a magazine. can you bring me one")
    assert run_ons.marked("what can you see") == "what can you see"
    assert run_ons.marked("i think you can grab it") == "i think you can grab it"


@pytest.mark.parametrize("text, room", [
    ("let 's go get my book in the living room", "living room"), ("go fetch the cup from the bedroom", "bedroom"),
    ("go look for my keys in the office", "office"),
])
def test_going_said_before_the_verb_asked_for_refuses_the_verb_with_its_room(text, room):
    said, requested = _done(text)
    assert requested == [] and len(said) == 1
    assert said[0].endswith(f"I am an arm at this table, not in the {room}.")


# ---- a rank, a plural or a shade typed as people type them --------------------------------------

@pytest.mark.parametrize("said, read", [
    ("remove first block", "remove the first block"), ("grab leftmost blue", "grab the leftmost blue"),
    ("add red block to first block", "add red block to the first block"), ("remove top red block", "remove the top red block"),
])
def test_a_rank_typed_without_its_determiner_gets_the(said, read):
    assert " ".join(typed_noun_phrases.rank_with_the(load(), said.split())) == read


@pytest.mark.parametrize("said, read", [
    ("remove the rightmost red", "remove the rightmost red one"), ("grab the top reds", "grab the top red ones"),
])
def test_a_colour_after_a_rank_is_the_thing_of_that_colour(said, read):
    assert " ".join(typed_noun_phrases.colour_after_rank(load(), said.split())) == read


@given(st.lists(_WORDS, min_size=1, max_size=10))
def test_the_typed_readings_only_add_words(ws):
    for rewrite in (typed_noun_phrases.rank_with_the, typed_noun_phrases.colour_after_rank):
        out = rewrite(load(), ws)
        assert out is None or [w for w in out if w not in ("the", "one", "ones")] == [w for w in ws if w not in ("one", "ones")]


@pytest.mark.parametrize("text, grasped", [
    ("grab the dark blue block", "blue_block"), ("grab light red block", "red_block"), ("grab the pale-blue cup", "cup"),
])
def test_a_shade_of_a_colour_is_the_colour(text, grasped):
    _, requested = _done(text)
    assert requested == [("graspObject", (grasped,))]


def test_a_shade_word_alone_is_kept():
    assert typed_noun_phrases.without_shades(load(), "turn on the light") == "turn on the light"
    assert typed_noun_phrases.without_shades(load(), "a light cup") == "a light cup"


@pytest.mark.parametrize("text", ["put red ones on blue ones", "put red things on top of blue things",
                                  "stack red objects on the blue objects"])
def test_a_plural_typed_without_its_determiner_is_put_where_said(text):
    _, requested = _done(text)
    assert requested == [("placeObject", ("red_block", "blue_block"))]


@pytest.mark.parametrize("text, requested", [
    ("put reds on the plate", [("placeObject", ("red_block", "plate"))]),
    ("remove reds and blue", []),
    ("point at silvers", [("pointTo", ("knife",)), ("pointTo", ("spoon",))]),
])
def test_a_colour_in_the_plural_is_the_things_of_that_colour(text, requested):
    said, done = _done(text)
    assert done == requested
    assert "reds" not in " ".join(said) and "silvers" not in " ".join(said)


# ---- two things said by colour alone ------------------------------------------------------------

@pytest.mark.parametrize("text, moved, onto", [
    ("put red on blue", "red_block", "blue_block"), ("stack blue on red", "blue_block", "red_block"),
])
def test_two_things_said_by_colour_alone_are_of_one_kind(text, moved, onto):
    _, requested = _done(text)
    assert requested == [("placeObject", (moved, onto))]


def test_a_thing_said_by_colour_alone_with_no_other_is_still_asked_about():
    said, requested = _done("point at blue")
    assert requested == [] and said == ["Which one do you mean, the block or the cup?"]


def test_a_noun_said_keeps_its_own_reading():
    _, requested = _done("put the red block on the blue cup")
    assert requested == [("placeObject", ("red_block", "cup"))]


# ---- meeting -------------------------------------------------------------------------------------

@pytest.mark.parametrize("text", ["it's nice to meet you", "pleased to meet you", "Nice meeting you.", "I am glad to meet you"])
def test_meeting_said_as_a_pleasure_is_met(text):
    said, requested = _done(text)
    assert requested == [] and said == ["Nice to meet you too! I am ready."]


@pytest.mark.parametrize("said, read", [
    ("remove all", "remove all the things"),
    ("move all", "move all the things"),
    ("remove all but red", "remove all the things except the red one"),
    ("remove all blocks except blue block", "remove all the blocks except the blue block"),
])
def test_all_typed_for_all_the_things_and_but_for_except(said, read):
    assert typed_noun_phrases.all_typed(load(), said) == read


@pytest.mark.parametrize("said", [
    "that is all", "all done", "is that all", "take away all blocks but left red block",  # a side or a rank in the
    "remove all except sixth",  # exception is not excluded by the references: left as typed, not understood
])
def test_all_not_typed_as_a_verbs_object_or_with_an_exception_it_cannot_exclude_is_left_as_typed(said):
    assert typed_noun_phrases.all_typed(load(), said) == said


@given(st.lists(_WORDS | st.sampled_from(["all", "but", "except", "remove", "blocks", "red", "left"]),
                min_size=1, max_size=8).map(" ".join))
def test_all_typed_gives_text_with_every_word_typed_kept(text):
    out = typed_noun_phrases.all_typed(load(), text).split()
    assert set(text.split()) - {"but"} <= set(out)
    assert "but" in out or "but" not in text.split() or "except" in out  # "all but cup": "all the things except the cup"


def test_a_piece_is_a_thing_whatever_its_kind():
    said, requested = _done("put red pieces on top of blue pieces")
    assert requested[-1][0] == "placeObject" and requested[-1][1][:2] == ("red_block", "blue_block"), said
    assert _done("remove a red piece from left")[0] == ["Where should I put the red block?"]
