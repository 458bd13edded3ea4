"""The person saying what they will do next, asked nothing of the robot (issue 27.3; docs/language/
statements.md): "okay i will do that", "alright, I'll check", "I can do that", "sure, I will try",
"I'm on it", "will do". In a task dialogue it answers the robot, which has nothing to do but wait:
taken as said, "Ok." — never "I did not understand 'i will do that' as a sentence".

    Promise -> [markers] Subject Modal [try to] Verb [Pro] [Time]   "I will do that", "we'll try it now"
             | [markers] I am on it | will do | I will do my best | I will try
    Subject -> I | we;  Modal -> will | shall | can | am going to | are going to | would
    Verb    -> do | try | check | handle | fix | look | see | manage | sort | arrange
    Pro     -> it | that | this | so | them | that one | it out | into it;  Time -> now | then | too | later | first
A verb of the robot's actions ("I will grab the knife") is the person's announced action (the role swap,
a demonstration), not a promise."""

from __future__ import annotations

import re

from engine.dialogue import remarks

_VERBS = r"(?:do|try|check|handle|fix|look|see|manage|sort|arrange|figure)"
_PROMISE = re.compile(
    r"(?:(?:i|we) (?:will|shall|can|could|would|am going to|are going to|am gonna|will try to|can try to) "
    rf"{_VERBS}(?: (?:it|that|this|so|them|that one|it out|into it|out|on it|my best))?"
    r"(?: (?:now|then|too|later|first|right away|again))?"
    r"|(?:i|we) (?:am|are) on it|will do|(?:i|we) will do (?:my|our) best)")
GUARD = frozenset({"will", "shall", "can", "could", "would", "going", "gonna", "on", "do"})
_OPENERS = frozenset({"sure", "fine", "right", "good", "great", "yep", "yup", "of", "course", "absolutely", "cool"})


def promised(text: str) -> bool:
    """Whether the words only say that the speaker will (or can) do what was asked, or is doing it."""
    said = [w.lower() for w in remarks.said_words(text)]
    if not GUARD.intersection(said):
        return False
    body = remarks._body(said)
    while body and body[0] in _OPENERS:  # "sure, I will try that", "fine, I'll check"
        body = body[1:]
    return bool(body) and _PROMISE.fullmatch(" ".join(body)) is not None
