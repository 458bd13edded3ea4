"""A sentence that says again how a move just asked for is to turn out (issue 27.3, 27.4; docs/language/words.md
section 8): "Move X so that it is right of Y. Their sides should touch.", "Put X left of Y. It should not touch
the plate.", "Place X below Y. The top right corner of X should line up with the corner of Y."

The second sentence tells the result the command is to have, as a clause of result said after it would ("...,
so that their sides touch"): it is joined to the command as one, so that what the result restates is taken off
with it (engine/nlu/board_adjuncts.py: placing's models are adjacent and aligned already) and what it adds is set
aside as the person's purpose and given back (engine/nlu/reasons.py), never a statement about the world
answered "there is nothing for me to do" beside the move.

A sentence is one when it opens with the thing or a part of it ("it", "they", "their sides", "both", "the top
right corner of X", "X's edge") and a modal ("should", "must", "needs to", "has to"), follows a command that
moves or places a thing, and is not itself a move ("it should then be moved up": a command of its own).
"""

from __future__ import annotations

import re

from engine.nlu import block_moves

_RESULT = re.compile(r"^(?:it|they|their \w+|its \w+|both\b.*?|the (?:[\w-]+ ){0,3}(?:of (?:it|them|the \w+(?: \w+)?))"
                     r"|the \w+(?: \w+)?'s \w+(?: \w+){0,2}|there) "
                     r"(?:should|must|needs to|need to|has to|have to|ought to)"
                     r"(?: not| only| also| still)? (?!be moved|be placed|be put|be slid|move|go|then)\w", re.I)
MOST_WORDS = 36  # a command and its result joined stay under the words an utterance may have (lexicon max_tokens)
_COMMANDS = frozenset(block_moves.PLACING_VERBS_SET | {"pick", "pickup"})


def joined(sentences: tuple[str, ...]) -> tuple[str, ...]:
    """The sentences with each that restates how the move before it turns out joined to it as its clause of
    result ("Move X right of Y. Their sides should touch." -> "Move X right of Y, so that their sides should
    touch."); the same sentences when none does."""
    if len(sentences) < 2:
        return sentences
    out = [sentences[0]]
    for sentence in sentences[1:]:
        if _RESULT.match(sentence.strip()) and _moves(out[-1]) and len(f"{out[-1]} {sentence}".split()) <= MOST_WORDS:
            out[-1] = f"{out[-1].rstrip(' .!')}, so that {sentence[0].lower()}{sentence[1:]}"
        else:
            out.append(sentence)
    return tuple(out)


def _moves(sentence: str) -> bool:
    """Whether a sentence is a command that moves or places a thing (its first word a verb of doing so)."""
    first = sentence.strip().split(None, 1)[0].lower() if sentence.strip() else ""
    return first in _COMMANDS
