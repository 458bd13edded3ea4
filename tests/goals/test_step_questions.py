"""A learned action's step that names an object several in view fit (its constant `the_block`
with two blocks, or `the_knife` with two knives) asks which one, as a top-level command does;
the answer completes the step and the goal goes on (issue 17, point 6)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine import app
from engine.goals.scripts import parse_scripts
from schemas import events, inputs
from tests.nlu.corpus import Table

STACK = """action stack(?actor,?arg_1)
  ?actor.graspObject(the_block)
  ?actor.moveObject(the_block,up)
end
"""
FETCH_KNIFE = """action tidy(?actor)
  ?actor.graspObject(the_silver_knife)
end
"""


def _table(scripts: str, scene: str = "handover") -> Table:
    table = Table(scene=scene)
    table.send(inputs.Knowledge(origin="test", scripts=tuple(parse_scripts(scripts))), source="loader")
    return table


def test_a_step_whose_description_fits_two_blocks_asks_by_colour_and_the_answer_goes_on():
    table = _table(STACK)
    table.line("Stack up.")
    assert table.said() == ["Which block do you mean, the blue one or the red one?"]
    assert not table.records(events.ActionRequested) and not table.records(events.GoalFailed)
    [asked] = [r for r in table.records(events.ReferencesResolved) if r.status == "ambiguous"]
    assert asked.question == table.said()[0] and asked.memory.pending.candidates == ("blue_block", "red_block")
    mark = len(table.journal.entries)
    table.line("The red one.")
    # the answer's grounding is recorded as a top-level answer is, then both steps use it
    [grounded] = table.records(events.ReferencesResolved, mark)
    assert grounded.status == "resolved" and grounded.memory.entities[-1].percept == "red_block"
    assert [(r.name, r.args) for r in table.records(events.ActionRequested, mark)] == [
        ("graspObject", ("red_block",)), ("moveObject", ("red_block", "up"))]
    assert table.said(mark) == ["Ok."]
    assert [r.code for r in table.records(events.GoalFailed)] == []
    mark = len(table.journal.entries)
    table.line("Release it.")  # "it" is the block the answer named
    assert [r.args for r in table.records(events.ActionRequested, mark)] == [("red_block",)]
    assert table.replays()


def test_two_objects_of_one_colour_and_type_are_told_apart_by_the_robots_side():
    table = _table(FETCH_KNIFE, scene="tests/scenes/two_silver_knives.toml")
    table.line("Tidy.")
    assert table.said() == ["Which knife do you mean, the one on my left or the one on my right?"]
    table.line("The one on your right.")  # the robot's right, as the question put it
    [requested] = table.records(events.ActionRequested)
    objects = table.engine.state["world"].objects
    assert objects[requested.args[0]].pose[1] == min(o.pose[1] for o in objects.values() if o.type == "knife")
    assert table.replays()


def test_an_answer_that_fits_neither_asks_again_and_another_command_drops_the_question():
    table = _table(STACK)
    table.line("Stack up.")
    mark = len(table.journal.entries)
    table.line("The green one.")
    assert table.said(mark) == ["Which block do you mean, the blue one or the red one?"]
    assert table.engine.state["goals"].active is not None, "still waiting for the answer"
    mark = len(table.journal.entries)
    table.line("Grab the knife.")
    assert [r.args for r in table.records(events.ActionRequested, mark)] == [("knife",)]
    assert [r.code for r in table.records(events.GoalFailed, mark)] == ["cancelled"]
    assert table.said(mark) == ["Ok."]
    assert table.engine.state["goals"].active is None
    assert table.replays()


def test_stop_while_asking_cancels_the_goal():
    table = _table(STACK)
    table.line("Stack up.")
    mark = len(table.journal.entries)
    table.line("Stop.")
    assert table.said(mark) == ["Ok, I stopped grasping the block."]
    assert [r.code for r in table.records(events.GoalFailed, mark)] == ["cancelled"]
    assert table.replays()


_TURNS = ["Stack up.", "The red one.", "The green one.", "The one on your left.", "Stop.", "Continue.",
          "Grab the knife.", "Release it.", "What are you doing?"]


@settings(max_examples=20, deadline=None)
@given(st.lists(st.sampled_from(_TURNS), min_size=1, max_size=8))
def test_any_mix_of_step_questions_answers_and_control_folds_back_to_the_live_state_and_replays(turns):
    table = _table(STACK)
    for turn in turns:
        assert table.line(turn), turn
    folded = app.fold_entries(table.journal.entries)
    for name in ("goals", "language"):
        assert folded[name] == table.engine.state[name], name
    assert table.replays()


def test_a_question_asked_back_leaves_the_step_question_open_and_the_answer_still_completes_it():
    table = _table(STACK)
    table.line("Stack up.")
    table.line("What do you see?")
    assert table.said()[-1].startswith("I see ")
    mark = len(table.journal.entries)
    table.line("The red one.")
    assert table.requested(mark) == [("graspObject", ("red_block",)), ("moveObject", ("red_block", "up"))]
    assert table.said(mark) == ["Ok."]
    assert table.replays()
