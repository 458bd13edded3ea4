"""The words, addressed words and tokens kept per text (engine/nlu/memo.py) change no parse: a
parse with them warm from other utterances, or from the same one, is the parse with them empty;
a caller changing what it was given changes nothing kept."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from engine.nlu import memo, parser, utterances
from engine.nlu.lexicon import load

_WORDS = ("pick", "up", "put", "the", "red", "cup", "on", "plate", "knife", "down", "and", "it", "um", "uh", "sorry",
          "i", "mean", "blue", "block", "simon", ",", "please", "no", "grab", "look", "at", "left", "quickly", "if",
          "you", "see", "five", "centimetres", "go", "a", "bit", "grabb", "teh", "because", "ok", "so")
utterances_said = st.lists(st.sampled_from(_WORDS), min_size=1, max_size=10).map(" ".join)


def _parse(text: str) -> parser.ParseResult:
    return parser.parse_with(load(), text, "human", "Simon")


@settings(max_examples=200, deadline=None)
@given(st.lists(utterances_said, max_size=3), utterances_said)
def test_a_parse_is_the_same_with_the_memos_warm_or_empty(before, text):
    for other in before + [text]:
        _parse(other)
    warm = _parse(text)
    memo.clear()
    assert _parse(text) == warm


def test_changing_the_words_given_changes_nothing_kept():
    lexicon = load()
    said = "um grab the the red cup, Simon"
    first = utterances.words(said, lexicon)
    first.append("knife")
    first[0] = "drop"
    addressed = utterances.strip_addressing(utterances.words(said, lexicon), lexicon, "Simon")
    addressed.clear()
    tokens = utterances.tokenize(said, lexicon, "Simon", "human")
    tokens.keys.append("knife")
    assert utterances.words(said, lexicon) == ["grab", "the", "red", "cup", ",", "simon"]
    assert utterances.strip_addressing(utterances.words(said, lexicon), lexicon, "Simon") == ["grab", "the", "red", "cup"]
    assert utterances.tokenize(said, lexicon, "Simon", "human").keys == ["grab", "the", "red", "cup"]


def test_an_utterance_that_cannot_be_tokenised_says_why_every_time():
    lexicon = load()
    long = " ".join(["cup"] * (lexicon.settings.max_tokens + 1))
    for _ in range(2):
        try:
            utterances.tokenize(long, lexicon, "Simon", "human")
        except utterances.UtteranceError as exc:
            assert "too many words" in str(exc)
        else:
            raise AssertionError("a too long utterance was tokenised")


def test_the_memos_are_bounded():
    kept = memo.TextMemo(3)
    lexicon = object()
    for i in range(10):
        kept.get(lexicon, i, lambda: i)
    assert len(kept._kept) <= 3
    assert kept.get(lexicon, 9, lambda: "made again") == 9
    assert kept.get(object(), 9, lambda: "another lexicon") == "another lexicon"
