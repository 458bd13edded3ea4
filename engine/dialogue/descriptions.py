"""Statements the grammar does not take whole, kept as what the person said (issue 27.3).

"A cup is an irregularly round object with a predominantly blue color", "apples are red": a
description of a kind (its subject is "a"/"an" and a noun, or a bare plural). The robot keeps
the words it can use of a thing (colours, sizes, kinds it knows) and says, in one sentence,
which it left out. "The stove is off", "mauve is a colour": a statement about something it has
no words or sight for, taken as the person's belief, and said so. Both are kept as claims taken
as beliefs (`claim_judged`, judged `believed`): describes(cup,blue_object), told(stove,off).

Only a sentence of one copula, with no clause after it ("the goal is that ...", "if ..."), is
taken here; anything else the parser could not read is said not understood, as before.
"""

from __future__ import annotations

import re

from engine.wording import generate
from schemas import events

_COPULAS = ("is", "are")
_ARTICLES = frozenset({"a", "an", "the", "this", "that", "some"})
_CLAUSES = frozenset({"that", "if", "when", "then", "until", "because", "so", "which", "who", "where", "while",
                      "and", "but", "or", "is", "are", "not", "you", "i", "me", "do", "does", "can", "will"})
_FILLING = frozenset({"a", "an", "the", "with", "of", "in", "and", "very", "quite", "kind", "sort", "type", "one",
                      "color", "colour", "shape", "thing"})  # words of a description that name no property
_MAX_WORDS = 14


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z][a-z'-]*", text.casefold())


def _split(words: list[str]) -> tuple[list[str], list[str]] | None:
    """(subject, predicate) of 'S is P' with one copula, or None."""
    at = [i for i, w in enumerate(words) if w in _COPULAS]
    if len(at) != 1 or not 0 < at[0] < len(words) - 1 or len(words) > _MAX_WORDS:
        return None
    subject, predicate = words[:at[0]], words[at[0] + 1:]
    if any(w in _CLAUSES for w in subject + predicate) or len([w for w in subject if w not in _ARTICLES]) > 3:
        return None
    return subject, predicate


def _usable(word: str) -> bool:
    """A word of a description the robot can use of a thing: a colour, a size, a kind it knows."""
    from engine.dialogue import world_answers
    from engine.nlu.lexicon import load  # the language decider's NLU; a journal is read without it

    return (word in generate.COLOURS or word in load().sizes or word in world_answers.VAGUE_KINDS
            or world_answers.known_kind(word))


def statement(seq: int, speaker: str, text: str) -> list | None:
    """The events of a statement the parser could not read as a whole: a kind described, or a
    belief about something unknown; None for any other sentence."""
    from engine.wording.said import say

    words = _words(text)
    split = _split(words)
    if split is None:
        return None
    subject, predicate = split
    kind_words = [w for w in subject if w not in _ARTICLES]
    if not kind_words:
        return None
    generic = subject[0] in ("a", "an") or (len(subject) == 1 and subject[0].endswith("s"))
    if generic:
        kept = [w for w in predicate if w not in _FILLING and _usable(w)]
        left = [w for w in predicate if w not in _FILLING and not _usable(w)]
        if not kept and not left:
            return None
        kind = " ".join(kind_words)
        said_kind = f"{subject[0]} {kind} is" if subject[0] in ("a", "an") else f"{kind} are"
        if not kept:
            reply = f"I noted what you said of {kind}, but I cannot see {_quoted(left)} for myself."
        else:
            reply = f"I take it that {said_kind} {generate.noun_phrase(tuple(_ordered(kept)), 'a')}" + (
                f", leaving out {_quoted(left)}, which I cannot see." if left else ".")
        claim = f"describes({_atom(kind_words)},{_atom(kept)})"
    else:
        said = " ".join(words)
        reply = f"I take your word that {said}; I cannot see that for myself."
        claim = f"told({_atom(kind_words)},{_atom(w for w in predicate if w not in _ARTICLES)})"
    return [events.ClaimJudged(cause=seq, speaker=speaker, claim=claim, judged="believed"), say(seq, reply, speaker)]


def _ordered(kept: list[str]) -> list[str]:
    """A noun phrase's words in English order: sizes and colours before the kind ('blue object')."""
    from engine.dialogue import world_answers

    nouns = [w for w in kept if w in world_answers.VAGUE_KINDS or world_answers.known_kind(w)]
    return [w for w in kept if w not in nouns] + (nouns[-1:] or ["thing"])


def _atom(words) -> str:
    """Words as one atom of a claim's text: 'in-a-row' -> in_a_row."""
    return re.sub(r"[^a-z0-9]+", "_", "_".join(words)).strip("_") or "said"


def _quoted(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
