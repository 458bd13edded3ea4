"""The words a person calls the robot by after a greeting, dropped like its name (docs/language/aalborg.md):
"hello boy", "hi there my friend", "good evening my helper", "hello you", "hi bot there is an orange on the
table". The address terms themselves are the lexicon's `vocatives`; here is where they stand: right after a
greeting, with or without "my", and "you" said to the robot after a greeting (never "you" of a sentence:
"hello you have a lot of things" keeps it)."""

from __future__ import annotations

GREETINGS = frozenset({"hello", "hi", "hey", "hallo", "howdy", "greetings", "yo", "hiya"})
TIMES_OF_DAY = frozenset({"morning", "afternoon", "evening", "day"})  # "good morning"


def greeting_ends_at(ws: list[str], i: int) -> bool:
    """Whether a greeting ends with word i: "hello", "hi there", "good morning"."""
    w = ws[i]
    if w in GREETINGS:
        return True
    if w in TIMES_OF_DAY:
        return i > 0 and ws[i - 1] == "good"
    return w == "there" and i > 0 and ws[i - 1] in GREETINGS


def without_address_terms(ws: list[str], terms: frozenset[str]) -> list[str]:
    """The words without an address term said right after a greeting ("hello my dear" -> "hello"), a
    comma where it was when more follows."""
    if not GREETINGS.intersection(ws) and "good" not in ws:  # most utterances: nothing to look at
        return ws
    out: list[str] = []
    i = 0
    while i < len(ws):
        out.append(ws[i])
        dropped = _term_length(ws, i + 1, terms) if greeting_ends_at(ws, i) else 0
        if dropped and i + 1 + dropped < len(ws) and ws[i + 1 + dropped] != ",":
            out.append(",")  # "hi bot there is a cup": the greeting ends where the term was ("hi, there is ...")
        i += 1 + dropped
    return out


def _term_length(ws: list[str], i: int, terms: frozenset[str]) -> int:
    """How many words from i are an address term: "boy", "my dear", "you" (at an end or by a comma)."""
    if i < len(ws) and ws[i] in terms:
        return 1
    if i + 1 < len(ws) and ws[i] == "my" and ws[i + 1] in terms:
        return 2
    if i < len(ws) and ws[i] == "you" and (i + 1 == len(ws) or ws[i + 1] == ","):
        return 1
    return 0
