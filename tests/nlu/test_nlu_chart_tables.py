"""The chart's table of what two categories combine into is kept between utterances: a parse
with the table warm from others is the parse with it empty, whatever words came before."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine.nlu import parser
from engine.nlu.lexicon import load

_WORDS = ("pick", "up", "put", "the", "red", "cup", "on", "plate", "knife", "next", "to", "and", "it", "is", "what",
          "blue", "block", "that", "in", "front", "of", "me", "grab", "look", "at", "left", "which", "one", "a", "you")
utterances = st.lists(st.sampled_from(_WORDS), min_size=1, max_size=9).map(" ".join)


def _cold(text: str) -> parser.ParseResult:
    parser.clear_cache()
    return parser.parse_with(load(), text, "human", "Simon")


@settings(max_examples=150, deadline=None)
@given(st.lists(utterances, max_size=3), utterances)
def test_a_parse_is_the_same_with_the_table_warm_or_empty(before, text):
    for other in before:
        _cold(other)
    warm = _cold(text)
    parser._NUMBERS.clear()
    parser._COMBINED.clear()
    assert _cold(text) == warm


def test_the_table_is_bounded(monkeypatch):
    monkeypatch.setattr(parser, "_NUMBERS_MAX", 3)
    expected = _cold("put the red cup on the plate")
    _cold("grab the knife and look at it")
    assert _cold("put the red cup on the plate") == expected
    assert len(parser._NUMBERS) < 60
