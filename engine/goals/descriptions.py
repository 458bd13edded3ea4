"""Description constants: how a learned action names an object that is not one of its inputs.

A reference id (`object_0`) or a world object id means something in one session only, so a
step keeps such a constant as the object's description instead: `the_blue_cup` (the words of
"the blue cup", joined by underscores; a plain constant to the term parser and the script
text form). Performing the step resolves the description in the scene of that moment: the
one object whose type and colour fit.
"""

from __future__ import annotations

from typing import Sequence

from engine.wording import generate
from schemas import inputs

PREFIX = "the_"


def is_description(value: str) -> bool:
    return value.startswith(PREFIX) and len(value) > len(PREFIX)


def from_words(words: Sequence[str]) -> str:
    """('cup', 'red') -> 'the_red_cup': modifiers before the noun, as the phrase is said."""
    return generate.noun_phrase(words).replace(" ", "_")


def of_object(obj: inputs.ObjectPercept) -> str:
    """The object's type and colour: 'the_blue_cup'."""
    return from_words((obj.colour, obj.type) if obj.colour else (obj.type,))


def phrase(value: str) -> str:
    """'the_blue_cup' -> 'the blue cup'."""
    return value.replace("_", " ")


VACUOUS = ("object", "thing", "one")  # words that fit any object ("the yellow one")


def fits(obj: inputs.ObjectPercept, value: str) -> bool:
    """Whether the object is one the description constant names: its type and colour, its type
    alone when the description gives no colour, or its own id said as words ("tag 17")."""
    if value == PREFIX + obj.id:
        return True
    words = value[len(PREFIX):].split("_")
    return obj.type.split("_")[-1] in words and fits_words(obj, words)


def fits_words(obj: inputs.ObjectPercept, words: Sequence[str]) -> bool:
    """Whether every word said of a referent ('yellow', 'block', 'yellow_block', 'one', its id)
    is one of the object's own: so ('red', 'block') fits a red block, () fits anything."""
    parts = obj.type.split("_")
    own = {obj.type, obj.id, *parts, *VACUOUS}
    if obj.colour:
        own |= {obj.colour, f"{obj.colour}_{obj.type}"}
    return all(w in own for w in words)


def matches(objects: dict[str, inputs.ObjectPercept], value: str) -> list[str]:
    """The ids of the objects the description fits, in id order."""
    return [oid for oid in sorted(objects) if fits(objects[oid], value)]
