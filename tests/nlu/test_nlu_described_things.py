"""A thing described as people describe it (docs/language/descriptions.md section 6, tenth session):
a landmark the robot does not see (issue 27.4), a size word it lacks but WordNet relates to one,
"more" with a size word, sizes that tie in a command, a colour said through the noun "colour",
shapes from the dimensions, a degree before a size or a place, the back and the front of a layout,
a particle's word after an article, and "that's the ... one" answering which one. Phrasings written
for this test (none taken from a corpus), on the handover table (tests/nlu/corpus.py)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import colour_nouns, degree_words, shapes, size_senses
from engine.nlu.lexicon import load
from tests.nlu.corpus import Table


def _done(*lines: str) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    """What the robot said and asked of the world for the last line, after the others."""
    table = Table.after(*lines[:-1])
    mark = len(table.journal.entries)
    table.line(lines[-1])
    assert table.replays()
    return table.said(mark), table.requested(mark)


def _acted_on(*lines: str) -> list[str]:
    """The things the last line's primitives act on, in order."""
    return [args[0] for _, args in _done(*lines)[1]]


# ---- a landmark not in sight (issue 27.4) ------------------------------------------------------

@pytest.mark.parametrize("text, thing, unseen", [
    ("grab the red block behind the bowl", "red_block", "bowl"),
    ("point at the cup next to the fork", "cup", "fork"),
    ("grab the knife near the vase", "knife", "vase"),
])
def test_a_landmark_not_in_sight_leaves_the_thing_it_describes_done_and_said(text, thing, unseen):
    said, done = _done(text)
    assert [args[0] for _, args in done] == [thing]
    assert f"I see no {unseen}" in said[0]


def test_a_landmark_not_in_sight_among_several_of_the_kind_asks_which_and_says_why():
    said, done = _done("grab the block behind the bowl")
    assert done == []
    assert said == ["I see no bowl. Which block do you mean, the blue one or the red one?"]


def test_the_table_is_no_landmark_out_of_sight():
    said, _ = _done("grab the block at the back of the table")
    assert not any("I see no table" in s for s in said)


def test_a_question_about_a_landmark_not_in_sight_is_still_answered_as_such():
    said, _ = _done("is the cup next to the bowl?")
    assert "bowl" in said[0] and "?" not in said[0]


# ---- size words: WordNet's senses, "more", ties ------------------------------------------------

@pytest.mark.parametrize("text, thing, meant", [
    ("point at the lankiest object", "cup", "tallest"),
    ("point at the skinniest silver thing", "spoon", "thinnest"),
    ("grab the bulkiest item on the table", "cup", "largest"),
    ("point at the slender knife", "knife", "thin"),
])
def test_an_adjective_the_robot_lacks_is_read_as_the_size_word_it_means_and_said_back(text, thing, meant):
    said, done = _done(text)
    assert done[0][1][0] == thing
    assert f"to mean '{meant}'" in said[0]


def test_size_senses_keep_the_degree_and_leave_words_of_no_size():
    sizes = frozenset(load().sizes)
    assert size_senses.size_word_meant("slimmer", sizes) == "thinner"
    assert size_senses.size_word_meant("teeniest", sizes) == "smallest"
    assert size_senses.size_word_meant("heavy", sizes) is None  # weight is no size here
    assert size_senses.size_word_meant("tall", sizes) is None  # a size word already


def test_more_with_a_size_word_is_its_comparative():
    said, done = _done("point at the more narrow silver thing")
    assert done == [("pointTo", ("spoon",))]
    said, _ = _done("is the knife more long than the spoon?")
    assert said[0].startswith("Yes")


@pytest.mark.parametrize("text", ["grab the big block", "point at the narrower block", "grab the tiny block"])
def test_sizes_that_tie_in_a_command_are_said_and_which_one_asked(text):
    said, done = _done(text)
    assert done == []
    assert "the same" in said[0] and said[0].endswith("the blue one or the red one?")


def test_sizes_that_tie_in_a_question_are_said_not_asked():
    said, _ = _done("is the large block to the right of the blue cup?")
    assert said == ["The blocks are both the same size, so neither is the large one."]


# ---- a colour said through the noun "colour" ------------------------------------------------

@pytest.mark.parametrize("text, thing", [
    ("grab the block whose colour is red", "red_block"),
    ("point at the block of blue colour", "blue_block"),
    ("grab the block that has a red colour", "red_block"),
    ("point at the one that is white in colour", "plate"),
    ("grab the blue-coloured block", "blue_block"),
    ("point at the block coloured red", "red_block"),
    ("grab the block with the colour blue", "blue_block"),
])
def test_a_colour_said_through_the_noun_colour_picks_that_colour(text, thing):
    assert _acted_on(text) == [thing]


@settings(max_examples=60, deadline=None)
@given(st.text(alphabet="abcdefghijklmnopqrstuvwxyz ,.", max_size=60))
def test_words_without_colour_are_left_as_said(text):
    assert "colo" in text or colour_nouns.as_adjectives(load(), text) == text


# ---- shapes from dimensions -----------------------------------------------------------------

def test_shapes_come_from_the_dimensions():
    assert shapes.of_size((0.05, 0.05, 0.05)) == {shapes.CUBIC}
    assert shapes.of_size((0.20, 0.024, 0.02)) == {shapes.OBLONG}
    assert shapes.of_size((0.06, 0.06, 0.09)) == frozenset()  # the cup
    assert shapes.of_size(()) == frozenset()


@settings(max_examples=60, deadline=None)
@given(st.tuples(*[st.floats(0.001, 1.0)] * 3))
def test_no_box_is_both_cubic_and_oblong(size):
    assert len(shapes.of_size(size)) <= 1


@pytest.mark.parametrize("text, thing", [
    ("point at the rectangular white thing", "plate"),
    ("point at the cubic thing that is red", "red_block"),
    ("grab the squarish blue thing", "blue_block"),
    ("point at the oblong silver object nearest to you", "knife"),
])
def test_a_shape_word_picks_the_things_of_that_shape(text, thing):
    assert _acted_on(text) == [thing]


def test_a_shape_is_answered_from_the_dimensions():
    assert _done("is the knife rectangular?")[0][0].startswith("Yes")
    assert _done("is the cup square?")[0][0].startswith("No")


def test_a_shape_word_names_no_kind_when_asked_which():
    said, _ = _done("grab the square one")
    assert said == ["Which one do you mean, the blue one or the red one?"]


# ---- a degree before a size or a place; the back of a layout; a particle's word as a noun -----

@pytest.mark.parametrize("text, thing", [
    ("grab the block that is fairly close to you", "red_block"),
    ("grab the block kind of far from you", "blue_block"),
    ("take the blue block way in the back", "blue_block"),
    ("grab the block in the back", "blue_block"),
    ("point at the frontmost block", "red_block"),
])
def test_a_degree_or_a_side_of_the_layout_keeps_the_thing_picked(text, thing):
    assert _acted_on(text) == [thing]


def test_a_degree_of_a_move_is_still_written_on_the_move():
    _, done = _done("Grab the cup.", "move it a little to the left")
    assert done == [("moveObject", ("cup", "left_a_bit"))]


def test_degree_words_before_anything_else_stay():
    assert degree_words.without_degrees(load(), "point at the pretty cup") == "point at the pretty cup"
    assert degree_words.without_degrees(load(), "show me the way to the plate") == "show me the way to the plate"


# ---- "that's the ... one" answering which one -----------------------------------------------

@pytest.mark.parametrize("answer, thing", [
    ("that's the red one", "red_block"),
    ("that is the one nearer to me", "blue_block"),
    ("thats the one closest to you", "red_block"),
    ("it would be the blue one", "blue_block"),
])
def test_that_is_the_one_answers_which_one(answer, thing):
    assert _acted_on("Grab the block.", answer) == [thing]
