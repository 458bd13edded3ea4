"""A person offering help or answers (issue 27.3; docs/language/statements.md): in a task dialogue the
person who knows the task asks the robot back "can I answer any questions for you?", "do you have any
questions?", "is there anything I can help you with?", "would you like me to explain it again?", or
invites it: "please ask me questions to clarify". Such a question asks what the robot needs, not
whether something is so: it is answered with what the robot needs now, its own open question put again
when one is pending (engine/language/which_again.py), else "No, thank you: I have no question now."

The forms, after discourse markers and a call for attention:
    Offer -> Modal I Help ...                       "can I help you with something", "shall I explain it again"
           | (would you like | do you want) me to Help ...
           | [do you have | have you got | are there] [any | more | other | further] questions [...]
           | is there anything [else] I can ...     "is there anything I can do for you"
           | do you need [any | some | more] help ...
           | [please] ask me [any] questions ...    (an invitation), what [other] questions ...
    Modal -> can | could | may | shall | should
    Help  -> help | answer | explain | describe | clarify | repeat | tell | show | assist | rephrase | say
A hand-over offered ("can I hand you the cup?") is no offer of help: the role swap's (engine/language/roles.py).
"""

from __future__ import annotations

import re

from engine.dialogue import remarks

HELP_VERBS = frozenset({"help", "answer", "explain", "describe", "clarify", "repeat", "tell", "show", "assist",
                        "rephrase", "say", "guide", "spell"})
MODALS = frozenset({"can", "could", "may", "shall", "should"})
_QUESTION_WORDS = frozenset({"question", "questions"})
# Cheap guard: an offer holds one of these words.
GUARD = HELP_VERBS | _QUESTION_WORDS | {"anything"}
_AMOUNTS = frozenset({"any", "more", "other", "further", "some", "additional"})
_ASKS_FOR_QUESTIONS = re.compile(r"^(?:(?:do|did) you have |have you got |are there |got )?(?:any |more |other |further |additional )?questions?\b")
NO_QUESTION = "No, thank you: I have no question now."
ASKED_AGAIN = "Yes, please:"


def offered(text: str) -> bool:
    """Whether the words offer the robot help or answers, or invite its questions."""
    ws = remarks.said_words(text)
    if not GUARD.intersection(w.lower() for w in ws):
        return False
    ws = remarks._body([w.lower() for w in ws])
    joined = " ".join(ws)
    if len(ws) >= 3 and ws[0] in MODALS and ws[1] == "i" and ws[2] in HELP_VERBS:  # "can I help you?"
        return True
    for frame in ("would you like me to ", "do you want me to ", "should i ", "ask me "):
        if joined.startswith(frame) and joined[len(frame):].split(" ", 1)[0] in HELP_VERBS | _AMOUNTS | _QUESTION_WORDS:
            return True
    if joined.startswith(("please ask me ", "ask me ", "feel free to ask", "what questions", "what other questions")):
        return True
    if joined.startswith("is there anything") and (" i can " in f" {joined} " or " i could " in f" {joined} "):
        return True
    if joined.startswith(("do you need help", "do you need any help", "do you need some help", "do you need more help",
                          "need help", "need any help")):
        return True
    return bool(_ASKS_FOR_QUESTIONS.match(joined)) and not any(w in ("what", "which", "where") for w in ws[:1])
