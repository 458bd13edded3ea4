"""The floor of the seed 002 tables through the engine (issue 26.7): each perfect demonstration
taught as a journaled session (`studies.transparency.floor`) learns what the library learns from
it, so the floor's figures are the same either way, and each journal replays exactly."""

from __future__ import annotations

import pytest

from replay import check
from replay.reader import read_journal
from studies.tasks import spec as task_spec
from studies.transparency import experiment, floor


def test_a_perfect_demonstration_is_every_side_of_each_next_to_step_in_either_order_where_the_steps_allow():
    cleanup, door = floor.ways(task_spec.load_task("cleanup")), floor.ways(task_spec.load_task("door"))
    assert len(cleanup) == 18 and len(set(cleanup)) == 18  # 3 sides x 3 sides x 2 orders
    assert {w.order for w in cleanup} == {(0, 1), (1, 0)}
    assert door == [floor.Way(("", ""), (0, 1))]  # placed at targets, in order


def _same(engine: floor.Demonstrated, library: floor.Demonstrated) -> None:
    assert engine.way == library.way
    assert set(engine.goal) == set(library.goal) and engine.goal
    assert [set(o) for o in engine.objectives] == [set(o) for o in library.objectives]
    assert engine.table.keys() == library.table.keys()
    assert all(abs(a - b) < 0.002 for o in engine.table for a, b in zip(engine.table[o], library.table[o]))


@pytest.mark.parametrize("index", [0, 17])
def test_a_perfect_clean_up_taught_through_the_engine_learns_what_the_library_learns(tmp_path, index):
    spec = task_spec.load_task("cleanup")
    way = floor.ways(spec)[index]
    _same(floor.demonstrate(tmp_path, spec, index, way), experiment.library_perfect("cleanup")[index])


def test_the_floors_figures_through_the_engine_are_the_librarys_and_each_journal_replays_exactly(tmp_path):
    through = experiment.run_experiment("door", teachers=2, seed=5, perfect=floor.through_engine(tmp_path))
    library = experiment.run_experiment("door", teachers=2, seed=5)
    for key in ("raw_relations_per_action", "relations_per_action_once", "perfect_demonstration",
                "perfect_demonstration_stored", "floor_breakdown"):
        assert through[key] == library[key], key
    journals = sorted((tmp_path / "door").glob("perfect-*.mcap"))
    assert len(journals) == 1 and journals[0].with_suffix(".txt").read_text().count("@human placeObject") == 2
    read = read_journal(journals[0])
    assert check.check(read.entries, read.metadata).divergence is None
