"""The last command again on another thing, said as the next in a series: "The cup now.", "And now
the blue block.", "Next, the knife.", "Then the plate.", "Same with the cup." Not a correction:
nothing is stopped or taken back, and while a lesson is open it is the next step."""

from __future__ import annotations

import re

import msgspec

from engine.language import correction_words
from schemas.terms import Predicate, Term, Variable, conj, conjuncts

_NEXT_BEFORE = {("now",), ("next",), ("then",), ("and",), ("and", "now"), ("and", "then"), ("after", "that"),
                ("and", "next"), ("now", "do"), ("same", "with"), ("same", "for"), ("do", "the", "same", "with"),
                ("do", "the", "same", "for"), ("the", "same", "with"), ("also",), ("and", "also"), ("ok", "now"),
                ("okay", "now"), ("good", "now"), ("great", "now"), ("now", "try"), ("next", "up")}
_NEXT_AFTER = {("now",), ("next",), ("then",), ("too",), ("as", "well"), ("also",), ("please",), ("now", "please"),
               ("next", "please")}
_NEXT_TEXT = re.compile(r"\b(?:now|next|then|and|after|same|also|too|well)\b", re.I)


def goes_on(nlu, parsed, text: str, speaker: str, robot_name: str, agents, last_command: Term | None):
    """The parse of the last command on another thing said as the next of a series ("The cup
    now.", "Next, the knife."), or None: words that are more than a thing and its series words."""
    from engine.language import corrections

    if _NEXT_TEXT.search(text) is None or parsed.ok and not _alone(parsed.semantics):
        return None  # most utterances; a command or a question the grammar took
    words = [w for w in correction_words.said_words(text, robot_name) if w not in (",", ".", "!", ";", ":", "-")]
    before = correction_words.without_prefix(words, _NEXT_BEFORE)
    after = correction_words.without_suffix(before if before else words, _NEXT_AFTER)
    rest = after if after else before
    if not rest:
        return None
    parts = correction_words.noun_phrase(nlu, speaker, robot_name, agents)(" ".join(rest))
    if parts is None or not isinstance(parts[0], Variable):
        return None
    again = corrections.corrected(last_command, conj(parts))
    if again is None:
        return None
    return msgspec.structs.replace(parsed, ok=True, semantics=again, parts=[], error="", unknown_words=[],
                                   ignored_words=[], inferred_verbs=[], understood="")


def _alone(semantics) -> bool:
    return isinstance(semantics, Predicate) and semantics.name == "REPLY" and isinstance(
        conjuncts(semantics.args[2])[0], Variable)
