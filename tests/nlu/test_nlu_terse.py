"""Terse block-world commands as people type them to a blocks agent (issue 27.3,
docs/language/terse.md): stacking, adding what the robot cannot make, a thing named by the end of
the row or a colour alone, a group by a collective noun, "between", and "one" standing for a noun
said earlier in the same sentence. On the kinematic handover table (tests/nlu/corpus.py)."""

from __future__ import annotations

import pytest
from hypothesis import given, strategies as st

from engine.nlu import noun_phrases, parse
from engine.nlu.lexicon import load
from tests.nlu import corpus


def _done(text: str, before: tuple[str, ...] = ()) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, before, text, ())
    assert settled, text
    return table.said(mark), table.requested(mark)


@pytest.mark.parametrize("text, before", [
    ("stack the blocks", ()), ("Stack both blocks.", ()), ("make a stack of the blocks", ()),
    ("put the blocks on top of each other", ()), ("stack them up", ("Look at the red block and the blue block.",)),
])
def test_a_group_stacked_is_each_put_on_the_one_before(text, before):
    _, requested = _done(text, before)
    assert [name for name, _ in requested] == ["placeObject"]
    moved, onto = requested[0][1]
    assert {moved, onto} == {"red_block", "blue_block"}


def test_one_thing_stacked_with_no_place_asks_where():
    said, requested = _done("stack the red block")
    assert requested == [] and said == ["Where should I put the red block?"]


def test_stacking_on_a_thing_is_a_placement_on_it():
    _, requested = _done("stack red block on blue block")
    assert requested == [("placeObject", ("red_block", "blue_block"))]


@pytest.mark.parametrize("text, made", [
    ("add red block", "a new red block"), ("Add row of blue blocks", "new blue blocks"),
    ("add two red blocks", "new red blocks"), ("create a new block", "a new block"), ("add one red", "a new red one"),
    ("add a red block to the plate", "a new red block"),
])
def test_a_new_thing_is_refused_with_the_reason_and_nothing_moves(text, made):
    said, requested = _done(text)
    assert requested == [] and said == [f"I cannot make {made}: I can only move the things on this table."]


def test_a_thing_it_has_added_to_a_place_is_put_there():
    _, requested = _done("add the red block to the plate")
    assert requested == [("placeObject", ("red_block", "plate"))]


@pytest.mark.parametrize("text", ["point at the row of blocks", "point at row of blocks", "look at the pile of blocks",
                                  "find the stack of blocks"])
def test_a_collective_noun_is_the_group_of_its_things(text):
    _, requested = _done(text)
    assert sorted(args[0] for _, args in requested) == ["blue_block", "red_block"]


@pytest.mark.parametrize("said, meant", [("point at the leftmost", "point at the leftmost one"),
                                         ("point at rightmost block", "point at the rightmost block"),
                                         ("point at right end block", "point at the rightmost block"),
                                         ("point at the right most block", "point at the rightmost block")])
def test_an_end_of_the_row_said_as_typed_is_the_thing_there(said, meant):
    replies, requested = _done(said)
    assert (replies, requested) == _done(meant) and (requested or replies[0].startswith("Which one"))


def test_one_stands_for_the_noun_said_before_it_in_the_sentence():
    _, requested = _done("put the red block on the blue one")
    assert requested == [("placeObject", ("red_block", "blue_block"))]


@pytest.mark.parametrize("text", ["put the red block between the cup and the plate", "put red block between cup and plate"])
def test_a_placement_between_two_things_is_refused_with_what_it_can_do(text):
    said, requested = _done(text)
    assert requested == [] and len(said) == 1 and said[0].startswith("I cannot put the red block between two things")


def test_a_relation_said_alone_is_the_things_so_placed():
    said, requested = _done("Remove above red blocks")
    assert requested == [] and said == ["I cannot do that: I see nothing above the red block."]


_COLOURS = sorted(w for w in ("red", "blue", "green", "white", "silver") if w in load().adjectives)


@given(st.sampled_from(["the", "one", "two", "a", "another"]), st.sampled_from(_COLOURS), st.booleans(),
       st.sampled_from(["", "on the plate", "please"]))
def test_a_colour_for_the_thing_is_read_as_a_colour_and_one(determiner, colour, plural, rest):
    said = f"add {determiner} {colour}{'s' if plural else ''} {rest}".split()
    read = noun_phrases.reading(load(), said)
    assert read is not None
    at = read.index(colour)
    assert read[at + 1] == ("ones" if plural else "one") and read[at + 2:] == rest.split()
    assert parse(" ".join(read), "human").ok


@pytest.mark.parametrize("text, pointed", [
    ("point at the blocks but not the red one", ["blue_block"]),
    ("point at all but the red block", ["blue_block", "cup", "knife", "plate", "spoon"]),
])
def test_an_exception_after_a_definite_plural_or_a_bare_all(text, pointed):
    _, requested = _done(text)
    assert sorted(args[0] for _, args in requested) == pointed


def test_a_verb_taught_as_its_own_action_is_read_as_the_lesson_read_it_not_as_the_lexicon_verb():
    assert str(parse("Stack up.", "human", taught=frozenset({"stack"})).semantics) == "INSTRUCT(human,self,stack(self,up))"
    assert parse("Stack the blocks.", "human", taught=frozenset({"stack"})).inferred_verbs == ["stack"]
    assert "putObject" in str(parse("Stack the blocks.", "human").semantics)
    assert str(parse("Stack.", "human").semantics) == "INSTRUCT(human,self,putObject(self))"


_ONE_WORD_VERBS = sorted({p for ps in load().action_words.values() for p in ps if p.isalpha()})


@given(st.sampled_from(_ONE_WORD_VERBS))
def test_any_lexicon_verb_taught_as_its_own_action_names_that_action_when_said(verb):
    read = parse(f"{verb} the cup.", "human", taught=frozenset({verb}))
    assert not read.ok or read.inferred_verbs == [verb]
    assert verb not in parse(f"{verb} the cup.", "human").inferred_verbs  # untaught, the lexicon's verb
