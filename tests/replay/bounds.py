"""Records at the bounds of their schema: every string, number and array at its least or its
most, as the schema's own constraints (`msgspec.Meta`) allow, read from `msgspec.inspect`.

`pick()` says, bound by bound, whether to take the most (True) or the least (False). An array
at its longest has its first item built with `pick` and the rest at their least, so a record
with nested arrays stays a few megabytes at most."""

from __future__ import annotations

import math
from typing import Any, Callable

import msgspec.inspect as mi

# characters of one, two, three and four UTF-8 bytes: a string at its longest in characters
TEXT = "aé☃𝄞"
U64_MAX, I64_MIN = 2**64 - 1, -(2**63)


def value_at(t: mi.Type, pick: Callable[[], bool]) -> Any:
    if isinstance(t, mi.StrType):
        n = t.max_length if pick() and t.max_length is not None else max(t.min_length or 0, 1 if t.max_length is None else 0)
        return (TEXT * (n // len(TEXT) + 1))[:n]
    if isinstance(t, mi.BoolType):
        return pick()
    if isinstance(t, mi.IntType):
        return _int_at(t, pick())
    if isinstance(t, mi.FloatType):
        return _float_at(t, pick())
    if isinstance(t, (mi.VarTupleType, mi.ListType, mi.SetType, mi.FrozenSetType)):
        n = t.max_length if pick() and t.max_length is not None else (t.min_length or 0)
        items = [value_at(t.item_type, pick)] + [value_at(t.item_type, _least) for _ in range(n - 1)] if n else []
        return tuple(items) if isinstance(t, mi.VarTupleType) else items
    if isinstance(t, mi.TupleType):
        return tuple(value_at(item, pick) for item in t.item_types)
    if isinstance(t, mi.DictType):
        n = t.max_length if pick() and t.max_length is not None else (t.min_length or 0)
        keys = [_key(t.key_type, i) for i in range(n)]
        return {k: value_at(t.value_type, pick if i == 0 else _least) for i, k in enumerate(keys)}
    if isinstance(t, mi.LiteralType):
        return t.values[-1] if pick() else t.values[0]
    if isinstance(t, mi.UnionType):
        options = [o for o in t.types if not isinstance(o, mi.NoneType)]
        if len(options) < len(t.types) and not pick():
            return None
        return value_at(options[-1] if pick() else options[0], pick)
    if isinstance(t, mi.NoneType):
        return None
    if isinstance(t, mi.StructType):
        return struct_at(t, pick)
    if isinstance(t, mi.AnyType):
        return None
    raise TypeError(f"no bounds rule for {t!r}")


_BUILDING: list[type] = []  # the structs being built, outermost first


def struct_at(t: mi.StructType, pick: Callable[[], bool]):
    """A struct inside one of its own kind (a term among a term's arguments) is built at its least, so a
    recursive type at its most is one level deep, not endless."""
    inner = _least if t.cls in _BUILDING else pick
    _BUILDING.append(t.cls)
    try:
        return t.cls(**{f.name: value_at(f.type, inner) for f in t.fields})
    finally:
        _BUILDING.pop()


def _least() -> bool:
    return False


def _key(t: mi.Type, i: int):
    if isinstance(t, mi.StrType):
        return f"k{i}".ljust(max(t.min_length or 0, 1), "k")
    return i


def _int_at(t: mi.IntType, most: bool) -> int:
    low = t.ge if t.ge is not None else (t.gt + 1 if t.gt is not None else I64_MIN)
    high = t.le if t.le is not None else (t.lt - 1 if t.lt is not None else (U64_MAX if low >= 0 else 2**63 - 1))
    return high if most else low


def _float_at(t: mi.FloatType, most: bool) -> float:
    if most:
        return t.le if t.le is not None else math.nextafter(t.lt, -math.inf) if t.lt is not None else 1.0e300
    return t.ge if t.ge is not None else math.nextafter(t.gt, math.inf) if t.gt is not None else -1.0e300


def record_types() -> list[type]:
    """Every input body type and every event type."""
    from schemas import events, inputs

    return [*inputs.InputBody.__args__, *events.EVENT_TYPES]


def input_at(body_type: type, pick: Callable[[], bool]):
    """An `Input` envelope at its bounds around a body at its bounds (the schema version as it is)."""
    from schemas import inputs

    envelope = mi.type_info(inputs.Input)
    fields = {f.name: value_at(f.type, pick) for f in envelope.fields if f.name not in ("body", "v")}
    return inputs.Input(**fields, body=struct_at(mi.type_info(body_type), pick))
