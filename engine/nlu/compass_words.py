"""Compass points in the words people say them with (issue 27 item 3; docs/language/clauses.md section 1):
"turn to the east", "move towards the west", "face due south", "go to the north-west", "up north", "south
west". Each is the compass point the lexicon has as a direction ("east", "northwest"), said after the verb
as "turn east" is, so that the grammar reads it; a compass point of a thing or a side ("to the east of
the plate", "the north edge", "on the south side of Y") is a place and is left as said.

Runs on every utterance before its words are read; leaves at once when no compass point is said."""

from __future__ import annotations

import re

_POINT = r"(?:north|south|east|west)"
_CORNER = re.compile(r"\b(north|south)[\s-]+(east|west)\b", re.IGNORECASE)
# a compass point that names a side or a part of something, never a way to go
_OF_A_THING = r"(?!\s*-?(?:of|side|sides|edge|edges|wall|walls|corner|corners|end|ends|part|border|half|row|column|" \
              r"most|ern|entrance|door|doorway|opening|room|hallway|hall)\b)"
_TOWARD = re.compile(
    rf"\b(?:(?:over|off|out|back|straight|directly|all the way)\s+)?(?:to|towards|toward|in the direction of)"
    rf"(?:\s+(?:the|your))?\s+(?:due\s+)?(?P<point>(?:north|south)(?:east|west)|{_POINT})(?:wards?)?\b{_OF_A_THING}",
    re.IGNORECASE)
_DUE = re.compile(rf"\b(?:due|up|down)\s+(?P<point>(?:north|south)(?:east|west)|{_POINT})\b{_OF_A_THING}", re.IGNORECASE)
_UP_DOWN = {"up": "north", "down": "south"}  # "up north", "down south": the point itself; "up east" is no phrase


def as_compass_points(text: str) -> str:
    """'turn to the east' -> 'turn east', 'go to the north-west' -> 'go northwest'; the text itself when it
    says no compass point, or says one only of a thing ("to the east of the plate")."""
    lowered = text.lower()
    if "north" not in lowered and "south" not in lowered and "east" not in lowered and "west" not in lowered:
        return text  # most utterances: no compass point at all
    text = _CORNER.sub(lambda m: m[1] + m[2].lower(), text)
    text = _TOWARD.sub(lambda m: m["point"], text)
    return _DUE.sub(_without_due, text)


def _without_due(m: re.Match) -> str:
    first = m.group(0).split()[0].lower()
    if first in _UP_DOWN and _UP_DOWN[first] != m["point"].lower():
        return m.group(0)  # "up east": as said
    return m["point"]
