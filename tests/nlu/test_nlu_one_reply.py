"""A line of several sentences gets one reply (engine/language/one_reply.py; docs/language/one_reply.md):
a part it did not understand that may change what is done is asked about before anything moves, a
part that can be set aside is named in the reply of what is done, a greeting or thanks needs no
reply of its own. The phrasings were written before the code, in words used nowhere else."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from schemas import events
from tests.nlu.corpus import Table, _NOTE, reply_class

# A command beside a part set aside: (line, primitive done, the words named as left out).
SET_ASIDE = [
    ("Grasp the knife. My grandmother adores shiny cutlery.", "graspObject", "my grandmother adores shiny cutlery"),
    ("Grasp the red block. Because tomorrow we celebrate.", "graspObject", "because tomorrow we celebrate"),
    ("Look at the spoon. Yesterday was exhausting.", "look", "yesterday was exhausting"),
    ("Grab the blue block. Such marvellous sunshine outside.", "graspObject", "such marvellous sunshine outside"),
    ("Point at the plate. Much appreciated.", "pointTo", "much appreciated"),
]
# A command beside a part that may change what is done: (line, primitive a yes does, what is named).
ASKED = [
    ("Grab the knife. Twirl it gracefully.", "graspObject", "twirl"),
    ("Grab the cup. Balance it upside down.", "graspObject", "balance it upside down"),
    ("Scrub the plate. Then point at the red block.", "pointTo", "scrub"),
    ("Put the knife on the plate. Fasten everything securely.", "placeObject", "fasten"),
    ("Grasp the blue block. Sprinkle glitter onto it.", "graspObject", "sprinkle"),
]
# A greeting, thanks or praise beside a command: (line, primitive done).
SOCIAL = [
    ("Good morning Simon. Grab the cup.", "graspObject"),
    ("Grab the knife. Cheers.", "graspObject"),
    ("Howdy! Point at the blue block.", "pointTo"),
    ("Nice work so far. Grab the red block.", "graspObject"),
    ("Thank you kindly. Look at the plate.", "look"),
]


def _said(table: Table, line: str) -> tuple[list[str], list[str]]:
    mark = len(table.journal.entries)
    assert table.line(line), line
    return table.said(mark), [name for name, _ in table.requested(mark)]


def _classes(replies: list[str]) -> set[str]:
    return {reply_class(r) for r in replies if not _NOTE.match(r)}


@pytest.mark.parametrize("line, done, left_out", SET_ASIDE)
def test_a_part_set_aside_is_named_in_the_one_reply_of_what_is_done(line, done, left_out):
    table = Table()
    said, requested = _said(table, line)
    assert _classes(said) == {"understood"}, said
    assert requested == [done]
    assert f"leaving out '{left_out}'" in said[0], said
    assert table.replays()


@pytest.mark.parametrize("line, done, named", ASKED)
def test_a_part_that_may_change_what_is_done_is_asked_about_before_anything_moves(line, done, named):
    table = Table()
    said, requested = _said(table, line)
    assert _classes(said) == {"question"} and len(said) == 1, said
    assert requested == [] and named in said[0] and said[0].startswith("I can "), said
    said, requested = _said(table, "Yes.")
    assert requested == [done], said
    assert table.replays()


@pytest.mark.parametrize("line, done, named", ASKED[:2])
def test_a_no_to_the_lines_question_keeps_everything(line, done, named):
    table = Table()
    _said(table, line)
    before = table.sim.world.objects()
    said, requested = _said(table, "No.")
    assert requested == [] and _classes(said) == {"understood"}, said
    assert table.sim.world.objects() == before
    assert table.replays()


@pytest.mark.parametrize("line, done", SOCIAL)
def test_a_greeting_or_thanks_beside_a_command_needs_no_reply_of_its_own(line, done):
    said, requested = _said(Table(), line)
    assert said == ["Ok."] and requested == [done]


def test_a_remark_a_later_it_may_name_is_asked_about_not_set_aside():
    """'My nephew polished something shiny. Grab it.': "it" may be what he polished, so nothing is done."""
    said, requested = _said(Table(), "My nephew polished something shiny. Grab it.")
    assert requested == [] and _classes(said) == {"question"}, said


def test_a_line_with_a_statement_it_understood_is_decided_sentence_by_sentence_as_before():
    said, requested = _said(Table(), "The cup is blue. Grab it.")
    assert requested == ["graspObject"] and _classes(said) == {"understood"}, said


_COMMANDS = {"Grab the cup.": "graspObject", "Point at the knife.": "pointTo", "Look at the plate.": "look"}
_ASIDES = ["Dinner smelled wonderful.", "Because grandpa visits later.", "Lovely weather.", "Thanks a lot.",
           "Hello there."]
_UNCLEAR = ["Whisk it briskly.", "Fold the napkins neatly.", "Wobble gently."]


@settings(max_examples=12, deadline=None)
@given(st.sampled_from(sorted(_COMMANDS)), st.sampled_from(_ASIDES + _UNCLEAR), st.booleans())
def test_every_line_of_a_command_and_another_part_gets_one_reply_class(command, other, first):
    """Either order: one class, the command done unless the other part is asked about first."""
    line = f"{other} {command}" if first else f"{command} {other}"
    said, requested = _said(Table(), line)
    assert len(_classes(said)) == 1, (line, said)
    if other in _UNCLEAR:
        assert requested == [] and said[-1].endswith("?"), (line, said)
    else:
        assert requested == [_COMMANDS[command]], (line, said)


def test_a_part_already_true_beside_a_command_needs_no_sentence_of_its_own():
    """'There's a cup on your table, can you grab it': agreed with, kept as judged, and the grasp's reply alone."""
    table = Table()
    said, requested = _said(table, "there’s a cup in the middle of your table can you grab it please")
    assert said == ["Ok."] and requested == ["graspObject"], said
    assert [c.judged for c in table.records(events.ClaimJudged)] == ["agreed"]
