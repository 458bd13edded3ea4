"""Every integer and string an input may carry has a bound the journal holds.

The walk below finds every field of every input body (msgspec's own view of the schema): an
integer is bounded within [0, 2^63 - 1], a string and a sequence by a length. And an input at
those bounds is journaled by the MCAP writer (a time of 2^64 used to kill the engine there).
"""

from __future__ import annotations

import json

import msgspec
from hypothesis import given, settings, strategies as st

from engine import app
from engine.core import input_key
from engine.journal import MemoryJournal
from engine.settings import Settings
from replay.mcap_journal import McapJournal
from schemas import SCHEMA_VERSION, codec, inputs

INT_MAX = (1 << 63) - 1


def unbounded(info, where: str = "Input", seen: set | None = None) -> list[str]:
    """The places in a msgspec type where an integer, a string or a sequence has no bound."""
    seen = set() if seen is None else seen
    ti = msgspec.inspect
    out: list[str] = []
    if isinstance(info, ti.IntType):
        if info.ge is None or info.ge < 0 or info.le is None or info.le > INT_MAX:
            out.append(where)
    elif isinstance(info, ti.StrType):
        if info.max_length is None:
            out.append(where)
    elif isinstance(info, (ti.ListType, ti.VarTupleType, ti.SetType, ti.FrozenSetType)):
        if info.max_length is None:
            out.append(where)
        out += unbounded(info.item_type, f"{where}[]", seen)
    elif isinstance(info, ti.TupleType):
        for n, item in enumerate(info.item_types):
            out += unbounded(item, f"{where}[{n}]", seen)
    elif isinstance(info, ti.UnionType):
        for member in info.types:
            out += unbounded(member, where, seen)
    elif isinstance(info, ti.StructType):
        if info.cls in seen:
            return out
        seen.add(info.cls)
        for f in info.fields:
            out += unbounded(f.type, f"{info.cls.__name__}.{f.name}", seen)
    return out


def test_every_integer_string_and_sequence_of_an_input_is_bounded():
    assert unbounded(msgspec.inspect.type_info(inputs.Input)) == []


@settings(max_examples=50, deadline=None)
@given(time_ns=st.integers(0, INT_MAX), input_id=st.integers(1, INT_MAX), request_id=st.integers(0, INT_MAX))
def test_an_input_at_any_bound_is_journaled(tmp_path_factory, time_ns, input_id, request_id):
    record = inputs.Input(source="sim", input_id=input_id, time_ns=time_ns,
                          body=inputs.ObservationResult(request_id=request_id, holds=True))
    payload = codec.encode(record)
    assert codec.decode_input(payload) == record
    engine = app.fresh_engine(Settings(), MemoryJournal())
    outcome = engine.accept(input_key("default", "observation_result"), payload)
    journal = McapJournal(tmp_path_factory.mktemp("journal"))
    for entry in outcome.entries:
        journal.append(entry)  # packs time_ns and seq as unsigned 64 bits
    journal.close()


@given(too_big=st.integers(INT_MAX + 1, 1 << 80), field=st.sampled_from(["time_ns", "input_id", "v"]))
def test_an_integer_past_the_bound_is_refused_at_decoding(too_big, field):
    raw = {"source": "sim", "input_id": 1, "body": {"kind": "tick"}, "time_ns": 0, "v": SCHEMA_VERSION, field: too_big}
    try:
        codec.decode_input(json.dumps(raw).encode())
    except msgspec.ValidationError:
        return
    raise AssertionError(f"{field} = {too_big} was taken")
