"""Follow-ups of the last move ("Higher.", "A bit more.", "Now to the left."), generated from
tests/nlu/followups.toml: each moves the held object as the full command it stands for does in a
twin session, each is recorded as the command it resolved to, and both sessions replay exactly.
"""

from __future__ import annotations

import random
import tomllib
from pathlib import Path
from typing import NamedTuple

import pytest
from hypothesis import given, settings, strategies as st

from engine.goals.scripts import to_text
from schemas import events
from tests.nlu import corpus

DATA = tomllib.loads(Path(__file__).with_name("followups.toml").read_text())
WORDS = DATA["words"]
DIRECTIONS: dict[str, str] = DATA["directions"]


class Line(NamedTuple):
    follow_up: str  # what the person says ("A bit more.")
    full: str  # the full command it stands for ("Move it up a bit.")
    again: bool = False  # "Again.": the goal manager's repeat, not a follow-up of the language decider


class Move(NamedTuple):
    degree: str
    direction: str  # as the full command says it

    def command(self) -> str:
        return _sentence(f"move it {self.degree} {self.direction}")


def _sentence(words: str) -> str:
    text = " ".join(words.split())
    return text[:1].upper() + text[1:] + "."


def chain(rng: random.Random, first: Move, length: int) -> list[Line]:
    """A random chain of follow-ups after `first`, each with the full command it stands for."""
    lines, last = [], first
    for _ in range(length):
        kind = rng.choice(("redirect", "redirect", "repeat", "again"))
        degree, opening = rng.choice(WORDS["degrees"]), rng.choice(WORDS["openings"])
        if kind == "redirect":
            said = rng.choice(sorted(DIRECTIONS))
            last = Move(degree, DIRECTIONS[said])
            lines.append(Line(_sentence(f"{opening} {degree} {said}"), last.command()))
        elif kind == "repeat":
            last = Move(degree or last.degree, last.direction)
            lines.append(Line(_sentence(f"{opening} {degree} {rng.choice(WORDS['repeats'])}"), last.command()))
        else:
            lines.append(Line(_sentence(rng.choice(WORDS["again"])), last.command(), again=True))
    return lines


def generated() -> list[tuple[str, Move, list[Line]]]:
    rng = random.Random(DATA["seed"])
    out = []
    for _ in range(DATA["sequences"]):
        obj = rng.choice(DATA["objects"])
        first = Move(rng.choice(WORDS["degrees"]), rng.choice(WORDS["first_moves"]))
        out.append((obj, first, chain(rng, first, rng.randint(DATA["min_follow_ups"], DATA["max_follow_ups"]))))
    return out


class Said(NamedTuple):
    moves: list[tuple[str, tuple[str, ...]]]  # the primitives the line asked of the world
    positions: dict[str, tuple[float, ...]]  # every object's position after it
    goals: list[str]
    follow_ups: list[events.FollowUpResolved]


def _line(table: corpus.Table, text: str) -> Said:
    mark = len(table.journal.entries)
    assert table.line(text), f"the robot did not settle after {text!r}"
    positions = {o.id: o.pose[:3] for o in table.sim.world.objects()}
    return Said(table.requested(mark), positions, [str(g.goal) for g in table.records(events.GoalSubmitted, mark)],
                table.records(events.FollowUpResolved, mark))


def _run_twins(obj: str, first: Move, lines: list[Line]) -> None:
    told, twin = corpus.Table(), corpus.Table()
    for table in (told, twin):
        _line(table, f"Grab the {obj}.")
        _line(table, first.command())
    for line in lines:
        a, b = _line(told, line.follow_up), _line(twin, line.full)
        where = f"{line.follow_up!r} against {line.full!r} (after grabbing the {obj}, {first.command()!r})"
        assert a.moves == b.moves and a.moves, where
        assert a.positions == b.positions, where
        assert a.goals == b.goals, where
        if not line.again:
            assert [str(f.command) for f in a.follow_ups] == [f"INSTRUCT(human,self,{g})" for g in b.goals], where
    assert told.replays() and twin.replays()


@pytest.mark.parametrize("obj, first, lines", generated(), ids=lambda v: v if isinstance(v, str) else None)
def test_each_follow_up_moves_the_held_object_as_its_full_command_does(obj, first, lines):
    _run_twins(obj, first, lines)


@settings(max_examples=12, deadline=None)
@given(st.sampled_from(DATA["objects"]), st.sampled_from(WORDS["first_moves"]), st.integers(1, 4), st.randoms(use_true_random=False))
def test_any_chain_of_follow_ups_moves_as_its_full_commands_do(obj, direction, length, rng):
    first = Move("", direction)
    _run_twins(obj, first, chain(rng, first, length))


@pytest.mark.parametrize("text", corpus.dialogue_acts())
def test_a_yes_or_an_okay_after_a_move_is_never_a_follow_up_and_is_answered_as_with_nothing_moved(text):
    moved = corpus.Table.after("Grab the cup.", "Move it up.")
    held = {o.id: o.pose[:3] for o in moved.sim.world.objects()}
    said = _line(moved, text)
    fresh = corpus.Table()
    _line(fresh, text)
    assert not said.follow_ups and not said.moves and not said.goals, text
    assert said.positions == held
    assert len(fresh.said()) == 1, (text, fresh.said())
    if text.lower().rstrip(".!") in _A_NO:  # a no to what it just did: what to do instead (engine/language/complaints.py)
        assert moved.said()[-1:] == ["Sorry. What should I do instead?"], (text, moved.said())
    else:
        assert moved.said()[-1:] == fresh.said()[-1:], (text, moved.said(), fresh.said())
    assert moved.replays()


_A_NO = ("no", "nope", "nah")


def test_a_follow_up_with_no_move_before_it_asks_nothing_of_the_world_and_says_why():
    table = corpus.Table()
    said = _line(table, "A bit more.")
    assert not said.moves and said.follow_ups[0].command is None and said.follow_ups[0].reason
    assert table.said()[-1] == said.follow_ups[0].reason


def test_a_question_pending_takes_the_direction_as_its_answer_not_as_a_follow_up():
    table = corpus.Table.after("Grab the cup.", "Move it up.", "Move the cup.")
    said = _line(table, "To the left.")
    assert not said.follow_ups and said.moves == [("moveObject", ("cup", "left"))]


def test_a_step_not_understood_while_teaching_is_said_not_to_be_added():
    table = corpus.Table.after("I will teach you how to tidy the cup.", "Grab the cup.")
    taught = table.engine.state["goals"].learning[-1].steps
    for text in ("Then blorp it quux.", "More."):
        mark = len(table.journal.entries)
        table.line(text)
        assert table.said(mark)[-1].startswith("I did not add that step to tidy."), text
        assert table.engine.state["goals"].learning[-1].steps == taught, text


def test_lift_it_up_a_bit_while_teaching_is_learned_as_a_move_with_its_degree():
    table = corpus.Table.after("I will teach you how to tidy the cup.", "Grab the cup.", "Then lift it up a bit.",
                               "Higher.", "That is how you tidy the cup.")
    script = to_text(table.engine.state["goals"].scripts["tidy"])
    moves = [line.strip() for line in script.splitlines() if "moveObject" in line]
    assert moves == ["?actor.moveObject(?object,up_a_bit)", "?actor.moveObject(?object,up)"], script
    assert table.replays()


def test_actually_corrects_the_last_command_as_no_does():
    actually = corpus.Table.after("Grab the knife.", "No, the spoon.")
    no = corpus.Table.after("Grab the knife.", "No, the spoon.")
    a, b = _line(actually, "Actually, the cup."), _line(no, "No, the cup.")
    assert a.moves == b.moves == [("graspObject", ("cup",))] and a.positions == b.positions
    assert a.follow_ups[0].way == "correction"
