"""What must never reach a person in a reply (issue 27.1): a parser term, or a function word
named as a word the robot did not understand."""

from __future__ import annotations

import re

from engine.nlu.lexicon import load

_TERM = re.compile(r"\\|exists \w|still expects|(INSTRUCT|QUESTION|STATEMENT|REPLY|SOCIAL)\(|∧|internal parser error")
# "I did not understand 'of', 'blorp'." names words; "... 'grab the' as a sentence" names the utterance
_NAMED = re.compile(r"(?:I did not understand|I don't know the word) ('.*?')(?:\.|$)|I don't know what ('[^']*') means")


def leak(reply: str) -> str | None:
    """Why `reply` must not be said, or None."""
    if _TERM.search(reply):
        return "a parser term"
    found = _NAMED.search(reply)
    if found:
        named = (found.group(1) or found.group(2))[1:-1].split("', '")
        function = [w for w in named if " " not in w and w in load().closed_class]
        if function:
            return f"function words named as unknown: {function}"
    return None
