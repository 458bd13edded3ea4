"""How a direction argument carries a degree: "left_a_bit", "up_a_lot" (the parser writes them
from "a bit to the left", "a lot higher"). The engine's placement and the worlds' moveObject read
it the same way: the direction, and the factor that scales the move's distance.
"""

from __future__ import annotations

DEGREES = {"a_bit": 0.5, "a_lot": 2.0}  # suffix -> factor on the move's distance


def split_degree(value: str) -> tuple[str, float]:
    """'left_a_bit' -> ('left', 0.5); 'up' -> ('up', 1.0)."""
    for degree, scale in DEGREES.items():
        if value.endswith("_" + degree):
            return value[: -len(degree) - 1], scale
    return value, 1.0
