"""Every `said` event is built here: the robot's words to someone, in answer to a record.

A decider says something with `say(seq, text, to)`; nothing else constructs `events.Said`
(`tests/core/test_layering.py` checks it), so what the robot says has one way out.
"""

from __future__ import annotations

from schemas import events


def say(cause: int, text: str, to: str) -> events.Said:
    """`text` said to `to`, in answer to the record at sequence number `cause`."""
    return events.Said(cause=cause, text=text, to=to)
