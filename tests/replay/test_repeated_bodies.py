"""`replay.decoding.RepeatedBodies`: a journal's inputs decoded with a body that repeats the last
one's bytes taken from the last, which must be exactly `decode_input`: an equal input, or the
same error, for any bytes, canonical or not."""

from __future__ import annotations

import msgspec
from hypothesis import given, settings
from hypothesis import strategies as st

from replay.decoding import RepeatedBodies
from schemas import codec, inputs

INT_MAX = inputs.INT_MAX
_objects = st.sampled_from([
    inputs.ObjectPercept("block_00", "block", "red", (0.04, 0.04, 0.04), (0.25, -0.55, 0.02, 1, 0, 0, 0)),
    inputs.ObjectPercept("cup", "cup", "blue", (0.06, 0.06, 0.09), (0.6, 0.05, 0.045, 1, 0, 0, 0)),
    inputs.ObjectPercept("knife", "knife", "silver", (0.2, 0.02, 0.02), (0.4, 0.2, 0.01, 1, 0, 0, 0)),
])
_bodies = st.one_of(
    st.builds(lambda objects: inputs.Percepts(objects=tuple(objects)), st.lists(_objects, max_size=3)),
    st.just(inputs.Tick()),
    st.builds(lambda text: inputs.Utterance(speaker="human", text=text), st.text(max_size=8)),
)
_edge_ints = st.sampled_from([0, 1, 9, 10, INT_MAX - 1, INT_MAX])
_inputs = st.builds(
    inputs.Input,
    source=st.one_of(st.sampled_from(["sim", "teacher"]), st.text(min_size=1, max_size=3)),
    input_id=st.one_of(st.integers(1, 40), st.sampled_from([INT_MAX])),
    body=_bodies,
    time_ns=st.one_of(st.integers(0, 10**12), _edge_ints),
    epoch=st.one_of(st.just(msgspec.UNSET), st.integers(1, 5), st.just(INT_MAX)),
)


@st.composite
def payloads(draw) -> bytes:
    """An input as an adapter encodes it, or that encoding changed: a byte, an envelope value out
    of range, keys added after the body (duplicates too), whitespace, another key order."""
    data = codec.encode(draw(_inputs))
    change = draw(st.sampled_from(["none", "none", "none", "flip", "big", "key", "space", "order"]))
    if change == "flip" and data:
        at = draw(st.integers(0, len(data) - 1))
        data = data[:at] + bytes([data[at] ^ draw(st.integers(1, 255))]) + data[at + 1:]
    elif change == "big":
        data = data.replace(b'"time_ns":', b'"time_ns":9' + b"9" * draw(st.integers(17, 19)), 1)
    elif change == "key":  # after the body, before the tail: a key of the envelope again, or an unknown one
        key = draw(st.sampled_from([b'"epoch":5', b'"input_id":7', b'"source":"x"', b'"v":1', b'"other":1']))
        data = data.replace(b',"time_ns":', b"," + key + b',"time_ns":', 1)
    elif change == "space":
        data = data.replace(b'"body":', b'"body": ', 1)
    elif change == "order":
        data = data.replace(b'{"source":', b'{"v":2,"source":', 1)
    return data


def _outcome(decode, payload: bytes):
    try:
        return decode(payload)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        return type(err), str(err)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.tuples(payloads(), st.integers(0, 1), st.integers(0, 2)), max_size=30))
def test_decoding_with_repeated_bodies_is_decoding_each_input(stream):
    """Each payload sent once to three times in a row, on one of two channels."""
    repeated = RepeatedBodies(short_bytes=0)
    for payload, channel, again in stream:
        for _ in range(1 + again):
            assert _outcome(lambda p: repeated.decode(p, channel), payload) == _outcome(codec.decode_input, payload)


def test_a_repeated_body_is_decoded_once_and_shared():
    percepts = inputs.Percepts(objects=(inputs.ObjectPercept("cup", "cup", "blue", (0.06, 0.06, 0.09),
                                                            (0.6, 0.05, 0.045, 1, 0, 0, 0)),) * 4)
    repeated = RepeatedBodies()
    decoded = [repeated.decode(codec.encode(inputs.Input(source="sim", input_id=i, body=percepts, time_ns=i, epoch=3)), 1)
               for i in range(1, 5)]
    assert [d.input_id for d in decoded] == [1, 2, 3, 4] and all(d.body == percepts for d in decoded)
    assert decoded[1].body is decoded[2].body is decoded[3].body  # the fold passes over a body it just folded


def test_keys_after_a_repeated_body_are_not_taken_for_part_of_it():
    """`,"epoch":5` after the body, then the tail: the same bytes between "body": and "time_ns"
    again, now with an epoch in the tail too (a duplicate key: the last one counts)."""
    body = codec.encode(inputs.Percepts(objects=(inputs.ObjectPercept("cup", "cup", "blue", (0.1,) * 3, (0.0,) * 7),) * 3))
    first = b'{"source":"sim","input_id":1,"body":' + body + b',"epoch":5,"time_ns":1,"v":2}'
    second = b'{"source":"sim","input_id":2,"body":' + body + b',"epoch":5,"time_ns":1,"v":2,"epoch":7}'
    repeated = RepeatedBodies()
    for payload in (first, second, second):
        assert repeated.decode(payload, 1) == codec.decode_input(payload)
    assert repeated.decode(second, 1).epoch == 7
