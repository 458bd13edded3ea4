"""An ack goes out only once the records it covers are on stable storage: the journal's flush
ends with an fsync (`fdatasync`) of everything written, one per batch, and the shell flushes
before it publishes. Checked from outside: at every ack published on the bus, the journal's
file has been synced to its whole length."""

from __future__ import annotations

import os

from adapters.bus import LocalBus, LocalHub
from engine import app
from engine.core import input_key
from engine.settings import Settings
from engine.shell import EngineShell
from replay.mcap_journal import McapJournal
from replay.reader import read_journal
from schemas import codec, inputs, keys
from tests.core.sessions import SIM_CAPABILITIES

UTTERANCES = 50


def _spy_on_syncs(monkeypatch) -> dict[int, int]:
    """File descriptor -> its size at its last fsync or fdatasync."""
    synced: dict[int, int] = {}
    for name in ("fsync", "fdatasync"):
        real = getattr(os, name)

        def spy(fd, real=real):
            real(fd)
            synced[fd] = os.fstat(fd).st_size

        monkeypatch.setattr(os, name, spy)
    return synced


def test_every_ack_comes_after_its_records_are_synced(tmp_path, monkeypatch):
    monkeypatch.delenv("TEACHBUS_JOURNAL_FSYNC", raising=False)
    synced = _spy_on_syncs(monkeypatch)
    journal = McapJournal(tmp_path / "journal", metadata=app.settings_metadata(Settings()))
    fd = journal._file.fileno()
    engine = app.fresh_engine(Settings(), journal)
    hub = LocalHub()
    shell = EngineShell(engine, LocalBus(hub))
    acks_seen: list[tuple[int, int, int]] = []  # (acks in the message, file size, size synced)

    def on_ack(key: str, payload: bytes) -> None:
        acks_seen.append((sum(a.count for a in codec.decode_acks(payload)), os.path.getsize(journal.path),
                          synced.get(fd, -1)))

    LocalBus(hub).subscribe(keys.out_key(Settings().session, "*", "ack"), on_ack)
    sim = inputs.Input(source="sim", input_id=1, body=SIM_CAPABILITIES)
    shell.process([(input_key("default", "capabilities"), codec.encode(sim))])
    for i in range(1, UTTERANCES + 1):
        said = inputs.Input(source="teacher", input_id=i, body=inputs.Utterance(speaker="human", text="Look up."))
        shell.process([(input_key("default", "utterance"), codec.encode(said))])
    journal.close()
    assert sum(n for n, _, _ in acks_seen) == UTTERANCES + 1
    assert all(size == synced_size for _, size, synced_size in acks_seen), acks_seen[:3]
    teacher = [e for e in read_journal(tmp_path / "journal").entries if e.is_input and e.record.source == "teacher"]
    assert len(teacher) == UTTERANCES


def test_the_fsync_can_be_turned_off_for_the_bench_baseline_only(tmp_path, monkeypatch):
    synced = _spy_on_syncs(monkeypatch)
    monkeypatch.setenv("TEACHBUS_JOURNAL_FSYNC", "0")
    journal = McapJournal(tmp_path / "off.mcap")
    journal.flush()
    assert journal._file.fileno() not in synced
    journal.close()
