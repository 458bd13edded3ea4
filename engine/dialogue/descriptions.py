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
from schemas.claims import DESCRIBES, TOLD
from schemas.terms import Predicate, Term, conjuncts, fact

_VAGUE = frozenset({"object", "thing", "item", "something"})

_COPULAS = ("is", "are")
_ARTICLES = frozenset({"a", "an", "the", "this", "that", "some"})
_CLAUSES = frozenset({"that", "if", "when", "then", "until", "because", "so", "which", "who", "where", "while",
                      "and", "but", "or", "is", "are", "not", "you", "i", "me", "do", "does", "can", "will", "what",
                      "how", "why", "ask", "tell", "say", "there", "it", "they"})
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

    if text.rstrip().endswith("?"):
        return None  # a question, not a statement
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
        return kind_described(seq, speaker, subject[0] if subject[0] in ("a", "an") else "", kind_words, kept, left)
    return told(seq, speaker, kind_words, [w for w in predicate if w not in _ARTICLES], words)


def told(seq: int, speaker: str, about: list[str], said: list[str], words: list[str]) -> list:
    """A statement about something the robot has no words or sight for (`about`, what is `said`
    of it, all the `words`), taken as the person's belief and said so in one sentence."""
    from engine.wording.said import say

    reply = f"I take your word that {' '.join(words)}; I cannot see that for myself."
    claim = fact(TOLD, _atom(about), _atom(said))
    return [events.ClaimJudged(cause=seq, speaker=speaker, claim=claim, judged="believed"), say(seq, reply, speaker)]


def kind_described(seq: int, speaker: str, article: str, kind_words: list[str], kept: list[str],
                   left: list[str]) -> list | None:
    """'A cup is a blue object' (the article, "" for a bare plural): kept as what was said of the
    kind, with what it cannot use left out and said."""
    from engine.wording.said import say

    if not kept and not left:
        return None
    kind = " ".join(kind_words)
    said_kind = f"{article} {kind} is" if article else f"{kind} are"
    if not kept:
        reply = f"I noted what you said of {kind}, but I cannot see {_quoted(left)} for myself."
    else:
        reply = f"I take it that {said_kind} {generate.noun_phrase(tuple(_ordered(kept)), 'a')}" + (
            f", leaving out {_quoted(left)}, which I cannot see." if left else ".")
    claim = fact(DESCRIBES, _atom(kind_words), _atom(_ordered(kept)) if kept else "said")
    return [events.ClaimJudged(cause=seq, speaker=speaker, claim=claim, judged="believed"), say(seq, reply, speaker)]


def generic(seq: int, speaker: str, semantics: Term, text: str, ignored: tuple[str, ...]) -> list | None:
    """'A mug is a white object' as the parser reads it, claim(object(X) ∧ white(X)) ∧ mug(X) ∧
    indefinite(X): a definition of a kind (what is said of "a mug" is a kind of thing), kept as a
    description, not a claim about one mug in sight. None for any other statement."""
    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT" and semantics.arity == 3):
        return None
    claim, *said = conjuncts(semantics.args[2])
    if not (isinstance(claim, Predicate) and claim.name == "claim" and claim.arity == 1):
        return None
    inner = conjuncts(claim.args[0])
    x = inner[0].args[0] if isinstance(inner[0], Predicate) and inner[0].arity == 1 else None
    if x is None or any(not (isinstance(p, Predicate) and p.arity == 1 and p.args[0] == x) for p in inner):
        return None
    marks = {p.name for p in said if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == x}
    kinds = [p.name for p in said if isinstance(p, Predicate) and p.arity == 1 and p.args[0] == x
             and p.name not in ("indefinite", "plural", "definite", "activated", "familiar", "inFocus")]
    if "indefinite" not in marks or not kinds or not any(world_kind(p.name) for p in inner):
        return None
    names = [p.name for p in inner]
    kept = [n for n in names if _usable(n)]
    left = [n for n in names if not _usable(n)] + [w for w in ignored if w not in _FILLING]
    first = _words(text)[:1]
    return kind_described(seq, speaker, first[0] if first and first[0] in ("a", "an") else "a",
                          kinds[0].split("_"), kept, left)


def world_kind(name: str) -> bool:
    """A noun of a kind of thing (not a colour or a size): what makes 'is a ...' a definition."""
    return name not in generate.COLOURS and (name in _VAGUE or _known(name))


def _known(word: str) -> bool:
    from engine.dialogue import world_answers

    return world_answers.known_kind(word)


def _ordered(kept: list[str]) -> list[str]:
    """A noun phrase's words in English order: sizes and colours before the kind ('blue object')."""
    from engine.dialogue import world_answers

    nouns = [w for w in kept if w in world_answers.VAGUE_KINDS or world_answers.known_kind(w)]
    return [w for w in kept if w not in nouns] + (nouns[-1:] or ["thing"])


def _atom(words) -> str:
    """Words as one atom of a claim: 'in-a-row' -> in_a_row."""
    return re.sub(r"[^a-z0-9]+", "_", "_".join(words)).strip("_") or "said"


def _quoted(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
