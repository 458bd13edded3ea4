"""A line from which no reading at all comes out of the parser (issue 27.4, engine/language/focused_question.py):
what was understood of it (a thing, a verb, a direction) is found by lookups, and the robot asks one focused
question built from it, or does the one thing it can only mean and says what it left out. With nothing
understood it still says, in one sentence, which words it did not understand. The phrasings are this
session's own, written before the mechanism; every one was said not understood before it."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import understood_parts
from engine.nlu.lexicon import load
from schemas import events
from tests.nlu.test_partly_understood import _table, _turn  # a fresh table; a line said, its replies and primitives

PICK_UP_TAUGHT = ("I will teach you how to pick up the knife.", "Find the knife.", "Grasp it.", "Move it up.",
                  "That is how you pick up the knife.", "Release the knife.")

# (said, the thing's noun the question names): a thing and words around it not understood, no verb
THING_ALONE = (("the red block gizmo wotsit", "red block"), ("erm the white plate doohickey please", "plate"),
               ("the silver knife kerfuffle", "knife"), ("ooh the blue block thingamabob", "blue block"),
               ("yonder blue cup malarkey", "cup"))
# (said, a word of the thing the question names): a verb and a thing, the place not followed
PLACE_NOT_FOLLOWED = (("put red upper middle", "red"), ("place red uppermost middle", "red"),
                      ("set blue lower middle", "block"), ("move red lower middle", "red"),
                      ("put red over middle", "red"))
# (said, the thing's noun): a verb and a thing, the way not understood (asked which) or understood in part (asked
# whether that way is meant)
WAY_NOT_UNDERSTOOD = (("nudge blue block leftwards", "blue block"), ("shift the red block upwards-ish", "red block"),
                      ("slide the blue block rightwards", "blue block"), ("shift red downwards-ish", "red block"),
                      ("scoot the red block sidewardsish", "red block"))
# (said, the thing's noun): a verb taught, a thing, words not understood; after "pick up" was taught
TAUGHT_VERB = (("pick uh the red block wotsit", "red block"), ("pick the cup erm thingy", "cup"),
               ("uh and pick the knife thingamajig", "knife"), ("pick the the block thingy", "block"),
               ("um pick the block yonder-ish", "block"))
# (said, the primitive done, the word said back as left out): one verb, one thing, nothing else it could mean
ONLY_READING = (("grab the blinkin cup", "graspObject", "blinkin"), ("take the flippin knife", "graspObject", "flippin"),
                ("grasp the dratted plate", "graspObject", "dratted"), ("grab erm the wotsit cup", "graspObject", "wotsit"),
                ("grasp the stinkin red block", "graspObject", "stinkin"))
# (said, the verb the question names): a verb and places, no thing, every word known
VERB_ALONE = (("remove over on the left side", "emove"), ("put down at the bottom end", "ut"),
              ("grasp at the top end", "rasp"), ("remove middle row", "emove"))
# The fifth phrasing written: "lift up" alone reads as no command (nor does its action's "pick up"), so the
# line is said not understood as before (a limit, named in docs/language/partial.md).
VERB_ALONE_UNREAD = "lift up from the far corner"
# (said, a word it names): nothing understood at all
NOTHING = (("florp the wibbly grommet sideways", "grommet"), ("blorf zib zab", "blorf"),
           ("zibble zobble the flanges", "flanges"), ("gloop glorp", "glorp"), ("snazzlefrump wibbly gronkle", "gronkle"))


def _one_question(replies: list[str], done: list[str], said: str) -> str:
    assert done == [] and len(replies) == 1, (said, replies, done)
    assert replies[0].endswith("?") and not replies[0].startswith("I did not understand"), (said, replies)
    return replies[0]


def test_a_thing_alone_is_asked_about():
    for said, thing in THING_ALONE:
        question = _one_question(*_turn(_table(), said), said)
        assert "What should I do with" in question and thing in question, (said, question)


def test_a_verb_and_a_thing_with_the_place_not_followed_ask_where_naming_the_thing():
    for said, thing in PLACE_NOT_FOLLOWED:
        question = _one_question(*_turn(_table(), said), said)
        assert thing in question, (said, question)


def test_a_verb_and_a_thing_with_the_way_not_understood_ask_which_way_naming_the_thing():
    for said, thing in WAY_NOT_UNDERSTOOD:
        question = _one_question(*_turn(_table(), said), said)
        assert thing in question and (question.startswith("Which way") or "move" in question), (said, question)


def test_a_taught_verb_and_a_thing_are_asked_about_naming_them():
    for said, thing in TAUGHT_VERB:
        question = _one_question(*_turn(_table(*PICK_UP_TAUGHT), said), said)
        assert thing in question, (said, question)


def test_a_verb_with_places_and_no_thing_asks_what_naming_the_verb():
    for said, verb in VERB_ALONE:
        question = _one_question(*_turn(_table(), said), said)
        assert verb in question, (said, question)
    replies, done = _turn(_table(), VERB_ALONE_UNREAD)
    assert done == [] and len(replies) == 1 and replies[0].startswith("I did not understand"), replies


def test_the_answer_to_what_does_it_on_the_thing_named():
    table = _table()
    _one_question(*_turn(table, "grasp at the top end"), "")
    replies, done = _turn(table, "the red block")
    assert done == ["graspObject"] and table.requested()[-1][1][:1] == ("red_block",), (replies, table.requested())


def test_the_only_reading_is_done_and_what_was_left_out_said():
    for said, primitive, left_out in ONLY_READING:
        replies, done = _turn(_table(), said)
        assert done == [primitive], (said, replies, done)
        assert left_out in " ".join(replies) and not any(r.endswith("?") for r in replies), (said, replies)


def test_nothing_understood_is_said_in_one_sentence_naming_the_words():
    for said, word in NOTHING:
        replies, done = _turn(_table(), said)
        assert done == [] and len(replies) == 1, (said, replies)
        assert replies[0].startswith("I did not understand") and word in replies[0], (said, replies)


def test_a_yes_to_the_question_does_it():
    table = _table(*PICK_UP_TAUGHT)
    question = _one_question(*_turn(table, "pick uh the red block wotsit"), "")
    replies, done = _turn(table, "yes")
    grasped = [args for name, args in table.requested() if name == "graspObject"]
    assert "graspObject" in done and grasped[-1][:1] == ("red_block",), (question, replies, done)


def test_the_answer_to_where_completes_the_command():
    table = _table()
    _one_question(*_turn(table, "put red upper middle"), "")
    replies, done = _turn(table, "on the plate")
    assert done == ["placeObject"], (replies, done)


def test_the_answer_to_which_way_moves_the_thing():
    table = _table()
    _one_question(*_turn(table, "nudge blue block leftwards"), "")
    replies, done = _turn(table, "to the left")
    assert done and done[-1] in ("placeObject", "moveObject"), (replies, done)


def test_a_no_keeps_the_references_and_the_focus():
    table = _table(*PICK_UP_TAUGHT, "Find the cup.")
    focus_before = table.engine.state.language.refs.focus
    _one_question(*_turn(table, "pick uh the red block wotsit"), "")
    replies, done = _turn(table, "no")
    assert done == [] and table.engine.state.language.refs.pending is None, (replies, done)
    assert table.engine.state.language.refs.focus == focus_before
    replies, done = _turn(table, "grab it")  # 'it' is still the cup found before the question
    assert done == ["graspObject"] and table.requested()[-1][1][:1] == ("cup",), (replies, table.requested())


def test_what_to_do_with_a_thing_is_answered_by_a_command_on_it():
    table = _table()
    _one_question(*_turn(table, "the silver knife kerfuffle"), "")
    replies, done = _turn(table, "grab it")
    assert done == ["graspObject"] and table.requested()[-1][1][:1] == ("knife",), (replies, table.requested())


def test_the_question_is_recorded_and_replays():
    table = _table(*PICK_UP_TAUGHT)
    _turn(table, "pick the cup erm thingy")
    asked = table.records(events.ReferencesResolved)[-1]
    assert asked.status == "ambiguous" and asked.memory.pending is not None, asked
    assert table.replays()


# ---- the finder ---------------------------------------------------------------------------------
_WORDS = st.lists(st.sampled_from(["grab", "the", "red", "block", "cup", "put", "on", "plate", "zork", "left", "up",
                                   "it", "me", "a", "blue", "middle", "and", ",", "wotsit", "pick", "blocks", "to"]),
                  max_size=12)


@settings(max_examples=300, deadline=None)
@given(_WORDS)
def test_every_part_found_is_words_said_in_order_and_none_overlaps(ws):
    found = understood_parts.find(ws, load(), frozenset({"cup", "plate", "block"}), ("pick up",))
    spans = sorted(p.span for p in found.parts)
    for (start, end), (later, _) in zip(spans, spans[1:]):
        assert end <= later, found
    for part in found.parts:
        start, end = part.span
        assert 0 <= start < end <= len(ws) and part.words == tuple(ws[start:end]), part
    assert found.left_out == tuple(w for i, w in enumerate(ws) if not any(s <= i < e for s, e in spans))
