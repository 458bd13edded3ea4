"""A telling and a command typed as one line with no stop between them (issue 27 item 3;
docs/language/clauses.md section 6), each given the stop a person would hear:

- told, then commanded: "the cup is dirty put it on the plate", "this knife looks sharp hand it to
  me": the command, on the thing told of in place of its "it" or "them", and the telling its reason
  ("put the cup on the plate, because it is dirty");
- commanded, then the reason said: "grab the cup it is empty", "point at the plate it is clean": the
  reason joined by "because", which the command's reply says back ("..., because it is empty").

A telling is a noun phrase with its article, a copula, and at most three words, before a verb the
lexicon has with its object after it; a reason is "it", "this", "that" or "they" with a copula and at
most three words, said last after a command. Any other line is as said; most leave at once (no copula)."""

from __future__ import annotations

import re

from engine.nlu.lexicon import Lexicon, load
from engine.nlu.utterances import once_per_lexicon

_COPULAS = (" is ", " are ", " looks ", " seems ", " was ", " 's ", "'s ")
_OPENING = r"(?:(?:so|well|ok|okay|oh|hey|look|robot)\s+)*"
_TOLD = re.compile(
    _OPENING + r"(?P<thing>(?:the|this|that|these|those|my|your|our)\s+(?:\w+\s+){0,2}?\w+)"
    r"(?P<told>\s*(?:\s+is|\s+are|\s+looks|\s+seems|'s)(?:\s+(?!(?:to|be|being|been|not)\b)\w+){1,3}?)"
    r"\s+(?P<verb>\w+)\s+(?=(?:it|them|this|that|the|a|an|me|us|my|your|these|those|at|up|down)\b)", re.IGNORECASE)
_PRONOUN = re.compile(r"\b(?:it|them)\b", re.IGNORECASE)
_REASON = re.compile(r"\s+(?P<reason>(?:it|they)(?:\s+is|\s+are|'s|\s+looks|\s+seems)(?:\s+\w+){1,3})\s*(?P<stop>[.!]*)$",
                     re.IGNORECASE)
# words after which "it is ..." is part of the command's own phrase ("put it where it is", "grab the cup that is red")
_NOT_BEFORE_A_REASON = frozenset({"where", "what", "which", "that", "as", "because", "since", "if", "when", "while",
                                  "whether", "how", "so", "than", "and", "or", "but", "until", "till", "til", "unless",
                                  "once", "after", "before", "whenever", "wherever", "though", "although", "until",
                                  "where", "like", "see", "sure", "know", "think", "check"})


def marked(text: str, verbs: frozenset[str] | None = None) -> str:
    """The line with a stop before a command said after a telling, or "because" before a reason said
    after a command; the line itself for any other. `verbs`: the lexicon's verb words that are no function
    word (its own, when None)."""
    lowered = f" {text.lower()} "
    if not any(c in lowered for c in _COPULAS) or any(c in text.rstrip(".!") for c in ".?!;,"):
        return text  # most lines: no copula at all; or stops of their own, where the person put them
    verbs = once_per_lexicon(_command_verbs, load()) if verbs is None else verbs
    told = _TOLD.match(text)
    if told is not None and told["verb"].lower() in verbs:
        return _told_as_reason(told, text[told.start("verb"):])
    first = text.split(None, 1)[0].lower() if text.split() else ""
    reason = _REASON.search(text) if first in verbs else None
    if reason is None:
        return text
    before = text[:reason.start()].rstrip()
    if not before or before.rsplit(None, 1)[-1].lower() in _NOT_BEFORE_A_REASON or len(before.split()) < 2:
        return text
    return f"{before}, because {reason['reason']}{reason['stop']}"


def _told_as_reason(told: re.Match, command: str) -> str:
    """The command on the told thing (in place of its first "it" or "them"), the telling its reason."""
    stop = command[len(command.rstrip(".!")):]
    command = command.rstrip(".!")
    pronoun = _PRONOUN.search(command)
    if pronoun is None:
        return f"{command}, because {told['thing']}{told['told']}{stop}"
    plural = pronoun.group(0).lower() == "them"
    return (f"{command[:pronoun.start()]}{told['thing']}{command[pronoun.end():]}, because "
            f"{'they' if plural else 'it'}{told['told']}{stop}")


def _command_verbs(lexicon: Lexicon) -> frozenset[str]:
    """The words a command may open with: the lexicon's verb words that are no function word ("you", "the")."""
    return lexicon.verb_words - lexicon.closed_class
