"""A record the writer produced is always one the reader reads: every input and event type
at the bounds of its schema (strings at their longest in characters of up to four UTF-8
bytes, numbers at their extremes, arrays at their longest), and the knowledge inputs a user
can make (300 actions; one 20 KB script), journaled and read back equal, with no damage."""

from __future__ import annotations

import random
import tempfile
from pathlib import Path

import msgspec.inspect as mi
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from engine import app
from engine.goals.scripts import parse_scripts
from engine.journal import Entry, MemoryJournal, entry_for
from engine.settings import Settings
from replay.mcap_journal import McapJournal
from replay.reader import read_journal
from schemas import codec, events, inputs
from tests.replay.bounds import U64_MAX, input_at, record_types, struct_at


def _record(record_type: type, pick):
    if issubclass(record_type, events.Base):
        return struct_at(mi.type_info(record_type), pick)
    return input_at(record_type, pick)


def _journaled(records: list, first_seq: int = 1) -> list[Entry]:
    """`records` as the engine journals them: consecutive seqs, each with its encoding."""
    out = []
    for i, record in enumerate(records):
        time_ns = record.time_ns if isinstance(record, inputs.Input) else i
        out.append(entry_for(first_seq + i, min(time_ns, U64_MAX), record))
    return out


def _written_and_read(entries: list[Entry]):
    with tempfile.TemporaryDirectory() as tmp:
        journal = McapJournal(Path(tmp) / "journal", metadata=app.settings_metadata(Settings()))
        journal.extend(entries)
        journal.close()
        return read_journal(Path(tmp) / "journal")


@pytest.mark.parametrize("most", [False, True], ids=["least", "most"])
@pytest.mark.parametrize("record_type", record_types(), ids=lambda t: t.__name__)
def test_every_record_type_at_its_bounds_reads_back_as_written(record_type, most):
    entries = _journaled([_record(record_type, lambda: most)])
    codec.decode_input(entries[0].data) if entries[0].is_input else codec.decode_event(entries[0].data)
    read = _written_and_read(entries)
    assert read.damage == [] and read.entries == entries


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(record_types()), min_size=1, max_size=6), st.randoms(use_true_random=False))
def test_records_at_mixed_bounds_read_back_as_written(types, rng: random.Random):
    entries = _journaled([_record(t, lambda: rng.random() < 0.5) for t in types])
    read = _written_and_read(entries)
    assert read.damage == [] and read.entries == entries


def _script(name: str, steps: int = 1) -> str:
    body = "".join(f"  ?actor.look(up)\n" for _ in range(steps))
    return f"action {name}(?actor)\n  args ?actor\n  effect did({name}(?actor))\n{body}end\n"


@pytest.mark.parametrize("scripts", [tuple(_script(f"act{i}") for i in range(300)), (_script("long", steps=1300),)],
                         ids=["300 actions", "a 20 KB script"])
def test_knowledge_the_engine_takes_is_journaled_as_records_the_reader_reads(scripts):
    assert len(scripts) == 300 or len(scripts[0]) > 20_000
    journal = MemoryJournal()
    engine = app.fresh_engine(Settings(), journal)
    engine.accept_input(app.knowledge_input("taught.asl", tuple(parse_scripts("".join(scripts))), input_id=1))
    learned = app.learned_scripts(engine.state)
    read = _written_and_read(journal.entries)
    assert read.damage == [] and read.entries == journal.entries
    assert app.learned_scripts(app.fold_entries(read.entries)) == learned
    assert len(learned) == len(scripts)
