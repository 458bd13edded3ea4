"""A thing's shape from its dimensions (docs/language/descriptions.md section 6): what the shape
words of the lexicon's [shapes] say of a box of those extents. A box is `cubic` ("square", "cubic",
"cube shaped") when its longest side is at most CUBIC_RATIO times its shortest, `oblong`
("rectangular", "oblong") when it is at least OBLONG_RATIO times. A thing without dimensions has
no shape here: the words then pick nothing out, and the rest of the description does."""

from __future__ import annotations

CUBIC = "cubic"
OBLONG = "oblong"
CUBIC_RATIO = 1.25  # a 5 cm block
OBLONG_RATIO = 2.0  # a knife, a spoon, a narrow plate; a cup 6 by 6 by 9 cm is neither


def of_size(size: tuple[float, ...]) -> frozenset[str]:
    """The shape classes a box of these extents (x, y, z in metres) has."""
    if len(size) != 3 or min(size) <= 0:
        return frozenset()
    ratio = max(size) / min(size)
    return frozenset({CUBIC} if ratio <= CUBIC_RATIO else {OBLONG} if ratio >= OBLONG_RATIO else ())
