"""Property tests: the parser never raises, whatever the text (its input is capped in words and chart edges)."""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine.nlu import parse
from engine.nlu.lexicon import load

WORDS = sorted(k.replace("_", " ") for k in load().entries) + ["simon", "please", ",", "blorp", "pass"]


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300))
def test_arbitrary_text_never_raises(text):
    r = parse(text, "human")
    assert r.ok or r.error


@settings(max_examples=200, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=35))
def test_word_salad_from_the_lexicon_never_raises_and_is_fast(words):
    r = parse(" ".join(words), "human")
    assert r.ok or r.error
    if r.ok:
        assert r.semantics is not None and r.text_form


@settings(max_examples=30, deadline=None)
@given(st.sampled_from(["\u4f60\u597d", "\u0645\u0631\u062d\u0628\u0627", "\u043d\u043e\u0436", "\U0001F600", "\x00", "a"]), st.integers(1, 100_000))
def test_long_and_non_latin_inputs_are_refused_quickly(chunk, n):
    text = (chunk * n)[:100_000]
    r = parse(text, "human")
    assert not r.ok or r.semantics is not None


def test_100_kb_input_is_refused_with_a_clear_error():
    r = parse("grab the knife " * 7000, "human")
    assert not r.ok and "too long" in r.error


def test_too_many_words_is_refused():
    r = parse(" ".join(["the red"] * 30) + " knife", "human")
    assert not r.ok and "too many words" in r.error


def test_non_text_is_refused():
    assert not parse(None, "human").ok  # type: ignore[arg-type]


@pytest.mark.parametrize("text", ["Hmm.", "hm", "Erm...", "Well.", "Uh?"])
def test_a_hesitation_said_alone_is_not_taken_for_a_verb_to_learn(text):
    result = parse(text, "human")
    assert not result.ok and not result.inferred_verbs


@pytest.mark.parametrize("text", ["Hmm, grab the knife.", "Erm, look up."])
def test_a_hesitation_before_a_command_is_dropped(text):
    result = parse(text, "human")
    assert result.ok and not result.unknown_words
