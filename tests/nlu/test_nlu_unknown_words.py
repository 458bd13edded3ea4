"""Words the robot could not use as said: an unknown word said alone is named, a verb close to a
known one is offered ("Do you mean pick up the cup?"; yes does it, no leaves it a verb to teach),
a direction or manner a known action does not take is left out and said so, and a held object's
move to the left says whose left it is. Each case beside a seeded, generated neighbourhood."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, strategies as st

from engine import language
from engine.nlu import dictionary, morphology, near_words, parse, readings
from engine.nlu.lexicon import load
from schemas import events
from tests.nlu.corpus import Table

SEED = 20261221
PICK_UP = ("I will teach you how to pick up the knife.", "Find it.", "Grasp the knife.", "Move it up.",
           "That is how you pick up the knife.", "Release the knife.")
RAISE = ("I will teach you how to raise the cup.", "Grab the cup.", "Move it up.", "That is how you raise the cup.",
         "Release the cup.")


def _judged(table: Table, since: int = 0) -> list[tuple[str, str, str]]:
    return [(e.word, e.judged, e.action) for e in table.records(events.WordJudged, since)]


def _names(table: Table, since: int = 0) -> list[str]:
    return [name for name, _ in table.requested(since)]


# --- an unknown word said alone ----------------------------------------------------------------
def test_an_unknown_word_said_alone_is_named_with_how_to_teach_it():
    table = Table.after("qwerty")
    [reply] = table.said()
    assert reply.startswith("I don't know the word 'qwerty'.") and "I will teach you how to qwerty" in reply
    assert _judged(table) == [("qwerty", "named", "")]
    assert table.records(events.GoalSubmitted) == []
    assert table.replays()


def test_an_unknown_verb_with_an_object_is_still_the_seeds_verb_to_teach():
    table = Table.after("Pass me the knife.")
    assert table.said() == ["Sorry, I don't know how to do that."]
    assert _judged(table) == []


# --- a verb close to a known one ----------------------------------------------------------------
def test_pick_when_pick_up_is_known_is_pick_up_and_said_so():
    """A phrasal verb said without its particle, the only known verb phrase the word opens, is
    taken as it and said back (issue 27.2), not asked about."""
    table = Table.after(*PICK_UP)
    mark = len(table.journal.entries)
    table.line("Pick the cup.")
    assert table.said(mark) == ["I will pick up the cup, taking 'pick' to mean 'pick up'.", "Ok."]
    assert table.requested(mark) == [("findObject", ("cup",)), ("graspObject", ("cup",)), ("moveObject", ("cup", "up"))]
    assert table.replays()


def test_a_slip_of_pick_up_is_offered_and_yes_picks_it_up():
    table = Table.after(*PICK_UP)
    mark = len(table.journal.entries)
    table.line("Pirk up the cup.")  # r for c: keys apart, sounds apart: not sure enough to do
    assert table.said(mark) == ["Do you mean pick up the cup?"]
    assert table.requested(mark) == []
    table.line("Yes.")
    assert table.requested(mark) == [("findObject", ("cup",)), ("graspObject", ("cup",)), ("moveObject", ("cup", "up"))]
    assert table.replays()


def test_pick_taken_as_pick_up_can_still_be_taught_as_its_own_verb():
    table = Table.after(*PICK_UP, "Pick the cup.", "Release the cup.")
    mark = len(table.journal.entries)
    table.line("I will teach you how to pick the cup.")
    assert [e.name for e in table.records(events.LearningStarted, mark)] == ["pick"]
    assert table.replays()


def test_before_pick_up_is_taught_the_seed_dialogue_is_unchanged():
    table = Table.after("Pass me the knife", "I will teach you how to pass me the knife.")
    mark = len(table.journal.entries)
    table.line("Pick up the knife.")
    assert table.said(mark) == ["Sorry, I do not know how to do that."]
    table.line("I will teach you how to pick up the knife.")
    assert table.said(mark)[-1] == "Ok."
    assert _judged(table) == []


def test_something_else_said_drops_the_question():
    table = Table.after("Grabb the knife.", "Find the cup.")
    mark = len(table.journal.entries)
    table.line("Yes.")
    assert table.said(mark) == ["I did not ask anything."]
    assert table.requested(mark) == []


def _slip(word: str, rng: random.Random) -> str:
    """One typing slip after the first letter: a letter dropped, doubled, or two swapped."""
    i = rng.randrange(1, len(word))
    kind = rng.choice(("drop", "double", "swap"))
    if kind == "double":
        return word[:i] + word[i] + word[i:]
    if kind == "swap" and i + 1 < len(word):
        return word[:i] + word[i + 1] + word[i] + word[i + 2:]
    return word[:i] + word[i + 1:]


# A sentence each action's verb takes, in the handover scene (a fresh table: nothing held).
_SENTENCES = {"graspObject": "{} the cup.", "findObject": "{} the plate.", "look": "{} up.", "pointTo": "{} at the spoon."}


def _takes(sentence: str) -> bool:
    """Whether the sentence, with its verb spelt right, is one the robot understands as a command."""
    parsed = parse(sentence, "human")
    return parsed.ok and not parsed.inferred_verbs and parsed.text_form.startswith("INSTRUCT(")


def _generated_slips(count: int = 14) -> list[tuple[str, str, str]]:
    """(action, the verb, a slip of it) for single-word verbs of the robot's own actions, seeded."""
    rng = random.Random(SEED)
    lexicon = load()
    verbs = [(a, p) for a in sorted(_SENTENCES) for p in lexicon.verb_phrases(a) + ["point"] * (a == "pointTo")
             if " " not in p and not p.endswith("ing") and len(p) >= 4 and _takes(_SENTENCES[a].format(p))]
    out: list[tuple[str, str, str]] = []
    while len(out) < count:
        action, verb = rng.choice(verbs)
        slip = _slip(verb, rng)
        # a slip that is itself an English verb of another first letter is a verb of its own ("lay" of "play")
        english = morphology.is_verb(slip) and slip[0] != verb[0]
        if slip != verb and not lexicon.knows(slip) and not english and (action, verb, slip) not in out:
            out.append((action, verb, slip))
    return out


def test_generated_slips_of_known_verbs_are_done_when_sure_else_offered_and_yes_does_what_was_offered():
    lexicon = load()
    known = [(a, p) for a in sorted(_SENTENCES) for p in lexicon.verb_phrases(a) + ["point"] if " " not in p]
    for action, verb, slip in _generated_slips():
        sentence = _SENTENCES[action].format(slip.capitalize())
        table = Table.after(sentence)
        # a typist's slip of this verb alone, no word of English ("pint" of point is a noun: asked): done and said back
        if not dictionary.kinds(slip) and readings.a_sure_slip(lexicon, slip, verb):
            assert f"taking '{slip}' to mean '" in table.said()[0], (sentence, table.said())
            assert table.requested() == Table.after(_SENTENCES[action].format(verb)).requested(), sentence
            continue
        [question] = table.said()
        assert question.startswith("Do you mean ") and question.endswith("?"), (sentence, question)
        offered = question[len("Do you mean "):-1]
        first = offered.split()[0]
        assert near_words.edits(slip, first) <= min(near_words.edits(slip, verb), near_words.allowed_edits(slip)), (slip, offered)
        if all(near_words.edits(slip, p) > near_words.edits(slip, verb) for a, p in known if a != action):
            assert any(p == first for p in lexicon.verb_phrases(action) + ["point"]), (slip, offered)
        mark = len(table.journal.entries)
        table.line("Yes.")
        reworded = Table.after(offered)
        assert table.requested(mark) == reworded.requested(), (sentence, offered)
        assert table.replays()


@given(st.text(alphabet="abcdefgh", max_size=7), st.text(alphabet="abcdefgh", max_size=7))
def test_edits_are_zero_only_for_the_same_word_and_the_same_both_ways(a, b):
    assert (near_words.edits(a, b) == 0) == (a == b)
    assert near_words.edits(a, b) == near_words.edits(b, a)
    assert near_words.edits(a, b) <= max(len(a), len(b))


@given(st.text(alphabet="abcdefghijklmnop", min_size=3, max_size=8))
def test_the_nearest_verb_is_never_further_than_a_word_allows(word):
    phrases = [("a", p) for p in load().verb_phrases("graspObject") + load().verb_phrases("pickUp")]
    near = near_words.nearest(word, [], phrases)
    if near is not None:
        assert near.distance <= near_words.allowed_edits(word)
        assert near == near_words.nearest(word, [], phrases)  # the same answer every time


# --- a direction or manner a known action does not take --------------------------------------------
def test_a_learned_verb_with_a_direction_is_done_without_it_and_says_so():
    table = Table.after(*RAISE)
    mark = len(table.journal.entries)
    table.line("Raise the cup up high.")
    assert _names(table, mark) == ["graspObject", "moveObject"]
    assert table.said(mark) == ["I will raise the cup, leaving out 'up': raising takes no direction.", "Ok."]
    assert _judged(table, mark) == [("up", "ignored", "raise")]
    assert table.replays()


def test_generated_manners_leave_the_learned_verb_as_it_was_taught():
    rng = random.Random(SEED)
    manners = rng.sample([" ".join(m) for m in load().settings.manner_words], 4) + ["speedily"]
    plain = Table.after(*RAISE)
    mark = len(plain.journal.entries)
    plain.line("Raise the cup.")
    for manner in manners:
        table = Table.after(*RAISE)
        since = len(table.journal.entries)
        table.line(f"Raise the cup {manner}.")
        assert table.requested(since) == plain.requested(mark), manner
        assert table.said(since)[0] == f"I will raise the cup, leaving out '{manner}': I don't know how to do it {manner}."
        assert _judged(table, since) == [(manner, "ignored", "raise")]


# --- whose left ---------------------------------------------------------------------------------
def test_a_held_move_to_the_left_says_it_is_the_robots_left_and_moves_as_before():
    table = Table.after("Grab the knife.")
    mark = len(table.journal.entries)
    table.line("Move it a bit to the left.")
    assert table.requested(mark) == [("moveObject", ("knife", "left_a_bit"))]
    assert table.said(mark) == ["I will move the knife a bit to the left, as I see it.", "Ok."]
    table.line("Move it up.")
    assert table.said(mark)[2:] == ["Ok."]  # up and down are nobody's side
    assert table.replays()


def test_a_placement_still_takes_the_persons_left():
    table = Table.after("Move the cup to the left.")
    assert table.said()[0] == "I will move the cup to the left, as you see it."


# --- the fold -----------------------------------------------------------------------------------
@given(st.lists(st.tuples(st.text(min_size=1, max_size=5), st.sampled_from(["named", "suggested", "ignored"])), max_size=20))
def test_the_language_projection_keeps_the_latest_words_judged(judgements):
    value = language.initial()
    for seq, (word, judged) in enumerate(judgements):
        value = language.FOLDS[events.WordJudged](value, seq, 0, events.WordJudged(cause=seq, word=word, judged=judged))
    assert value.judged == tuple((w, j, "") for w, j in judgements)[-language.JUDGED_KEPT:]


_COMMANDS = ("Grab the knife", "Find the red block", "Look up", "Point at the cup", "Move the cup forward",
             "Pass me the knife", "Put the cup on the plate", "Grab the knife and look up")


@given(st.sampled_from(_COMMANDS), st.sampled_from([" ".join(m) for m in load().settings.manner_words] + ["speedily"]),
       st.booleans())
def test_a_manner_word_before_or_after_a_command_is_taken_out_and_the_rest_parses_as_without_it(command, manner, first):
    said = f"{manner} {command.lower()}" if first and manner != "speedily" else f"{command} {manner}"
    with_manner, plain = parse(said, "human"), parse(command, "human")
    assert with_manner.ok and with_manner.text_form == plain.text_form
    assert with_manner.ignored_words == [manner]


def test_a_discourse_memory_journaled_before_suggestions_reads_and_encodes_as_it_was():
    from schemas import codec
    from schemas.references import Pending, ReferenceState
    from common.term_syntax import parse_term

    old = ReferenceState(pending=Pending(parse_term("INSTRUCT(human,self,graspObject(self,X))"), "human", "X", (), ("knife",)))
    event = events.ReferencesResolved(cause=1, status="ambiguous", memory=old)
    encoded = codec.encode(event)
    assert b"otherwise" not in encoded
    assert codec.decode_event(encoded) == event


@pytest.mark.parametrize("text, verb", [("Can you play with me?", "play"), ("Sing me a song.", "sing"),
                                        ("Bake the cup.", "bake"), ("Hug the plate.", "hug"),
                                        ("Could you dance for me?", "dance")])
def test_a_word_people_use_as_a_verb_is_never_offered_as_a_slip_of_another(text, verb):
    said = " ".join(Table.after(text).said())
    assert "Do you mean" not in said and "did not understand" not in said, said


def test_an_english_verb_is_a_slip_only_of_a_verb_with_its_first_letter():
    phrases = [("placeObject", "lay"), ("graspObject", "grab"), ("findObject", "find")]
    assert near_words.nearest("play", [], phrases) is None  # never "lay"
    assert near_words.nearest("garb", [], phrases).phrase == "grab"  # a rare verb, the same first letter
    assert near_words.nearest("plya", [], phrases) is None  # two edits from a word of four letters
    assert near_words.nearest("lya", [], phrases).phrase == "lay"  # not a word: a slip
