"""JSON Schema export of every input and event, for the journal and for users."""

from __future__ import annotations

import json

import msgspec

from schemas import events, inputs


def input_schema() -> dict:
    return msgspec.json.schema(inputs.Input)


def event_schema(event_type: type) -> dict:
    return msgspec.json.schema(event_type)


def all_schemas() -> dict[str, dict]:
    out = {"input": input_schema()}
    for t in events.EVENT_TYPES:
        out[f"event/{t.__struct_config__.tag}"] = event_schema(t)
    return out


def main() -> None:
    print(json.dumps(all_schemas(), indent=2, sort_keys=True))


if __name__ == "__main__":
    main()
