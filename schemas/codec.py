"""Encoders and decoders, built once: deterministic JSON for the journal and the bus."""

from __future__ import annotations

import os

import msgspec

from schemas import events, inputs

# "1": every event the engine journals is read back and compared with itself (the tests set it):
# a field holding another type than its schema's (a goal built as an f-string where a term belongs)
# encodes without complaint, and only reading the journal back would fail.
ROUND_TRIP_ENV = "TEACHBUS_CHECK_ROUND_TRIP"
CHECK_ROUND_TRIP = os.environ.get(ROUND_TRIP_ENV) == "1"

_encoder = msgspec.json.Encoder(order="deterministic")
_input_decoder = msgspec.json.Decoder(inputs.Input)
_event_decoder = msgspec.json.Decoder(events.Event)
_ack_decoder = msgspec.json.Decoder(list[inputs.Ack])


def encode(value: object) -> bytes:
    return _encoder.encode(value)


# decode_input(data) decodes and validates an input envelope, raising msgspec.ValidationError
# or DecodeError; the decoder's own method, as a call per input through a function costs 10 %.
decode_input = _input_decoder.decode


def decode_event(data: bytes) -> events.Base:
    return _event_decoder.decode(data)


class RoundTripError(Exception):
    """An event that does not read back as itself: a bug in the code that built it."""


def encode_event(event: events.Base) -> bytes:
    """An event's bytes; with `CHECK_ROUND_TRIP`, raises RoundTripError unless they decode to an equal event."""
    data = _encoder.encode(event)
    if CHECK_ROUND_TRIP:
        check_round_trip(event, data)
    return data


_JOURNALED = frozenset(events.EVENT_TYPES)  # the types the journal's decoder reads (tests add others)


def check_round_trip(event: events.Base, data: bytes) -> None:
    if type(event) not in _JOURNALED:
        return
    try:
        back = _event_decoder.decode(data)
    except (msgspec.ValidationError, msgspec.DecodeError) as err:
        raise RoundTripError(f"{type(event).__name__} does not read back: {err}") from None
    if back != event:
        raise RoundTripError(f"{type(event).__name__} reads back as another value: {event!r} became {back!r}")


def decode_acks(data: bytes) -> list[inputs.Ack]:
    """The acks of one batch, as the engine publishes them on out/ack."""
    return _ack_decoder.decode(data)
