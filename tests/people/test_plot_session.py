"""`teachbus plot` draws the session in its journal: checked on what each picture draws.

Journals of real sessions: the handover (conftest), the seed 002 cleanup (tabletop, about a
second) and the seed 001 rubble session (about 4 s)."""

from __future__ import annotations

import pytest

from engine.cli import plot, plot_network, plot_relations
from engine.cli.main import main
from engine.transparency import relations
from replay.reader import read_journal
from schemas import events


def _run(tmp_path_factory, scene: str, script: str):
    from adapters.session_script import load_script
    from engine.cli import session
    from engine.settings import Settings

    log = tmp_path_factory.mktemp("plots") / scene
    outcome = session.run_local(scene, load_script(script), log, Settings(), physics=False)
    assert outcome.result.completed, outcome.result.problem
    return log


@pytest.fixture(scope="module")
def cleanup_log(tmp_path_factory):
    return _run(tmp_path_factory, "cleanup", "tests/sessions/cleanup.txt")


@pytest.fixture(scope="module")
def rubble_log(tmp_path_factory):
    return _run(tmp_path_factory, "rubble", "tests/sessions/rubble.txt")


# --- scene -------------------------------------------------------------------------------
def _held_seq(entries, fact: str) -> int:
    """A record just after the robot came to believe `fact` (the percepts of that moment in)."""
    start = next(e.seq for e in entries if isinstance(e.record, events.FactsChanged) and fact in map(str, e.record.added))
    return start + 2


def test_scene_labels_say_height_and_holder_and_never_overlap(handover_read, tmp_path):
    at = _held_seq(handover_read.entries, "moved(self,knife,up)")  # holding it up
    picture = plot.plot_scene(handover_read.entries, handover_read.metadata, tmp_path / "held.png", at)
    labels = picture.label_texts()
    world = plot.scene_at(handover_read.entries, handover_read.metadata, at)
    assert "held by Simon" in labels["knife"]  # the robot's name, from the percepts
    for oid, obj in world.objects.items():
        assert labels[oid].startswith(oid) and f"z {obj.pose[2]:.2f} m" in labels[oid]
    assert not any("held by" in labels[o] for o in world.objects if o != "knife")
    boxes = list(picture.label_boxes().values())
    assert len(boxes) == len(world.objects) + len(world.agents)
    for i, a in enumerate(boxes):  # the hand and the gripper share a place; their labels do not
        for b in boxes[i + 1:]:
            assert not a.overlaps(b), (a, b)


def test_a_time_strip_draws_each_moment_asked_for(handover_log, handover_read, tmp_path):
    out = tmp_path / "strip.png"
    assert main(["plot", str(handover_log), "--what", "scene", "--at", "50,150,300", "--out", str(out)]) == 0
    picture = plot.plot_strip(handover_read.entries, handover_read.metadata, out, [50, 150, 300])
    assert [ax.get_title() for ax in picture.axes] == ["seq 50", "seq 150", "seq 300"]
    worlds = plot.worlds_at(handover_read.entries, handover_read.metadata, [50, 150, 300])
    for moment, world in enumerate(worlds):  # each moment's world, as `state --at` folds it
        assert world == plot.scene_at(handover_read.entries, handover_read.metadata, [50, 150, 300][moment])
        assert set(picture.label_texts(moment)) == set(world.objects) | set(world.agents)
    knife_x = [picture.pixel(*w.objects["knife"].pose[:2], m)[0] - picture.pixel(0, 0, m)[0] for m, w in enumerate(worlds)]
    assert knife_x[0] < knife_x[2]  # one scale for every moment: the knife moved forward

    seqs = plot.strip_seqs(handover_read.entries, 4)
    assert len(seqs) == 4 and seqs[-1] == handover_read.entries[-1].seq
    assert main(["plot", str(handover_log), "--what", "scene", "--strip", "4", "--out", str(tmp_path / "s4.png")]) == 0


def test_moments_past_the_end_or_malformed_are_refused(handover_log, tmp_path, capsys):
    out = tmp_path / "no.png"
    assert main(["plot", str(handover_log), "--what", "scene", "--at", "10,999999", "--out", str(out)]) == 2
    assert "past the end" in capsys.readouterr().err
    assert main(["plot", str(handover_log), "--what", "scene", "--at", "ten", "--out", str(out)]) == 2
    assert "--at takes sequence numbers" in capsys.readouterr().err
    assert main(["plot", str(handover_log), "--what", "scene", "--strip", "3", "--at", "5", "--out", str(out)]) == 2
    assert not out.exists()


# --- plan --------------------------------------------------------------------------------
def test_the_cleanup_session_yields_its_plan_as_clarified(cleanup_log, tmp_path):
    read = read_journal(cleanup_log)
    graph = plot.plan_from_journal(read.entries)
    assert graph["title"] == "plan learned for clean_up from 2 demonstrations after 1 clarification"
    assert ["yellow_block", "blue_keystone"] in graph["edges"] and ["blue_keystone", "done"] in graph["edges"]
    keystone = next(n["label"] for n in graph["nodes"] if n["id"] == "blue_keystone")
    assert "Next_To(blue_block,blue_keystone)" in keystone
    assert "yellow_block" not in keystone  # "forget the yellow block" was applied
    fig, _ = plot.draw_plan(graph, graph["title"])
    drawn = plot.texts(fig)
    assert graph["title"] in drawn and keystone in drawn and "done" in drawn
    assert main(["plot", str(cleanup_log), "--what", "plan", "--out", str(tmp_path / "plan.png")]) == 0


# --- relations ---------------------------------------------------------------------------
def test_the_relations_are_the_ones_the_task_learner_observed(cleanup_log, tmp_path):
    read = read_journal(cleanup_log)
    observed = plot_relations.relations_from_journal(read.entries, read.metadata)
    moves = [e.record for e in read.entries if isinstance(e.record, events.TaskMoveObserved)]
    assert len(observed) == sum(len(m.objectives) for m in moves)
    assert {(o["relation"], o["a"], o["b"]) for o in observed} == \
        {(r.name, r.a, r.b) for m in moves for r in m.objectives}
    models = relations.load_models()
    assert all(o["deviations"] <= models.threshold + 1e-9 for o in observed)  # each held when observed
    fig = plot_relations.draw_relations(observed)
    drawn = plot.texts(fig)
    counts = {name: sum(o["relation"] == name for o in observed) for name in {o["relation"] for o in observed}}
    for name, n in counts.items():
        assert any(t.startswith(f"{name} ({n} observed;") for t in drawn), name
    assert any("yellow_block - yellow_arch (seq" in t for t in drawn)
    assert main(["plot", str(cleanup_log), "--what", "relations", "--out", str(tmp_path / "rel.png")]) == 0


# --- network -----------------------------------------------------------------------------
def test_the_network_is_the_one_the_rubble_session_learned(rubble_log, tmp_path):
    read = read_journal(rubble_log)
    network = plot_network.network_from_journal(read.entries)
    series, learned = network["series"], network["learned"]
    activations = [e for e in read.entries if isinstance(e.record, events.NetworkActivated)]
    assert len(series["activation"]) == len(activations)
    assert len(series["demonstrations"]) == 3  # four demonstrations, three boundaries
    assert [g["contexts"] for g in learned["goals"]] == [["Find Human", "Get Rubble", "Move Rubble"]]
    last = [e.record for e in read.entries if isinstance(e.record, events.ContextsLearned)][-1]
    nodes, contexts, weights = plot_network.weight_table(learned)
    for j, context in enumerate(last.learned):
        assert contexts[j] == context.name
        for node, weight in context.kept:
            assert weights[nodes.index(node), j] == pytest.approx(weight)
    drawn = plot.texts(plot_network.draw_network(network))
    assert "Find Human\n(Explore and Reach)" in drawn
    assert any("Take the Rubble from Human = Find Human > Get Rubble > Move Rubble" in t for t in drawn)
    assert f"{last.learned[0].kept[0][1]:.2f}" in drawn
    assert main(["plot", str(rubble_log), "--what", "network", "--out", str(tmp_path / "net.png")]) == 0


def test_a_session_without_a_network_or_relations_says_so(rubble_log, cleanup_log, tmp_path, capsys):
    assert main(["plot", str(rubble_log), "--what", "relations", "--out", str(tmp_path / "r.png")]) == 2
    assert "holds no relations" in capsys.readouterr().err
    assert main(["plot", str(cleanup_log), "--what", "network", "--out", str(tmp_path / "n.png")]) == 2
    assert "holds no learned network" in capsys.readouterr().err
