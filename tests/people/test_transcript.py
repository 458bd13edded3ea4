"""`teachbus transcript LOG` (issue 29.5): the conversation as the README shows it, folded from
the journal (what was said, the world's notes, the robot's actions), and `--json`; `state` lists
the spatial relations that hold between the objects, by the relation models the journal records."""

from __future__ import annotations

import json
import re

from hypothesis import given
from hypothesis import strategies as st

from conftest import ROOT
from engine.cli import relations_view
from engine.cli.main import main
from engine.cli.transcript import turns
from engine.journal import Entry
from schemas import codec, events, inputs


def _readme_conversation() -> list[str]:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```\n(human: Pass me the knife\n.*?)```", text, re.S)[1]
    return [line for line in block.splitlines() if line and line != "..." and not line.startswith("journal:")]


def _is_subsequence(wanted: list[str], lines: list[str]) -> bool:
    it = iter(lines)
    return all(any(w == line for line in it) for w in wanted)


def test_the_transcript_of_the_demo_is_the_conversation_the_readme_shows(handover_log, capsys):
    assert main(["transcript", str(handover_log)]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert _is_subsequence(_readme_conversation(), lines), lines
    assert "@human graspObject knife" in lines  # the world's notes
    assert "  [robot graspObject knife]" in lines  # the robot's actions
    assert lines.index("human: Grasp the knife.") < lines.index("  [robot graspObject knife]")


def test_transcript_json_has_the_same_lines_with_their_records(handover_log, capsys):
    assert main(["transcript", str(handover_log)]) == 0
    text = capsys.readouterr().out.splitlines()
    assert main(["transcript", str(handover_log), "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)
    assert [t["text"] for t in shown["lines"]] == text
    seqs = [t["seq"] for t in shown["lines"]]
    assert seqs == sorted(seqs) and len(set(seqs)) == len(seqs)
    said = [t for t in shown["lines"] if t["kind"] == "said"]
    assert said and all(t["who"] == "robot" and t["text"].startswith("robot: ") for t in said)


def _entry(seq: int, record) -> Entry:
    return Entry(seq, seq * 1000, record, codec.encode(record))


TURN = st.one_of(
    st.builds(lambda t: inputs.Input(source="teacher", input_id=1, body=inputs.Utterance(speaker="human", text=t)),
              st.text("abc .?", min_size=1, max_size=12)),
    st.builds(lambda t: events.Said(cause=0, text=t), st.text("xyz !", min_size=1, max_size=12)),
    st.builds(lambda ok: ("action", ok), st.booleans()),
)


@given(st.lists(TURN, max_size=30))
def test_the_transcript_folds_every_turn_in_journal_order(script):
    """Each utterance and each `said` is one line, in order; a robot action is one line, and one
    more only when it did not succeed."""
    entries, expected, seq, request = [], [], 0, 0
    for turn in script:
        seq += 1
        if isinstance(turn, tuple):
            request += 1
            entries.append(_entry(seq, events.ActionRequested(cause=0, request_id=request, goal_id=1, adapter="sim", actor="self",
                                                               name="look", args=("up",))))
            expected.append("  [robot look up]")
            seq += 1
            entries.append(_entry(seq, inputs.Input(source="sim", input_id=seq, body=inputs.ActionResult(
                request_id=request, ok=turn[1], reason="" if turn[1] else "blocked"))))
            if not turn[1]:
                expected.append("  [robot look up: failed: blocked]")
        elif isinstance(turn, events.Said):
            entries.append(_entry(seq, turn))
            expected.append(f"robot: {turn.text}")
        else:
            entries.append(_entry(seq, turn))
            expected.append(f"human: {turn.body.text}")
    assert [t["text"] for t in turns(entries)] == expected


# --- state: the relations between the objects ------------------------------------------------
class _World:
    def __init__(self, **objects) -> None:
        self.objects = {oid: inputs.ObjectPercept(id=oid, type=oid, colour="red", size=size, pose=(*xyz, 1.0, 0.0, 0.0, 0.0))
                        for oid, (xyz, size) in objects.items()}


def test_a_block_stacked_on_another_is_on_it_and_one_beside_it_is_not():
    world = _World(lower=((0.5, 0.0, 0.025), (0.05, 0.05, 0.05)), upper=((0.505, 0.0, 0.075), (0.05, 0.05, 0.05)),
                   beside=((0.5, 0.2, 0.025), (0.05, 0.05, 0.05)))
    models, _ = relations_view.models_of({})
    on = [r for r in relations_view.holding_between(world, models) if r["relation"] == "On"]
    assert on == [{"relation": "On", "a": "upper", "b": "lower", "words": "the upper is on the lower"}]


def test_state_lists_the_relations_by_the_models_the_journal_records(handover_log, handover_read, capsys):
    assert relations_view.METADATA_KEY in handover_read.metadata
    assert main(["state", str(handover_log), "--json"]) == 0
    shown = json.loads(capsys.readouterr().out)["relations"]
    assert shown["models"].startswith("the relation models recorded in the journal")
    assert {"relation": "Left_Of", "a": "red_block", "b": "blue_block",
            "words": "the red block is left of the blue block"} in shown["holding"]
    assert main(["state", str(handover_log)]) == 0
    out = capsys.readouterr().out
    assert "relations (by the relation models recorded in the journal" in out
    assert "  the red block is left of the blue block  (Left_Of(red_block,blue_block))" in out


def test_the_journal_s_models_are_used_even_when_the_data_file_changed(handover_read, monkeypatch):
    """A view of an old journal does not change with today's data file: the models come from it."""
    from engine import app, world
    from engine.transparency import relations

    folded = app.fold_entries(handover_read.entries)
    before = relations_view.view(folded[world.NAME], handover_read.metadata)
    widened = relations.RelationModels(models=tuple(relations.RelationModel(m.name, m.feature, m.mean,
                                                                            tuple(tuple(100 * v for v in row) for row in m.cov), m.n)
                                                    for m in relations.load_models().models))
    monkeypatch.setattr(relations, "load_models", lambda path=None: widened)
    assert relations_view.view(folded[world.NAME], handover_read.metadata) == before
    without = {k: v for k, v in handover_read.metadata.items() if k != relations_view.METADATA_KEY}
    today = relations_view.view(folded[world.NAME], without)
    assert today["models"].startswith("today's relation models") and today != before
