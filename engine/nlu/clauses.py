"""Where a condition said first ends when no comma or "then" marks it (issue 27.1, the function
words family): "if you can't tell me go over to it", "when you see the cup grab it", "if the cup is
on the plate point at it". People type the comma seldom; the condition is a clause of its own (a
subject and its verb), and the command after it opens with a verb, so the condition ends before the
first verb said after the condition's own verb and its objects (a word that is a noun too, "wave",
only right after a pronoun: "if you can't hear me wave at me")."""

from __future__ import annotations

import re
from typing import Callable

from engine.nlu import watching

OPENERS = frozenset({"if", "when", "whenever", "once", "unless"})
_WORD = re.compile(r"[A-Za-z]+(?:['\u2019][A-Za-z]+)?|\S")
# Words after which a verb still belongs to the condition ("if you want to grab it", "if you can see it")
_TAKES_A_VERB = frozenset({"to", "can", "could", "will", "would", "do", "does", "did", "not", "n't", "cannot", "should",
                           "must", "may", "might", "and", "or", "is", "are", "am", "was", "were", "be", "been", "have",
                           "has", "had", "let", "help", "make", "you", "i", "we", "they", "he", "she", "the", "a", "an",
                           "this", "that", "my", "your"})


_OBJECTS = frozenset({"me", "it", "them", "him", "her", "us"})  # a verb after one opens the command ("... hear me wave")


def with_comma(text: str, is_verb: Callable[[str], bool], is_command_verb: Callable[[str], bool]) -> str:
    """The text with a comma where a condition said first ends, when none is said; as said otherwise.
    `is_verb`: any verb (the condition's own); `is_command_verb`: a verb that opens a command."""
    words = _WORD.findall(text)
    if len(words) < 5 or words[0].lower() not in OPENERS or any(w in (",", ";") for w in words) \
            or re.search(r"\bthen\b", text, re.I):
        return text
    lower = [w.lower() for w in words]
    own = next((i for i in range(2, len(lower)) if is_verb(lower[i])), None)  # the condition's verb
    if own is None:
        return text
    for i in range(own + 1, len(lower) - 1):
        if lower[i].isalpha() and lower[i] not in _TAKES_A_VERB and lower[i - 1] not in _TAKES_A_VERB \
                and (is_command_verb(lower[i]) or lower[i - 1] in _OBJECTS and is_verb(lower[i])):
            at = _offset(text, words, i)
            return f"{text[:at].rstrip()}, {text[at:]}"
    return text


def _offset(text: str, words: list[str], i: int) -> int:
    """Where the i-th word starts in the text."""
    at = 0
    for w in words[: i + 1]:
        at = text.index(w, at) + (len(w) if w is not words[i] else 0)
    return at


# A condition said after its command ("grab the red block if it is on the plate"): said first, as
# the conditional it is ("if the red block is on the plate, grab it"), so that it is checked, never
# left out; the command's thing stands for "it" in the condition. A courtesy is no condition.
COURTESIES = frozenset({"you can", "you could", "you want", "you like", "you would", "possible", "you please",
                        "you do not mind", "you don't mind", "you dont mind", "you would not mind", "you wouldn't mind",
                        "you are able", "you have time", "necessary", "needed", "you get a chance", "that is okay",
                        "that's okay", "that is ok", "that's ok", "it is okay", "it's okay", "that is alright",
                        "that's alright"})
_PRONOUNS = re.compile(r"\b(it|they|them)\b", re.I)
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "my", "your"})


def condition_first(text: str, is_function_word: Callable[[str], bool]) -> str:
    """'grab the red block if it is on the plate' -> 'if the red block is on the plate, grab it';
    the text as said when no condition follows a command (`is_function_word`: the lexicon's)."""
    m = re.match(r"^(?P<command>.+?)\s*,?\s+(?P<opener>if)\s+(?P<condition>.+?)\s*[.!?]*$", text.strip(), re.I)
    if m is None or m["command"].split()[0].lower() in OPENERS or tuple(
            m["command"].lower().split()) in watching.TELLING_WHEN:  # "tell me if you see the cup": a search
        return text
    condition, command = m["condition"], m["command"]
    if " ".join(condition.lower().split()[:4]) in COURTESIES or any(
            " ".join(condition.lower().split()[:n]) in COURTESIES for n in (1, 2, 3)):
        return text
    if len(condition.split()) < 2:
        return text
    thing = _thing_of(command, is_function_word)
    if thing is not None and _PRONOUNS.search(condition):
        condition = _PRONOUNS.sub(thing, condition, count=1)
        command = command.replace(thing, "it", 1)
    return f"{m['opener'].lower()} {condition}, {command}"


def _thing_of(command: str, is_function_word: Callable[[str], bool]) -> str | None:
    """The noun phrase a command acts on as said ("the red block" of "grab the red block on the
    left"): a determiner and the words after it up to a function word; None when there is none."""
    ws = command.split()
    start = next((i for i, w in enumerate(ws) if w.lower() in _DETERMINERS), None)
    if start is None:
        return None
    end = start + 1
    while end < len(ws) and not is_function_word(ws[end].lower()) and ws[end].isalpha():
        end += 1
    return " ".join(ws[start:end]) if end > start + 1 else None
