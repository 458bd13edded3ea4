"""A turn's direction said before its verb (ARL SCOUT's Commanders: "to your left turn thirty degrees",
"to your right turn forty degrees", "and to the left rotate ninety degrees"): the direction is moved
after the verb phrase ("turn thirty degrees to your left"), where the grammar reads it. Only a
direction of the robot's own sides (left, right) or a compass point ("towards the east move": east, by
engine/nlu/compass_words.py, which runs first) before a verb of turning, looking or moving ("okay to your
right move", "now to your left go"; docs/language/clauses.md section 2), said first (after an opener at
most); any other words are as said."""

from __future__ import annotations

import re

_FRONTED = re.compile(
    r"^(?P<opener>(?:(?:and|so|now|then|okay|ok|robot|alright|please)\s+)*)"
    r"(?:over\s+)?(?P<direction>to\s+(?:your|the)\s+(?:left|right)|(?:north|south)(?:east|west)?|east|west)\s*,?\s+"
    r"(?P<turn>(?:turn|rotate|pivot|spin|swivel|look|move|go|head|walk|drive|slide|shift|push)\b.*?)(?P<stop>[.!]*)$",
    re.IGNORECASE)
_OPENERS = ("to ", "and ", "so ", "now ", "then ", "ok", "robot", "alright", "please", "over ", "north", "south", "east",
            "west")
_SIDE_SAID = re.compile(r"\b(?:left|right|north|south|east|west|northeast|northwest|southeast|southwest)\b", re.IGNORECASE)


def turn_after(text: str) -> str:
    """'to your left turn thirty degrees' -> 'turn thirty degrees to your left'; the text itself when
    no direction is said first."""
    if not text[:12].lower().lstrip().startswith(_OPENERS):
        return text  # most utterances: no direction said first
    m = _FRONTED.match(text.strip())
    if m is None or _SIDE_SAID.search(m["turn"]):
        return text  # "to your left turn right": two directions, as said
    return f"{m['opener']}{m['turn']} {m['direction']}{m['stop']}"
