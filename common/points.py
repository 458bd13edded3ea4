"""A point in space as the constant that names it: one encoding for every place a step goes to.

A goal or a step names a place as it names a thing, by a constant (`pointTo(self,xyz_0.45_m0.12_0.02)`,
`goToLocation(self,xyz_8.2_m3_0)`), so a point is one more name the worlds resolve:

    xyz_<x>_<y>_<z>     metres to the millimetre, trailing zeros dropped, 'm' for a minus;
                        a point on the ground has z 0

`point_name` writes it (the placing frames, the task learner's pointing, seed 001's strolls and
tele-operation), `point_of` reads it back (the worlds), `is_point` tells it from an object's id.
Before schema version 8 three writers wrote two forms (xy_8.200_m3.000, and xyz_ with or without
trailing zeros); `replay/upcast.py` reads those as this one.
"""

from __future__ import annotations

from typing import Iterable

PREFIX = "xyz_"


def _number(v: float) -> str:
    text = f"{abs(float(v)):.3f}".rstrip("0").rstrip(".") or "0"
    return "m" + text if v < 0 and text != "0" else text


def point_name(x: float, y: float, z: float = 0.0) -> str:
    """The constant that names the point (x, y, z), in metres: xyz_0.45_m0.12_0.01."""
    return PREFIX + "_".join(_number(v) for v in (x, y, z))


def name_of(point: Iterable[float]) -> str:
    """`point_name` of a point given as a sequence of two or three numbers (a ground point's z is 0)."""
    return point_name(*point)


def _value(text: str) -> float:
    return -float(text[1:]) if text.startswith("m") else float(text)


def point_of(name: str) -> tuple[float, float, float] | None:
    """The point a constant names (`point_name`'s form), or None for any other name."""
    if not name.startswith(PREFIX):
        return None
    parts = name[len(PREFIX):].split("_")
    if len(parts) != 3 or not all(p and p[p.startswith("m"):].replace(".", "", 1).isdigit() for p in parts):
        return None
    x, y, z = (_value(p) for p in parts)
    return x, y, z


def is_point(name: str) -> bool:
    """Whether a value names a point (not an object, an agent or a word)."""
    return point_of(name) is not None
