"""A degree said in any of the words people use for it (issue 27.3; docs/language/words.md section 8):
"just a tiny bit", "ever so slightly", "a touch", "a smidge", "a tad", "a hair", "a notch", "all the way".

A small degree is a phrase of a closed grammar: (INTENSIFIER)* (a|one)? (SMALL)* UNIT (more)?, or
(INTENSIFIER)* slightly|barely|marginally; a large one "all the way", "as far as possible|you can".
Each is said as the degree the lexicon has a name for ("a bit", "a long way": lexicon [degrees]),
so that the move is scaled by it as before; any other words as said.
"""

from __future__ import annotations

import re
from typing import Collection

INTENSIFIERS = ("just", "only", "ever so", "very", "really", "so", "super", "quite", "the", "teeny", "tiny")
SMALL = ("tiny", "little", "wee", "small", "teeny", "teensy", "itty bitty", "very small", "tiny little", "slight")
UNITS = ("bit", "touch", "smidge", "smidgen", "smidgeon", "tad", "hair", "notch", "fraction", "little", "nudge",
         "jot", "skosh", "trifle")
SLIGHTLY = ("slightly", "barely", "marginally", "a little", "somewhat", "minimally")
# a degree is said before a direction or a place, or last ("move it a little to the left", "a touch higher"),
# never before a noun ("a little cup")
AFTER = ("to", "toward", "towards", "left", "right", "up", "down", "forward", "forwards", "back", "backward",
         "backwards", "closer", "nearer", "further", "farther", "north", "south", "east", "west", "away", "over",
         "higher", "lower", "more", "then", "and")
_INTENSIFIER = "(?:" + "|".join(INTENSIFIERS) + ") "
_SMALL_DEGREE = re.compile(
    rf"\b(?:{_INTENSIFIER})*(?:(?:a|one) (?:(?:{'|'.join(SMALL)}) )*(?:{'|'.join(UNITS)})"
    rf"|(?:{'|'.join(SLIGHTLY)}))(?= (?:{'|'.join(AFTER)})\b|$)")
_LARGE_DEGREE = re.compile(r"\b(?:all the way|as far as (?:possible|you can|it goes|it will go))\b")
_SLIGHT_SIDE = re.compile(r"\bto the slight(?:ly)? (left|right)\b")  # "move it up and to the slight left"
_CUES = frozenset(UNITS) | {"slight"} | frozenset(s.split()[-1] for s in SLIGHTLY) | {"all", "far", "way"}


def as_named(ws: list[str], named: Collection[tuple[str, ...]]) -> list[str]:
    """The words with each degree phrase said as "a bit" or "a long way"; the same words when none is said.
    `named`: the degree phrases the lexicon has (lexicon [degrees]), left as said."""
    if not _CUES.intersection(ws):  # most utterances: no degree at all
        return ws
    text = " ".join(ws)

    def small(m: re.Match) -> str:
        return m.group(0) if tuple(m.group(0).split()) in named else "a bit"

    said = _LARGE_DEGREE.sub("a long way", _SMALL_DEGREE.sub(small, _SLIGHT_SIDE.sub(r"a bit to the \1", text)))
    return said.split() if said != text else ws
