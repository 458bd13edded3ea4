"""Teaching keeps what was taught (issue 27.5): a synonym never overwrites a lesson, a lesson
ends in a person's words, an open lesson is said, a nested one says so, and "it" means what is
held when the verb acts on the held object."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.goals import learning
from engine.nlu.lexicon import load
from schemas import events
from schemas.scripts import IfElse, RepeatUntil, Script, step as make_step
from schemas.terms import pred
from tests.nlu.corpus import Table

HAND_OVER = ("I will teach you how to pass me the knife.", "Grab the knife.", "Move it forward.",
             "I will grab the knife.", "@human graspObject knife", "Release the knife.",
             "That is how you pass me the knife.", "@human releaseObject knife")


def _scripts(table: Table) -> dict:
    return table.engine.state["goals"].scripts


def _said(table: Table, line: str) -> list[str]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.said(mark)


@pytest.fixture(scope="module")
def handed_over() -> Table:
    return Table.after(*HAND_OVER)


HANDING = [w for w in load().verb_phrases("pass") if w not in ("take", "receive", "accept", "get")]  # "X me the cup"


@pytest.mark.parametrize("word", HANDING)
def test_teaching_a_synonym_of_a_learned_action_asks_first_and_no_keeps_the_lesson(word):
    table = Table.after(*HAND_OVER)
    before = _scripts(table)["pass"]
    asked = _said(table, f"I will teach you how to {word} me the cup.")
    assert asked == [f"I know '{word}' as 'pass'. Shall I learn '{word}' as a new action?"]
    assert not table.engine.state["goals"].learning, "nothing is learned before the answer"
    assert _said(table, "No.") == [f"Ok, I will keep '{word}' as 'pass'; nothing new is learned."]
    assert _scripts(table) == {"pass": before}
    assert not table.records(events.LearningStarted, len(table.journal.entries) - 10)
    assert table.replays()


def test_yes_learns_the_synonym_as_a_new_action_beside_the_old_one():
    table = Table.after(*HAND_OVER)
    before = _scripts(table)["pass"]
    _said(table, "I will teach you how to hand me the cup.")
    assert _said(table, "Yes.") == ["Ok."]
    for line in ("Point at the cup.", "Look up.", "That is how you hand me the cup."):
        assert _said(table, line) == ["Ok."], line
    scripts = _scripts(table)
    assert scripts["pass"] == before, "the lesson given as 'pass' is kept as it was"
    assert [s.name for s in scripts["hand"].body] == ["pointTo", "look"]
    mark = len(table.journal.entries)
    table.line("Hand me the plate.")
    assert [r.name for r in table.records(events.ActionRequested, mark)] == ["pointTo", "look"]
    assert table.replays()


@pytest.mark.parametrize("word", ["bring", "fetch", "give"])
def test_a_synonym_taught_first_is_the_actions_name_and_the_other_words_point_at_it(word):
    table = Table.after(f"I will teach you how to {word} me the cup.", "Point at the cup.",
                        f"That is how you {word} me the cup.")
    assert set(_scripts(table)) == {word}, "the verb the person said names the action"
    for other in ("Pass me the plate.", "Hand me the knife."):
        mark = len(table.journal.entries)
        table.line(other)
        assert [r.name for r in table.records(events.ActionRequested, mark)] == ["pointTo"], other
    assert table.replays()


def test_closing_a_lesson_that_would_call_itself_is_refused_and_the_lesson_stays_open(handed_over):
    table = Table.after(*HAND_OVER, "I will teach you how to pass me the cup.", "Pass me the cup.",
                        "@human graspObject cup")
    [refusal] = _said(table, "That is how you pass me the cup.")
    assert refusal.startswith("I cannot learn how to pass like this: pass calls pass, so it would never stop.")
    assert [ls.name for ls in table.engine.state["goals"].learning] == ["pass"], "the lesson is still open"
    assert _scripts(table)["pass"] == _scripts(handed_over)["pass"], "the old lesson is kept"
    _said(table, "Undo that.")
    _said(table, "Look up.")
    assert _said(table, "That is how you pass me the cup.") == ["Ok."]
    assert [s.name for s in _scripts(table)["pass"].body] == ["look"]
    assert table.replays()


def _script(name: str, calls: list[tuple[str, str]]) -> Script:
    """A script whose body calls each name plainly, inside a repeat, or inside an if."""
    body = []
    for called, how in calls:
        step = make_step("?actor", called)
        body.append({"plain": step, "repeat": RepeatUntil(body=(step,), until=pred("done", "x")),
                     "if": IfElse(condition=pred("ready", "x"), then=(step,))}[how])
    return Script(name=name, params=("?actor",), args=("?actor",), effects=(), body=tuple(body))


NAMES = ("a", "b", "c", "d")
calls = st.lists(st.tuples(st.sampled_from(NAMES), st.sampled_from(["plain", "repeat", "if"])), max_size=3)


@settings(max_examples=200, deadline=None)
@given(st.fixed_dictionaries({n: calls for n in NAMES}), st.sampled_from(NAMES))
def test_an_endless_call_is_found_exactly_when_the_new_script_always_reaches_itself(graph, new):
    scripts = {n: _script(n, graph[n]) for n in NAMES if n != new}
    script = _script(new, graph[new])
    always = {n: {c for c, how in graph[n] if how != "if"} for n in NAMES}
    reached, frontier = set(), set(always[new])
    while frontier:
        reached |= frontier
        frontier = {c for n in frontier for c in always[n]} - reached
    chain = learning.endless_call(script, scripts)
    assert bool(chain) == (new in reached)
    if chain:
        assert chain[0] == chain[-1] == new
        assert all(b in always[a] for a, b in zip(chain, chain[1:])), "each call in the chain is made"


ENDINGS = ["Done.", "That's all.", "That's how you do it.", "And that's it.", "The task is finished.",
           "I'm done.", "That is everything.", "Now you know how to do it."]


@pytest.mark.parametrize("ending", ENDINGS)
def test_a_lesson_ends_in_a_persons_words(ending):
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.", "Move it up.")
    assert _said(table, ending) == ["Ok."]
    assert not table.engine.state["goals"].learning
    assert [s.name for s in _scripts(table)["wave"].body] == ["graspObject", "moveObject"]
    assert table.replays()


def test_an_ending_with_no_lesson_open_is_said_to_end_nothing():
    table = Table()
    assert _said(table, "That's all.") == ["I am not learning an action now, so there is nothing to end."]


def test_an_ending_not_understood_says_the_lesson_is_still_open():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.")
    said = _said(table, "Okey dokey, finito.")
    assert said[0].startswith("I did not understand")
    assert "I am still learning how to wave" in said[-1]
    assert [ls.name for ls in table.engine.state["goals"].learning] == ["wave"]


def test_a_lesson_begun_inside_another_says_so_and_its_steps_go_to_it():
    table = Table.after("I will teach you how to wave the knife.", "Grab the knife.")
    said = _said(table, "I will teach you how to nod.")
    assert said[0].startswith("I will learn how to nod as a step of how to wave")
    for line in ("Look down.", "That's all.", "Move it up.", "That's all."):
        _said(table, line)
    scripts = _scripts(table)
    assert [s.name for s in scripts["nod"].body] == ["look"]
    assert [s.name for s in scripts["wave"].body] == ["graspObject", "nod", "moveObject"]


def test_a_lesson_that_teaches_the_step_just_refused_nests_as_the_seed_does():
    table = Table.after("I will teach you how to pass me the knife.", "Pick up the knife.")
    assert _said(table, "I will teach you how to pick up the knife.") == ["Ok."]


@pytest.mark.parametrize("verb, moved", [("Move it up.", "cup"), ("Release it.", "cup"), ("Find it.", "knife")])
def test_it_is_what_is_held_when_the_verb_acts_on_the_held_object(verb, moved):
    table = Table.after("Grab the cup.", "Point at the knife.")
    mark = len(table.journal.entries)
    table.line(verb)
    [request] = table.records(events.ActionRequested, mark)
    assert request.args[0] == moved
    assert table.replays()
