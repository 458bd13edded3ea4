"""Small journals for the replay tests: a few inputs through a fresh engine."""

from __future__ import annotations

from pathlib import Path

from engine import app
from engine.journal import Entry, MemoryJournal
from engine.settings import Settings
from replay.mcap_journal import McapJournal
from schemas import inputs
from tests.core.sessions import OBJECTS, SIM_CAPABILITIES

SETTINGS = Settings()


def pick_up_inputs() -> list[inputs.Input]:
    """Capabilities, percepts and one instruction the robot cannot do yet (it says so)."""
    return [inputs.Input(source="sim", input_id=1, body=SIM_CAPABILITIES, time_ns=0),
            inputs.Input(source="sim", input_id=2, body=inputs.Percepts(objects=OBJECTS), time_ns=1_000),
            inputs.Input(source="teacher", input_id=1, time_ns=2_000,
                         body=inputs.Utterance(speaker="human", text="Pick up the knife."))]


def decided_entries() -> list[Entry]:
    """What a fresh engine journals for `pick_up_inputs`."""
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    for record in pick_up_inputs():
        engine.accept_input(record)
    return list(journal.entries)


def write_journal(directory: Path, entries: list[Entry]) -> Path:
    """`entries` as a journal directory on disk, with the settings' metadata."""
    journal = McapJournal(directory, metadata=app.settings_metadata(SETTINGS))
    journal.extend(entries)
    journal.close()
    return directory
