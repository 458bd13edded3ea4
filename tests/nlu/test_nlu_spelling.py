"""Spelling slips in any word (issue 27.2): a one-edit slip of a lexicon word in a command is read
as that word, or the verb is asked about with the slip's word in the question; two words typed
as one are split; a slip of a function word is corrected silently and one of a content word said
back once."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from engine.nlu import dictionary, near_words, readings, suggest, wordnet
from engine.nlu.lexicon import load
from engine.nlu.parser import parse
from engine.nlu.readings import run_together, two_letter_guesses
from schemas import events
from tests.nlu import corpus

COMMANDS = ("grab the red block", "point at the white plate", "find the silver knife", "put the cup on the plate",
            "find the blue block", "point at the spoon", "grasp the knife")
LETTERS = "abcdefghijklmnopqrstuvwxyz"


def _slip(word: str, kind: int, at: int, letter: str) -> str:
    """One edit of `word` after its first letter (seldom mistyped; a slip of it, "nife" or "qhite",
    is a known gap): a letter dropped, doubled, changed, or two neighbours swapped."""
    at = max(1, at % len(word))
    if kind == 0:
        return word[:at] + word[at + 1:]
    if kind == 1:
        return word[:at] + word[at] + word[at:]
    if kind == 2:
        return word[:at] + letter + word[at + 1:]
    at = min(at, len(word) - 2)
    return word[:at] + word[at + 1] + word[at] + word[at + 2:]


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.filter_too_much])
@given(st.sampled_from(COMMANDS), st.integers(0, 5), st.integers(0, 3), st.integers(0, 10), st.sampled_from(LETTERS))
def test_a_one_edit_slip_of_a_lexicon_word_is_read_as_it_or_asked(command, position, kind, at, letter):
    lexicon = load()
    ws = command.split()
    word = ws[position % len(ws)]
    slipped = _slip(word, kind, at, letter)
    # a slip that makes another word ("red": "bed", "the": "she") may mean it: not a slip to correct
    # and so may a word of WordNet ("bock", "wite"): an English word is never taken for another content word
    if len(word) < 4 or slipped == word or dictionary.is_english(slipped) or wordnet.senses(slipped, "noun") \
            or lexicon.knows(slipped) or lexicon.is_function_word(slipped):
        return
    said = " ".join(w if w != word else slipped for w in ws)
    meant, heard = parse(command, "human", "robot"), parse(said, "human", "robot")
    if heard.ok and not heard.inferred_verbs:
        # read as the word meant, or the slip kept as a word it does not know (said so, or asked
        # about): never taken for another known word ("plae" near both "plate" and "place" is a gap)
        assert heard.text_form == meant.text_form or slipped in heard.text_form or slipped in heard.unknown_words, (
            said, heard.text_form)
        return
    if not heard.ok and slipped in heard.unknown_words:
        return  # not read, and the word named as not understood ("I did not understand 'bue'.")
    # read with the slip as a verb to learn: asked about with the verb it is near
    asked = suggest.reworded(said, slipped, [(a, p) for a, ps in lexicon.action_words.items() for p in ps],
                             "human", "robot")
    assert asked is not None and asked.parsed.ok, (said, heard.text_form)


def test_two_words_typed_as_one_are_split_into_a_phrase_first():
    lexicon = load()
    assert run_together(lexicon, "nextto") == ("next", "to")
    assert run_together(lexicon, "redblock") == ("red", "block")
    assert run_together(lexicon, "spooon") is None


def test_a_two_letter_slip_is_guessed_swapped_first():
    functions = load().function_words
    assert two_letter_guesses("ot", functions)[0] == "to"
    assert "it" in two_letter_guesses("ot", functions)


def test_a_verb_slipped_as_typists_do_is_done_and_every_content_word_said_back():
    table = corpus.Table()
    mark = len(table.journal.entries)
    table.say("Fnid teh spon.")
    assert table.said(mark) == ["I will find the spoon, taking 'fnid' to mean 'find' and 'spon' to mean 'spoon'."]


def test_a_verb_slip_it_is_less_sure_of_is_asked_about_with_the_other_slips_corrected():
    table = corpus.Table()
    mark = len(table.journal.entries)
    table.say("Grob teh spon.")  # o for a: keys apart
    assert table.said(mark) == ["Do you mean grab the spoon?"]


@given(st.sampled_from(sorted(load().verb_words)), st.integers(0, 20), st.sampled_from(("left out", "doubled", "swapped", "key beside")))
def test_a_typists_slip_of_a_verb_is_sure_only_when_no_other_verb_is_as_near(verb, at, kind):
    lexicon = load()
    at = at % len(verb)
    slipped = {"left out": verb[:at] + verb[at + 1:], "doubled": verb[:at] + verb[at] + verb[at:],
               "swapped": verb[:at] + verb[at + 1:at + 2] + verb[at] + verb[at + 2:],
               "key beside": verb[:at] + readings.KEYS_NEAR[verb[at]][0] + verb[at + 1:]}[kind]
    if slipped == verb or len(slipped) < 3 or slipped in lexicon.verb_words:
        return
    actions = {a: {p.split()[0] for p in phrases} for a, phrases in lexicon.action_words.items()}
    of = {v: {a for a, ws in actions.items() if v in ws} for v in lexicon.verb_words}
    others = [v for v in lexicon.verb_words if of[v] != of[verb] and near_words.edits(slipped, v) <= 1]
    if readings.a_sure_slip(lexicon, slipped, verb):
        assert all(readings.slip_kind(slipped, v) > readings.slip_kind(slipped, verb) for v in others), (slipped, others)
    else:
        assert others, (verb, slipped)  # a typist's slip near the verbs of one action alone is always sure


def test_keys_beside_each_other_touch_both_ways_and_never_themselves():
    for key, near in readings.KEYS_NEAR.items():
        assert key not in near and all(key in readings.KEYS_NEAR[other] for other in near)
    assert set(readings.KEYS_NEAR["g"]) == set("fhtybv")


def test_a_content_word_misspelt_twice_is_said_back_once():
    heard = parse("grab the spon and point at the spon", "human", "robot")
    assert heard.ok and heard.corrected == [("spon", "spoon")]


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(sorted(load().verb_words)), st.sampled_from(("s", "ed", "ing")))
def test_a_slip_read_as_a_verbs_inflection_is_said_back_as_the_verb_itself(verb, ending):
    """'grasb' is read as 'grabs' (two letters swapped) and said back as 'grab', the word of the
    command (NOTE.md: it was said back as 'grabs')."""
    lexicon = load()
    form = verb + ending  # 'grabs', 'pointed', 'pointing' (a form lemminflect does not take back is skipped)
    if lexicon.word_kind(form) or dictionary.lemma(form, dictionary.VERB) != verb:
        return
    assert readings._as_said_back(lexicon, form) == verb
    assert readings._as_said_back(lexicon, verb) == verb


def test_grasb_is_said_back_as_grab():
    table = corpus.Table()
    mark = len(table.journal.entries)
    table.say("grasb the cup")
    assert table.said(mark)[0] == "I will grasp the cup, taking 'grasb' to mean 'grab'."


def test_a_two_letter_slip_is_guessed_by_the_key_beside_and_by_a_letter_left_out():
    functions = load().function_words
    assert two_letter_guesses("uo", functions)[0] == "up"  # o beside p
    assert two_letter_guesses("yu", functions) == ["you"]


@pytest.mark.parametrize("said, done", [
    ("coud you grab the cup", [("graspObject", ("cup",))]),  # a slip first, not a name for the robot
    ("can yu point at the knife", [("pointTo", ("knife",))]),
    ("put the cup ot the plate", [("placeObject", ("cup", "plate"))]),
])
def test_a_slip_of_a_function_word_first_or_beside_a_pronoun_is_read_as_the_word(said, done):
    table = corpus.Table()
    mark = len(table.journal.entries)
    assert table.line(said)
    assert [(name, args[:len(want)]) for (name, args), (_, want) in zip(table.requested(mark), done)] == done


@pytest.mark.parametrize("said", ["whre is the cup", "wat is the knife", "wher is the plate"])
def test_a_question_word_slipped_names_nothing_and_is_answered(said):
    table = corpus.Table()
    mark = len(table.journal.entries)
    assert table.line(said)
    assert not table.records(events.ThingNamed, mark)
    assert corpus.reply_class(table.said(mark)[-1]) == "answer"
