"""Helpers: the rubble scenario run through the engine in-process, with the SAPIEN world as the sim."""

from __future__ import annotations

import contextlib
from pathlib import Path
from typing import Iterator

import numpy as np
import pytest

from engine import app, subsystems
from engine.contexts import subsystem as contexts
from studies.rubble.experiment import GOAL, layout
from engine.contexts.rfid import ReaderModel, ranged, read
from engine.settings import Settings
from schemas import events, inputs

GOAL_WORDS = GOAL.replace(" ", "_")


@contextlib.contextmanager
def contexts_in_engine() -> Iterator[None]:
    """The contexts subsystem in the default list (it is, in `engine.subsystems`; kept for older trees)."""
    with pytest.MonkeyPatch.context() as mp:
        default = subsystems.default_subsystems
        if all(sub.name != contexts.NAME for sub in default(Settings())):
            mp.setattr(subsystems, "default_subsystems", lambda settings: default(settings) + [contexts.subsystem(settings)])
        yield


def reader(seed: int):
    rng = np.random.default_rng([seed, 11])
    model = ReaderModel()
    return lambda robot_xy, tags: ranged(read(robot_xy, tags, rng, model), model)


def new_engine(journal_dir: Path | None = None):
    settings = Settings()
    if journal_dir is None:
        return app.fresh_engine(settings)
    from replay.mcap_journal import McapJournal

    return app.fresh_engine(settings, McapJournal(journal_dir, metadata=app.settings_metadata(settings, {"scene": "rubble"})))


def demonstrate(teleop, world, human: str, rubble: str) -> None:
    """One tele-operated demonstration of the rubble goal in `world`."""
    teleop.world = world
    teleop.tutor("demonstrate", GOAL_WORDS)
    teleop.sense()
    teleop.tutor("context", "Find_Human")
    assert teleop.go_to(human)
    teleop.tutor("context", "Get_Rubble")
    assert teleop.grip(rubble)
    teleop.tutor("context", "Move_Rubble")
    assert teleop.go_to("Safe Sign")
    teleop.release()
    teleop.tutor("end")


def setups(seed: int, demos: int, same_person: bool, bystander_in: int | None):
    rng = np.random.default_rng(seed)
    humans = ("David", "John", "Kate", "Mary")
    rubble = ("Brick", "Stone1", "Stone2")
    out = []
    for k in range(demos):
        h = "John" if same_person else humans[int(rng.integers(4))]
        r = "Stone1" if same_person else rubble[int(rng.integers(3))]
        out.append((h, r, layout(rng, h, r), "Kate" if k == bystander_in else None))
    return out


def teach(engine, plan, seed: int):
    """Tele-operate every demonstration of `plan` in a fresh SAPIEN scene each, then `@tutor learn`."""
    from adapters.sim.rubble import RubbleTeleop, RubbleWorld, load_rubble_scene

    spec = load_rubble_scene("rubble")
    teleop = RubbleTeleop(None, engine.accept_input, reader(seed))
    for human, rubble, positions, bystander in plan:
        world = RubbleWorld(spec, placement=positions, offers=((human, rubble),), bystander=bystander,
                            start_ns=engine.state["intake"].clock_ns + 1_000_000_000)
        demonstrate(teleop, world, human, rubble)
    teleop.tutor("learn")
    return teleop


def record_session(log: Path | str, seed: int = 6, demos: int = 4):
    """The whole rubble scenario through the engine, journaled as MCAP in `log`: `demos` tele-operated
    demonstrations, learning, then "Take the rubble from the human" with the robot already next to
    Mary (so "Find Human" is skipped). Returns (engine, teleop). With the contexts subsystem in
    `default_subsystems()`, `teachbus replay <log> --check` re-decides it identically:

        PYTHONPATH=. python -c "from tests.contexts.rubble_engine import *; \\
            record_session('runs/rubble-0')" && teachbus replay runs/rubble-0 --check
    """
    from adapters.sim.rubble import RubbleWorld, load_rubble_scene

    with contexts_in_engine():
        engine = new_engine(Path(log))
        teleop = teach(engine, setups(seed=seed, demos=demos, same_person=False, bystander_in=None), seed=seed)
        positions = {"Mary": (0.9, 0.0), "Brick": (0.6, 0.35), "Safe Sign": (6.0, 3.0), "Red Sign": (-6.0, -2.0)}
        teleop.world = RubbleWorld(load_rubble_scene("rubble"), placement=positions, offers=(("Mary", "Brick"),),
                                   start_ns=engine.state["intake"].clock_ns + 1_000_000_000)
        for _ in range(3):
            teleop.world.tick()
            teleop.sense()
        teleop.say("human", "Take the rubble from the human")
        engine.journal.close()
    return engine, teleop


def asked_after_learning(journal, request: str = "Take the rubble from the human"):
    """A fresh engine given a recorded session's inputs up to the contexts being learned, then
    the teacher's `request`: (engine, the learning's seq, each source's last input id, now)."""
    engine = app.fresh_engine(app.settings_from_metadata(journal.metadata))
    learned = next(e.seq for e in journal.entries if isinstance(e.record, events.ContextsLearned))
    for e in journal.entries[:learned]:
        if e.is_input:
            engine.accept_input(e.record)
    now = engine.state["intake"].clock_ns
    ids = {e.record.source: e.record.input_id for e in journal.entries[:learned] if e.is_input}
    engine.accept_input(inputs.Input(source="teacher", input_id=ids["teacher"] + 1, time_ns=now,
                                     body=inputs.Utterance(speaker="human", text=request)))
    return engine, learned, ids, now
