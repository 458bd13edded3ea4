"""Words that only say where a command stands in a sequence (issue 27.1, 27.3; docs/language/words.md
section 8): "First, ...", "After that, ...", "Once that is done, ...", "... and afterwards point at it",
"... and next find the spoon", "... and also point at the plate". The robot does the commands of a turn
in the order said anyway, so such a phrase adds nothing: said first it is dropped, said after "and" or a
comma before the next command it is that command's "and then" (where the parser splits commands).

A sequence phrase is one of three shapes, each a closed class:
- an adverb of order or time: `ORDER_WORDS` ("then", "next", "afterwards", "later", "finally", "also" ...);
- a preposition of time and a word pointing back: "after|following that|this|it|which";
- a clause of something done: "once|when|after|as soon as (that|this|it|you|everything) (is|are|has been)
  done|finished|over|ready|complete", or said shorter ("once done", "when finished");
- a step named: "as|for (a|the) first|next|second|last|final step", "to begin|start|finish (with)",
  "first of all", "for starters", "in the end", "at last".
It is a sequence phrase only when a verb follows it (after a comma at most): "next to the cup" stays a place.
"""

from __future__ import annotations

import re
from typing import Callable

ORDER_WORDS = ("then", "next", "afterwards", "afterward", "later", "subsequently", "thereafter", "finally", "lastly",
               "last", "first", "firstly", "second", "secondly", "third", "thirdly", "now", "also", "again", "too")
_POINTING_BACK = r"(?:that|this|it|which|these|those)"
_DONE = r"(?:done|finished|over|through|ready|complete|completed)"
_SUBJECT = r"(?:that|this|it|you|everything|all|we|i)"
_BE = r"(?:is|are|am|has been|have been|s|re|m)"
_ORDINAL = r"(?:first|next|second|third|last|final|new)"
_ONE = (rf"(?:(?:once|when|after|as soon as|now that) (?:{_SUBJECT} {_BE} )?{_DONE}(?: with (?:that|this|it))?"
        rf"|(?:as|for) (?:a|the|your|our) {_ORDINAL} (?:step|thing|move|task)"
        rf"|(?:after|following) {_POINTING_BACK}"
        rf"|{'|'.join(ORDER_WORDS)}"
        rf"|to (?:begin|start|finish|end)(?: with| off)?|first of all|first off|for starters|in the end|at last"
        rf"|at the end|after all that|and)")
# one or more of them, with the commas people type between ("and then, after that,")
_PHRASE = rf"(?:{_ONE})(?: ,? ?(?:{_ONE}))*"
_FIRST = re.compile(rf"^(?P<phrase>{_PHRASE}) ?,? (?P<verb>[a-z]+)\b")
_AFTER_A_JOIN = re.compile(rf"(?P<join> (?:and|,|, and)) (?P<phrase>{_PHRASE}) ?,? (?P<verb>[a-z]+)\b")
# a word each sequence phrase has ("to begin", "in the end", "as a first step", "once that is done")
_CUES = frozenset(ORDER_WORDS) | {"after", "following", "begin", "start", "finish", "end", "step", "task", "starters",
                                  "soon", "done", "finished", "ready", "complete", "completed", "off"}
AT_A_THING = frozenset({"at", "toward", "towards"})  # a pointing's or a look's thing, its verb left out
_NOT_A_COMMAND = frozenset({"to", "of", "the", "a", "an", "it", "you", "i", "is", "are", "that", "this", "one"})


def in_order(ws: list[str], is_verb: Callable[[str], bool], is_phrase: Callable[[tuple[str, ...]], bool]) -> list[str]:
    """The words without a sequence phrase said first, each one said after "and" or a comma before
    a command said "and then"; the same words when there is none. `is_verb`: a verb the robot knows;
    `is_phrase`: words that are one phrase of the lexicon ("also keep": an action of its own)."""
    if not _CUES.intersection(ws):  # most utterances: no sequence word at all
        return ws
    text = " ".join(ws)

    def own_phrase(m: re.Match) -> bool:
        return is_phrase((m["phrase"].split()[-1], m["verb"]))

    first = _FIRST.match(text)
    if first and first["phrase"] != "and" and _a_command(first["verb"], is_verb) and not own_phrase(first):
        text = text[first.start("verb"):]

    def joined(m: re.Match) -> str:
        if m["phrase"] == "and" or own_phrase(m) or not (_a_command(m["verb"], is_verb) or m["verb"] in AT_A_THING):
            return m.group(0)
        return f" and then {m['verb']}"  # "point at the cup and also at the knife": the verb said once

    text = _AFTER_A_JOIN.sub(joined, text) if " and " in f" {text} " or "," in ws else text
    return text.split() if text != " ".join(ws) else ws


def _a_command(word: str, is_verb: Callable[[str], bool]) -> bool:
    return word not in _NOT_A_COMMAND and is_verb(word)
