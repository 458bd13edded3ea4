"""The utterance corpus (tests/nlu/corpus.toml) on the handover scene without physics.

What is asserted: the corpus runs; every utterance gets exactly one reply class (never
silence, a traceback or two contradictory replies); and the share that behaves as expected
does not fall below the floor measured when the corpus was last improved. The share itself
and the cases that miss are printed (`pytest -s`), and `make bench` reports them as a figure.
"""

from __future__ import annotations

import pytest
from hypothesis import given, settings, strategies as st

from engine import nlu
from engine.language import sentences
from schemas import events
from tests.nlu import corpus

# Measured share as expected, minus a margin of about two points; raise it as the corpus improves.
FLOOR = 0.94  # measured 0.985 (446 of 453), then 0.978 (489 of 500; the misses not the parser's) on 2026-12-16;
# 0.957 of 3,442 on 2026-12-25 (eighth session): development blocks of people's lines from the sources' own
# files keep their honest misses, each a known limit


@pytest.fixture(scope="module")
def outcomes() -> list[corpus.Outcome]:
    return corpus.run_corpus()


def test_the_corpus_is_large_and_each_case_names_a_reply_class():
    cases = corpus.load()
    assert len(cases) >= 300
    assert {c.expect for c in cases} <= set(corpus.CLASSES)
    assert len({(c.group, c.text) for c in cases}) == len(cases), "a case is listed twice in its group"


def test_every_utterance_gets_exactly_one_reply_class(outcomes):
    broken = [o for o in outcomes if o.problem or not o.reply_class]
    assert not broken, "\n" + corpus.report(broken)


def test_the_share_as_expected_stays_above_the_floor(outcomes):
    share = corpus.share_as_expected(outcomes)
    print("\n" + corpus.report(outcomes))
    assert share >= FLOOR, corpus.report(outcomes)


@pytest.mark.parametrize("text, expected", [
    ("Ok.", "understood"), ("I did not understand 'blorp'.", "not_understood"),
    ("Which block do you mean, the red one or the blue one?", "question"),
    ("Sorry, I don't know how to do that.", "refused"), ("I could not find a red cup.", "failed"),
    ("The cup is blue.", "answer"), ("Hello!", "social"),
])
def test_replies_are_classed_by_their_words(text, expected):
    assert corpus.reply_class(text) == expected


_WORDS = sorted({w.strip(".,!?").lower() for c in corpus.load() for w in c.text.split()} - {""})


def _one_class_of_reply(text: str) -> None:
    table = corpus.Table()
    mark = len(table.journal.entries)
    table.say(text)
    table.settle()
    replies = [e.record.text for e in table.journal.entries[mark:] if isinstance(e.record, events.Said)]
    classes = {corpus.reply_class(r) for r in replies if not corpus._NOTE.match(r)}
    # several sentences are several turns, each with one class of its own; the commands of one
    # sentence are done in turn, so "grab the cup, then dance" may do the first and refuse the second
    parsed = nlu.parse(text, "human")
    commands = len(parsed.parts) if parsed.ok and parsed.parts else 1
    assert 1 <= len(classes) <= max(1, len(sentences.split(text))) + commands - 1, (text, replies)


@settings(max_examples=60, deadline=None)
@given(st.lists(st.sampled_from(_WORDS), min_size=1, max_size=8).map(" ".join))
def test_any_mix_of_the_corpus_words_gets_one_class_of_reply(text):
    _one_class_of_reply(text)


@settings(max_examples=40, deadline=None)
@given(st.text(max_size=60))
def test_any_text_gets_one_class_of_reply(text):
    _one_class_of_reply(text)


def test_no_reply_shows_a_parser_term_or_calls_a_function_word_unknown(outcomes):
    from tests.nlu.leaks import leak

    bad = [(o.case.text, r, why) for o in outcomes for r in o.replies if (why := leak(r))]
    assert not bad, "\n".join(map(str, bad))
