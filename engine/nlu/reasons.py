"""A clause of reason or purpose said after a command, set aside (issue 27.4, the function words
family): "look for the cup as I do not know where it is", "point at the plate because I want to
see it", "grab the knife so that I can take it", "find the spoon since it is not on the plate".
It says why the person asks, which changes nothing the robot does: the command is done, and the
reason given back from the robot's side ("I will look for the cup, as you do not know where it is.").

A clause is one when a word that opens a reason (`OPENERS`) follows the command's first words and
is followed by a subject and at least one more word (a finite clause: "as I do not know", not
"as a tower"); a phrase of the lexicon that opens with such a word ("as you see it") or ends with it
("in the same row as") is no reason.
It runs to the end of the utterance, or to an "and" or "then" that opens another command."""

from __future__ import annotations

OPENERS = (("because",), ("cause",), ("cos",), ("coz",), ("cuz",), ("since",), ("as",), ("so", "that"), ("so",),
           ("in", "order", "that"), ("given", "that"), ("seeing", "that"), ("now", "that"))
SUBJECTS = frozenset({"i", "you", "we", "it", "they", "he", "she", "there", "this", "that", "the", "my", "your",
                      "our", "its", "nobody", "someone", "somebody", "everyone", "these", "those"})
_FIRST = frozenset(o[0] for o in OPENERS)
NEXT = frozenset({"and", "then", "and_then"})


def set_aside(ws: list[str], lexicon) -> tuple[list[str], list[str]]:
    """The words without a clause of reason said after the command, and that clause as said."""
    for i in range(2, len(ws) - 2):
        if ws[i] not in _FIRST:
            continue
        opener = next((o for o in OPENERS if tuple(ws[i:i + len(o)]) == o), None)
        if opener is None:
            continue
        start = i + len(opener)
        if start + 1 >= len(ws) or ws[start] not in SUBJECTS or _a_phrase_at(ws, i, lexicon) \
                or _a_phrase_ending_at(ws, i, lexicon):
            continue
        end = next((j for j in range(start + 2, len(ws) - 1) if ws[j] in NEXT and ws[j + 1] in lexicon.verb_words),
                   len(ws))
        return ws[:i] + ws[end:], [" ".join(ws[i:end])]
    return ws, []


def is_reason(words: str) -> bool:
    """Whether words set aside are a clause of reason (they open with one of `OPENERS`)."""
    ws = tuple(words.split())
    return any(ws[:len(o)] == o and len(ws) > len(o) + 1 and ws[len(o)] in SUBJECTS for o in OPENERS)


def _a_phrase_at(ws: list[str], i: int, lexicon) -> bool:
    """Whether a phrase of the lexicon starts at word i ("as you see it")."""
    return any(tuple(ws[i:i + n]) in lexicon.phrases for n in range(2, lexicon.max_phrase + 1))


def _a_phrase_ending_at(ws: list[str], i: int, lexicon) -> bool:
    """Whether a phrase of the lexicon ends at word i ("in the same row as")."""
    return any(tuple(ws[j:i + 1]) in lexicon.phrases for j in range(max(0, i + 1 - lexicon.max_phrase), i))
