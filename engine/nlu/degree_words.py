"""A degree said before a size, a distance or a place (docs/language/descriptions.md section 6):
"pretty close to you", "fairly near the plate", "somewhat to the left", "somewhat bigger", "the
block way in the back", "kind of far". The degree says how much, never which: the
words are left out before the first parse, so the size or the place is read as the lexicon has it.
A degree word before anything else ("a pretty cup") is left as said, and so is "way" after an
article ("the way to the plate")."""

from __future__ import annotations

import re

from engine.nlu.lexicon import Lexicon

# ("a bit", "a little", "slightly" are the lexicon's degree_modifiers, written on a move's direction:
# "move it a bit to the left" moves it less far; these scale nothing the robot does)
DEGREES = (("pretty",), ("fairly",), ("somewhat",), ("relatively",), ("reasonably",), ("way",), ("kind", "of"),
           ("sort", "of"), ("kinda",), ("sorta",))
_FIRST_WORDS = frozenset(d[0] for d in DEGREES)
# what a degree may be said of, besides the size words: a place opens with these
PLACE_OPENERS = frozenset({"left", "right", "in", "on", "at", "to", "near", "nearer", "next", "behind", "beside",
                           "above", "below", "under", "middle", "centre", "center", "back", "front", "up", "down",
                           "over", "off", "away", "out", "forward", "forwards", "backwards", "further", "farther"})
# "the way to the plate", "which way in": the noun
_NOT_AFTER = frozenset({"the", "a", "an", "this", "that", "my", "your", "its", "which", "no", "any", "one"})


def without_degrees(lexicon: Lexicon, text: str) -> str:
    """The text with each degree said before a size word or a place left out; itself when none is."""
    ws = text.split()
    if not _FIRST_WORDS.intersection(w.lower() for w in ws):
        return text
    out: list[str] = []
    i = 0
    while i < len(ws):
        degree = next((d for d in sorted(DEGREES, key=len, reverse=True)
                       if tuple(w.lower() for w in ws[i:i + len(d)]) == d), None)
        after = ws[i + len(degree)].lower().strip(",.!?") if degree and i + len(degree) < len(ws) else ""
        before = out[-1].lower() if out else ""
        if degree and (after in lexicon.sizes or after in PLACE_OPENERS) and not (degree == ("way",) and before in _NOT_AFTER):
            i += len(degree)
            continue
        out.append(ws[i])
        i += 1
    return " ".join(out)


# "move it over a smidge to the right": "over" is the particle of the move, said before its degree; the move
# is "move it a smidge to the right" (docs/language/clauses.md section 5)
_OVER_BEFORE_DEGREE = re.compile(
    r"\bover\s+(?=(?:just\s+|only\s+|ever\s+so\s+)?(?:(?:a|one)\s+(?:(?:tiny|little|wee|teeny|small)\s+)*"
    r"(?:bit|touch|smidge|smidgen|smidgeon|tad|hair|notch|fraction|jot|skosh|little)\b|slightly\b|barely\b))",
    re.IGNORECASE)


def without_over_before_degree(text: str) -> str:
    """'move it over a touch to the right' -> 'move it a touch to the right'; the text itself when no
    "over" is said before a degree."""
    if " over " not in text.lower():
        return text  # most utterances: no "over" at all
    return _OVER_BEFORE_DEGREE.sub("", text)
