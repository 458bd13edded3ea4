"""Self-repairs said in the middle of an utterance: a word or phrase said, an editing term ("I
mean", "sorry", ", no,", ", wait,"), then what was meant. The repair replaces what it repairs:

- a restart, when the repair opens with a word said before ("grab the red, I mean the blue
  block", "grab the cup, sorry, the knife"): the words from that word's last saying up to the
  repair are dropped;
- a substitution, when it opens with a content word of the lexicon of a kind said before ("grab
  the red block, I mean blue"; "grab the cup, I mean point at it"): the last word of that kind (a
  verb, a modifier, a noun) and what follows it up to the repair are dropped; a repair of one
  word keeps what followed the word it replaces ("the blue block").

An editing term said first ("Sorry, the knife", "I mean the blue one") repairs nothing said in
the utterance: it is a correction of what was said before (engine/language/correction_words.py)
and is left as it is."""

from __future__ import annotations

from engine.nlu.lexicon import Lexicon

#: What people say between a slip and its repair. The ambiguous ones ("no", "wait", "actually")
#: are editing terms only after a comma ("grab the cup, no, the knife"; not "there is no cup").
EDITING_TERMS = (("i", "mean"), ("i", "meant"), ("sorry",), ("or", "rather"), ("oops",), ("whoops",))
AFTER_A_COMMA = (("no", "wait"), ("no",), ("wait",), ("actually",), ("rather",))


def without_self_repairs(ws: list[str], lexicon: Lexicon) -> list[str]:
    """The words with every self-repair made (see the module's docstring); the same words when none is said."""
    if not _may_hold_a_repair(ws):
        return ws
    out = list(ws)
    at = 1
    while at < len(out):
        term = _editing_term_at(out, at)
        repaired = _repaired(out, at, term, lexicon) if term else None
        if repaired is None:
            at += 1
            continue
        out = repaired
    return out


_FIRST_WORDS = frozenset(t[0] for t in EDITING_TERMS + AFTER_A_COMMA)


def _may_hold_a_repair(ws: list[str]) -> bool:
    return not _FIRST_WORDS.isdisjoint(ws)


def _editing_term_at(ws: list[str], at: int) -> tuple[str, ...] | None:
    if ws[at] not in _FIRST_WORDS:  # most words open no editing term
        return None
    for term in EDITING_TERMS + tuple(t for t in AFTER_A_COMMA if ws[at - 1] == ","):
        if tuple(ws[at : at + len(term)]) == term:
            return term
    return None


def _repaired(ws: list[str], at: int, term: tuple[str, ...], lexicon: Lexicon) -> list[str] | None:
    """The words with the repair after the editing term `term` (said at `at`) made; None when
    nothing said before it is repaired (only commas before it, nothing after it, or no word of
    the repair's kind)."""
    start = at + len(term)
    while start < len(ws) and ws[start] == ",":
        start += 1
    end = at
    while end > 0 and ws[end - 1] == ",":
        end -= 1
    if start >= len(ws) or end == 0 or ws[start] in lexicon.settings.conjunctions:
        return None
    before, repair = ws[:end], ws[start:]
    first = repair[0]
    if first in before:  # a restart: "the red, I mean the blue block"
        return before[: len(before) - 1 - before[::-1].index(first)] + repair
    first_kind = lexicon.word_kind(first)
    replaced = next((i for i in range(len(before) - 1, -1, -1) if first_kind and lexicon.word_kind(before[i]) == first_kind), None)
    if replaced is None:
        return None
    kept = before[replaced + 1 :] if len(repair) == 1 else []  # "the red block, I mean blue": the blue block
    return before[:replaced] + repair[:1] + kept + repair[1:]

