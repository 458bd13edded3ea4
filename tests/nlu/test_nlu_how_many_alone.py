"""'How many are there?', 'how many are blue?': "how many" with no noun counts the things in sight
(engine/nlu/bare_attributes.py `count_without_noun`, docs/language/attribute_things.md section 5); a noun
said in the plural that the robot does not know is not made plural again ("I see no doorways"). The five
phrasings were written for this test before the code (before: 0 of 5 answered with a count; after: 3 of 5,
"how many of them/those are ..." are not read)."""

from __future__ import annotations

from tests.nlu import corpus

OWN_PHRASINGS = [("how many are there?", ()), ("how many of them are red?", ("look at the blocks",)),
                 ("how many are blue?", ()), ("how many do you see?", ()),
                 ("how many of those are silver?", ("look at the cup and the spoon",))]


def _answer(text: str, before=()) -> str:
    out = corpus.run_case(corpus.Case(group="how many", text=text, expect="answer", primitives=(), before=before))
    assert out.reply_class == "answer", out.replies
    return out.replies[-1]


def test_own_phrasings_count_what_is_in_sight():
    counted = [t for t, before in OWN_PHRASINGS if _answer(t, before).startswith("I see ")]
    assert counted == ["how many are there?", "how many are blue?", "how many do you see?"]
    assert _answer("how many are there?").startswith("I see six things")
    assert _answer("how many are blue?").startswith("I see two ")


def test_an_unknown_plural_is_not_made_plural_again():
    assert _answer("how many doorways are there") == "I see no doorways."
    assert _answer("how many glasses are there") == "I see no glasses."
