"""A colour said with the noun "colour" (docs/language/descriptions.md section 6): "the block whose colour
is red", "the block of red colour", "the cup that has a blue colour", "the block with the colour red",
"the one that is blue in colour", "the red-coloured block", "the block coloured red", "is in orange
colour". Each says only that the thing is of that colour: rewritten, before the first parse, into the
colour as the lexicon says it ("the block that is red", "the red block", "is orange"). Only a colour
the lexicon knows is rewritten; "the colour of the cup" is left as said."""

from __future__ import annotations

import functools
import re

from engine.nlu.lexicon import Lexicon

_COLOUR = r"colou?r"
_GUARD = "colo"  # every rewrite needs "colour", "color", "coloured" or "colored"


def as_adjectives(lexicon: Lexicon, text: str) -> str:
    """The text with each colour said through the noun "colour" said as its adjective; the text
    itself when it has none."""
    if _GUARD not in text.lower():
        return text
    for pattern, replacement in _rewrites(frozenset(lexicon.colours)):
        text = pattern.sub(replacement, text)
    return text


@functools.lru_cache(maxsize=8)
def _rewrites(colours: frozenset[str]) -> tuple[tuple[re.Pattern, str], ...]:
    """(pattern, replacement) in the order applied: said after a copula first ("is in red colour": is
    red), then as a relative's ("that has a red colour", "whose colour is red"), then after a noun."""
    c = "(?P<c>" + "|".join(sorted(map(re.escape, colours), key=len, reverse=True)) + ")"
    article = r"(?:(?:a|an|the)\s+)?"
    rules = [
        (rf"\b(?P<be>is|are|was|were)\s+(?:in\s+)?{article}{c}\s+{_COLOUR}\b", r"\g<be> \g<c>"),
        (rf"\b(?P<be>is|are|was|were)\s+(?:colou?red\s+|of\s+{article}{_COLOUR}\s+){c}\b", r"\g<be> \g<c>"),
        (rf"\b(?:that|which)\s+(?:has|have|has got)\s+{article}{c}\s+{_COLOUR}\b", r"that is \g<c>"),
        (rf"\bwhose\s+{_COLOUR}\s+is\s+{c}\b", r"that is \g<c>"),
        (rf"\b(?:with|of|in)\s+{article}{c}\s+{_COLOUR}\b", r"that is \g<c>"),
        (rf"\b(?:with|of|in)\s+(?:the|a)\s+{_COLOUR}\s+{c}\b", r"that is \g<c>"),
        (rf"\b{c}\s+in\s+{_COLOUR}\b", r"\g<c>"),
        (rf"\b{c}(?:\s+|-){_COLOUR}ed\b", r"\g<c>"),
        (rf"\b{_COLOUR}ed\s+{c}\b", r"that is \g<c>"),
    ]
    return tuple((re.compile(p, re.IGNORECASE), r) for p, r in rules)
