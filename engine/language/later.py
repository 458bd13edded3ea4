"""A command said for a later time (docs/language/lessons.md, section 4): "At 8:15, move the cup
onto the plate.", "After ten minutes, open the box.", "Grab the cup tomorrow.", "In five minutes,
point at the knife".

The robot keeps no clock to act by, so it cannot do a thing at a time or after a delay. A time is
not a manner that can be left out (issue 27.4): done now, the command would be done when it was
not asked for. So nothing is done; the robot says why in one sentence and proposes to do it now
("I cannot do that at 8:15: I keep no clock to act by. Shall I put the cup on the plate now?"), a
proposal answered as every proposal is (engine/language/proposals.py).

The time is a phrase said first (before a comma or not) or last: a clock time ("at 8:15", "at 5
pm", "at noon", "by six o'clock"), a delay ("in five minutes", "after ten seconds", "in an hour", "in
a while"), or a day or a part of one ("tomorrow", "tonight", "this afternoon", "on Monday", "next
week", "later").
"""

from __future__ import annotations

import re

from engine.language import acts, checks, context, proposals, quantified
from engine.language.context import Heard, Turn
from schemas import events

_NUMBER = (r"(?:\d+|a|an|one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve|fifteen|twenty|thirty|"
           r"forty|fifty|sixty|a\s+few|a\s+couple\s+of|several)")
_UNIT = r"(?:seconds?|secs?|minutes?|mins?|hours?|hrs?|days?|weeks?)"
_CLOCK = (r"(?:at|by|around|about)\s+(?:\d{1,2}(?::\d{2})?\s*(?:[ap]\.m\.|[ap]m\b|o'?clock)?|noon|midnight|midday|"
          r"(?:one|two|three|four|five|six|seven|eight|nine|ten|eleven|twelve)(?:\s+o'?clock)?|"
          r"(?:dawn|dusk|night|lunch(?:time)?|dinner(?:time)?|breakfast))")
_DELAY = rf"(?:in|after|within)\s+(?:{_NUMBER}\s+(?:more\s+)?{_UNIT}|a\s+while|a\s+moment|{_NUMBER}\s+(?:and\s+a\s+half\s+)?{_UNIT})"
_DAY = (r"(?:tomorrow(?:\s+(?:morning|afternoon|evening|night))?|tonight|later(?:\s+on|\s+today)?|"
        r"this\s+(?:morning|afternoon|evening)|next\s+(?:week|month|time)|"
        r"on\s+(?:monday|tuesday|wednesday|thursday|friday|saturday|sunday))")
TIME = rf"(?:{_CLOCK}|{_DELAY}|{_DAY})"
_FIRST = re.compile(rf"^\s*(?P<time>{TIME})\s*,?\s+(?P<rest>\S.*)$", re.I)
_LAST = re.compile(rf"^(?P<rest>.*\S)\s*,?\s+(?P<time>{TIME})\s*(?P<end>[.!]*)\s*$", re.I)


def said_for_later(text: str) -> tuple[str, str] | None:
    """(the time as said, the command without it), or None when no time is said first or last."""
    match = _FIRST.match(text)
    if match is not None:
        return match["time"], match["rest"]
    match = _LAST.match(text)
    if match is not None:
        return match["time"], match["rest"] + (match["end"] or ".")
    return None


def decide(nlu, state, settings, seq: int, text: str, speaker: str, commands: frozenset[str], agents, refs) -> list | None:
    """The events for a command said for a later time, or None when the utterance is no such command
    (no time said, or what is left without it is no instruction). `refs`: the references with the
    percepts brought up to date, as for any utterance."""
    found = said_for_later(text)
    if found is None:
        return None
    time_words, command = found
    robot_name = settings.robot_name
    parsed = nlu.parse(command, speaker, robot_name, agents)
    parts = tuple(parsed.parts or ([parsed.semantics] if parsed.semantics is not None else []))
    if not parsed.ok or not parts or any(acts.core(p) is None for p in parts):
        return None
    out: list = [events.UtteranceParsed(cause=seq, speaker=speaker, text=text, ok=True)]
    turn = Turn(nlu, state, settings, seq, speaker, commands, out)
    turn.heard = Heard(text, robot_name, agents, (), (), len(parts))
    if not all(checks.known_or_asked(turn, p) for p in parts):
        return None  # "After ten minutes, open the box.": that it cannot open is the answer
    resolved_refs, resolution = nlu.resolve(refs, parts[0], speaker)
    doing = (quantified.verb_phrase(context.describer(turn, resolved_refs), acts.core(resolution.semantics))
             if resolution.status == "resolved" and len(parts) == 1 else "do it")
    question = f"{cannot_keep(time_words)} Shall I {doing} now?"
    proposals.ask_to_do(turn, refs, parts, question, "a time the robot keeps no clock for")
    return out


def cannot_keep(time_words: str) -> str:
    """'I cannot do that at 8:15: I keep no clock to act by.'"""
    words = " ".join(time_words.split()).lower()
    return f"I cannot do that {words}: I keep no clock to act by."

