"""The thing most in the centre, as people say it (docs/language/attribute_things.md section 3): "the
one most in the center", "the block that is most in the middle", "the thing nearest the centre", "the
most central cup", "the centermost block". Each is the thing closest to the middle of the table, the
superlative the lexicon has for a part of the table (tableSpot_middle, engine/nlu/positions.py): rewritten
so before the first parse. "The middle of the plate", "the centre of the group" are left as said (a
part of a thing or of a group, which the lexicon has)."""

from __future__ import annotations

import re

from engine.nlu.lexicon import Lexicon

GUARD = frozenset({"center", "centre", "middle", "central", "centermost", "centremost", "middlemost", "centered",
                   "centred", "centrally"})
_MIDDLE = "the middle of the table"
_CENTRE = r"(?:center|centre|middle)"
_AFTER = rf"(?!\s+of\b)"  # "the centre of the plate": a part of a thing, as the lexicon has it
_SAID_AFTER = [
    # "most in the center", "that is most in the middle", "the most in the centre", "most towards the center"
    re.compile(rf"\b(?:(?:that|which)\s+(?:is|are)\s+)?(?:the\s+)?(?:most|closest|nearest)\s+(?:in|at|towards?|to)\s+"
               rf"the\s+(?:very\s+)?{_CENTRE}\b{_AFTER}", re.IGNORECASE),
    # "closest to the center", "nearest the middle", "that is nearest to the centre"
    re.compile(rf"\b(?P<rel>(?:(?:that|which)\s+(?:is|are)\s+)?(?:the\s+)?(?:closest|nearest)(?:\s+to)?)\s+the\s+"
               rf"{_CENTRE}\b{_AFTER}", re.IGNORECASE),
    # "that is most central", "which is the most centered"
    re.compile(r"\b(?:(?:that|which)\s+(?:is|are)\s+)?(?:the\s+)?(?:most\s+(?:central|centrally\s+(?:placed|located)"
               r"|cent(?:er|r)ed)|centermost|centremost|middlemost)\b(?=\s*(?:$|[,.;!?]|and\b|then\b))", re.IGNORECASE),
]
_BEFORE_NOUN = re.compile(r"\b(?:most\s+(?:central|centrally\s+(?:placed|located)|cent(?:er|r)ed)|centermost|centremost"
                          r"|middlemost)\s+", re.IGNORECASE)


def as_nearest_the_middle(lexicon: Lexicon, text: str) -> str:
    """The text with the thing most in the centre said as the one closest to the middle of the table;
    the text itself when it says no centre."""
    lowered = text.lower()
    if "cent" not in lowered and "middl" not in lowered or not GUARD.intersection(re.findall(r"[a-z]+", lowered)):
        return text
    text = _before_the_noun(lexicon, text)
    for pattern in _SAID_AFTER:
        text = pattern.sub(f"closest to {_MIDDLE}", text)
    return text


def _before_the_noun(lexicon: Lexicon, text: str) -> str:
    """'the most central red block' -> 'the red block most central': said after its noun, as the
    patterns above read it (the first noun or "one" after it, within three words)."""
    m = _BEFORE_NOUN.search(text)
    if m is None:
        return text
    rest = text[m.end():].split(" ")
    for n, word in enumerate(rest[:3]):
        bare = word.lower().strip(",.;:!?")
        if bare in ("one", "ones") or lexicon.word_kind(bare) == "noun" or lexicon.word_kind(bare.rstrip("s")) == "noun":
            noun_phrase = " ".join(rest[:n + 1])
            tail = word[len(word.rstrip(",.;:!?")):]
            return (text[:m.start()] + noun_phrase.rstrip(",.;:!?") + f" closest to {_MIDDLE}" + tail
                    + (" " if n + 1 < len(rest) else "") + " ".join(rest[n + 1:]))
    return text
