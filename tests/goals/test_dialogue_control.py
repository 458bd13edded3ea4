"""Control, questions and corrections a person uses while teaching (issue 17), on the handover
tabletop in lockstep (tests/nlu/corpus.py's `Table`), each journal replayed by `replay --check`."""

from __future__ import annotations

import re

from hypothesis import given, settings, strategies as st

from engine import app
from schemas import events
from tests.nlu.corpus import Table



def _until_requested(table: Table) -> list:
    """Control periods until the robot has asked the world for an action (its reach is observed first)."""
    for _ in range(50):
        requested = table.records(events.ActionRequested)
        if requested:
            return requested
        table.sim.period()
    return []


def test_stop_pre_empts_the_running_grasp_and_the_goal_ends_cancelled():
    table = Table.after("!Grab the knife.")
    requested = _until_requested(table)
    assert [r.name for r in requested] == ["graspObject"]
    mark = len(table.journal.entries)
    table.line("Stop.")
    assert table.said(mark) == ["Ok, I stopped grasping the knife."]  # and no "Ok." for the grasp
    assert [r.request_id for r in table.records(events.ActionCancelled, mark)] == [requested[0].request_id]
    failed = table.records(events.GoalFailed, mark)
    assert [f.code for f in failed] == ["cancelled"]
    assert table.engine.state["goals"].records[str(failed[0].goal_id)].status == "cancelled"
    assert table.engine.state["goals"].active is None
    assert table.replays()


def test_continue_resumes_the_stopped_goal():
    table = Table.after("!Grab the knife.", "Stop.")
    mark = len(table.journal.entries)
    table.line("Continue.")
    assert [r.name for r in table.records(events.ActionRequested, mark)] == ["graspObject"]
    assert table.said(mark) == ["Ok."]
    assert table.replays()


def test_undo_takes_back_the_last_step_taught():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "Move it up.", "Undo that.",
                   "Move it forward.", "That is how you wave the knife.")
    assert [r.step.text() for r in table.records(events.StepRetracted)] == ["?actor.moveObject(?object,up)"]
    script = table.engine.state["goals"].scripts["wave"]
    assert [(s.name, s.values()[1:]) for s in script.body] == [("graspObject", ("?object",)), ("moveObject", ("?object", "forward"))]
    assert table.replays()


def test_forget_how_to_retracts_a_learned_action():
    table = Table.after("I will teach you how to raise the knife.", "Grab the knife.", "Move it up.",
                   "That is how you raise the knife.", "Forget how to raise things.")
    assert [r.name for r in table.records(events.ActionForgotten)] == ["raise"]
    assert "raise" not in table.engine.state["goals"].scripts
    mark = len(table.journal.entries)
    table.line("Raise the cup.")
    assert table.said(mark) == ["Sorry, I don't know how to do that."]
    assert table.replays()


def test_cancel_and_start_over_abandon_the_steps_being_taught():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "Start over.")
    goals = table.engine.state["goals"]
    assert [ls.name for ls in goals.learning] == ["wave"] and goals.learning[0].steps == ()
    table.line("Cancel.")
    assert table.engine.state["goals"].learning == ()
    assert [r.name for r in table.records(events.LearningAbandoned)] == ["wave", "wave"]
    assert table.replays()


def test_teaching_a_known_verb_says_it_replaces_it_and_no_steps_is_refused():
    table = Table.after("I will teach you how to raise the knife.", "Grab the knife.", "Move it up.",
                   "That is how you raise the knife.", "Release the knife.")
    mark = len(table.journal.entries)
    table.line("I will teach you how to raise the cup.")
    assert table.said(mark)[0] == "I already know how to raise; what you show me now will replace it."
    mark = len(table.journal.entries)
    table.line("That is how you raise the cup.")
    assert table.said(mark)[0].startswith("You have not shown me any steps yet")
    assert table.engine.state["goals"].learning, "the teaching goes on"
    table.line("Grab the cup.")
    table.line("That is how you raise the cup.")
    assert [r.replaced for r in table.records(events.ActionLearned)] == [False, True]
    assert table.replays()


def test_questions_are_answered_from_the_state_in_words():
    table = Table.after("Grab the cup.")
    questions = ["What can you do?", "What are you holding?", "Where is the knife?", "What do you know about the cup?",
                 "Do you know how to raise the cup?", "What do you see?", "What are you doing?", "What have you learned?"]
    answers = []
    for q in questions:
        mark = len(table.journal.entries)
        table.line(q)
        answers += table.said(mark)
    assert len(answers) == len(questions)
    assert answers[1] == "I am holding the blue cup."
    assert answers[2] == "The silver knife is close to me, on my left."
    assert answers[4].startswith("No, I do not know how to raise the cup")
    for a in answers:
        assert not re.search(r"\w\(|_|\?\w", a), a  # no predicate syntax, no ids, no variables
    assert table.replays()


def test_a_description_that_matches_nothing_is_answered_then_forgotten():
    table = Table.after("Find the red cup.")
    assert table.said()[-1] == "I could not find a red cup; I can see a blue cup."
    assert table.engine.state["language"].refs.entities == ()
    mark = len(table.journal.entries)
    table.line("Grab the cup.")
    assert [(r.name, r.args) for r in table.records(events.ActionRequested, mark)] == [("graspObject", ("cup",))]
    assert table.replays()


def test_coordinated_commands_run_in_order():
    table = Table.after("Point at the spoon and then look up.")
    assert [(r.name, r.args) for r in table.records(events.ActionRequested)] == [("pointTo", ("spoon",)), ("look", ("up",))]
    table = Table.after("Find the knife and the cup.")  # a bare noun phrase takes the verb before it
    assert [r.args for r in table.records(events.ActionRequested)] == [("knife",), ("cup",)]
    assert table.replays()


def test_a_command_dropped_because_the_one_before_it_failed_keeps_why_and_says_nothing_more():
    table = Table.after("Move the knife up and then look up.")
    assert table.said() == ["I cannot move the knife up because I am not holding the knife."]
    assert [r.name for r in table.records(events.ActionRequested)] == []  # nor does it look up
    moved, looked = table.records(events.GoalFailed)
    assert (moved.code, looked.code) == ("precondition", "cancelled")
    assert looked.reason == "not done: a command before it in the same utterance failed"
    record = table.engine.state["goals"].records[str(looked.goal_id)]
    assert (str(record.goal), record.status, record.reason) == ("look(self,up)", "cancelled", looked.reason)
    assert table.replays()


def test_a_missing_argument_is_asked_for_and_the_answer_completes_the_command():
    table = Table.after("Grasp.")
    assert table.said() == ["Grasp what?"]
    table.line("The knife.")
    assert [(r.name, r.args) for r in table.records(events.ActionRequested)] == [("graspObject", ("knife",))]
    table.line("Move it.")
    assert table.said()[-1] == "Which way should I move it?"
    table.line("Up.")
    assert [r.name for r in table.records(events.ActionRequested)][-1] == "moveObject"
    assert table.replays()


def test_a_correction_re_targets_the_last_command():
    table = Table.after("Grab the block.", "The red one.")
    mark = len(table.journal.entries)
    table.line("No, I meant the blue one.")  # the red block is set down first: one hand
    assert table.requested(mark) == [("releaseObject", ("red_block",)), ("graspObject", ("blue_block",))]
    assert table.replays()


def test_again_repeats_the_last_command_and_a_negation_is_kept_as_a_rule():
    table = Table.after("Look up.", "Do that again.")
    assert [r.name for r in table.records(events.ActionRequested)] == ["look", "look"]
    mark = len(table.journal.entries)
    table.line("Don't drop the knife.")
    assert table.said(mark) == ["Ok, I will not release the knife until you say I may."]
    assert [r.action for r in table.records(events.RuleKept)] == ["releaseObject"]
    assert table.replays()


def test_a_scripted_session_with_questions_undo_and_forget_replays_exactly(run_session):
    s = run_session("""
human: Hello Simon!
human: What can you do?
human: I will teach you how to raise the knife.
human: Grab the knife.
human: Move it forward.
human: Undo that.
human: Move it up.
human: That is how you raise the knife.
human: What have you learned?
human: Forget how to raise things.
human: Do you know how to raise the cup?
""")
    assert s.result.completed, s.result.problem
    assert s.replies[0] == "Hello! I am ready."
    assert s.replies[-1].startswith("No, I do not know how to raise the cup")
    assert "I have learned how to raise (grasp the object and move the object up)." in s.replies
    assert [e.record.name for e in s.events("action_forgotten")] == ["raise"]
    assert s.state["actions"] == []
    assert s.replays_exactly()


_TURNS = ["I will teach you how to wave the knife.", "Grab the knife.", "Move it up.", "Move it forward.", "Undo that.",
          "Start over.", "Cancel.", "That is how you wave the knife.", "Forget how to wave.", "Stop.", "!Grab the cup.",
          "Continue.", "Again.", "What have you learned?", "Find the red cup.", "Grasp.", "The cup.", "Release it.",
          "Grab the block.", "The red one.", "No, I meant the blue one.", "Look up and then look down."]


@settings(max_examples=25, deadline=None)
@given(st.lists(st.sampled_from(_TURNS), min_size=1, max_size=10))
def test_any_mix_of_control_and_teaching_folds_back_to_the_live_state_and_replays(turns):
    """The events are the state: folding the journal gives what the engine holds, and deciding
    its inputs again gives the same journal."""
    table = Table.after(*turns)
    table.settle()
    folded = app.fold_entries(table.journal.entries)
    live = table.engine.state
    for name in ("goals", "language"):
        assert folded[name] == live[name], name
    assert table.replays()


def test_a_correction_while_teaching_replaces_the_wrong_step():
    table = Table.after("I will teach you how to wave the knife.", "Grab the block.", "The red one.",
                   "No, I meant the blue one.", "That is how you wave the knife.")
    assert [r.args for r in table.records(events.ActionRequested)] == [("red_block",), ("red_block",), ("blue_block",)]
    assert len(table.records(events.StepRetracted)) == 1
    learned = table.records(events.ActionLearned)
    assert [s.name for s in learned[-1].definition.body] == ["graspObject"]  # one step: the blue block's
    assert table.replays()


def test_continue_goes_on_from_the_step_a_learned_action_was_stopped_in():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "Move it up.", "Move it down.",
                   "That is how you wave the knife.", "Release the knife.", "!Wave the knife.")
    mark = len(table.journal.entries)
    for _ in range(200):  # until the second step (moving up) has been asked of the world
        if len(table.records(events.ActionRequested, mark)) >= 2:
            break
        table.sim.period()
    table.line("Wait!")
    [stopped] = table.records(events.GoalStopped, mark)
    assert stopped.active.stack[-1].name == "moveObject"
    resumed = len(table.journal.entries)
    table.line("Continue.")
    assert [(r.name, r.args) for r in table.records(events.ActionRequested, resumed)] == [
        ("moveObject", ("knife", "up")), ("moveObject", ("knife", "down"))]  # not the grasp again
    assert table.said(resumed) == ["Ok."]
    assert table.replays()
