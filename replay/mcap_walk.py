"""An MCAP file's records as mcap's `StreamReader` reads them, with where each one lies.

`walk` hands out the records of a stretch of bytes (a segment's data section, its summary, a
chunk's records), each with its start and end: `StreamReader` steps from record to record and
reads each one; what is done here is checking each record's head before it reads it, since
`StreamReader` passes over an opcode it does not know (forward compatibility), reads a field
past its record's length into the next one, cannot go on after a record that does not read,
and stops at a footer (in a damaged file more may follow). Where the walk cannot go on it raises `Unread`, naming the byte; the caller (the journal
reader) says what the damage is and starts a new walk where the next intact record is.

`StreamReader` reads straight from the stream it is given, with no read-ahead, so the stream's
position between two records is where the next one starts: that is how each head is checked
before mcap reads it, how a record is checked to have ended at its length, and how index
records are passed over unread.

The one thing the library is not used for is the message records of an intact chunk
(`chunk_records`): mcap's `breakup_chunk` reads each message's four fields one by one and builds
a `Message`, which made reading a journal 0.57-0.61 of `StreamReader` (0.70 is the target);
here one `struct` call unpacks them (1.07-1.19). The chunk is still decompressed and
CRC-checked by mcap (`get_chunk_data_stream`), and its channels read by mcap.
"""

from __future__ import annotations

import io
import struct
from typing import Iterator

import zstandard
from mcap.data_stream import ReadDataStream
from mcap.exceptions import EndOfFile, McapError
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Footer, McapRecord, Message, Metadata
from mcap.stream_reader import StreamReader, get_chunk_data_stream

MAGIC = b"\x89MCAP0\r\n"
RECORD_HEAD = struct.Struct("<BQ")  # every MCAP record's opcode and length: where the next one starts
OPCODES = frozenset(int(o) for o in Opcode)
MESSAGE_FIELDS_BYTES = 22
_MESSAGE_FIELDS = struct.Struct("<HIQQ")  # a Message's channel_id, sequence, log_time, publish_time (as Message.read)
_CHANNEL_ID = struct.Struct("<H")
# read by indexed readers, not by the journal's: the records themselves are the journal
INDEXES = frozenset({Opcode.MESSAGE_INDEX, Opcode.CHUNK_INDEX, Opcode.ATTACHMENT_INDEX, Opcode.METADATA_INDEX,
                     Opcode.STATISTICS, Opcode.SUMMARY_OFFSET})
UNREADABLE = (McapError, EOFError, ValueError, OverflowError, struct.error, UnicodeDecodeError, IndexError, KeyError,
              zstandard.ZstdError, RuntimeError)  # lz4's errors are RuntimeErrors
_FIELD_PAST_ITS_RECORD = "a field runs past the end of its record"


class Unread(Exception):
    """Where a walk stopped, at byte `pos`: its record's head is damaged (`head_damaged`), the
    record runs past the end of the bytes walked (`cut`), or mcap could not read it (`error`)."""

    def __init__(self, pos: int, head_damaged: bool = False, cut: bool = False, error: Exception | None = None):
        super().__init__(f"the record at byte {pos} does not read")
        self.pos, self.head_damaged, self.cut, self.error = pos, head_damaged, cut, error

    def reason(self) -> str:
        """What mcap said, for a record it could not read."""
        return str(self.error) or type(self.error).__name__


def walk(data: bytes, pos: int, limit: int, passed_over: frozenset[int] = INDEXES
         ) -> Iterator[tuple[int, int, McapRecord | None]]:
    """(start, end, record) of each record of `data` from byte `pos` to `limit`, read by mcap
    (a chunk as a whole: its records are `chunk_records`); a record whose opcode is in
    `passed_over` is handed out as None, unread. Stops with fewer than a head's bytes left;
    raises `Unread` where a record does not read."""
    stream = io.BytesIO(data)
    stream.seek(pos)
    records = _library_records(stream)
    unpack = RECORD_HEAD.unpack_from
    while pos + RECORD_HEAD.size <= limit:
        opcode, length = unpack(data, pos)
        end = pos + RECORD_HEAD.size + length
        if opcode not in OPCODES or (opcode == Opcode.MESSAGE and length < MESSAGE_FIELDS_BYTES):
            raise Unread(pos, head_damaged=True)
        if end > limit:
            raise Unread(pos, cut=True)
        if opcode in passed_over:
            stream.seek(end)
            yield pos, end, None
            pos = end
            continue
        try:
            record = next(records)
        except UNREADABLE as err:
            # a length field inside the record said more than it holds: mcap read on into the next
            # record's bytes (or the end of them) before it stopped
            past = stream.tell() > end or isinstance(err, EndOfFile)
            raise Unread(pos, error=ValueError(_FIELD_PAST_ITS_RECORD) if past else err) from None
        if stream.tell() != end:  # as above, and what mcap read on into did read
            raise Unread(pos, error=ValueError(_FIELD_PAST_ITS_RECORD))
        yield pos, end, record
        if type(record) is Footer:  # mcap's reader stops after a footer; in a damaged file more may follow
            records = _library_records(stream)
        pos = end


def _library_records(stream: io.BytesIO) -> Iterator[McapRecord]:
    return StreamReader(stream, skip_magic=True, emit_chunks=True).records


def record_at(data: bytes, pos: int, limit: int | None = None) -> McapRecord:
    """The one record at byte `pos`, read by mcap (`Unread` if it does not read, or is one the
    walk passes over)."""
    for _, _, record in walk(data, pos, len(data) if limit is None else limit, passed_over=frozenset()):
        return record
    raise Unread(pos, cut=True)


def channel_id_at(data: bytes, pos: int) -> int:
    """The channel of the message record whose head is at byte `pos`."""
    return _CHANNEL_ID.unpack_from(data, pos + RECORD_HEAD.size)[0]


def chunk_records(chunk: Chunk) -> list:
    """The messages and channels of an intact chunk, its CRC checked (`CRCValidationError`): mcap
    decompresses it and reads each channel. A message is a tuple of its fields, in `Message`'s
    order, unpacked at once (see the module's docstring); only one the reader must name becomes
    a `Message` (`as_message`)."""
    stream, size = get_chunk_data_stream(chunk, validate_crc=True)
    data = stream.read(size) if size else b""
    buffer = io.BytesIO(data)
    fields = ReadDataStream(buffer)
    unpack, unpack_message, seek = RECORD_HEAD.unpack_from, _MESSAGE_FIELDS.unpack_from, buffer.seek
    out: list = []
    pos = 0
    while pos < size:
        opcode, length = unpack(data, pos)
        end = pos + 9 + length
        if end > size or (opcode == Opcode.MESSAGE and length < MESSAGE_FIELDS_BYTES):
            raise ValueError(f"the record at byte {pos} of the chunk's records does not fit in them")
        if opcode == Opcode.MESSAGE:
            out.append((*unpack_message(data, pos + 9), data[pos + 31:end]))
        elif opcode == Opcode.CHANNEL:
            seek(pos + 9)
            out.append(Channel.read(fields))
        pos = end
    return out


def as_message(fields: tuple) -> Message:
    """A chunk's message as `chunk_records` gives it (channel, sequence, log time, publish
    time, data), as mcap's record."""
    channel_id, sequence, log_time, publish_time, data = fields
    return Message(channel_id=channel_id, log_time=log_time, data=data, publish_time=publish_time, sequence=sequence)


def records_as_far_as_they_read(chunk: Chunk) -> list[McapRecord]:
    """The records of a chunk that does not check out, read by mcap until one does not (for
    naming it)."""
    try:
        stream, size = get_chunk_data_stream(chunk, validate_crc=False)
        data = stream.read(size) if size else b""
    except UNREADABLE:
        return []
    out: list[McapRecord] = []
    try:
        for _, _, record in walk(data, 0, len(data)):
            if record is not None:
                out.append(record)
    except Unread:
        pass
    return out


def leading_metadata(data: bytes, name: str) -> dict[str, str]:
    """The metadata named `name` of a segment, if it comes before the first message or chunk."""
    if data[:len(MAGIC)] != MAGIC:
        return {}
    try:
        for _, _, record in walk(data, len(MAGIC), len(data)):
            if isinstance(record, (Message, Chunk)):
                break
            if isinstance(record, Metadata) and record.name == name:
                return dict(record.metadata)
    except Unread:
        pass  # damaged: `read_journal` says how
    return {}
