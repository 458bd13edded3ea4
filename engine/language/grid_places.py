"""A place on a blocks agent's screen that our table does not have (docs/language/terse.md section 4):
a row, a column, a level or a position named by its number ("add red blocks on row two column
one", "remove the red block from column 2", "add orange block level two position 1"), a level or a
column by its rank ("remove two brown from first layer", "add a red block to the last stack"), and
the screen's odd or even columns ("add orange to even"). The things on our table are not in rows
or columns, so such a command is refused in one sentence naming the place as said, nothing done:
"I cannot find column 2: the things on this table are not in rows, columns or levels."

A row named by its rank alone ("the block in the second row") is left to the relation models: the
things on the table may stand in rows, as a person sees them. Runs on every utterance: it leaves at
once when no word is one of these."""

from __future__ import annotations

import re

# (Not the abbreviations of a private code, "rem blk pos 1": that is asked about or not understood.)
_GRID = frozenset({"row", "rows", "column", "columns", "level", "levels", "layer", "layers", "position", "positions",
                   "space", "spaces", "slot", "slots", "stack", "stacks", "floor"})
_VERBS_TOO = frozenset({"stack", "stacks"})  # "stack 1 layer of red blocks": the verb and a count
_RANKED = frozenset({"column", "columns", "level", "levels", "layer", "layers", "stack", "stacks", "floor"})
_PARITY = frozenset({"odd", "even"})
_WORDS = re.compile(r"[a-z]+|\d+(?:st|nd|rd|th)?")
_NUMBERS = frozenset({"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven",
                      "twelve"})
_RANKS = frozenset({"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
                    "last", "top", "bottom", "middle", "next", "lowest", "highest", "upper", "lower", "outermost"})
_JOINING = frozenset({"and", "to", "through"})  # "columns 2 and 3", "rows one to three"
_PLACE_OPENING = frozenset({"to", "on", "onto", "in", "into", "at", "from", "of", "off"})


def _a_number(word: str) -> bool:
    return word in _NUMBERS or word[0].isdigit()


def named(text: str) -> str | None:
    """The grid place the words name, as said ("row two column one", "the last stack", "even"),
    or None when they name none."""
    ws = _WORDS.findall(text.lower())
    if not (_GRID & set(ws) or _PARITY & set(ws)):
        return None
    for i, w in enumerate(ws):
        if i + 1 < len(ws) and ws[i + 1] == "with":  # "the top and bottom level with the 8": even with it
            continue
        if w in _GRID and w not in _VERBS_TOO and i + 1 < len(ws) and _a_number(ws[i + 1]):
            end = i + 2
            while end + 1 < len(ws) and ws[end] in _JOINING and _a_number(ws[end + 1]):
                end += 2
            if end + 1 < len(ws) and ws[end] in _GRID and _a_number(ws[end + 1]):  # "row two column one"
                end += 2
            return " ".join(ws[i:end])
        if w in _RANKED and i and (ws[i - 1] in _RANKS or _a_number(ws[i - 1]) and ws[i - 1][-1].isalpha()
                                   and ws[i - 1] not in _NUMBERS):
            start = i - 1
            while start > 0 and ws[start - 1] in _RANKS | {"and"}:  # "the second and last stack"
                start -= 1
            return " ".join(["the", *ws[start:i + 1]])  # "from first layer": the first layer
        if w in _PARITY and i and ws[i - 1] in _PLACE_OPENING and (i + 1 == len(ws) or ws[i + 1] in _GRID | {"intervals"}):
            return " ".join(ws[i:i + 2]) if i + 1 < len(ws) else f"the {w} columns"
    return None


def refused(text: str) -> str | None:
    """The one sentence that refuses a command or question naming a grid place; None for any other."""
    place = named(text)
    if place is None:
        return None
    return f"I cannot find {place}: the things on this table are not in rows, columns or levels."
