"""Whose left and right an instruction said in a board's words takes (docs/language/blocks.md, "The board
and the table").

People who move blocks on a board seen from above (Bisk et al.'s crowd-workers) say where a block goes in
the board's words: its top and bottom ("above", "north of", "the bottom edge", "slide it up"), the compass,
and left and right. The board seen from above is the table as the robot sees it, its far side the top:
the board's top is the side of the table away from the robot (toward the person across it), and the
board's left and right are the robot's. The board's own words (the lexicon's [placements], the
block-move shapes of engine/nlu/block_moves.py) say so wherever they occur; "left" and "right" are the
person's own in any other instruction, so in one said in the board's words they are turned here into the
person's (the robot's left is the person's right), before anything reads them.
"""

from __future__ import annotations

import re

# Words that only a board's frame gives a sense on a table: its top and bottom, the compass.
BOARD_WORDS = frozenset({"north", "south", "east", "west", "northeast", "northwest", "southeast", "southwest",
                         "above", "below", "beneath", "underneath", "under", "upper", "lower", "bottom",
                         "upward", "upwards", "downward", "downwards"})
_UP_DOWN = frozenset({"up", "down", "top"})  # board words only in some uses ("slide it up", not "pick up")
# "up"/"down" along the board: after a slide or before a side ("up and to the left"), a unit, an until;
# "top" as a side of the board or a thing ("the top edge", "its top left corner"), not "on top of".
_BOARD_UP_DOWN = re.compile(
    r"\b(?:slide|slid|push|shift|drag|nudge|scoot|pull|move|moving|place|put|set)(?: it| \w+(?: \w+)?)? "
    r"(?:straight |slightly |a bit )?(?:up|down)\b(?! (?:to|on|onto|off|from)\b)"
    r"|\b(?:up|down) (?:and (?:to the |slightly |a bit )?(?:left|right)\b|by |one |two |three |until\b|till\b)"
    r"|(?<!\bon )\btop\b")
# A side said of a place or a move, which the board gives: "left of Y", "the right side of Y", "the top left
# corner of Y", "its left edge", "to the right", "slide it left", "up and left". Not a thing's place in the
# layout ("the top left ball", "the ball in the bottom right corner"), which is the robot's view already
# (engine/nlu/positions.py).
_SIDES = tuple(re.compile(p) for p in (
    r"\b(left|right)(?= (?:hand )?(?:side |edge |corner |end |part )?of\b)",
    r"(?<=\bto the )(left|right)\b", r"(?<=\bit )(left|right)\b", r"(?<=\bthem )(left|right)\b",
    r"(?<=\bits )(left|right)\b", r"(?<='s )(left|right)\b", r"(?<=\bits top )(left|right)\b",
    r"(?<=\bits bottom )(left|right)\b", r"(?<=\bits upper )(left|right)\b", r"(?<=\bits lower )(left|right)\b",
    r"(?<= and )(left|right)\b(?! \w+ (?!of\b))",
    r"(?<=\bslide )(left|right)\b", r"(?<=\bmove )(left|right)\b", r"(?<=\bpush )(left|right)\b",
    r"(?<=\bblock )(left|right)\b(?= (?:until|till|one|a|by|and|then)\b|$)",
    r"(?<=\bspace )(left|right)\b", r"(?<=\bspot )(left|right)\b", r"(?<=\bsquare )(left|right)\b",
    r"(?<=\bslightly )(left|right)\b"))  # "slide it one spot right", "move it slightly left"
# "right" as a degree, not a side: "right next to", "right on top of", "right above", "right here"
DEGREE_RIGHT = re.compile(r"\bright(?= (?:next|on|onto|by|beside|above|below|under|beneath|underneath|against|at|in|"
                           r"into|behind|over|there|here|now|away|up|where|before|after|alongside)\b)")


def in_board_words(ws: list[str]) -> bool:
    """Whether an utterance says where things go in a board's words (its top and bottom, the compass)."""
    said = set(ws)
    if said & BOARD_WORDS:
        return True
    return bool(said & _UP_DOWN) and _BOARD_UP_DOWN.search(" ".join(ws)) is not None


def as_seen_by_the_person(ws: list[str], board: bool | None = None) -> list[str]:
    """The words with the board's left and right said as the person's, in an utterance said in the board's
    words ('put X below Y, then slide it left' -> '... slide it right'; `board`: whether it is, when that
    was decided on more words than these); the same words otherwise."""
    if not ("left" in ws or "right" in ws) or not (in_board_words(ws) if board is None else board):
        return ws
    text = " ".join(ws)
    degrees = {m.start() for m in DEGREE_RIGHT.finditer(text)}
    sides = sorted({m.start() for p in _SIDES for m in p.finditer(text)} - degrees)
    if not sides:
        return ws
    out, at = [], 0
    for start in sides:
        word = "left" if text.startswith("left", start) else "right"
        out += [text[at:start], _OTHER[word]]
        at = start + len(word)
    return "".join(out + [text[at:]]).split()


_OTHER = {"left": "right", "right": "left"}
