"""A distance said with a placement by a thing on the board (issue 27.4; docs/language/blocks.md, shape 15):
"two spaces above Y", "a full two blocks under Y", "six spots to the left of Y", "one column to the left of Y",
"a row below and to the right of Y", "two spaces up from Y", "two blocks north and two blocks west of Y".

The robot puts a thing beside another (placing's models are adjacent), so one unit of the board said
before the relation ("one row above Y", "a space to the left of Y") is the relation itself, and half of one
is the small gap the model leaves anyway. More than one unit the robot cannot measure out: the words keep
the relation and the distance is returned as said, to be said back as left out (27.4: the core done, the
rest said), where a move by a distance ("slide it two spaces left") stays refused (a measure: the move
itself would change). A direction said with "from" ("two spaces up from Y") is the board's relation of that
direction ("above Y"); two distances on the compass ("two blocks north and two blocks west of Y") the corner
between them ("northwest of Y")."""

from __future__ import annotations

import re
from typing import Callable

from engine.nlu import block_moves

_ONE = r"(?:one|a|an|1|a single|just one|half a|a half|half|one half)"
_MORE = (r"(?:two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|[2-9]|1[0-9]|[0-9]+\.[0-9]+|a couple of|a few|"
         r"several|(?:one|two|three|four|five|six|seven|[0-9]+) and (?:a|one) half)")
_FILL = r"(?:(?:full|whole|empty|open|free|intervening|blank|more|extra|entire) )*"
# a board unit: a space, a row, a block's width ("two block widths", "three blocks width", "two empty block spaces")
_UNIT = (r"(?:(?:block|cube|box|tile)(?:'s|s)? (?:spaces?|lengths?|widths?|sizes?)|(?:spaces?|spots?|squares?|slots?|"
         r"places?|positions?|rows?|columns?|blocks?|cubes?|boxes|box|lengths?|widths?|units?)(?: (?:widths?|lengths?))?)")
_UNIT_WORDS = frozenset({"space", "spaces", "spot", "spots", "square", "squares", "slot", "slots", "place", "places",
                         "position", "positions", "row", "rows", "column", "columns", "block", "blocks", "cube",
                         "cubes", "box", "boxes", "length", "lengths", "width", "widths", "unit", "units"})
_COUNT_WORDS = frozenset({"one", "a", "an", "half", "two", "three", "four", "five", "six", "seven", "eight", "nine",
                          "ten", "eleven", "twelve", "couple", "few", "several"})
_THING = r"(?=(?:the|a|an|it|them|block|box|cube)\b)(?!the (?:left|right|top|bottom|east|west|north|south|side|same)\b)"
# no distance is said on or into a thing ("put the cup and two blocks on the plate": the blocks are things)
_NOT_ON = (r"(?!(?:on|onto|upon|in|into|inside|over|top|on top of|on to|over to|up to|across to|back to|down to) )"
           r"(?!to (?!the (?:left|right|immediate|direct|east|west|north|south|top|bottom|upper|lower|same)\b))")
# "up from Y": the board's direction as the relation by Y (its top is away from the robot: docs/language/blocks.md)
_FROM = {"up": "above", "upward": "above", "north": "north of", "above": "above", "down": "below", "downward": "below",
         "south": "south of", "below": "below", "left": "to the left of", "right": "to the right of",
         "east": "east of", "west": "west of"}
_CORNERS = {("north", "east"): "northeast", ("north", "west"): "northwest", ("south", "east"): "southeast",
            ("south", "west"): "southwest"}


def _distance(count: str) -> str:
    return rf"(?:by )?(?:a )?(?:full |whole )?(?P<{count}>{_ONE}|{_MORE}) {_FILL}{_UNIT}"


def apart(ws: list[str], placement_words: tuple[str, ...], is_verb: Callable[[str], bool]) -> tuple[list[str], list[str]]:
    """The words with each distance said before a placement by a thing taken out (the relation kept), and the
    distances of more than one unit as said, to be said left out."""
    said = set(ws)
    if not said & _UNIT_WORDS or not (said & _COUNT_WORDS or any(w[0].isdigit() for w in ws)):
        return ws, []
    text = " ".join(ws)
    places = block_moves.placement_pattern(placement_words)
    left_out: list[str] = []

    def unit_dropped(m: re.Match) -> str:
        if not _after_the_thing(text, m.start(), is_verb):
            return m.group(0)
        if not re.fullmatch(_ONE, m.group("n")):
            left_out.append(m.group("d"))
        return m.group("rest") if m.group("rest") else _FROM[m.group("dir")] + " "

    text = _re_corners().sub(lambda m: _corner(m, text, is_verb, left_out), text)
    pattern = (rf"\b(?P<d>{_distance('n')}) (?:(?P<rest>(?:{block_moves.DEGREE}){_NOT_ON}(?:{places}) {_THING})|"
               rf"(?P<dir>{'|'.join(_FROM)}) (?:from|of) {_THING})")
    text = block_moves.compiled(pattern).sub(unit_dropped, text)
    return (ws, []) if text == " ".join(ws) else (text.split(), left_out)


def _after_the_thing(text: str, start: int, is_verb: Callable[[str], bool]) -> bool:
    """Whether a distance comes after the moved thing ("put X two spaces above Y"), not as the thing itself
    ("put two blocks above Y", "stack a block on the plate")."""
    before = text[:start].split()
    return (bool(before) and not is_verb(before[-1]) and before[-1] not in _NO_THING_BEFORE
            and before[-2:-1] not in (["there"], ["here"]))


# Words after which a count and a unit ("two blocks", "a block") are the thing said, never a distance:
# "point at a block next to the cup", "there are two blocks beside the plate" (the plurals' grammar).
_NO_THING_BEFORE = frozenset({"then", "the", "all", "of", "at", "to", "for", "with", "from", "by", "about",
                              "see", "there", "here", "there's", "here's", "saw", "are", "were", "has", "have",
                              "had"})


def _re_corners() -> re.Pattern:
    one = _distance("n1")
    two = _distance("n2")
    return block_moves.compiled(rf"\b(?P<d1>{one}) (?P<v>north|south) and (?P<d2>{two}) (?P<h>east|west) of {_THING}")


def _corner(m: re.Match, text: str, is_verb: Callable[[str], bool], left_out: list[str]) -> str:
    if not _after_the_thing(text, m.start(), is_verb):
        return m.group(0)
    left_out.extend(f"{m.group(d)} {m.group(way)}" for d, n, way in (("d1", "n1", "v"), ("d2", "n2", "h"))
                    if not re.fullmatch(_ONE, m.group(n)))
    return f"{_CORNERS[(m.group('v'), m.group('h'))]} of "


def is_distance(words: str) -> bool:
    """Whether words set aside are a distance of more than one board unit ("two spaces", "a full two blocks")."""
    m = block_moves.compiled(rf"{_distance('n')}(?: (?:north|south|east|west))?").fullmatch(words)
    return m is not None and not re.fullmatch(_ONE, m.group("n"))


def is_one_unit(words: str) -> bool:
    """Whether words are one board unit or half of one ("a block", "one block width", "half a space")."""
    m = block_moves.compiled(rf"{_distance('n')}").fullmatch(words)
    return m is not None and re.fullmatch(_ONE, m.group("n")) is not None
