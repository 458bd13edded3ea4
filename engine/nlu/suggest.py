"""An utterance reworded with a known verb for a word the lexicon does not know: "Pick the cup."
-> "pick up the cup", parsed, for the robot to ask "Do you mean pick up the cup?"."""

from __future__ import annotations

from typing import NamedTuple, Sequence

from engine.nlu import near_words, readings
from engine.nlu.lexicon import load
from engine.nlu.parser import ParseResult, parse
from engine.nlu.utterances import strip_addressing, words


class Suggestion(NamedTuple):
    near: near_words.Near
    said: str  # the utterance as reworded, as the robot says it back ("pick up the cup")
    parsed: ParseResult


def reworded(text: str, word: str, phrases: Sequence[tuple[str, str]], speaker: str, robot_name: str,
             agents: tuple[tuple[str, str], ...] = ()) -> Suggestion | None:
    """The utterance with `word` replaced by the nearest of `phrases` ((action, verb phrase), in
    order of preference) and parsed again; None when no phrase is near."""
    lexicon = load()
    ws = strip_addressing(words(text, lexicon), lexicon, robot_name)
    if word not in ws:
        return None
    at = ws.index(word)
    near = near_words.nearest(word, ws[at + 1:], phrases)
    if near is None:
        return None
    said = ws[:at] + list(near.words) + ws[at + 1:]
    # the other words' slips corrected too, so the question says what would be done: "Do you mean
    # find the spoon?" for "fnid teh spon"
    fixed = readings.corrected(lexicon, said, {speaker.lower(), robot_name.lower()}, ())
    said = " ".join(fixed.text.split() if fixed is not None else said).replace(" ,", ",")
    return Suggestion(near, said, parse(said, speaker, robot_name, agents))
