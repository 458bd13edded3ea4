"""JSON Schemas in the form Foxglove's JSON Schema reader accepts (`foxglove_schema`).

The root and every object are `"type": "object"` with `properties`, every field has one
concrete `type` (Foxglove reads no `$ref`, no bare `enum`, no `prefixItems`), and a tagged
union is one object listing every variant's fields. The journal writer
(`replay.mcap_journal`) and the live server (`engine.cli.foxglove_live`, through
`replay.foxglove`) write their channels' schemas with it. It knows nothing of scenes, so the
writer imports it without the scene's code.
"""

from __future__ import annotations

import copy
import json


def foxglove_schema(schema: dict) -> dict:
    """`schema` (as `msgspec.json.schema` writes it) in the form Foxglove's reader accepts."""
    defs = schema.get("$defs", {})
    root = _normalise(schema, defs, ())
    title = schema.get("title") or _resolve(schema, defs).get("title")
    if title:
        root["title"] = title
    return root


def _resolve(node: dict, defs: dict) -> dict:
    seen = set()
    while "$ref" in node:
        ref = node["$ref"]
        if not ref.startswith("#/$defs/") or ref in seen:
            raise ValueError(f"unsupported $ref {ref!r}: only internal references are allowed")
        seen.add(ref)
        extra = {k: v for k, v in node.items() if k != "$ref"}
        node = {**defs[ref[len("#/$defs/"):]], **extra}
    return node


def _is_nested_array(prop: dict) -> bool:
    items = prop.get("items")
    return prop.get("type") == "array" and isinstance(items, dict) and (items.get("type") == "array"
                                                                        or _words_or_arrays(items))


def _words_or_arrays(prop: dict) -> bool:
    """A union of a string and an array (a bound value: a name or a term): Foxglove reads one type only."""
    types = {v.get("type") for v in prop.get("anyOf", ())}
    return {"string", "array"} <= types


def _leave_out_nested_arrays(obj: dict) -> None:
    """Foxglove reads no array of arrays (pairs of names, a learner's samples) and no union of a string and
    an array (a bound value): such a field is left out of the schema it reads, and still arrives in the
    message, which stays valid."""
    nested = [k for k, v in obj["properties"].items() if _is_nested_array(v) or _words_or_arrays(v)]
    if not nested:
        return
    obj["properties"] = {k: v for k, v in obj["properties"].items() if k not in nested}
    if "required" in obj:
        obj["required"] = [k for k in obj["required"] if k not in nested]
    obj.pop("additionalProperties", None)


def _normalise(node: dict, defs: dict, path: tuple[str, ...]) -> dict:
    node = _resolve(node, defs)
    if path.count(node.get("title", "")) > 1 and node.get("title"):
        # a recursive type (a term's arguments, a script's nested blocks, all objects): Foxglove
        # takes no recursive schema, so below its second level an object of any fields is accepted
        return {"title": node["title"], "type": "object", "properties": {}}
    path = path + (node.get("title", ""),)
    out = {k: copy.deepcopy(v) for k, v in node.items() if k not in ("$defs", "discriminator")}
    for key in ("anyOf", "oneOf"):
        if key in node:
            present = [v for v in node[key] if _resolve(v, defs).get("type") != "null"]
            if len(present) == 1 < len(node[key]):
                # an optional value (X | None): Foxglove has no null type, so it is read as X
                rest = {k: v for k, v in node.items() if k not in (key, "default")}
                return _normalise({**rest, **_resolve(present[0], defs)}, defs, path[:-1])
            variants = [_normalise(v, defs, path) for v in node[key]]
            out[key] = variants
            if all(v.get("type") == "object" for v in variants):
                merged: dict[str, dict] = {}
                for v in variants:
                    for name, prop in v.get("properties", {}).items():
                        if name in merged and merged[name] != prop:
                            merged[name] = _loosest(merged[name], prop)
                        else:
                            merged.setdefault(name, prop)
                out["type"] = "object"
                out["properties"] = merged
                # the variants stay only in the merged fields: kept beside them, every union
                # nested in a union doubled the schema (a goal's progress took 400 kB a segment)
                del out[key]
            elif all(v.get("type") == "array" for v in variants if v.get("type") != "null"):
                # structs written as arrays, the tag first (a term, a script's step): one array
                # of the loosest item, as Foxglove reads no union
                out["type"] = "array"
                out["items"] = _loosest(*(v.get("items", {}) for v in variants))
                del out[key]
            elif all("const" in v and isinstance(v["const"], (int, float)) for v in variants):
                pass  # Foxglove reads a oneOf of numeric constants as an enum
            else:
                types = {v.get("type") for v in variants}
                if len(types) == 1 and None not in types:
                    out["type"] = types.pop()
                elif None not in types:  # a number or a word for what JSON has no number for ("inf"),
                    out.update(_loosest(*variants))  # a tag or a struct written as an array (a goal's purpose)
    if "enum" in node and "type" not in out:
        kinds = {type(v) for v in node["enum"]}
        if kinds == {str}:
            out["type"] = "string"
        elif kinds <= {int}:
            out["type"] = "integer"
        elif kinds <= {int, float}:
            out["type"] = "number"
        elif kinds == {bool}:
            out["type"] = "boolean"
    if "const" in node and "type" not in out and isinstance(node["const"], str):
        out["type"] = "string"
    if out.get("type") == "object":
        if "properties" in node:
            out["properties"] = {k: _normalise(v, defs, path) for k, v in node["properties"].items()}
            _leave_out_nested_arrays(out)
        else:
            out.setdefault("properties", {})  # a dict field: Foxglove still needs `properties`
        if isinstance(node.get("additionalProperties"), dict):
            value = _normalise(node["additionalProperties"], defs, path)
            if _words_or_arrays(value):  # left out, as nested arrays are: the messages stay valid
                out.pop("additionalProperties", None)
            else:
                out["additionalProperties"] = value
    if out.get("type") == "array":
        if "prefixItems" in node:
            items = [_normalise(v, defs, path) for v in node["prefixItems"]]
            if all(i == items[0] for i in items) and node.get("items") is False:
                del out["prefixItems"]
                out["items"] = items[0]
                out.setdefault("minItems", len(items))
                out.setdefault("maxItems", len(items))
            else:
                out["prefixItems"] = items
                out["items"] = _loosest(*items)
        elif isinstance(node.get("items"), dict):
            out["items"] = _normalise(node["items"], defs, path)
    return out


def _loosest(*schemas: dict) -> dict:
    """A schema admitting every one of `schemas`, with the one type Foxglove needs."""
    types = {s.get("type") for s in schemas}
    if types == {"integer", "number"}:
        return {"type": "number"}
    if len(types) == 1 and None not in types:
        kind = types.pop()
        if kind == "object":
            return {"type": "object", "properties": {}}
        if kind == "array":
            return {"type": "array", "items": _loosest(*(s.get("items", {}) for s in schemas))}
        return {"type": kind}
    if types <= {"string", None}:
        return {"type": "string"}
    kind = sorted(t for t in types if t)[0]
    return _loosest(*(s for s in schemas if s.get("type") == kind))


def schema_bytes(schema: dict) -> bytes:
    return json.dumps(schema, sort_keys=True).encode()
