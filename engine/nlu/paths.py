"""The way a thing goes, said before where it is to end (issue 27.3; docs/language/words.md section 8): "move the
red block up and place it just beneath the blue block", "slide X up left beside Y", "push X right and then put it
next to Y". The robot lifts a thing and sets it down where it is to be: the way there is its own, so the
directions said before the place add nothing, and the command is the placement ("put X just beneath Y").

The shape: VERB NP (DIRECTION (and|,)?)+ ((and) (then)? VERB it)? PLACE NP, VERB a verb of moving or placing
(block_moves' placing verbs), DIRECTION a direction of the table or the board. A direction alone ("move X left")
or one followed by "until ..." (block_moves' until clauses) is as said.
"""

from __future__ import annotations

import functools
import re

from engine.nlu import block_moves

DIRECTIONS = ("up", "down", "left", "right", "forward", "forwards", "backward", "backwards", "back", "north", "south",
              "east", "west", "upward", "upwards", "downward", "downwards", "over", "across", "diagonally", "straight")
_CUES = frozenset(DIRECTIONS)
_SIDES = frozenset({"left", "right", "to", "above", "below", "north", "south", "east", "west"})  # a place's first words


@functools.lru_cache(maxsize=4)
def _pattern(places: str) -> re.Pattern:
    verb = "|".join(sorted(block_moves.PLACING_VERBS_SET))
    direction = "|".join(DIRECTIONS)
    thing = r"(?:the|a|an|it|this|that)(?: [a-z']+){0,4}?"
    return re.compile(rf"^(?P<verb>{verb}) (?P<np>{thing}) (?:(?:{direction})(?: and| ,)? )+(?:(?:and )?(?:then )?"
                      rf"(?:{verb}) it )?(?P<place>(?:just |directly |right |immediately )?(?:{places}) "
                      rf"(?:the|a|an)\b.*)$")


def as_placed(ws: list[str], places: str) -> list[str]:
    """The words without the way said before the place ("move X up and place it beneath Y" -> "put X beneath Y");
    the same words when no way is said before a place. `places`: block_moves.placement_pattern."""
    if len(ws) < 5 or ws[0] not in block_moves.PLACING_VERBS_SET or not _CUES.intersection(ws[2:8]):
        return ws
    m = _pattern(places).match(" ".join(ws))
    if m is None or " until " in m["place"] or m["np"].split()[-1] in _CUES:
        return ws
    way = " ".join(ws)[m.end("np"):m.start("place")]
    if way.endswith(" and ") and m["place"].split()[0] in _SIDES:  # "down and right of Y": one diagonal place
        return ws
    if not way.endswith(" it ") and m["place"].split()[0] in ("to", "of"):  # "east to Y", "up to Y": the place itself
        return ws
    return f"put {m['np']} {m['place']}".split()
