"""`teachbus plot`: every picture is checked on what it draws (its data and its texts):
a scene that puts objects where the journal says, with heights, holders and labels that do
not overlap, also as a time strip; the plan, network and relations of the session, or a
refusal that says the session has none."""

from __future__ import annotations

import struct

import matplotlib.colors
import matplotlib.image
import numpy as np
import pytest

from engine.cli import plot
from engine.cli.main import main


def _png_size(path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def _colour_at(path, pixel) -> np.ndarray:
    image = matplotlib.image.imread(path)
    col, row = pixel
    return image[row, col, :3]


def _under_another(world, obj) -> bool:
    return any(o.id != obj.id and o.pose[2] > obj.pose[2] and abs(o.pose[0] - obj.pose[0]) < (o.size[0] + obj.size[0]) / 2
               and abs(o.pose[1] - obj.pose[1]) < (o.size[1] + obj.size[1]) / 2 for o in world.objects.values())


@pytest.mark.parametrize("at", [100, None])
def test_the_scene_plot_puts_every_object_where_the_journal_says(handover_log, handover_read, tmp_path, at):
    out = tmp_path / "scene.png"
    picture = plot.plot_scene(handover_read.entries, handover_read.metadata, out, at)
    assert _png_size(out) == plot.SIZE_PX
    world = plot.scene_at(handover_read.entries, handover_read.metadata, at)
    pixels = picture.pixels()
    assert set(pixels) == set(world.objects) and len(world.objects) == 6
    for oid, obj in world.objects.items():
        assert pixels[oid] == picture.pixel(*obj.pose[:2])
        if _under_another(world, obj):
            continue  # seen from above, a higher object hides it
        expected = np.array(matplotlib.colors.to_rgb(plot.object_colour(obj.colour)))
        assert np.abs(_colour_at(out, pixels[oid]) - expected).max() < 0.06, oid


def test_the_scene_moves_with_the_sequence_number(handover_read, tmp_path):
    before = plot.scene_at(handover_read.entries, handover_read.metadata, 100).objects["knife"].pose
    after = plot.scene_at(handover_read.entries, handover_read.metadata, None).objects["knife"].pose
    assert after[0] > before[0] + 0.1  # the knife was moved forward after seq 100


def test_the_command_writes_the_scene_and_refuses_a_plan_the_journal_lacks(handover_log, tmp_path, capsys):
    out = tmp_path / "cli-scene.png"
    assert main(["plot", str(handover_log), "--what", "scene", "--at", "50", "--out", str(out)]) == 0
    assert _png_size(out) == plot.SIZE_PX
    for what, said in (("plan", "holds no learned plan"), ("network", "holds no learned network"),
                       ("relations", "holds no relations")):
        assert main(["plot", str(handover_log), "--what", what, "--out", str(tmp_path / f"{what}.png")]) == 2
        assert said in capsys.readouterr().err
        assert not (tmp_path / f"{what}.png").exists()


def test_a_hand_made_plan_is_drawn_as_a_graph(tmp_path):
    from engine.transparency.plans import learn_plan
    from engine.transparency.relations import Relation

    learned = learn_plan([["yellow_block", "blue_keystone"], ["yellow_block", "blue_keystone"]],
                         {"yellow_block": [Relation("Next_To", "yellow_block", "yellow_arch")],
                          "blue_keystone": [Relation("Next_To", "blue_keystone", "blue_block")]})
    graph = plot.plan_graph(learned)
    assert ["yellow_block", "blue_keystone"] in graph["edges"]
    fig, pos = plot.draw_plan(graph)
    assert pos["yellow_block"][0] < pos["blue_keystone"][0] < pos["done"][0]  # precedence left to right
    out = plot._save(fig, tmp_path / "plan.png")
    assert _png_size(out) == plot.SIZE_PX
    by_hand = {"nodes": [{"id": "a", "label": "Move(a)"}, {"id": "b"}, {"id": "done"}],
               "edges": [["a", "done"], ["b", "done"]]}
    fig, pos = plot.draw_plan(by_hand)
    assert pos["a"][0] == pos["b"][0] < pos["done"][0]
    plot._save(fig, tmp_path / "plan2.png")


def test_a_plan_journaled_by_a_task_learner_is_found(handover_read):
    from engine.journal import entry_for
    from engine.transparency.plans import Plan, PlanAction, learn_plan
    from engine.transparency.relations import Relation
    from schemas import events

    learned = learn_plan([["yellow_block", "blue_keystone"], ["yellow_block", "blue_keystone"]],
                         {"yellow_block": [Relation("Next_To", "yellow_block", "yellow_arch")],
                          "blue_keystone": [Relation("Next_To", "blue_keystone", "blue_block")]})
    entries = list(handover_read.entries)
    one = Plan(actions=(PlanAction("x"),), tree=(("done", ("x",)), ("x", ())))
    for i, plan in enumerate((one, learned)):  # the last one counts
        entries.append(entry_for(entries[-1].seq + 1, 0, events.TaskDemonstrationEnded(
            cause=1, task="stack", demonstrations=i + 1, plan=plan)))
    found = plot.plan_from_journal(entries)
    assert found["edges"] == plot.plan_graph(learned)["edges"]
    assert sorted(found["nodes"], key=str) == sorted(plot.plan_graph(learned)["nodes"], key=str)
    assert plot.plan_from_journal(entries[:-1])["edges"] == [["x", "done"]]
    assert plot.plan_from_journal(handover_read.entries) is None




def test_a_block_stacked_on_another_leaves_the_lower_one_in_sight(tmp_path):
    """Issue 29.6: the robot puts the red block on the blue block; seen from above both colours
    show (the red at the centre, the blue around it), and the label says what rests on what."""
    from adapters.session_script import parse_script
    from engine.cli import session
    from engine.settings import Settings
    from replay.reader import read_journal

    log = tmp_path / "stack"
    outcome = session.run_local("handover", parse_script("human: Put the red block on the blue block.\n"), log,
                                Settings(), physics=False)
    assert outcome.result.completed, outcome.result.problem
    read = read_journal(log)
    out = tmp_path / "stack.png"
    picture = plot.plot_scene(read.entries, read.metadata, out)
    world = plot.scene_at(read.entries, read.metadata, None)
    red, blue = world.objects["red_block"], world.objects["blue_block"]
    assert red.pose[2] > blue.pose[2] + 0.04, "the red block is not on the blue one"
    centre = picture.pixel(*red.pose[:2])
    assert np.abs(_colour_at(out, centre) - matplotlib.colors.to_rgb(plot.object_colour("red"))).max() < 0.06
    # points inside the blue block's footprint and outside the red one's as drawn, at its four
    # corners (the labels' leader lines leave from the centres, straight)
    blue_rgb = matplotlib.colors.to_rgb(plot.object_colour("blue"))
    ring = [(blue.pose[0] + dx * 0.4 * blue.size[0], blue.pose[1] + dy * 0.4 * blue.size[1])
            for dx, dy in ((1, 1), (-1, 1), (1, -1), (-1, -1))]
    shown = [np.abs(_colour_at(out, picture.pixel(*xy)) - blue_rgb).max() < 0.06 for xy in ring]
    assert all(shown), shown
    assert "on blue_block" in picture.label_texts()["red_block"]
