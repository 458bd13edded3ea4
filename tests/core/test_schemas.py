import json

import jsonschema
import msgspec
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from schemas import codec, events, export, inputs


# The engine writes finite numbers only: positions come from percepts the schema checks, and
# msgspec writes a NaN or an infinity as null, which would not decode.
st.register_type_strategy(float, st.floats(allow_nan=False, allow_infinity=False))


def every_field(struct_type: type) -> st.SearchStrategy:
    """All fields drawn, defaults included (hypothesis would pass msgspec's default factories)."""
    return st.builds(struct_type, **{f.name: st.from_type(f.type) for f in msgspec.structs.fields(struct_type)})


def _value_types():
    from schemas import contexts, execution, references, scripts, tasks, terms

    for module in (contexts, execution, references, scripts, tasks, terms, inputs):
        for value in vars(module).values():
            if isinstance(value, type) and issubclass(value, msgspec.Struct) and value.__module__ == module.__name__:
                yield value


# a task learner's or a goal's state is a deep value: fewer, larger examples
LARGE_VALUES = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.data_too_large, HealthCheck.too_slow, HealthCheck.filter_too_much])

for _type in _value_types():  # nested values too, with every field drawn
    st.register_type_strategy(_type, st.deferred(lambda t=_type: every_field(t)))


@pytest.mark.parametrize("event_type", events.EVENT_TYPES, ids=lambda t: t.__struct_config__.tag)
def test_every_event_type_round_trips(event_type):
    @LARGE_VALUES
    @given(every_field(event_type))
    def round_trip(event):
        data = codec.encode(event)
        assert codec.decode_event(data) == event
        assert codec.encode(codec.decode_event(data)) == data

    round_trip()


@pytest.mark.parametrize("event_type", events.EVENT_TYPES, ids=lambda t: t.__struct_config__.tag)
def test_every_event_type_validates_against_its_exported_schema(event_type):
    schema = export.all_schemas()[f"event/{event_type.__struct_config__.tag}"]

    @LARGE_VALUES
    @given(every_field(event_type))
    def validates(event):
        jsonschema.validate(json.loads(codec.encode(event)), schema)

    validates()


def test_encoding_is_deterministic_whatever_the_dict_order():
    a = events.ReferencesResolved(cause=1, status="resolved", bindings={"Y": "object_1", "X": "object_0"})
    b = events.ReferencesResolved(cause=1, status="resolved", bindings={"X": "object_0", "Y": "object_1"})
    assert codec.encode(a) == codec.encode(b)


def test_exported_schemas_validate_what_the_engine_writes():
    schemas = export.all_schemas()
    said = events.Said(cause=3, text="Ok.")
    jsonschema.validate(json.loads(codec.encode(said)), schemas["event/said"])
    utterance = inputs.Input(source="teacher", input_id=1, body=inputs.Utterance(speaker="human", text="Look up."))
    jsonschema.validate(json.loads(codec.encode(utterance)), schemas["input"])


@pytest.mark.parametrize("pose", [[float("nan")] + [0] * 6, [1e999] + [0] * 6])
def test_non_finite_poses_are_refused_by_the_schema(pose):
    raw = {"source": "sim", "input_id": 1, "body": {"kind": "percepts", "objects": [
        {"id": "a", "type": "t", "colour": "c", "size": [1, 1, 1], "pose": pose}]}}
    data = json.dumps(raw).encode()  # NaN is written as a bare NaN, infinity as 1e999's overflow
    with pytest.raises((msgspec.ValidationError, msgspec.DecodeError)):
        codec.decode_input(data)
