"""A question the robot cannot answer, said so in one sentence (issue 27.3, the questions family):
"what date is it today?", "what does the cup sound like?", "are you friendly?", "can you play
with me?". It is a question by its form (a wh-word or an auxiliary first, or a question mark) that
did not parse into one the robot answers; the reply names what it does not know, never "I did not
understand", and an ability asked about ("can you play ...") is answered as one: not yet, teach me."""

from __future__ import annotations

import re

WH = frozenset({"what", "which", "who", "whom", "whose", "where", "when", "why", "how"})
INVERTED = frozenset({"am", "are", "is", "was", "were", "do", "does", "did", "can", "could", "will", "would",
                      "have", "has", "had", "should", "shall", "may", "might", "must"})
ABILITY = (("can", "you"), ("could", "you"), ("are", "you", "able", "to"), ("do", "you", "know", "how", "to"),
           ("will", "you"), ("would", "you"))
_WORD = re.compile(r"[a-z]+(?:'[a-z]+)?")


COPULAS = frozenset({"am", "are", "is", "was", "were"})


def is_question(text: str) -> bool:
    """A wh-word first, an auxiliary first with a verb after it ("does the cup sound ...", not the
    unfinished "does a steeple"), or a question mark after more than one word (not "Simon?")."""
    ws = _WORD.findall(text.lower())
    if not ws:
        return False
    if ws[0] in INVERTED and ws[0] not in COPULAS:
        from engine.nlu import morphology  # the language decider's own NLU; never read from a journal

        return any(morphology.is_verb(w) for w in ws[2:])
    return ws[0] in WH or ws[0] in COPULAS or (len(ws) > 1 and text.rstrip().endswith("?"))


def reply(text: str, unknown: list[str]) -> str | None:
    """The sentence for a question that did not parse, or None when the words are not a question."""
    if not is_question(text):
        return None
    ws = _WORD.findall(text.lower())
    for asking in ABILITY:
        rest = ws[len(asking):]
        if tuple(ws[: len(asking)]) == asking and rest and rest[0] in unknown:
            doing = " ".join("you" if w == "me" else "me" if w == "you" else w for w in rest)
            return f"No, I do not know how to {doing} yet; you can teach me: say 'I will teach you how to {rest[0]}'."
    if unknown:
        return f"I do not know enough about {_quoted(unknown)} to answer that."
    return "I do not know the answer to that: I know what I see here, what I have done and what you taught me."


def _quoted(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]
