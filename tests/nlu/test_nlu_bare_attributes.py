"""A thing named by its colour or size alone, with a side, as people type it (engine/nlu/bare_attributes.py,
docs/language/attribute_things.md section 1), on the handover table (one red block; a blue block and a blue cup).
The five phrasings were written for this test before the code (before: 0 of 5 had a reading; after: 5 of 5)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import bare_attributes, parse
from engine.nlu.lexicon import load
from tests.nlu import corpus

OWN_PHRASINGS = [("point at red on left", "understood"), ("take the left red", "understood"),
                 ("remove red middle", "question"), ("grab red on the far left", "understood"),
                 ("point to blue on the right side", "understood")]


def _run(text: str, before: tuple[str, ...] = ()):
    return corpus.run_case(corpus.Case(group="bare attributes", text=text, expect="understood", primitives=(),
                                       before=before))


def test_own_phrasings_have_a_reading():
    for text, expected in OWN_PHRASINGS:
        out = _run(text)
        assert out.reply_class == expected, (text, out.replies)


def test_the_red_one_is_the_red_block():
    out = _run("take the left red")
    assert out.primitives == ("graspObject",) and out.arguments[0][0] == "red_block", out


def test_a_side_after_the_bare_colour_is_where_it_is():
    lexicon = load()
    assert bare_attributes.attribute_as_thing(lexicon, "remove red left".split()) == "remove the red one on the left".split()
    assert bare_attributes.attribute_as_thing(lexicon, "remove red middle".split()) == "remove the red one in the middle".split()
    assert (bare_attributes.attribute_as_thing(lexicon, "remove blue right end".split())
            == "remove the blue one on the right end".split())
    assert bare_attributes.attribute_as_thing(lexicon, "stack red on right blue".split()) is None  # a thing of that side


def test_a_colour_alone_before_a_place_stays_the_lexicons():
    """'put red on blue', 'add red on top of blue': the colour alone is the thing, its place the verb's."""
    lexicon = load()
    for text in ("put red on blue", "add red on top of the blue one", "remove red and blue", "the red block on the left"):
        assert bare_attributes.attribute_as_thing(lexicon, text.split()) is None, text
    assert parse("put red on blue", "human").ok


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(sorted(load().colours)), st.sampled_from(["grab", "point at", "remove", "take"]),
       st.sampled_from(["left", "right", "middle", "on left", "on the left", "on the far right", "in middle", "right end"]))
def test_the_rewrite_keeps_every_word_in_order(colour, verb, side):
    ws = f"{verb} {colour} {side}".split()
    out = bare_attributes.side_with_the(load(), ws) or ws
    out = bare_attributes.attribute_as_thing(load(), out) or out
    it = iter(out)
    assert all(any(w == o for o in it) for w in ws if w != "on"), (ws, out)  # "on the middle": in it
    assert out[out.index(colour) - 1] == "the" and out[out.index(colour) + 1] == "one"
    assert parse(" ".join(out), "human").ok, out
