"""Words as people type them (issue 27.2/27.1): contractions without their apostrophe, a space
typed inside a word or one letter off, commands run on, self-repairs and phrases restarted. The
normalising functions are checked as properties: idempotent, keeping every letter or content word
they do not repair, inventing none."""

from __future__ import annotations

from hypothesis import given, settings, strategies as st

from engine.nlu import dictionary
from engine.nlu.lexicon import load
from engine.nlu.parser import parse
from engine.nlu.readings import rejoined
from engine.nlu.repairs import AFTER_A_COMMA, EDITING_TERMS, without_self_repairs
from engine.nlu.utterances import said_again, without_disfluencies, words

CONTENT = ("grab", "point", "look", "put", "cup", "knife", "plate", "spoon", "red", "blue", "block", "white")
FUNCTION = ("the", "a", "at", "on", "to", "it", "and", "then")
SAID = st.lists(st.sampled_from(CONTENT + FUNCTION + (",", "um", "uh", "sorry", "i", "mean", "no", "wait")),
                max_size=14)


@settings(max_examples=300, deadline=None)
@given(SAID)
def test_taking_out_disfluencies_is_idempotent_and_invents_no_word(ws):
    lexicon = load()
    once = without_disfluencies(ws, lexicon)
    assert without_disfluencies(once, lexicon) == once
    assert set(once) <= set(ws)


@settings(max_examples=300, deadline=None)
@given(st.lists(st.sampled_from(CONTENT + FUNCTION), max_size=10), st.sampled_from(EDITING_TERMS + AFTER_A_COMMA),
       st.lists(st.sampled_from(CONTENT + FUNCTION), min_size=1, max_size=5))
def test_a_self_repair_keeps_what_was_meant_and_drops_only_what_it_repairs(before, term, repair):
    lexicon = load()
    if repair[0] in lexicon.settings.conjunctions:
        return
    ws = before + [","] + list(term) + [","] + repair
    out = without_self_repairs(ws, lexicon)
    if out == ws:  # nothing said before of the repair's word or kind: kept as said
        return
    assert out[: len(out) - len(repair)] == before[: len(out) - len(repair)] or len(repair) == 1
    assert out[-len(repair) + 1 :] == repair[1:] if len(repair) > 1 else repair[0] in out
    assert not set(term) & set(out) - set(before) - set(repair)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(CONTENT + FUNCTION), max_size=10))
def test_words_said_once_without_editing_terms_are_kept_as_said(ws):
    lexicon = load()
    if any(a == b for a, b in zip(ws, ws[1:])) or any(said_again(ws[:i]) for i in range(len(ws) + 1)) \
            or sum(w in ("a", "the") for w in ws) > 1:  # a repeat, or a noun phrase that may be said again
        return
    assert without_disfluencies(ws, lexicon) == ws


def test_a_phrase_restarted_is_said_once():
    assert said_again(["put", "the", ",", "put", "the"]) == 3
    assert said_again(["grab", "the", "cup", "grab", "the", "cup"]) == 3
    assert said_again(["point", "at", "the", "cup"]) == 0


@settings(max_examples=300, deadline=None)
@given(st.lists(st.text(alphabet="abcdefghiklmnoprstuw", min_size=1, max_size=6), max_size=8), st.booleans())
def test_rejoining_keeps_every_letter_and_is_idempotent(ws, moved):
    lexicon = load()
    out = rejoined(lexicon, ws, set(), moved=moved)
    assert "".join(out) == "".join(ws)
    assert rejoined(lexicon, out, set(), moved=moved) == out


def test_a_space_typed_inside_a_word_or_a_letter_off_is_read_where_it_belongs():
    lexicon = load()
    assert rejoined(lexicon, ["point", "at", "the", "kni", "fe"], set()) == ["point", "at", "the", "knife"]
    assert rejoined(lexicon, ["put", "it", "ont", "he", "plate"], set(), moved=True) == ["put", "it", "on", "the", "plate"]
    assert rejoined(lexicon, ["give", "mee", "the", "cup"], set()) == ["give", "mee", "the", "cup"]  # a slip of "me"


def test_known_words_are_never_rejoined():
    lexicon = load()
    for said in (["on", "to", "the", "plate"], ["in", "to", "the", "cup"], ["the", "red", "block"]):
        assert rejoined(lexicon, said, set()) == said


def test_a_contraction_typed_without_its_apostrophe_reads_as_the_contraction():
    """Every contraction of the lexicon: the same words without the apostrophe (a word of English,
    'wont', is a homograph, read so only where the contraction parses)."""
    lexicon = load()
    for contraction, expansion in lexicon.contractions.items():
        if "'" not in contraction:
            continue
        joined = contraction.replace("'", "")
        if lexicon.knows(joined) or lexicon.is_function_word(joined):
            continue  # "its", "well", "were": the lexicon's own words, swapped only as [confusables] say
        table = lexicon.confusables if dictionary.is_english(joined) else lexicon.contractions
        assert table.get(joined) == expansion, contraction


SENTENCES = ("don't point at the plate", "what's on the plate", "where's the knife", "who's holding the cup",
             "that's the red block", "there's a cup on the plate", "i'll hand you the knife", "i'm holding the cup",
             "it's on the plate")


@settings(max_examples=40, deadline=None)
@given(st.sampled_from(SENTENCES), st.sampled_from(("", "'")))
def test_a_sentence_parses_the_same_with_its_apostrophe_left_out_or_misplaced(sentence, misplaced):
    contraction = next(w for w in sentence.split() if "'" in w)
    at = contraction.index("'")
    typed = contraction[:at] + contraction[at + 1 :]
    typed = typed[: at + 1] + misplaced + typed[at + 1 :] if misplaced and at + 1 < len(typed) else typed
    meant, heard = parse(sentence, "human", "Simon"), parse(sentence.replace(contraction, typed), "human", "Simon")
    assert meant.ok and heard.text_form == meant.text_form, (typed, heard.text_form)


def test_words_keep_a_contraction_with_its_apostrophe_misplaced():
    assert words("do'nt grab it", load()) == ["do", "not", "grab", "it"]
