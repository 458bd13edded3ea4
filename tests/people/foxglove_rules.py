"""What Foxglove's JSON Schema reader accepts, in Python.

A port of the rules of `parseJsonSchema` in Foxglove's `mcap-support` package (the function
that turns a channel's `jsonschema` into the message definitions its panels use): the root
and every nested object must say `"type": "object"` and list `properties`; every field has
one of the types boolean, string, number, integer, object, array (a `oneOf` only of numeric
constants is an enum); array items likewise; no `$ref` is followed. It raises ValueError
where Foxglove would throw."""

from __future__ import annotations


def check(schema: dict, name: str = "root", path: tuple[str, ...] = ()) -> int:
    """Raise ValueError where Foxglove would reject `schema`; returns the number of fields read."""
    if schema.get("type") != "object":
        raise ValueError(f"Expected \"type\": \"object\" for schema {name}, got {schema.get('type')!r}")
    properties = schema.get("properties")
    if not isinstance(properties, dict):
        raise ValueError(f"{'.'.join(path) or name}: an object schema without properties")
    count = 0
    for field, sub in properties.items():
        where = ".".join(path + (field,))
        count += 1
        if isinstance(sub.get("oneOf"), list):
            if all(isinstance(alt.get("const"), (int, float)) for alt in sub["oneOf"]):
                continue
            raise ValueError(f"Unsupported type for {where}: oneOf alternatives must have number values")
        kind = sub.get("type")
        if kind in ("boolean", "number", "integer"):
            continue
        if kind == "string":
            if sub.get("contentEncoding") not in (None, "base64"):
                raise ValueError(f"Unsupported contentEncoding in {where}")
            continue
        if kind == "object":
            count += check(sub, f"{name}.{field}", path + (field,))
            continue
        if kind == "array":
            items = sub.get("items")
            if not isinstance(items, dict):
                raise ValueError(f"Unsupported type {items!r} for array item {where}")
            item_kind = items.get("type")
            if item_kind in ("boolean", "number", "integer"):
                continue
            if item_kind == "string":
                if items.get("contentEncoding") is not None:
                    raise ValueError(f"Unsupported contentEncoding for array item {where}")
                continue
            if item_kind == "object":
                count += check(items, f"{name}.{field}", path + (field,))
                continue
            raise ValueError(f"Unsupported type {item_kind!r} for array item {where}")
        raise ValueError(f"Unsupported type {kind!r} for {where}")
    return count


def refs(node) -> list[str]:
    """Every `$ref` in a schema."""
    if isinstance(node, dict):
        out = [node["$ref"]] if isinstance(node.get("$ref"), str) else []
        for v in node.values():
            out += refs(v)
        return out
    if isinstance(node, list):
        return [r for v in node for r in refs(v)]
    return []
