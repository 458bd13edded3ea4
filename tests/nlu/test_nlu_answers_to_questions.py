"""The answers to the robot's own questions (docs/language/dialogue.md, sections 8-10): one reader
for a yes or a no to whatever it proposed, a drop ("never mind") and a bare no to every question
it asks, and a sentence of several commands with one it cannot do answered in one reply."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.language import yes_no
from schemas import events
from tests.nlu.corpus import Table

# Each proposal the robot makes, and the grasp it proposes: a thing for one it lacks, a verb for
# an unknown one, the part of a request it can do.
PROPOSALS = {"a thing": ("Grab the mug.", "Do you mean the cup?"),
             "a verb": ("Grob the cup.", "Do you mean grab the cup?"),
             "a part": ("Bring me the cup.", "Shall I grasp the cup?")}


def _asked(line: str) -> Table:
    table = Table.after(line)
    assert table.said()[-1].endswith("?"), table.said()
    return table


def _answer(table: Table, line: str) -> tuple[list[str], list[tuple[str, tuple[str, ...]]]]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.said(mark), table.requested(mark)


@pytest.mark.parametrize("kind", sorted(PROPOSALS))
@pytest.mark.parametrize("answer, done", [
    ("Yes, please do.", [("graspObject", ("cup",))]), ("Go ahead.", [("graspObject", ("cup",))]),
    ("Yeah, grab it.", [("graspObject", ("cup",))]), ("Nope, the plate.", [("graspObject", ("plate",))]),
    ("Yes, but the knife.", [("graspObject", ("knife",))]), ("Not the cup, the plate.", [("graspObject", ("plate",))]),
    ("Never mind.", []), ("No, forget it.", []), ("Scratch that.", []),
])
def test_every_proposal_is_answered_by_one_reader(kind, answer, done):
    """The same words mean the same to whatever the robot proposed: a yes does it, a thing named
    does it on that thing, a drop lets it go and says so."""
    table = _asked(PROPOSALS[kind][0])
    said, requested = _answer(table, answer)
    assert requested == done, (kind, answer, said)
    if not done:
        assert said == ["Ok, I will not grasp anything then."]
    assert table.replays()


def test_a_bare_no_to_a_verb_proposed_takes_the_words_as_said_and_to_a_thing_declines():
    """The one difference: "Do you mean grab the cup?" "No." says the verb was meant as said (one it
    does not know, which can be taught); a no to a thing or a part proposed declines it."""
    said, requested = _answer(_asked("Grob the cup."), "No.")
    assert requested == [] and said == ["Sorry, I don't know how to do that."]
    for line, _ in (PROPOSALS["a thing"], PROPOSALS["a part"]):
        assert _answer(_asked(line), "No.") == (["Ok, I will not grasp anything then."], [])


_QUESTIONS = ["Grab the block.", "Put the cup.", "Move the cup.", "Grab.", "Grab the mug.", "Bring me the cup.",
              "You made a mistake.", "And down.", "Twenty degrees.", "Up the red block to.",
              "Wash the cup and put it on the plate."]


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(_QUESTIONS), st.sampled_from(sorted(yes_no.DROPPING)), st.sampled_from(["", "oh", "just", "um"]),
       st.sampled_from(["", "then", "thanks", "please"]))
def test_a_drop_lets_every_question_go(question, drop, opener, closer):
    """A drop in any of its forms, with openers and closers, said to any question the robot asks:
    the question is gone (a yes after it is told nothing was asked) and nothing is done."""
    table = _asked(question)
    said, requested = _answer(table, " ".join(w for w in (opener, " ".join(drop), closer) if w) + ".")
    assert requested == [] and len(said) == 1 and said[0].startswith("Ok, I will"), (question, drop, said)
    assert _answer(table, "Yes.")[0] == ["I did not ask anything."]


@pytest.mark.parametrize("question", _QUESTIONS)
def test_a_bare_no_answers_every_question(question):
    said, requested = _answer(_asked(question), "No.")
    assert requested == [] and len(said) == 1 and said[0].startswith("Ok, I will"), (question, said)


@given(st.lists(st.sampled_from(sorted(yes_no.DECLINING | yes_no.NO_WORDS)), min_size=1, max_size=3))
def test_a_no_drops_exactly_when_one_of_its_parts_is_a_drop(parts):
    words = [w for part in parts for w in (*part, ",")]
    assert yes_no.drops(words) == any(p in yes_no.DROPPING for p in parts)


# --- several commands, one it cannot do ---------------------------------------------------------
KNOWN = {"grab the cup": ("graspObject", "grasp the cup"), "point at the knife": ("pointTo", "point to the knife"),
         "find the plate": ("findObject", "find the plate"), "look up": ("look", "look up")}
UNKNOWN = ("dance", "whistle", "jump", "sing", "meditate")


@settings(max_examples=25, deadline=None)
@given(st.sampled_from(sorted(KNOWN)), st.sampled_from(UNKNOWN), st.booleans(), st.sampled_from([", then", " and", " and then"]))
def test_a_command_it_cannot_do_is_set_aside_and_said_with_the_one_it_does(known, unknown, first, joined):
    """Either order, any joining: the one it can do is done, and the one reply says what it will do
    and what it cannot; no goal of the unknown verb is submitted (so no second refusal)."""
    text = f"{unknown}{joined} {known}." if first else f"{known}{joined} {unknown}."
    table = Table()
    mark = len(table.journal.entries)
    table.line(text[:1].upper() + text[1:])
    primitive, phrase = KNOWN[known]
    said = table.said(mark)
    assert said == [f"I will {phrase}; I do not know how to {unknown} yet.", "Ok."], (text, said)
    assert [name for name, _ in table.requested(mark)] == [primitive]
    assert all(g.goal.name != unknown for g in table.records(events.GoalSubmitted, mark))


def test_a_later_command_on_the_thing_of_one_it_cannot_do_is_asked_about_first():
    table = Table()
    said, requested = _answer(table, "Wash the cup and put it on the plate.")
    assert said == ["I do not know how to wash the cup yet. Shall I put the cup on the plate anyway?"]
    assert requested == []
    said, requested = _answer(table, "Yes.")
    assert [name for name, _ in requested] == ["placeObject"] and requested[0][1][0] == "cup"
    assert table.replays()


def test_a_sentence_of_one_command_it_cannot_do_keeps_the_seeds_reply():
    assert _answer(Table(), "Wash the cup.")[0] == ["Sorry, I don't know how to do that."]


def test_an_action_the_robot_lacks_is_said_once_for_two_things():
    table = Table()
    table.say("Give me the knife and the spoon.")
    assert table.settle()
    reply = table.said()[-1]
    assert reply.count("pass") == 1 and " or " not in reply, reply
