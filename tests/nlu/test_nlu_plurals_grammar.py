"""The plurals grammar (issue 27.3, docs/language/plurals.md): "one" standing for the noun of the
group just spoken of, the things of a coordination as a group, sentences that present things before
a command, noun phrases read as the grammar means them, a collective placement and the place of
"put" said inside its object. Scenes and words written for this test (forks, bowls, mugs)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import noun_phrases, parse, presentations, quantities
from engine.nlu.lexicon import load
from engine.nlu.partitives import place_of_put
from engine.nlu.references import grounding, observe_objects, resolve
from engine.nlu.utterances import words
from schemas.references import ReferenceState
from schemas.terms import Constant, Predicate, Variable, conj, pred
from tests.nlu import corpus

SCENE = [  # id, type, colour, position, size
    ("fork_long", "fork", "green", (0.40, 0.20, 0.01), (0.22, 0.03, 0.02)),
    ("fork_short", "fork", "green", (0.70, 0.15, 0.01), (0.12, 0.03, 0.02)),
    ("bowl", "bowl", "yellow", (0.30, -0.10, 0.03), (0.30, 0.30, 0.08)),
    ("mug", "mug", "white", (0.35, -0.25, 0.05), (0.08, 0.08, 0.10)),
]


def _said(state: ReferenceState, text: str):
    result = parse(text, "human")
    assert result.ok, f"{text!r}: {result.error}"
    return resolve(state, result.semantics, "human")


def _object(state: ReferenceState, resolution) -> str:
    return grounding(state, resolution.bindings[sorted(resolution.bindings)[0]])


def _scene() -> ReferenceState:
    return observe_objects(ReferenceState(), SCENE)


@pytest.mark.parametrize("text, meant", [
    ("point at the short one", "fork_short"),
    ("find the longer one", "fork_long"),
    ("point at the one furthest from the mug", "fork_short"),
    ("grab the one closest to the bowl", "fork_long"),
])
def test_one_with_no_noun_after_a_group_is_one_of_the_group(text, meant):
    state, _ = _said(_scene(), "look at the forks")
    after, res = _said(state, text)
    assert res.status == "resolved" and _object(after, res) == meant


def test_one_with_no_noun_is_of_the_whole_table_when_nothing_of_the_group_fits():
    state, _ = _said(_scene(), "look at the forks")
    after, res = _said(state, "point at the yellow one")  # no fork is yellow: the bowl
    assert res.status == "resolved" and _object(after, res) == "bowl"


def test_a_noun_said_is_not_taken_from_the_group():
    state, _ = _said(_scene(), "look at the forks")
    after, res = _said(state, "point at the biggest object")  # a noun said: of everything in sight
    assert res.status == "resolved" and _object(after, res) == "bowl"


def test_the_things_of_several_commands_are_spoken_of_together():
    state, _ = _said(_scene(), "look at the mug")
    state, _ = _said(state, "look at the bowl")
    together = quantities.spoken_together(state, list(state.focus) + [e.ref_id for e in state.entities])
    assert {grounding(together, r) for r in together.group} == {"mug", "bowl"}
    assert quantities.spoken_together(together, together.group) is together  # already the group: unchanged


@pytest.mark.parametrize("sentence, looked_for", [
    ("There are two forks near the bowl.", "find two forks near the bowl"),
    ("Okay, there's a mug.", "find a mug"),
    ("On the left there are two forks.", "find two forks On the left"),
    ("Next to the bowl is a mug.", "find a mug Next to the bowl"),
    ("Behind it are two forks.", "find two forks Behind it"),
    ("Two forks are next to the bowl.", "find Two forks next to the bowl"),
    ("A mug sits beside the bowl.", "find A mug beside the bowl"),
    ("I see a green fork.", "find a green fork"),
    ("You will see two forks.", "find two forks"),
    ("Do you see the forks?", "find the forks"),
    ("You see the mug?", "find the mug"),
    ("See the bowl?", "find the bowl"),
    ("The fork I want is green.", "find the fork that is green"),
    ("The fork I mean is the one on the left.", "find the fork on the left"),
    ("I want the one that is closest to you.", "find the one that is closest to you"),
    ("There are three forks here.", "find three forks"),
    ("The fork is the one closest to you.", "find the fork closest to you"),
    ("The mug I want is the big white one.", "find the big white mug"),
    ("It's the one nearest the bowl.", "find the one nearest the bowl"),
])
def test_a_sentence_that_presents_things_is_looking_for_them(sentence, looked_for):
    assert presentations.presented(sentence) == looked_for


def test_seeing_before_a_question_is_answered_not_looked_for():
    assert presentations.presented("I see two forks.", before_a_command=False) is None
    assert presentations.presented("Do you see the mug?", before_a_command=False) is None
    assert presentations.presented("There is a mug.", before_a_command=False) == "find a mug"


@pytest.mark.parametrize("sentence", ["Grab the mug.", "The mug is on the bowl.", "Is the fork green?",
                                      "What do you see?", "I want you to grab the mug."])
def test_other_sentences_present_nothing(sentence):
    assert presentations.presented(sentence) is None


_COLOURS = ("red", "blue", "green", "yellow", "white", "black", "orange", "purple", "grey", "brown", "silver")
_NOUNS = ("fork", "bowl", "mug", "bottle", "box", "ball", "plate", "cup")


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(_COLOURS), st.sampled_from(_COLOURS), st.sampled_from(_NOUNS), st.booleans(), st.booleans())
def test_a_split_coordination_is_two_noun_phrases(first, second, noun, the, plural):
    said_noun = quantities.plural_of(noun) if plural else noun  # "the red and blue forks": the red forks and the blue forks
    said = f"point at the {first} and {'the ' if the else ''}{second} {said_noun}"
    read = noun_phrases.reading(load(), words(said, load()))
    assert read is not None and " ".join(read) == f"point at the {first} {said_noun} and the {second} {said_noun}"


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(("all the", "every", "each")), st.sampled_from(_NOUNS),
       st.sampled_from(("except", "except for", "but", "apart from", "other than", "besides", "excluding")),
       st.sampled_from(_COLOURS))
def test_an_exception_is_what_the_group_is_not(quantifier, noun, marker, colour):
    plural = noun + "s" if quantifier == "all the" else noun
    read = noun_phrases.reading(load(), words(f"find {quantifier} {plural} {marker} the {colour} one", load()))
    verb = "are" if quantifier == "all the" else "is"
    assert read is not None and " ".join(read) == f"find {quantifier} {plural} that {verb} not {colour}"


@pytest.mark.parametrize("said, read", [
    ("grab whichever fork is nearer to you", "grab the fork that is nearer to you"),
    ("point at everything on the table", "point at every thing on the table"),
    ("find a couple of forks", "find two forks"),
    ("find one of the two forks", "find one of the forks"),
    ("the green one , grab it", "grab the green one"),
])
def test_noun_phrases_are_read_as_the_grammar_means_them(said, read):
    assert " ".join(noun_phrases.reading(load(), said.split())) == read


@pytest.mark.parametrize("said, read", [
    ("Point at both the mug and the bowl.", "Point at the mug and the bowl."),
    ("Find both forks.", "Find both forks."),  # a quantifier, not a correlative
    ("Grab both of them and the mug.", "Grab both of them and the mug."),
])
def test_both_and_joins_two_noun_phrases(said, read):
    assert noun_phrases.correlatives(said) == read


def test_a_superlative_from_a_thing_is_of_another_thing():
    state, res = _said(_scene(), "point at the thing nearest the bowl")
    assert res.status == "resolved" and _object(state, res) == "mug"


def test_a_superlative_of_size_is_of_everything_in_sight_spoken_of_or_not():
    state, _ = _said(_scene(), "look at the bowl")
    state, _ = _said(state, "look at the mug")
    after, res = _said(state, "point at the biggest object")  # the bowl was spoken of: still the biggest
    assert res.status == "resolved" and _object(after, res) == "bowl"


def test_put_takes_the_last_place_said_of_its_object_as_its_place():
    x, y = Variable("X"), Variable("Y")
    content = conj([Predicate("putObject", (Constant("self"), x)), pred("block", x), Predicate("holding", (Constant("self"), x)),
                    pred("plate", y), Predicate("related", (Constant("on"), x, y))])
    placed = place_of_put(content)
    assert str(placed).startswith("putObject(self,X,on,Y)") and "related" not in str(placed)
    alone = conj([Predicate("putObject", (Constant("self"), x)), pred("block", x), Predicate("related", (Constant("on"), x, y))])
    assert place_of_put(alone) == alone  # "put the block on the plate" said as one noun phrase: its own reading


@pytest.mark.parametrize("text, done", [
    ("Put the blocks together.", [("placeObject", "red_block")]),
    ("There's a knife and a spoon. Point at the shorter one.", [("findObject", "knife"), ("findObject", "spoon"),
                                                                 ("pointTo", "spoon")]),
    ("Look at the knife and the spoon. Point at the longer one.", [("look", "knife"), ("look", "spoon"),
                                                                    ("pointTo", "knife")]),
    ("Next to the knife is a cup. Grab it.", [("findObject", "cup"), ("graspObject", "cup")]),
    ("Find all the blocks except the red one.", [("findObject", "blue_block")]),
    ("Grab the block. The one closest to you.", [("graspObject", "red_block")]),  # an afterthought: its object
    ("Point at the block. The blue one.", [("pointTo", "blue_block")]),
    ("Grab the cup. The knife.", [("graspObject", "cup")]),  # another kind: no afterthought, asked about
])
def test_on_the_table(text, done):
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, (), text, ())
    assert settled and [(name, args[0]) for name, args in table.requested(mark)] == done, table.said(mark)


@pytest.mark.parametrize("text", ["Where are the blocks?", "tell me where both blocks are", "Are the blocks red?",
                                  "What is next to the blocks?", "The blocks are red.", "are all the blocks on the table?"])
def test_a_question_or_a_statement_about_a_group_is_about_each_of_it(text):
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, (), text, ())
    replies = table.said(mark)
    assert settled and table.requested(mark) == []
    assert any("blue block" in r or "it is blue" in r for r in replies) and any("red block" in r for r in replies), replies


def test_a_group_that_only_picks_the_thing_acted_on_is_not_acted_on_each():
    table = corpus.Table()
    mark, _, settled = corpus.said_on(table, (), "Grab the thing taller than the blocks.", ())
    assert settled and [(name, args[0]) for name, args in table.requested(mark)] == [("graspObject", "cup")]
