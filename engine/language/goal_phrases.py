"""A goal as people state it (docs/language/lessons.md, section 1): the words before the goal's
clause, and a goal said to be kept.

The subject names the goal in any of the shapes Rosie's instructors and others use: a determiner
or a possessive ("the", "my", "our", "its", "the task's"), words that single it out ("only", "main",
"one", "final"), the noun ("goal", "aim", "objective", "target"), and what it is the goal of or
where ("of this task", "of stowing the cup", "here", "now"); then "is" and the goal itself ("that the
cup is on the plate", "for the cup to be on the plate", "to have the cup on the plate").

A goal said to be kept ("the cup is always on the plate", "stays on the plate", "on the plate at all
times", "from now on") is reached as any goal is, each time the learned action is used (or now,
outside a lesson); the robot does not watch the world between times, so what it leaves out of the
keeping is said (`kept_note`).
"""

from __future__ import annotations

import re

_END = r"\s*[.!]*\s*$"
_OPENER = r"(?:(?:so|and|now|ok|okay|well)\s*,?\s+)?"
_DETERMINER = r"(?:the|my|your|our|its|their|this|that|(?:the|this|that|your|my|our)\s+(?:task|lesson|job)'s)"
_SINGLING = r"(?:only|main|one|sole|single|real|actual|final|end|ultimate|whole|overall|primary|new|first)"
# (clauses, tenth session) what a person says is to come out of the task: "the end result should be ...",
# "the idea is that ...", "the plan is to have ...": the goal by another name
_NOUN = r"(?:goal|aim|objective|target|result|outcome|idea|plan|point|state|arrangement|configuration|setup|picture)"
_OF = (r"(?:\s+(?:of|for|in)\s+(?:the|this|that|your|my|our)\s+(?:task|lesson|job|exercise|game|puzzle|activity)"
       r"|\s+of\s+\w+ing(?:\s+(?:the|a|an|it|them)(?:\s+\w+)?)?"
       r"|\s+(?:here|now|then|today))?")
_BE = r"\s+(?:is|will\s+be|should\s+be|would\s+be|must\s+be|needs\s+to\s+be|has\s+to\s+be|ought\s+to\s+be)\s+"
GOAL = re.compile(rf"^{_OPENER}{_DETERMINER}\s+(?:{_SINGLING}\s+)*{_NOUN}{_OF}{_BE}"
                  rf"(?:that\s+|for\s+|to\s+have\s+)?(?P<goal>.+?){_END}", re.I)

# the words that say a state is to be kept, dropped from the clause (its state is the goal)
_KEEPING = re.compile(r",?\s*\b(?P<words>always|at all times|all the time|from now on|forever|for good|constantly"
                      r"|permanently|still)\b,?", re.I)
# a verb of staying, said for the copula: "the cup stays on the plate" is "the cup is on the plate"
_STAYING = re.compile(r"\b(?P<verb>stays|remains|keeps being|stay|remain|keep being)\b", re.I)
_AS_COPULA = {"stays": "is", "remains": "is", "keeps being": "is", "stay": "are", "remain": "are", "keep being": "are"}
# a verb of coming to be, said for the copula: "the cup ends up on the table" is the state reached
_BECOMING = re.compile(r"\b(?:(?P<one>ends up|winds up|comes to rest|lands)|(?:end up|wind up|come to rest|land))\b", re.I)


# a goal said as a thing and its place with no verb ("to have the cup on the plate", "the knife on the plate"),
# or with a verb of resting ("the cup sits on the plate"): the state "the cup is on the plate"
_PLACE = (r"(?:on|in|into|onto|inside|next to|beside|behind|in front of|under|underneath|below|above|over|near|by"
          r"|to the (?:left|right) of|left of|right of|close to|at|against|between|on top of)")
_RESTING = re.compile(r"^(?P<np>.+?)\s+(?:sits|lies|rests|stands|sit|lie|rest|stand)\s+(?=" + _PLACE + r"\b)", re.I)
_SMALL_CLAUSE = re.compile(r"^(?P<np>(?:the|a|an|my|your|this|that|it|its|both|all)\b"
                           r"(?:(?!\b(?:is|are|be|was|were|has|have|stays|remains|ends|goes|go)\b).)*?)"
                           r"\s+(?P<place>" + _PLACE + r"\b.*)$", re.I)


def as_state(clause: str) -> str:
    """A goal's clause with its copula: 'the cup on the plate' and 'the cup sits on the plate' -> 'the cup
    is on the plate'; a clause with a verb of its own as said."""
    clause = _RESTING.sub(lambda m: f"{m['np']} is ", clause.strip(), count=1)
    m = _SMALL_CLAUSE.match(clause)
    return f"{m['np']} is {m['place']}" if m else clause


def kept(clause: str) -> tuple[str, str]:
    """A goal's clause as the state it names, and the words that said it is to be kept ("" if none):
    'the cup is always on the plate' -> ('the cup is on the plate', 'always')."""
    words: list[str] = []

    def dropped(match: re.Match) -> str:
        words.append(match["words"].lower())
        return ""

    def copula(match: re.Match) -> str:
        words.append(match["verb"].lower())
        return _AS_COPULA[match["verb"].lower()]

    state = _STAYING.sub(copula, _KEEPING.sub(dropped, as_state(clause)))
    state = _BECOMING.sub(lambda m: "is" if m["one"] else "are", state)
    return " ".join(state.split()), " ".join(words)


def kept_note(words: str, verb_words: str | None) -> str:
    """What a goal said to be kept leaves out, in one sentence: the robot reaches it each time it
    does the learned action (`verb_words`, None outside a lesson: now), and does not watch between."""
    when = f"each time I {verb_words}" if verb_words else "now"
    return f"I will see to it {when}, leaving out '{words}': I do not keep watching that it stays so."
