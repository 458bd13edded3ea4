"""Encoders and decoders, built once: deterministic JSON for the journal and the bus."""

from __future__ import annotations

import msgspec

from schemas import events, inputs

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


def decode_acks(data: bytes) -> list[inputs.Ack]:
    """The acks of one batch, as the engine publishes them on out/ack."""
    return _ack_decoder.decode(data)
