"""`teachbus log`: filters by kind, source and sequence range; rejections and failures stand out."""

from __future__ import annotations

import json

from engine.cli.main import main


def _lines(capsys):
    return [l for l in capsys.readouterr().out.splitlines() if l.strip()]


def test_kind_filter_keeps_only_those_kinds(handover_log, capsys):
    assert main(["log", str(handover_log), "--kind", "said", "--kind", "goal_failed", "--json"]) == 0
    kinds = {json.loads(l)["kind"] for l in _lines(capsys)}
    assert kinds == {"said", "goal_failed"}


def test_source_filter_keeps_only_inputs_from_that_source(handover_log, capsys):
    assert main(["log", str(handover_log), "--source", "teacher", "--json"]) == 0
    rows = [json.loads(l) for l in _lines(capsys)]
    assert rows and {r["source"] for r in rows} == {"teacher"} and {r["kind"] for r in rows} == {"utterance"}


def test_sequence_range_is_inclusive(handover_log, capsys):
    assert main(["log", str(handover_log), "--from", "10", "--to", "20", "--json"]) == 0
    seqs = [json.loads(l)["seq"] for l in _lines(capsys)]
    assert seqs[0] == 10 and seqs[-1] == 20 and seqs == sorted(seqs)


def test_failures_are_marked_when_not_on_a_terminal(handover_log, capsys):
    assert main(["log", str(handover_log), "--kind", "goal_failed", "--kind", "said"]) == 0
    lines = _lines(capsys)
    failed = [l for l in lines if "goal_failed" in l]
    assert failed and all(l.startswith("! ") for l in failed)
    assert all(not l.startswith("! ") for l in lines if " said " in l)


def test_the_derived_foxglove_channels_do_not_appear_in_the_timeline(handover_log, capsys):
    assert main(["log", str(handover_log), "--json"]) == 0
    assert not any("foxglove" in json.loads(l)["kind"] for l in _lines(capsys))


def test_the_timeline_names_the_state_an_event_carries_and_shows_the_rules_of_a_learned_step(handover_log, capsys):
    """A goal's stack or the discourse memory stays in `log --json`; the timeline names it."""
    assert main(["log", str(handover_log), "--kind", "goal_progressed", "--kind", "references_resolved",
                 "--kind", "step_learned"]) == 0
    lines = _lines(capsys)
    progressed = [l for l in lines if "goal_progressed" in l]
    assert progressed and all(len(l) < 200 for l in progressed)
    assert any("active=Active(…)" in l for l in progressed)
    assert any("memory=ReferenceState(…)" in l for l in lines if "references_resolved" in l)
    assert any("arguments=?actor=self(known),?object=object_0(input)" in l for l in lines if "step_learned" in l)
    assert main(["log", str(handover_log), "--kind", "goal_progressed", "--json"]) == 0
    assert any(json.loads(l)["record"].get("active") for l in _lines(capsys))  # whole in the JSON
