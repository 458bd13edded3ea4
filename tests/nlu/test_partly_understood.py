"""An utterance that does not parse as a whole, read in part (issue 27.4, engine/language/partly_understood.py):
what is left out that changes nothing done is set aside and said, the core done; anything else is asked
about in one question that names what would be done, whose yes does it and whose no keeps things as they
were. The phrasings are this session's own, written before the mechanism (none parsed whole before it)."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import partial_readings
from schemas import events
from tests.nlu.corpus import Table

# (said, the primitive done, words of what was left out said back)
SET_ASIDE = (("okay right so um, grab the knife for me", "graspObject", ""),
             ("grab the blue block ever so delicately please and thank you kindly", "graspObject", "ever so delicately"),
             ("take the knife nice and easy like", "graspObject", "nice and easy like"),
             ("grasp the plate with your one and only claw thingy", "graspObject", "claw thingy"),
             ("grab the red block, the one nearest the edgeish bit", "graspObject", "the one nearest the edgeish bit"))
# (said, what the question names, what it did not follow)
ASKED = (("grab the knife and then do the thing with the fork", "grasp the knife", "do the thing with the fork"),
         ("grab the spoon, the shiny one i mean, and put it on the plate", "put it on the plate", "the shiny one i mean"),
         ("grab the blue block and put it where the sun shines brightest", "grasp the blue block and put it?", "where the sun shines"),
         ("take the red block and do whatever you reckon is best", "grasp the red block", "you reckon is best"),
         ("grab the cup and keep on going till you hear a beep", "grasp the cup", "till you hear a beep"))


def _table(*before: str) -> Table:
    table = Table()
    for line in before:
        assert table.line(line)
    return table


def _turn(table: Table, said: str) -> tuple[list[str], list[str]]:
    mark = len(table.journal.entries)
    table.say(said)
    assert table.settle()
    return table.said(mark), [name for name, _ in table.requested(mark)]


def test_what_changes_nothing_done_is_set_aside_the_core_done_and_what_was_left_out_said():
    for said, primitive, left_out in SET_ASIDE:
        replies, done = _turn(_table(), said)
        assert done == [primitive], (said, replies, done)
        assert not any("understand '" in r and "leaving out" not in r for r in replies), (said, replies)
        assert left_out in " ".join(replies), (said, replies)
        assert not any(r.endswith("?") for r in replies), (said, replies)


def test_anything_else_is_one_question_that_names_what_would_be_done():
    for said, named, not_followed in ASKED:
        replies, done = _turn(_table(), said)
        assert done == [] and len(replies) == 1, (said, replies, done)
        assert replies[0].endswith("?") and named in replies[0] and not_followed in replies[0], (said, replies)
        assert not replies[0].startswith("I did not understand"), replies


def test_a_yes_does_what_was_asked_about():
    table = _table()
    _turn(table, "grab the knife and then do the thing with the fork")
    replies, done = _turn(table, "yes")
    assert done == ["graspObject"], (replies, done)
    assert table.requested()[-1][1][:1] == ("knife",), table.requested()


def test_a_no_keeps_everything_as_it_was():
    table = _table("Find the cup.")
    focus_before = table.engine.state.language.refs.focus
    replies, _ = _turn(table, "take the red block and do whatever you reckon is best")
    assert table.engine.state.language.refs.pending is not None, replies
    replies, done = _turn(table, "no")
    assert done == [] and table.engine.state.language.refs.pending is None, (replies, done)
    assert table.engine.state.language.refs.focus == focus_before
    replies, done = _turn(table, "grab it")  # 'it' is still the cup found before the question
    assert done == ["graspObject"] and table.requested()[-1][1][:1] == ("cup",), (replies, table.requested())


def test_the_question_is_recorded_as_a_proposal_and_replays():
    table = _table()
    _turn(table, "grab the cup and keep on going till you hear a beep")
    asked = table.records(events.ReferencesResolved)[-1]
    assert asked.status == "ambiguous" and "till you hear a beep" in asked.question, asked
    assert asked.memory.pending is not None and asked.memory.pending.properties == ("proposed",), asked.memory
    assert table.replays()


def test_a_clause_after_an_instrument_is_not_set_aside_with_it():
    replies, done = _turn(_table(), "grab the cup with your gripper and then explode it into confetti")
    assert done == [] and replies[-1].endswith("?") and "explode it into confetti" in replies[-1], replies


def test_a_request_to_tell_more_is_answered_without_its_degree():
    replies, done = _turn(_table("Find the cup."), "please describe it a bit more")
    assert done == [] and len(replies) == 1 and "cup" in replies[0] and not replies[0].startswith("I did not"), replies


def test_an_utterance_with_no_part_it_can_do_is_still_said_not_understood():
    replies, done = _turn(_table(), "the flibber wobbles beyond the gronk")
    assert done == [] and not any(r.endswith("?") for r in replies), replies


# ---- the finder ---------------------------------------------------------------------------------
_WORDS = st.lists(st.sampled_from(["grab", "the", "cup", "and", "then", ",", "so", "it", "gently", "blue", "zork",
                                   "put", "on", "plate", "because", "one", "ok"]), max_size=14)


def _noun(word: str) -> bool:
    return word in ("cup", "plate", "it", "one")


def _verb(word: str) -> bool:
    return word in ("grab", "put")


@settings(max_examples=300, deadline=None)
@given(_WORDS)
def test_every_word_is_kept_or_in_a_span_left_out_and_none_is_lost(ws):
    for partial in partial_readings.partials(ws, _noun, _verb):
        kept, removed = set(), set()
        for start, end in partial.removed:
            assert 0 <= start < end <= len(ws)
            assert not removed & set(range(start, end)), partial  # spans never overlap
            removed |= set(range(start, end))
        kept = [w for i, w in enumerate(ws) if i not in removed]
        assert list(partial.kept) == kept
        assert sorted(partial.kept + tuple(w for span in partial.left_out for w in span)) == sorted(ws)
        assert partial.removed  # a reading of part leaves something out
        assert sum(w not in partial_readings.BOUNDARIES for w in partial.kept) >= partial_readings.SHORTEST


@settings(max_examples=300, deadline=None)
@given(_WORDS)
def test_the_readings_come_largest_first_and_never_twice(ws):
    found = partial_readings.partials(ws, _noun, _verb)
    sizes = [len(p.kept) for p in found]
    assert sizes == sorted(sizes, reverse=True)
    assert len({p.kept for p in found}) == len(found)
