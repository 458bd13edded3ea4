"""The relation a lexicon placement phrase names once the board's frame has read it (engine/nlu/board_frame.py):
a phrase said in the board's words with "left" or "right" in it ("below and to the left of") has the board's
left and right, the robot's, so it names the mirrored relation as the person sees it."""

from __future__ import annotations

from engine.nlu import board_frame

MIRRORED = {"left_of": "right_of", "right_of": "left_of", "behind_left_of": "behind_right_of",
            "behind_right_of": "behind_left_of", "in_front_left_of": "in_front_right_of",
            "in_front_right_of": "in_front_left_of"}


def relation_read(phrase: str, relation: str) -> str:
    """The relation `phrase` (of the lexicon's [placements] `relation`) names when said."""
    ws = phrase.split()
    if {"left", "right"} & set(ws) and board_frame.in_board_words(ws):
        return MIRRORED.get(relation, relation)
    return relation


def done_and_said(line: str) -> tuple[list[str], list[str]]:
    """The primitives asked of the world and the robot's replies when `line` is said on a fresh handover table."""
    from tests.nlu.corpus import Table

    table = Table()
    mark = len(table.journal.entries)
    table.line(line)
    return [name for name, _ in table.requested(mark)], table.said(mark)
