"""Lessons in the words of interactive task learning (issue 27, Rosie's users): goals and
conditions taught as steps, quoted speech, and what the robot says of a lesson in progress."""

from __future__ import annotations

import pytest

import msgspec
from hypothesis import given, strategies as st

from common.term_syntax import parse_term
from engine.goals import learning
from engine.goals.projection import LearningState
from schemas import codec, events
from schemas.execution import TaughtStep
from schemas.scripts import IfElse, step
from schemas.terms import Constant, Predicate
from tests.nlu.corpus import Table

LESSON = "I will teach you how to store the cup."


def _said(table: Table, line: str) -> list[str]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.said(mark)


def _requested(table: Table, line: str) -> list[tuple[str, tuple[str, ...]]]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.requested(mark)


def _script(table: Table, name: str = "store"):
    return table.engine.state["goals"].scripts[name]


def test_a_goal_taught_in_a_lesson_is_reached_now_said_back_and_seen_to_when_the_action_is_used():
    table = Table.after(LESSON)
    mark = len(table.journal.entries)
    table.line("The goal is that the cup is on the plate.")
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))]
    assert table.said(mark) == ["Ok, each time I store, I will see to it that the object is on the white plate."]
    [learned] = table.records(events.ConditionalStepLearned, mark)
    assert learned.taught_as == "goal" and str(learned.definition.condition) == "not(related(on,?object,the_white_plate))"
    table.line("That is how you store the cup.")
    [node] = _script(table).body
    assert node == IfElse(parse_term("not(related(on,?object,the_white_plate))"),
                          then=(step("?actor", "putObject", "?object", "on", "the_white_plate"),))
    assert _requested(table, "Store the knife.") == [("placeObject", ("knife", "plate"))]
    assert _requested(table, "Store the knife.") == [], "the goal holds already: nothing is moved"
    assert table.replays()


def test_a_goal_of_two_parts_with_a_negation_is_two_steps_and_the_hand_is_emptied():
    table = Table.after("Grab the cup.", LESSON)
    mark = len(table.journal.entries)
    table.line("The goal is that you are not holding the cup and the knife is on the plate.")
    assert table.requested(mark) == [("releaseObject", ("cup",)), ("placeObject", ("knife", "plate"))]
    conditions = [str(e.definition.condition) for e in table.records(events.ConditionalStepLearned, mark)]
    assert conditions == ["holding(?actor,?object)", "not(related(on,the_silver_knife,the_white_plate))"]
    assert table.replays()


def test_a_part_of_a_goal_the_robot_cannot_bring_about_is_left_out_and_said():
    table = Table.after(LESSON)
    mark = len(table.journal.entries)
    table.line("The goal is that the cup is on the plate and the knife is red.")
    assert table.said(mark)[0] == "I cannot make it so that the knife is red, so I left that out of the goal."
    assert table.requested(mark) == [("placeObject", ("cup", "plate"))]
    assert _said(table, "The goal is that the knife is red.") == [
        "Sorry, I cannot make it so that the knife is red: I can only move things, hold them and let them go.",
        "I did not add that step to store."]
    assert table.engine.state["goals"].learning[-1].name == "store", "the lesson stays open"


def test_a_goal_said_outside_a_lesson_is_a_request_to_reach_it():
    table = Table()
    assert _requested(table, "The goal is that the spoon is next to the plate.")[0][0] == "placeObject"
    table = Table.after("Put the cup on the plate.")
    mark = len(table.journal.entries)
    table.line("My goal is that the cup is on the plate.")
    assert table.requested(mark) == []
    assert table.said(mark) == ["The cup is already on the plate."]


def test_an_if_step_is_done_now_when_its_condition_holds_and_checked_each_time_the_action_is_used():
    table = Table.after(LESSON, "Put the cup on the plate.")
    mark = len(table.journal.entries)
    table.line("If the cup is on the plate, then point at the cup.")
    assert table.requested(mark) == [("pointTo", ("cup",))]
    assert table.said(mark) == ["Ok, each time I store, I will point to the object when the object is on the white plate."]
    table.line("That is how you store the cup.")
    mark = len(table.journal.entries)
    table.line("Store the knife.")
    assert table.requested(mark) == [("placeObject", ("knife", "plate")), ("pointTo", ("knife",))]
    checked = [(str(e.condition), e.holds, e.how) for e in table.records(events.ConditionChecked, mark) if e.role == "if"]
    assert checked == [("related(on,knife,plate)", True, "computed")]
    assert table.replays()


def test_an_if_step_whose_condition_does_not_hold_is_learned_without_being_done():
    table = Table.after(LESSON)
    mark = len(table.journal.entries)
    table.line("If the object is a block, then the goal is that the block is on the plate.")
    assert table.requested(mark) == [], "the cup is not a block"
    assert table.said(mark) == ["Ok, each time I store, I will put the object on the white plate when the object is a "
                                "block; that is not so now, so I did not do it now."]
    table.line("That is how you store the cup.")
    assert _requested(table, "Store the red block.") == [("placeObject", ("red_block", "plate"))]
    assert _requested(table, "Store the knife.") == [], "the knife is not a block"
    said = _said(table, "What did you learn?")
    assert said == ["I have learned how to store (put the object on the white plate when the object is a block)."]
    assert table.replays()


def test_an_if_outside_a_lesson_acts_only_when_its_condition_holds():
    table = Table()
    mark = len(table.journal.entries)
    table.line("If the cup is on the plate, point at the cup.")
    assert table.requested(mark) == []
    assert table.said(mark) == ["The cup is not on the plate, so I did not point at the cup."]
    assert _requested(table, "If the cup is not on the plate, then point at the cup.") == [("pointTo", ("cup",))]


@pytest.mark.parametrize("said, reply", [
    ("If the knife is a block, then first point at the knife.", "The knife is not a block, so I did not point at the knife."),
    ("If the knife is a block then the only goal is that the knife is on the plate.",
     "The knife is not a block, so I did not see to it that the knife is on the plate."),
])
def test_a_step_not_done_outside_a_lesson_is_said_as_a_step(said, reply):
    """Not 'so I did not first point ...' nor 'so I did not the only goal is that ...'."""
    table = Table()
    mark = len(table.journal.entries)
    table.line(said)
    assert table.said(mark) == [reply]


def test_a_part_of_a_goal_about_things_not_seen_yet_is_said_by_their_words():
    table = Table()
    mark = len(table.journal.entries)
    table.line("The goal is that a blue block is on a red block and the blue block is below a red block.")
    assert table.said(mark)[0] == "I cannot make it so that the blue block is below the red block, so I left that out of the goal."


def test_a_condition_the_robot_cannot_check_is_refused_naming_it_and_the_lesson_is_kept():
    table = Table.after(LESSON, "Put the cup on the plate.")
    said = _said(table, "If the cup contains a liquid, then put the cup on the plate.")
    assert said[0] == "Sorry, I cannot check whether the cup contains a liquid, so I cannot take a step that depends on it."
    learning_state = table.engine.state["goals"].learning[-1]
    assert learning_state.name == "store" and len(learning_state.steps) == 1


def test_a_quoted_say_step_is_learned_and_spoken_when_the_action_is_used():
    table = Table.after(LESSON)
    assert _said(table, 'Say "There is a fire." to the person.') == ['Ok, each time I store, I will say "There is a fire."']
    table.line("That is how you store the cup.")
    assert _script(table).body == (step("?actor", "say", "There_is_a_fire."),)
    assert _said(table, "Store the knife.") == ["There is a fire.", "Ok."]
    assert _said(table, "Say goodbye to Ada.") == ["goodbye"], "outside a lesson the words are said at once"
    assert table.replays()


def test_speech_the_robot_cannot_take_is_refused_in_one_sentence_and_the_lesson_kept():
    table = Table.after(LESSON)
    replies = {
        'Say "There is a fire." to the janitor.': "Sorry, I cannot say that to the janitor: I do not know who that is.",
        "Say the answer.": "Sorry, I cannot say the answer: I do not know what it is. Tell me the words to say in quotes.",
        'Ask "Is the door open?"': "Sorry, I cannot ask a question as a step yet: I could not wait for the answer or use it.",
        "Wait until the kettle is off.": "Sorry, I cannot wait until the kettle is off: I cannot check that.",
        "Interrupt cleaning.": "Sorry, I cannot interrupt 'cleaning': I am not doing it.",
    }
    for line, reply in replies.items():
        assert _said(table, line) == [reply, "I did not add that step to store."], line
    assert _said(table, "Do the following tasks.") == ["Ok, tell me the tasks one at a time as steps of how to store."]
    assert table.engine.state["goals"].learning[-1].name == "store"


def test_a_bare_yes_or_no_in_a_lesson_says_what_is_being_learned_and_keeps_the_lesson():
    table = Table.after(LESSON)
    for answer in ("Yes.", "No."):
        said = _said(table, answer)
        assert said == ["I am learning how to store and you have shown me no steps yet: show me the next step, "
                        "or say 'that is all' when you have shown me every step."], answer
    table.line("Point at the cup.")
    assert "you have shown me 1 step:" in _said(table, "Yes.")[0]
    assert table.engine.state["goals"].learning[-1].name == "store"
    assert _said(Table(), "Yes.") == ["I did not ask anything."]


def test_a_conditional_step_can_be_taken_back():
    table = Table.after(LESSON, "Point at the cup.", "If the cup is on the plate, then look up.")
    assert len(table.engine.state["goals"].learning[-1].steps) == 2
    assert _said(table, "Undo that.") == ["Ok, I took back the last step (look up) of how to store."]
    assert [s.name for s in table.engine.state["goals"].learning[-1].steps] == ["pointTo"]
    assert table.replays()


_VALUES = st.sampled_from(["object_0", "object_1", "human", "self", "on", "red", "block", "the_white_plate"])
_CONDITIONS = st.builds(lambda name, a, b: Predicate(name, (Constant(a), Constant(b))),
                        st.sampled_from(["hasProperty", "isA", "holding"]), _VALUES, _VALUES)


@given(_CONDITIONS, st.booleans(), st.sampled_from([learning.GOAL, learning.IF]))
def test_a_step_purpose_reads_back_from_the_journal_as_written(condition, done, kind):
    submitted = events.GoalSubmitted(cause=1, goal=condition, by="human", purpose=TaughtStep(kind, condition, done))
    read = codec.decode_event(codec.encode(submitted))
    assert learning.taught(read.purpose) == TaughtStep(kind, condition, done) and learning.taught("carry") is None


@given(_CONDITIONS)
def test_a_condition_under_a_step_names_every_input_and_agent_and_keeps_the_rest(condition):
    ls = LearningState(name="store", inputs=("self", "object_0"), names=(("?actor", "self"),))
    looked = step("?actor", "look", "up")
    stepped = msgspec.structs.replace(ls, steps=(looked,))
    after, node = learning.under_condition(stepped, looked, condition, frozenset({"self", "human"}))
    names = dict(after.names)
    written = [str(a) for a in node.condition.args]
    for value, word in zip((str(a) for a in condition.args), written):
        if value in ("self", "human", "object_0"):
            assert names[word] == value
        else:
            assert word == value
    assert after.steps[-1] == node and node.then == (looked,)



def test_explain_says_which_utterance_taught_a_conditional_step_and_whether_it_was_done():
    from engine.cli import explain

    table = Table.after(LESSON, "The goal is that the cup is on the plate and you are not holding the cup.",
                        "That is how you store the cup.")
    text = explain.text(explain.explain(table.journal.entries, "store"))
    assert "step 1: if not(related(on,?object,the_white_plate)) (a goal; done as it was taught)" in text
    assert "step 2: if holding(?actor,?object) (a goal; not done as it was taught: the goal held already)" in text
    assert "-> goal releaseObject(self,object_0)" in text


def test_looking_for_a_thing_only_for_an_action_it_has_not_got_is_not_done():
    """'If you see the cup, then throw it away.': the search is only for the throw, so neither is done."""
    from tests.nlu.corpus import Table

    for said, reply in (("If you see the cup then throw it away.", "I do not know how to throw yet, so I did not look for the cup."),
                        ("If you see a block, then dance.", "I do not know how to dance yet, so I did not look for a block.")):
        table = Table()
        table.say(said)
        assert table.settle()
        assert table.requested() == [] and table.said() == [reply], (said, table.said())
    table = Table()
    table.say("If you see the knife, grab it.")
    assert table.settle()
    assert table.requested() == [("findObject", ("knife",)), ("graspObject", ("knife",))]


@pytest.mark.parametrize("said", ["Repeat the following task for two times.", "Repeat these steps until the cup is on the plate.",
                                  "Repeat this three times.", "Loop the steps above while the knife is on the table."])
def test_a_loop_over_steps_is_refused_in_one_sentence_and_the_lesson_kept(said):
    table = Table.after(LESSON, "Grab the cup.")
    mark = len(table.journal.entries)
    table.line(said)
    assert table.said(mark)[0] == "Sorry, I cannot repeat steps yet: I do each step once, so tell me each one."
    assert table.requested(mark) == []
    assert table.engine.state["goals"].learning[-1].name == "store", "the lesson stays open"


def test_repeating_what_was_just_done_is_still_doing_it_again():
    table = Table.after("Point at the cup.")
    mark = len(table.journal.entries)
    table.line("Repeat that.")
    assert table.requested(mark) == [("pointTo", ("cup",))]


def test_a_goal_that_needs_the_hand_puts_down_what_is_held_first_and_learns_only_the_goal():
    table = Table.after(LESSON, "Grab the cup.")
    mark = len(table.journal.entries)
    table.line("The goal is that the knife is on the plate.")
    assert table.requested(mark) == [("releaseObject", ("cup",)), ("placeObject", ("knife", "plate"))]
    assert table.said(mark)[0] == "I will put the cup down first."
    learned = table.records(events.StepLearned, mark) + table.records(events.ConditionalStepLearned, mark)
    assert len(learned) == 1 and isinstance(learned[0], events.ConditionalStepLearned), learned
