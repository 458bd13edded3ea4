"""The questions family of issue 27.3, the answering side: naming statements checked by the type
and colour of what is in focus, wh-questions over any conjunction the parser writes (a relation
word said last, a negated copula, an attribute asked), questions asked indirectly, the robot's
past ("how did you do it?"), and questions it cannot answer said so in one sentence."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from common.term_syntax import parse_term
from engine import world
from engine.dialogue import answers, subsystem, unanswerable, world_answers
from engine.goals import placing
from engine.nlu import indirect, parse
from schemas import events
from schemas.commands import Command
from tests.nlu.corpus import Table, reply_class

OBJECTS = ("blue_block", "cup", "knife", "plate", "red_block", "spoon")
KINDS = ("block", "cup", "knife", "plate", "spoon", "bowl", "mug", "thing", "object")


def _said(table: Table, command: str, act: str = "QUESTION") -> list:
    event = events.CommandUnderstood(cause=0, act=act, speaker="human", command=Command.of(parse_term(command)))
    return subsystem._answer(table.settings, table.engine.state, len(table.journal.entries), 0, event)


def _text(table: Table, command: str) -> str:
    [said] = [e.text for e in _said(table, command) if isinstance(e, events.Said)]
    return said


def _view(table: Table) -> answers.View:
    s = table.engine.state
    return answers.View(s[world.NAME], s["goals"], s["language"], "human", "self", "Simon")


@pytest.fixture(scope="module")
def table() -> Table:
    return Table()


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(KINDS), st.sampled_from(placing.RELATIONS), st.sampled_from(OBJECTS))
def test_which_kind_is_related_names_exactly_the_things_the_models_say(table, kind, relation, reference):
    said = _text(table, f"askWhat({kind}(what) ∧ related({relation},what,{reference}))")
    w, view = table.engine.state[world.NAME], _view(table)
    bodies = placing.bodies(w.objects, w.agents, "self")
    subject = said.split(" is ")[0].split(" are ")[0].lower()
    for oid in OBJECTS:
        fits = oid != reference and set(kind.split("_")) <= world_answers.words_of(w.objects[oid]) and placing.holds(
            oid, relation, reference, bodies, "human")
        assert (not said.startswith("I do not see") and view.name(oid) in subject) == fits, said


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(OBJECTS), st.sampled_from(KINDS))
def test_a_naming_statement_is_agreed_exactly_when_the_kind_fits_the_object(table, oid, kind):
    [judged, said] = _said(table, f"claim({kind}({oid}))", act="STATEMENT")
    o = table.engine.state[world.NAME].objects[oid]
    fits = kind in world_answers.words_of(o)
    assert judged.judged == ("agreed" if fits else "corrected"), (kind, oid, said.text)
    assert said.text.startswith("Yes, that is" if fits else "No, that is")
    assert _view(table).name(oid) in said.text


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(OBJECTS), st.sampled_from(placing.RELATIONS), st.sampled_from(OBJECTS))
def test_a_negated_claim_is_judged_the_other_way_round(table, a, relation, b):
    if a == b:
        return
    plain = world_answers.judge(_view(table), parse_claim(f"related({relation},{a},{b})"))
    negated = world_answers.judge(_view(table), parse_claim(f"negated(related({relation},{a},{b}))"))
    assert negated.holds is (not plain.holds)


def parse_claim(text: str):
    from common.term_syntax import parse_term

    return parse_term(text)


def test_a_kind_the_robot_does_not_know_is_taken_as_the_persons_word_and_said_so(table):
    [judged, said] = _said(table, "claim(screwdriver(cup))", act="STATEMENT")
    assert judged.judged == "believed" and reply_class(said.text) == "answer"
    assert "screwdriver" in said.text and "take your word" in said.text


def test_what_a_thing_is_on_is_the_thing_under_it_or_the_table():
    before = Table()
    assert _text(before, "askWhat(related(on,red_block,what))") == "The red block is on the table, not on anything else."
    after = Table.after("Put the red block on the plate.")
    assert _text(after, "askWhat(related(on,red_block,what))") == "The red block is on the white plate."


def test_counting_with_a_negation_leaves_out_what_it_is_related_to(table):
    said = _text(table, "askCount(thing(what) ∧ negated(related(on,what,plate)))")
    assert said.startswith("I see five things not on the white plate: ") and "plate:" in said
    assert "white plate" not in said.split(": ")[1]


def test_what_size_a_thing_is_comes_from_its_dimensions(table):
    said = _text(table, "askWhat(size(what) ∧ plate(what))")
    plate = table.engine.state[world.NAME].objects["plate"]
    assert f"{round(plate.size[0] * 100)} by {round(plate.size[1] * 100)} cm" in said


@pytest.mark.parametrize("asked, direct", [
    ("tell me what you see", "what do you see"),
    ("could you tell me where the knife is", "where is the knife"),
    ("I want to know what colour the plate is", "what colour is the plate"),
    ("tell me which block is on the plate", "which block is on the plate"),
    ("let me know how many cups you see", "how many cups do you see"),
    ("do you know what the cup is on", "what is the cup on"),
    ("tell me whether the cup is blue", "is the cup blue"),
    ("can you tell me what you were doing", "what were you doing"),
])
def test_an_indirect_question_is_understood_as_the_direct_one(asked, direct):
    assert indirect.direct(asked.lower().split()) == direct.lower().split()
    assert parse(asked, "human").semantics == parse(direct, "human").semantics


@given(st.lists(st.sampled_from(["grab", "the", "cup", "me", "tell", "what", "is", "you", "on", "where", "did"]),
                max_size=7))
def test_an_indirect_question_keeps_its_words_and_adds_at_most_a_do(ws):
    direct = indirect.direct(ws)
    if direct is None:
        return
    said = [w for w in indirect._after_asking(ws) if w not in ("whether", "if")]
    asked = list(direct)
    if len(asked) == len(said) + 1:
        asked.remove("do")
    assert sorted(asked) == sorted(said)


@pytest.mark.parametrize("text", ["What day is it?", "What does the plate smell like?", "Are you tired?",
                                  "Can you whistle for me?", "Who made you?"])
def test_a_question_it_cannot_answer_gets_one_sentence_saying_so(text):
    [said] = Table.after(text).said()
    assert reply_class(said) == "answer" and said.count(". ") == 0, said
    assert "did not understand" not in said and "Do you mean" not in said


def test_only_a_question_is_answered_as_one():
    assert unanswerable.reply("Whistle the tune.", ["whistle"]) is None
    assert unanswerable.reply("Does a steeple", ["steeple"]) is None  # no verb: not a question yet
    assert unanswerable.reply("can you whistle", ["whistle"]).startswith("No, I do not know how to whistle")


def test_how_it_did_a_taught_action_lists_the_primitives_in_order():
    table = Table.after("I will teach you how to pick up the knife.", "Find the knife.", "Grasp it.", "Move it up.",
                        "That is how you pick up the knife.", "Release the knife.", "Pick up the cup.")
    said = _text(table, "askHow(pickUp(self,cup))")
    assert said.startswith("To pick up the blue cup, I ")
    assert said.index("found") < said.index("grasped") < said.index("moved")
    assert table.replays()


def test_an_utterance_of_which_only_a_thing_was_understood_asks_what_to_do_with_it():
    table = Table.after("Up the red block to.")
    [question] = table.said()
    assert reply_class(question) == "question" and question.endswith("What should I do with the red block?")
    mark = len(table.journal.entries)
    table.line("Grab it.")
    assert table.requested(mark) == [("graspObject", ("red_block",))]
    assert table.replays()


def test_a_thing_several_things_fit_is_not_asked_about():
    [said] = Table.after("A block up to.").said()
    assert reply_class(said) == "not_understood" and "What should I do" not in said


@pytest.mark.parametrize("text", ["Claim the cup.", "claim", "Claim the red block."])
def test_the_name_of_a_dialogue_command_said_as_a_verb_gets_a_reply(text):
    [said] = Table.after(text).said()
    assert reply_class(said) == "refused", said


@pytest.mark.parametrize("question", ["What is between the cup and the plate?",
                                      "How many blocks are between the knife and the cup?",
                                      "Is there anything between the plate and the cup?"])
def test_a_question_about_a_relation_it_does_not_judge_is_answered_in_one_sentence_not_dropped(question):
    table = Table()
    table.say(question)
    assert table.settle()
    [said] = table.said()
    assert "between" in said and "cannot tell" in said, said
