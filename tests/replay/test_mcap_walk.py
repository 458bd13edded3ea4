"""`replay.mcap_walk.walk`: mcap's `StreamReader` reads a journal's records, each handed out
with where it lies, and a record it would pass over or misread stops the walk at its byte
(the journal reader names it) instead of going by unnoticed."""

from __future__ import annotations

import io

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from mcap.opcode import Opcode
from mcap.records import (AttachmentIndex, ChunkIndex, DataEnd, Footer, MessageIndex, MetadataIndex, Statistics,
                          SummaryOffset)
from mcap.stream_reader import StreamReader

from replay.mcap_walk import INDEXES, MAGIC, RECORD_HEAD, Unread, walk
from tests.replay.journals import decided_entries, write_journal


@pytest.fixture(scope="module")
def segment_bytes(tmp_path_factory) -> bytes:
    log = write_journal(tmp_path_factory.mktemp("whole") / "journal", decided_entries())
    return next(log.glob("segment-*.mcap")).read_bytes()


def _data_section(data: bytes) -> list:
    """The data section's records as `StreamReader` alone reads them (chunks whole)."""
    out = []
    for record in StreamReader(io.BytesIO(data), emit_chunks=True).records:
        out.append(record)
        if isinstance(record, DataEnd):
            return out
    return out


def test_the_walk_reads_what_stream_reader_reads_each_record_where_it_lies(segment_bytes):
    walked = list(walk(segment_bytes, len(MAGIC), len(segment_bytes)))
    starts = [start for start, _, _ in walked]
    assert starts[0] == len(MAGIC)
    assert starts[1:] == [end for _, end, _ in walked[:-1]]  # one after the other, nothing between
    for start, end, _ in walked:
        assert end - start == RECORD_HEAD.size + RECORD_HEAD.unpack_from(segment_bytes, start)[1]
    read = [r for r in _data_section(segment_bytes) if not isinstance(r, _INDEX_RECORDS)]
    assert [r for _, _, r in walked if r is not None][:len(read)] == read
    indexes = [segment_bytes[start] for start, _, record in walked if record is None]
    assert indexes and set(indexes) <= INDEXES  # the chunks' message indexes, passed over unread


_INDEX_RECORDS = (MessageIndex, ChunkIndex, Statistics, SummaryOffset, MetadataIndex, AttachmentIndex)


def _second_record(data: bytes) -> int:
    return len(MAGIC) + RECORD_HEAD.size + RECORD_HEAD.unpack_from(data, len(MAGIC))[1]


def test_an_opcode_mcap_does_not_know_stops_the_walk_where_stream_reader_would_pass_over_it(segment_bytes):
    damaged = bytearray(segment_bytes)
    at = _second_record(segment_bytes)
    damaged[at] = 0x7F  # no MCAP opcode: StreamReader skips such a record as one from a later format
    with pytest.raises(Unread) as stop:
        list(walk(bytes(damaged), len(MAGIC), len(damaged)))
    assert (stop.value.pos, stop.value.head_damaged) == (at, True)


def test_a_field_longer_than_its_record_stops_the_walk_at_that_record(segment_bytes):
    at = len(MAGIC)  # the header: its profile's length field said to be longer than the record
    damaged = bytearray(segment_bytes)
    damaged[at + RECORD_HEAD.size:at + RECORD_HEAD.size + 4] = (40).to_bytes(4, "little")
    with pytest.raises(Unread) as stop:
        list(walk(bytes(damaged), len(MAGIC), len(damaged)))
    assert stop.value.pos == at
    assert "runs past the end of its record" in stop.value.reason()


def test_a_record_the_bytes_stop_inside_is_a_cut_not_a_damaged_head(segment_bytes):
    at = _second_record(segment_bytes)
    with pytest.raises(Unread) as stop:
        list(walk(segment_bytes[:at + RECORD_HEAD.size + 3], len(MAGIC), at + RECORD_HEAD.size + 3))
    assert (stop.value.pos, stop.value.cut, stop.value.head_damaged) == (at, True, False)


def test_the_walk_goes_on_after_a_footer_inside_the_bytes(segment_bytes):
    footer = RECORD_HEAD.pack(Opcode.FOOTER, 20) + bytes(20)
    at = _second_record(segment_bytes)
    spliced = segment_bytes[:at] + footer + segment_bytes[at:]
    records = [r for _, _, r in walk(spliced, len(MAGIC), len(spliced))]
    assert isinstance(records[1], Footer)
    assert any(isinstance(r, DataEnd) for r in records)  # mcap's reader alone stops at the footer


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(where=st.floats(0.0, 0.999), xor=st.integers(1, 255))
def test_a_walk_over_damaged_bytes_hands_out_records_one_after_the_other_or_stops_at_the_next(segment_bytes, where,
                                                                                            xor):
    damaged = bytearray(segment_bytes)
    damaged[int(where * len(damaged))] ^= xor
    pos = len(MAGIC)
    try:
        for start, end, _ in walk(bytes(damaged), pos, len(damaged)):
            assert start == pos and end > start
            pos = end
    except Unread as stop:
        assert stop.pos == pos  # the record after the last one handed out
