"""What a new user said while teaching that the robot did not yet follow (issue 17's leftovers):
a placement with no place is asked for, "forget that" while teaching takes back the step,
"stop teaching", a learned verb "again", and a verb left out of a coordination. On the handover
tabletop in lockstep (tests/nlu/corpus.py's `Table`); each journal is replayed by `replay --check`."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine import app, subsystems
from engine.goals import manager
from engine.settings import Settings
from engine.tasks import subsystem as tasks
from schemas import events
from tests.nlu.corpus import _NOTE as NOTE
from tests.nlu.corpus import Table, reply_class




# --- "Put the cup." -> "Where should I put the cup?" ------------------------------------------
@pytest.mark.parametrize("answer, relation", [
    ("On the plate.", "on"), ("Next to the knife.", "next_to"), ("To the left of the plate", "left_of"),
])
def test_a_placement_without_a_place_asks_where_and_the_answer_completes_it(answer, relation):
    table = Table.after()
    mark = len(table.journal.entries)
    table.line("Put the cup.")
    assert table.said(mark) == ["Where should I put the cup?"]
    assert table.requested(mark) == []
    mark = len(table.journal.entries)
    table.line(answer)
    assert [r for r in table.said(mark) if not r.startswith("I will put")] == ["Ok."]
    assert [name for name, _ in table.requested(mark)] == ["placeObject"]
    assert table.requested(mark)[0][1][0] == "cup"
    goals = [str(g.goal) for g in table.records(events.GoalSubmitted, mark)]
    assert len(goals) == 1 and goals[0].startswith("putObject(self,") and goals[0].split(",")[2] == relation
    assert table.replays()


def test_a_direction_answers_where_as_a_move_along_the_table():
    table = Table.after("Put the cup.")
    mark = len(table.journal.entries)
    table.line("To the left.")
    assert [name for name, _ in table.requested(mark)] == ["placeObject"]
    [goal] = [str(g.goal) for g in table.records(events.GoalSubmitted, mark)]
    assert goal.startswith("moveObject(self,") and goal.endswith(",left)")
    assert table.replays()


def test_an_answer_that_is_not_a_place_asks_again_and_the_next_answer_still_completes_it():
    table = Table.after("Put the cup.")
    mark = len(table.journal.entries)
    table.line("Up.")
    assert table.said(mark) == ["Where should I put the cup?"]
    table.line("On the plate.")
    assert [name for name, _ in table.requested(mark)] == ["placeObject"]
    assert table.replays()


def test_the_commands_after_an_unplaced_put_wait_for_the_answer():
    table = Table.after("Put the knife and then point at the cup.")
    assert table.requested() == []
    mark = len(table.journal.entries)
    table.line("On the plate.")
    assert [name for name, _ in table.requested(mark)] == ["placeObject", "pointTo"]
    assert table.requested(mark)[-1] == ("pointTo", ("cup",))
    assert table.replays()


def test_put_alone_asks_what_and_then_where():
    table = Table.after()
    table.line("Put.")
    mark = len(table.journal.entries)
    table.line("The cup.")
    assert table.said() == ["Put what?", "Where should I put the cup?"]
    table.line("On the plate.")
    assert [name for name, _ in table.requested(mark)] == ["placeObject"]
    assert table.replays()


def test_a_place_said_when_nothing_was_asked_asks_what_goes_there():
    table = Table.after()  # talk (2026-12-25): a place alone is half a placement, not an answer to nothing
    table.line("On the plate.")
    assert table.said() == ["What should I put on the plate?"] and not table.requested()


# --- "Forget that." while teaching an action ---------------------------------------------------
def _tasks_before_the_goal_manager() -> list:
    default = subsystems.default_subsystems(Settings())
    order = [s for s in default if s.name != tasks.NAME]
    order.insert(order.index(next(s for s in order if s.name == manager.NAME)),
                 next(s for s in default if s.name == tasks.NAME))
    return order


@pytest.mark.parametrize("order", ["default", "tasks first"])
@pytest.mark.parametrize("words", ["Forget that.", "Undo that.", "Forget this."])
def test_forget_that_while_teaching_takes_back_the_last_step_in_either_order(monkeypatch, order, words):
    if order == "tasks first":
        reordered = _tasks_before_the_goal_manager()
        monkeypatch.setattr(subsystems, "default_subsystems", lambda settings: reordered)
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "Move it up.")
    mark = len(table.journal.entries)
    table.line(words)
    assert table.said(mark) == ["Ok, I took back the last step (move the knife up) of how to wave."]
    assert not table.records(events.TaskCommandRefused)
    table.line("Move it forward.")
    table.line("That is how you wave the knife.")
    script = table.engine.state["goals"].scripts["wave"]
    assert [(s.name, s.values()[1:]) for s in script.body] == [("graspObject", ("?object",)), ("moveObject", ("?object", "forward"))]
    assert table.replays()


def test_forget_that_with_nothing_taught_is_still_the_task_dialogues_and_refused_there():
    table = Table.after("Grab the knife.")
    mark = len(table.journal.entries)
    table.line("Forget that.")
    assert table.said(mark) == ["Sorry, I cannot do that now: I am not showing you a task."]
    assert not table.records(events.StepRetracted)


# --- teaching: other words for it, stopping it, "again" --------------------------------------
def test_going_to_show_you_how_to_teaches_and_stop_teaching_abandons_it():
    table = Table.after("I'm going to show you how to wave the knife.", "Grab the knife.")
    assert [ls.name for ls in table.engine.state["goals"].learning] == ["wave"]
    mark = len(table.journal.entries)
    table.line("Stop teaching.")
    assert [r.name for r in table.records(events.LearningAbandoned, mark)] == ["wave"]
    assert table.engine.state["goals"].learning == ()
    assert "wave" not in table.engine.state["goals"].scripts
    assert table.replays()


def test_a_learned_verb_said_with_again_does_the_action():
    table = Table.after("I will teach you how to present the cup.", "Point at the cup.", "Look up.",
                   "That is how you present the cup.")
    mark = len(table.journal.entries)
    table.line("Present it again")
    assert table.requested(mark) == [("pointTo", ("cup",)), ("look", ("up",))]
    assert table.said(mark) == ["Ok."]
    assert table.replays()


def test_lift_is_pick_up_a_verb_to_be_taught():
    table = Table.after()
    table.line("Lift the cup.")
    assert table.said() == ["Sorry, I don't know how to do that."]
    table = Table.after("I will teach you how to pick up the cup.", "Grab the cup.", "Move it up.",
                   "That is how you pick up the cup.", "Release the cup.")  # one hand: free it first
    mark = len(table.journal.entries)
    table.line("Lift the knife.")
    assert table.requested(mark) == [("graspObject", ("knife",)), ("moveObject", ("knife", "up"))]
    assert table.replays()


# --- a verb left out, looking towards ----------------------------------------------------------
def test_look_at_the_cup_and_then_at_the_plate_looks_at_both_in_order():
    table = Table.after("Look at the cup and then at the plate")
    assert table.requested() == [("look", ("cup",)), ("look", ("plate",))]
    assert table.replays()


def test_look_towards_is_look_at():
    table = Table.after("Look towards the cup.")
    assert table.requested() == [("look", ("cup",))]
    assert table.said() == ["Ok."]


_TURNS = ["Put the cup.", "Put.", "The cup.", "On the plate.", "Next to the knife.", "To the left.", "Up.",
          "I'm going to show you how to wave the knife.", "Grab the knife.", "Move it up high.", "Forget that.",
          "Stop teaching.", "That is how you wave the knife.", "Wave it again", "Look at the cup and then at the plate",
          "Look towards the plate.", "Lift the cup.", "Put the knife."]
# Not "Put the knife and then point at the cup." here: when the first of two commands is refused by the
# goal manager ("next to itself"), the second still runs and says "Ok." (as for any coordination).


@settings(max_examples=20, deadline=None)
@given(st.lists(st.sampled_from(_TURNS), min_size=1, max_size=8))
def test_any_mix_of_these_turns_folds_back_to_the_live_state_and_replays(turns):
    """Each line gets one class of reply, and the journal is the state: folding it gives what the
    engine holds (the pending question for a place included), and deciding it again gives it again."""
    table = Table()
    for line in turns:
        mark = len(table.journal.entries)
        table.line(line)
        classes = {reply_class(r) for r in table.said(mark) if not NOTE.match(r)}
        assert len(classes) == 1, (line, table.said(mark))
    folded = app.fold_entries(table.journal.entries)
    for name in ("goals", "language", "tasks"):
        assert folded[name] == table.engine.state[name], name
    assert table.replays()
