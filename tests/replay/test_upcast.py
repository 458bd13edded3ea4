"""Journals of the schema version before today's (version 2, recorded by commit 178b446:
tests/replay/version2/, kept as they were written) read as today's records through
`replay.upcast`, and every reader answers as it did: the records are today's types, today's
deciders decide them again identically (`replay --check`), a resumed old journal reads on,
the node names of the seed-001 network come from the journal, not from today's file, and each
field version 3 changed upcasts from version 2's form for any value."""

from __future__ import annotations

import importlib
import math
import shutil
from pathlib import Path

import msgspec
import pytest
from hypothesis import given, strategies as st

from engine import app, views
from engine.contexts import ontology
from engine.settings import Settings
from replay import check, upcast
from replay.reader import read_journal
from schemas import SCHEMA_VERSION, codec, events
from schemas.contexts import ContextTable, NetworkState, NodeRow
from schemas.tasks import AlsoConsider, Forget, OnlyConsider, Relation
from schemas.terms import Predicate
from tests.core.test_terms import terms

cli = importlib.import_module("engine.cli.main")
VERSION2 = Path(__file__).parent / "version2"
JOURNALS = ("handover", "rubble")


def test_the_old_journals_are_of_the_version_before():
    for name in JOURNALS:
        assert read_journal(VERSION2 / name).metadata["schema_version"] == str(upcast.PREVIOUS) == str(SCHEMA_VERSION - 1)


@pytest.mark.parametrize("name", JOURNALS)
def test_an_old_journal_reads_as_todays_records_and_is_decided_again_identically(name):
    found = read_journal(VERSION2 / name)
    assert not found.damage and found.entries
    for entry in found.entries:  # today's types, each record's bytes its encoding today
        decoded = codec.decode_input(entry.data) if entry.is_input else codec.decode_event(entry.data)
        assert decoded == entry.record
        assert not entry.is_input or entry.record.v == SCHEMA_VERSION
    result = check.check(found.entries, found.metadata)
    assert result.inputs > 0 and result.divergence is None, check.describe(result.divergence)


def _rubble():
    return read_journal(VERSION2 / "rubble")


def test_the_old_contexts_fields_are_typed_and_the_network_named_once():
    entries = _rubble().entries
    learned = [e.record for e in entries if isinstance(e.record, events.ContextsLearned)]
    assert learned and all(isinstance(t, ContextTable) for t in learned[0].tables)
    rows = [r for t in learned[0].tables for r in t.rows]
    assert rows and all(r.F == "inf" or math.isfinite(r.F) for r in rows)
    assert {t.context for t in learned[0].tables} == set(learned[0].contexts)
    named = [e.record for e in entries if isinstance(e.record, (events.NetworkActivated, events.GoalSelected))
             and e.record.names]
    assert len(named) == 1 and named[0].names == upcast.V2_NODE_NAMES


def test_reading_a_journal_reads_no_network_file(monkeypatch):
    """The state of a journal decided today, and of an old one, with the network file gone:
    the node names are the journal's own."""
    read = _rubble()
    before = views.state_json(app.fold_entries(Settings(), read.entries))
    today = check.check(read.entries, read.metadata)  # decided again today: names journaled by the decider
    assert today.divergence is None

    def no_file(*args, **kwargs):
        raise AssertionError("a reader read the network file")

    monkeypatch.setattr(ontology, "read", no_file)
    after = views.state_json(app.fold_entries(Settings(), read.entries))
    assert after == before and after["seed001_goals"]["activation"]
    assert set(after["seed001_goals"]["activation"]) <= set(upcast.V2_NODE_NAMES)


def test_a_resumed_old_journal_goes_on_in_a_segment_of_todays_version(tmp_path, capsys):
    log = tmp_path / "handover"
    shutil.copytree(VERSION2 / "handover", log)
    script = tmp_path / "one.txt"
    script.write_text("human: Look up.\n")
    assert cli.main(["run", "--resume", str(log), "--script", str(script), "--world", "tabletop", "--local"]) == 0
    capsys.readouterr()
    segments = sorted(log.glob("segment-*.mcap"))
    assert len(segments) == 2
    found = read_journal(log)
    old = read_journal(VERSION2 / "handover")
    assert not found.damaged and found.metadata["schema_version"] == str(SCHEMA_VERSION)
    assert found.entries[:len(old.entries)] == old.entries and len(found.entries) > len(old.entries)
    assert check.check(found.entries, found.metadata).divergence is None


# -- the upcasting of each changed field, for any value ------------------------------------

_finite = st.floats(allow_nan=False, allow_infinity=False, width=64)
_rows = st.builds(NodeRow, node=st.text(min_size=1, max_size=8), BG=_finite, WG=_finite, T=_finite,
                  BDF=st.integers(0, 50), WDF=st.integers(0, 500), TDF=st.integers(0, 550),
                  F=st.one_of(_finite, st.just("inf")), F_crit=_finite, significant=st.booleans(), kept=st.booleans(),
                  weight=_finite)
_tables = st.builds(ContextTable, context=st.text(min_size=1, max_size=8), action=st.text(max_size=8),
                    demonstrations=st.integers(0, 9), samples=st.lists(st.integers(0, 99), max_size=4).map(tuple),
                    F_crit=_finite, rows=st.lists(_rows, max_size=3).map(tuple), goal=st.text(max_size=8),
                    attention=st.one_of(st.none(), st.text(max_size=8)),
                    demonstrations_used=st.lists(st.integers(1, 9), max_size=4).map(tuple))


def _as_version2(event: events.Base, field: str) -> bytes:
    """The event as version 2 wrote it: `field` as JSON text (an infinite F as "inf"), no names."""
    raw = msgspec.to_builtins(event)
    raw.pop("names", None)
    if field in raw:
        raw[field] = msgspec.json.encode(raw[field], order="deterministic").decode()
    return msgspec.json.encode(raw, order="deterministic")


@given(tables=st.lists(_tables, max_size=3).map(tuple))
def test_contexts_learned_tables_upcast_to_the_typed_tables(tables):
    event = events.ContextsLearned(cause=5, goals=("g",), contexts=tuple(t.context for t in tables), tables=tables)
    assert upcast.Upcaster().decode_event(_as_version2(event, "tables")) == event


@given(scores=st.dictionaries(st.text(max_size=8), _finite, max_size=4), primed=st.booleans())
def test_goal_selected_scores_upcast_and_the_first_network_is_named(scores, primed):
    network = NetworkState(time_ns=1, nodes=(0, 3), activation=(0.5, 1.0)) if primed else None
    event = events.GoalSelected(cause=3, goal="g", explicit=False, scores=scores, network=network)
    caster = upcast.Upcaster()
    first = caster.decode_event(_as_version2(event, "scores"))
    assert first == msgspec.structs.replace(event, names=upcast.V2_NODE_NAMES if primed else ())
    assert caster.decode_event(_as_version2(event, "scores")) == event  # named once per journal


def test_an_unchanged_event_and_an_input_upcast_as_they_were():
    said = events.Said(cause=2, text="Ok.", to="human")
    assert upcast.Upcaster().decode_event(codec.encode(said)) == said
    entry = next(e for e in read_journal(VERSION2 / "handover").entries if e.is_input)
    assert entry.record.v == SCHEMA_VERSION and b'"v":2' not in entry.data


_names = st.from_regex(r"[a-z][a-z0-9_]{0,8}", fullmatch=True)
_edits = st.one_of(st.builds(Forget, object=_names), st.builds(OnlyConsider, object=_names),
                   st.builds(AlsoConsider, relation=st.builds(Relation, name=st.from_regex(r"[A-Z][a-z_]{0,8}", fullmatch=True),
                                                              a=_names, b=_names)))


def _version2_edit_text(edit) -> str:
    """How version 2 wrote a goal edit (engine/tasks/subsystem.py's edit_text at 178b446)."""
    if isinstance(edit, Forget):
        return f"forget({edit.object})"
    if isinstance(edit, AlsoConsider):
        return f"also_consider({edit.relation})"
    return f"only_consider({edit.object})"


@given(edit=_edits, retracted=st.booleans())
def test_a_goal_edit_upcasts_from_its_text_form(edit, retracted):
    event = events.TaskGoalClarified(cause=9, task="t", object="o", edit=edit, clarification=2,
                                     before=("On(a,b)",), retracted=retracted)
    text = _version2_edit_text(edit)
    raw = msgspec.to_builtins(event)
    raw.pop("retracted", None)
    raw["edit"] = f"retract({text})" if retracted else text
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw)) == event


@pytest.mark.parametrize("text", ["", "forget(", "forget(a,b)", "remember(cup)", "also_consider(cup)"])
def test_a_goal_edit_that_is_no_edit_is_a_record_that_does_not_decode(text):
    raw = {"kind": "task_goal_clarified", "cause": 1, "task": "t", "object": "o", "edit": text, "clarification": 1}
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_event(msgspec.json.encode(raw))


def _no_conjunction(term) -> bool:
    """A term that is no conjunction anywhere (one of fewer than two conjuncts has no text of its own)."""
    return not isinstance(term, Predicate) or (term.name != "and" and all(_no_conjunction(a) for a in term.args))


@given(parse=st.lists(terms.filter(_no_conjunction), max_size=3).map(tuple), ok=st.booleans())
def test_a_parse_upcasts_from_its_text_form_to_its_terms(parse, ok):
    event = events.UtteranceParsed(cause=1, speaker="human", text="grab it and then look up", ok=ok, semantics=parse)
    raw = msgspec.to_builtins(event)
    raw.pop("semantics", None)
    if parse:
        raw["semantics"] = " ; ".join(str(t) for t in parse)  # as version 2 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw)) == event


def test_a_parse_whose_text_is_no_term_is_a_record_that_does_not_decode():
    raw = {"kind": "utterance_parsed", "cause": 1, "speaker": "human", "text": "x", "ok": True, "semantics": "grab(("}
    with pytest.raises(msgspec.ValidationError):
        upcast.Upcaster().decode_event(msgspec.json.encode(raw))


@given(command=terms.filter(_no_conjunction), act=st.sampled_from(["INSTRUCT", "QUESTION", "STATEMENT"]))
def test_a_command_upcasts_from_its_text_form_to_its_term(command, act):
    event = events.CommandUnderstood(cause=4, act=act, speaker="human", command=command)
    raw = msgspec.to_builtins(event)
    raw["command"] = str(command)  # as version 2 wrote it
    assert upcast.Upcaster().decode_event(msgspec.json.encode(raw)) == event
