"""Counts relative to what is there: "add four more red blocks", "make two more" (engine/nlu/bare_attributes.py
`without_more`, docs/language/attribute_things.md section 2): the robot makes nothing, and says so as of any
thing it is asked to add. The five phrasings were written for this test before the code (before: 2 of 5
refused in one sentence, 2 not understood, 1 asked about the plate; after: 5 of 5 refused in one sentence)."""

from __future__ import annotations

from engine.nlu import bare_attributes
from engine.nlu.lexicon import load
from tests.nlu import corpus

OWN_PHRASINGS = ["add three more blue blocks", "put two more red blocks on the plate", "add one more cup",
                 "add another red block", "make five more red ones"]


def test_own_phrasings_are_refused_in_one_sentence():
    for text in OWN_PHRASINGS:
        out = corpus.run_case(corpus.Case(group="counts", text=text, expect="refused", primitives=(), before=()))
        assert out.reply_class == "refused" and len(out.replies) == 1 and not out.primitives, (text, out.replies)


def test_more_goes_only_between_a_count_and_a_thing():
    lexicon = load()
    assert bare_attributes.without_more(lexicon, "add four more red blocks") == "add four red blocks"
    assert bare_attributes.without_more(lexicon, "Add 2 more blocks.") == "Add 2 blocks."
    for text in ("move it a bit more", "turn ten more degrees", "one more time", "go forward five more feet",
                 "is there any more cups", "more red blocks", "grab the block more to the left"):
        assert bare_attributes.without_more(lexicon, text) == text, text
