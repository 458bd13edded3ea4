"""Decoding a journal's inputs, a body that repeats the last one's bytes decoded only once.

A simulation reports its scene every control period, and while nothing moves each report's
body is byte for byte the one before: only its envelope (id, time) differs. An hour at 30 Hz
is 108,000 such reports, and decoding each one's 30 objects, validated, was most of what
reading such a journal cost. `RepeatedBodies.decode(payload, channel)` returns exactly what
`schemas.codec.decode_input(payload)` returns (an equal `Input`, or the same exception), but
when the payload's body is the bytes of the last body seen on that channel it reuses that
decoded body (the same object, so a fold may see it is a repeat: `engine.world`) and reads
only the envelope.

Why that is exact: the fast path takes only the canonical encoding, as msgspec writes it —
`{"source":"S","input_id":N,"body":` then the body then `,"time_ns":T,"v":V}` or
`,"time_ns":T,"v":V,"epoch":E}` — with each envelope value checked against the schema's limits
here (a name of printable ASCII without quote or backslash, 1 to 128 bytes; integers in range,
without leading zeros). A body is reused only once its bytes have decoded on their own as one
input body (so they are a single JSON value, and the object holds no other key than those five
or six); decoding is a function of the bytes, so the same bytes decode to an equal body inside
any envelope. Anything else — another key order, whitespace, escapes, a value out of range, a
body seen for the first time, bytes that do not decode — goes to `decode_input` itself.
"""

from __future__ import annotations

import re

import msgspec

from schemas import codec, inputs

_NAME = rb'[\x20\x21\x23-\x5b\x5d-\x7e]{1,128}'  # printable ASCII but '"' and '\': as long in characters as in bytes
_NATURAL = rb'(?:0|[1-9][0-9]{0,18})'
_POSITIVE = rb'[1-9][0-9]{0,18}'
_HEAD = re.compile(rb'\{"source":"(' + _NAME + rb')","input_id":(' + _POSITIVE + rb'),"body":')
_TAIL = re.compile(rb',"time_ns":(' + _NATURAL + rb'),"v":(' + _NATURAL + rb')(?:,"epoch":(' + _POSITIVE + rb'))?\}\Z')
_TAIL_START = b',"time_ns":'
SHORT_BYTES = 256  # an input shorter than this (a tick) decodes as fast as its envelope is read
_INT_MAX = inputs.INT_MAX
_body_decoder = msgspec.json.Decoder(inputs.InputBody)
_UNSET = msgspec.UNSET


class RepeatedBodies:
    """`decode_input`, with each channel's last body remembered (see the module's docstring)."""

    __slots__ = ("_last", "_short")

    def __init__(self, short_bytes: int = SHORT_BYTES) -> None:
        # channel -> (the last body's bytes, its body once those bytes decoded on their own, else None)
        self._last: dict[int, tuple[bytes, object]] = {}
        self._short = short_bytes

    def decode(self, payload: bytes, channel: int) -> inputs.Input:
        if len(payload) < self._short:
            return codec.decode_input(payload)
        head = _HEAD.match(payload)
        if head is None:
            return codec.decode_input(payload)
        start = head.end()
        tail = _TAIL.match(payload, max(start, payload.rfind(_TAIL_START, start)))
        if tail is None:
            return codec.decode_input(payload)
        body_bytes = payload[start:tail.start()]
        last = self._last.get(channel)
        if last is None or last[0] != body_bytes:
            self._last[channel] = (body_bytes, None)  # reused from its first repeat on, once it decodes alone
            return codec.decode_input(payload)
        body = last[1]
        if body is None:
            try:
                body = _body_decoder.decode(body_bytes)
            except (msgspec.ValidationError, msgspec.DecodeError):
                return codec.decode_input(payload)  # its own error, as the whole input gives it
            self._last[channel] = (body_bytes, body)
        input_id, time_ns, v, epoch = head[2], tail[1], tail[2], tail[3]
        input_id, time_ns, v = int(input_id), int(time_ns), int(v)
        epoch = _UNSET if epoch is None else int(epoch)
        if input_id > _INT_MAX or time_ns > _INT_MAX or v > _INT_MAX or (epoch is not _UNSET and epoch > _INT_MAX):
            return codec.decode_input(payload)
        return inputs.Input(source=head[1].decode("ascii"), input_id=input_id, body=body, time_ns=time_ns, v=v,
                            epoch=epoch)
