"""A turn's direction said before its verb (ARL SCOUT's Commanders: "to your left turn thirty degrees",
"to your right turn forty degrees", "and to the left rotate ninety degrees"): the direction is moved
after the verb phrase ("turn thirty degrees to your left"), where the grammar reads it. Only a
direction of the robot's own sides (left, right) before a verb of turning or looking, said first
(after an opener at most); any other words are as said."""

from __future__ import annotations

import re

_FRONTED = re.compile(
    r"^(?P<opener>(?:(?:and|so|now|then|okay|ok|robot|alright|please)\s+)*)"
    r"(?P<direction>to\s+(?:your|the)\s+(?:left|right))\s*,?\s+"
    r"(?P<turn>(?:turn|rotate|pivot|spin|swivel|look)\b.*?)(?P<stop>[.!]*)$", re.IGNORECASE)


def turn_after(text: str) -> str:
    """'to your left turn thirty degrees' -> 'turn thirty degrees to your left'; the text itself when
    no direction is said first."""
    if not text[:12].lower().lstrip().startswith(("to ", "and ", "so ", "now ", "then ", "ok", "robot", "alright",
                                                   "please")):
        return text  # most utterances: no direction said first
    m = _FRONTED.match(text.strip())
    if m is None or re.search(r"\b(?:left|right)\b", m["turn"], re.IGNORECASE):
        return text  # "to your left turn right": two directions, as said
    return f"{m['opener']}{m['turn']} {m['direction']}{m['stop']}"
