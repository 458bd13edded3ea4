"""What makes reading a long journal quick must not change what it reads: a scene at rest's
repeated percept bodies decoded once (`replay.decoding`), a body folded again passed over
(`engine.world`), and percepts with the ticks between them folded as one run (`engine.fold`).
The state `teachbus state` shows of a journal is the fold of every record, one by one, as the
engine made them."""

from __future__ import annotations

import importlib
import json
import tempfile
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from engine import app, subsystems, views
from engine.journal import MemoryJournal
from engine.settings import Settings
from replay.mcap_journal import McapJournal
from replay.reader import iter_entries, read_journal
from schemas import codec, inputs, keys
from tests.core.sessions import OBJECTS, SIM_CAPABILITIES

cli = importlib.import_module("engine.cli.main")
SETTINGS = Settings()
READING = subsystems.reading()
MOVED = tuple(inputs.ObjectPercept(o.id, o.type, o.colour, o.size, (0.1, 0.1, 0.1, 1, 0, 0, 0)) for o in OBJECTS)
SCENES = (OBJECTS, MOVED, OBJECTS[:1], MOVED[1:])  # few, so that a body often repeats the last one's bytes


@st.composite
def streams(draw) -> list[tuple[str, inputs.Input]]:
    """A simulation's stream as a journal holds it: capabilities, then percepts (often the same
    body again), ticks, a second source's percepts, an adapter that leaves and starts again."""
    ids = {"sim": 1, "camera": 0}
    epochs = {"sim": 11, "camera": 21}
    time_ns = 0
    out = [("sim", inputs.Input(source="sim", input_id=1, epoch=11, body=SIM_CAPABILITIES))]
    for step in draw(st.lists(st.sampled_from(["percepts", "percepts", "tick", "camera", "left"]), max_size=60)):
        source = "camera" if step == "camera" else "sim"
        if step == "left":
            out.append(("engine", inputs.Input(source="engine", input_id=len(out) + 1, time_ns=time_ns,
                                               body=inputs.AdapterLeft(adapter="camera"))))
            ids["camera"], epochs["camera"] = 0, epochs["camera"] + 1
            continue
        ids[source] += 1
        time_ns += draw(st.integers(0, 2)) * 33_000_000
        body = inputs.Tick() if step == "tick" else inputs.Percepts(objects=draw(st.sampled_from(SCENES)))
        out.append((source, inputs.Input(source=source, input_id=ids[source], epoch=epochs[source], time_ns=time_ns,
                                         body=body)))
    return out


def _journaled(stream) -> list:
    """What a fresh engine journals for the stream, each input taken as the bus brings it."""
    journal = MemoryJournal()
    engine = app.fresh_engine(SETTINGS, journal)
    for source, record in stream:
        if source == "engine":
            engine.accept_input(record)
        else:
            engine.accept(keys.source_input_key(SETTINGS.session, record.kind, source), codec.encode(record))
    return list(journal.entries)


def _one_by_one(entries, upto=None):
    state = READING.initial()
    for e in entries:
        if upto is None or e.seq <= upto:
            state = READING.evolve(state, e.seq, e.time_ns, e.record)
    return state


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(streams(), st.integers(1, 8), st.data())
def test_reading_a_journal_folds_it_as_every_record_one_by_one(stream, flush_every, data):
    entries = _journaled(stream)
    upto = data.draw(st.one_of(st.none(), st.integers(1, entries[-1].seq)))
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / "journal"
        journal = McapJournal(log, metadata=app.settings_metadata(SETTINGS), fsync=False)
        for i, entry in enumerate(entries):  # chunks of different lengths
            journal.append(entry)
            if i % flush_every == 0:
                journal.flush()
        journal.close()
        want = READING.snapshot(_one_by_one(entries, upto))
        assert READING.snapshot(app.fold_entries(iter_entries(log), upto)) == want
        assert READING.snapshot(app.fold_entries(read_journal(log).entries, upto)) == want


def test_state_of_a_scene_at_rest_is_its_last_report(tmp_path, capsys):
    """A thousand reports of the same scene, then one object moved: `state` shows the move."""
    stream = [("sim", inputs.Input(source="sim", input_id=1, epoch=5, body=SIM_CAPABILITIES))]
    for i in range(2, 1002):
        stream.append(("sim", inputs.Input(source="sim", input_id=i, epoch=5, time_ns=i * 1000,
                                           body=inputs.Percepts(objects=OBJECTS) if i % 2 else inputs.Tick())))
    stream.append(("sim", inputs.Input(source="sim", input_id=1002, epoch=5, time_ns=1_002_000,
                                       body=inputs.Percepts(objects=MOVED[:1]))))
    entries = _journaled(stream)
    log = tmp_path / "journal"
    journal = McapJournal(log, metadata=app.settings_metadata(SETTINGS), fsync=False)
    journal.extend(entries)
    journal.close()
    assert cli.main(["state", str(log), "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)
    want = views.state_json(_one_by_one(entries))
    shown.pop("relations")
    assert shown == json.loads(json.dumps(want, sort_keys=True))
    assert READING.snapshot(app.fold_entries(iter_entries(log))) == READING.snapshot(_one_by_one(entries))
    world = app.fold_entries(iter_entries(log))["world"]
    assert world.objects[MOVED[0].id] == MOVED[0] and world.objects[OBJECTS[1].id] == OBJECTS[1]
