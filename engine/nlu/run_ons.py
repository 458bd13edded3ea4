"""Two shapes of a spoken request that the words as said hide from the parser (HuRIC's transcribed
commands; docs/language/words.md section 7), each rewritten before it is parsed:

- a run-on: a want, a need or a thing's whereabouts said first, then the request with no stop
  between them ("i would like a cup can you bring me one", "there 's a cup on the table can you bring
  it to me", "i need some paper can you get me some"): the request with the thing said first in
  place of its "one", "it" or "some", or, when it has none, a sentence break before it (`marked`),
  so that each part is read as the sentence it is; how the speaker is, said as the request's
  reason ("i am thirsty can you bring me the cup"), is left to the request;
- the person for whom a thing is fetched said after it ("get a cup for me", "bring the book for
  us"), or said after a verb of carrying ("carry me the phone", "take me a cup"): the recipient of a
  handing over, read as "get me a cup", "bring me the phone" (`for_me`).

Both run on every utterance: each leaves at once when its words are not there."""

from __future__ import annotations

import re

# A statement the request follows: who wants or needs it, or where it is.
_STATED = re.compile(r"^(?:(?:robot|please|so|well|ok|okay|hey)\s+)*(?:i|i'm|i am|i'd|we|there|there's|it's|it|this|my)\b",
                     re.IGNORECASE)
_REQUEST = re.compile(r"\s+(?=(?:can|could|would|will)\s+you\b)", re.IGNORECASE)
_NOT_A_BREAK = frozenset({"what", "which", "where", "how", "who", "when", "why", "whether", "if", "that", "and", "or",
                          "you", "i", "we", "so", "think", "wonder", "know", "ask", "asked", "see"})
_FETCHING = ("get", "bring", "fetch", "carry")
_FOR_ME = re.compile(r"^(?P<head>(?:.*?\b)?)(?P<verb>" + "|".join(_FETCHING) + r")\s+(?P<thing>(?:the|a|an|my|some|that|"
                     r"this|your)\s+[\w' ]+?)\s+for\s+(?P<whom>me|us)(?P<tail>(?:,?\s+please)?\s*[.!?]*)$", re.IGNORECASE)


def marked(text: str) -> str:
    """The text with a stop before a request said after a statement with none between them, or,
    when the statement says what is wanted and the request stands for it by a pronoun, the request
    alone with the thing said in the pronoun's place ("i need a cup can you get me one": "can you
    get me a cup"); the text itself for any other."""
    wished = _wish_then_request(text)
    if wished is not None:  # "i want to watch tv bring me the remote": the request; the wish its reason
        return wished
    if " you" not in text.lower() or not _STATED.match(text):
        return text
    for m in _REQUEST.finditer(text):
        before = text[:m.start()].rstrip()
        last = before.rsplit(None, 1)[-1].lower() if before else ""
        if len(before.split()) >= 3 and last not in _NOT_A_BREAK and before[-1].isalnum():
            request = text[m.end():]
            if _REASON.match(before) and not (_WISH_SAID.match(before) and _STANDS_FOR.search(request)):
                return request  # the request is what is asked; its reason needs no reply of its own
            return _wanted_in(before, request) or f"{before}. {request}"
    return text


_WANTED = re.compile(r"^(?:(?:robot|please|so|well|ok|okay|hey)\s+)*(?:(?:i|we) (?:would like|would love|want|need)|i'd like|"
                     r"we'd like|there 's|there's|there is)\s+(?P<det>a|an|the|some|my|our|one)\s+(?P<rest>.+)$", re.IGNORECASE)
# How the speaker is, or what they wish to do, said as the reason for the request after it ("i am
# thirsty can you bring me a cup", "i want to jump in the shower can you turn it on").
_OPENING = r"^(?:(?:robot|please|so|well|ok|okay|hey)\s+)*"
_WISH = r"(?:i|we)(?:\s+would|\s*'d|\s+'d)?\s+(?:really\s+)?(?:like|love|want|need)\s+to\s+\w+"
_REASON = re.compile(_OPENING + r"(?:(?:i am|i'm|i 'm|we are|we're)\s+(?:\w+\s+){0,2}?\w+|" + _WISH + r"\b.*)$",
                     re.IGNORECASE)
_WISH_SAID = re.compile(_OPENING + _WISH, re.IGNORECASE)
# A wish said first, then a handing over said as a command with no stop between them.
_WISH_FIRST = re.compile(_OPENING + _WISH + r"\b.*?\s(?=(?:bring|get|fetch|pass|give|hand)\s+(?:me|us)\b)", re.IGNORECASE)


def _wish_then_request(text: str) -> str | None:
    """'i want to watch tv bring me the remote' -> 'bring me the remote'; None for other words."""
    if " to " not in text.lower():
        return None
    m = _WISH_FIRST.match(text)
    if m is None or " you " in f" {m.group(0).lower()}" or _STANDS_FOR.search(text[m.end():]):
        return None  # "... can you bring me one": a run-on of a want; "bring it": what it is is in the wish
    return text[m.end():]
_STANDS_FOR = re.compile(r"\b(?P<pronoun>one|it|some)\b", re.IGNORECASE)


def _wanted_in(statement: str, request: str) -> str | None:
    """The request with the thing the statement wants (or says is there) in place of its first
    pronoun; None when the statement names no thing so or the request has no such pronoun."""
    wanted = _WANTED.match(statement)
    pronoun = _STANDS_FOR.search(request)
    if wanted is not None and pronoun is None and wanted["rest"].lower() in request.lower():
        return request  # "i would like a cup can you get me a cup": one request, said twice
    if wanted is None or pronoun is None:
        return None
    det = wanted["det"].lower()
    if pronoun["pronoun"].lower() == "it" or det == "one":  # "it": the thing said, now known
        det = "the" if det in ("a", "an", "one", "some") else det
    return f"{request[:pronoun.start()]}{det} {wanted['rest']}{request[pronoun.end():]}"


_CARRIED_TO = re.compile(r"\b(?:carry|take)\s+(?P<whom>me|us)\s+(?=(?:the|a|an|my|some|that|this|your)\b)", re.IGNORECASE)


def for_me(text: str) -> str:
    """'get a cup for me' -> 'get me a cup', 'carry me the cup' -> 'bring me the cup'; the text
    itself when no fetching verb has "for me" after its thing and no carrying verb its recipient."""
    lowered = text.lower()
    if " me " in lowered or " us " in lowered:
        text = _CARRIED_TO.sub(lambda m: f"bring {m['whom']} ", text)
    if " for " not in lowered:
        return text
    m = _FOR_ME.match(text)
    if m is None:
        return text
    return f"{m['head']}{m['verb']} {m['whom']} {m['thing']}{m['tail']}"
