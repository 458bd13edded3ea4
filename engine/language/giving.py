"""The person's hand-over as a grammar of roles (docs/language/dialogue.md, section 5): any sentence in
which someone other than the robot gives a thing and the robot receives it, in any person and tense
("I'm passing the cup to you now", "you'll be getting the cup from me", "she gives you the cup", "the
cup is coming to you from me", "I'll be the one giving you the cup", "can I offer you the cup?"),
said again as the grammar's "I will hand you the cup" / "Ada will hand you the cup" (`roles.reread`).

    S        -> Modal? Giver (Aux | Adv | Lead)* Give Dative        "I'm about to offer you the cup"
              | Giver (Aux)* the one Give-ing Dative               "I'll be the one giving you the cup"
              | (it is)? Giver's turn to Give Dative               "my turn to hand you the cup"
              | you (Aux | Adv)* Receive Thing from Giver          "you will receive the cup from me"
              | Thing (Aux)* (coming | going | on its way) to you (from Giver)?
    Giver    -> I | we | she | he | they | a name of an agent | the human | the person   (never the robot)
    Lead     -> about to | going to | ready to | set to | want to | would like to | trying to | be
    Give     -> a verb of giving, any form (hand, give, pass, offer, bring, toss, deliver, send, slide ...) (over)?
    Dative   -> you Thing | Thing (over)? to you | you
    Receive  -> a verb of receiving, any form (get, receive, take, accept, catch, grab, have, be given ...)

A negation ("I won't give you the cup") is no hand-over; a thing is whatever noun phrase is said.
"""

from __future__ import annotations

import functools

from engine.language.judgements import AUXILIARIES, DEGREE

GIVING = frozenset({"hand", "give", "pass", "offer", "bring", "toss", "throw", "deliver", "send", "slide", "lend",
                    "present", "fetch", "return", "transfer", "pass", "chuck", "provide", "supply", "hand"})
RECEIVING = frozenset({"get", "receive", "take", "accept", "catch", "grab", "have", "obtain", "collect", "grasp",
                       "seize", "snag", "keep"})
LEADS = frozenset({"about", "going", "ready", "set", "want", "wanting", "like", "trying", "try", "gonna", "to", "now",
                   "just", "then", "first", "here", "also", "happy", "glad", "planning", "plan", "intend", "intending"})
MODALS = frozenset({"can", "may", "could", "shall", "should", "might", "would", "will", "let", "allow"})
THIRD = frozenset({"she", "he", "they", "human", "person", "teacher", "user", "operator"})
NEGATIONS = frozenset({"not", "never", "no"})
CLOSERS = frozenset({"now", "please", "then", "here", "soon", "next", "okay", "ok", "right", "away", "today", "too",
                     "again", "shortly", "in", "a", "second", "moment", "sec", "minute"})
DISTANCES = frozenset({"away", "far", "distant", "located", "apart", "removed", "opposite", "across"})
MOVING = frozenset({"coming", "going", "headed", "heading", "travelling", "traveling", "passing", "moving", "on"})


def reworded(words: list[str], agents: tuple[tuple[str, str], ...]) -> str | None:
    """The words said again as the grammar's hand-over ("i will hand you the cup", "ada will hand you the
    cup"), or None when they say no one but the robot receives a thing from someone."""
    names = {name for name, _ in agents}
    ws = _possessives_as_copula([w for w in words if w not in (",", ".", "!", "?", ";", ":", "-")], names)
    if not ws or set(ws) & NEGATIONS:
        return None
    return _given(ws, names) or _received(ws, names) or _coming(ws, names)


def _possessives_as_copula(words: list[str], names: set[str]) -> list[str]:
    """"Ada's handing you the cup": "ada is handing you the cup"."""
    out = []
    for w in words:
        out += [w[:-2], "is"] if w.endswith("'s") and (w[:-2] in names or w[:-2] in ("she", "he", "it")) else [w]
    return out


def _giver(ws: list[str], at: int, names: set[str]) -> tuple[str, int] | None:
    """(the giver as the grammar says it, where it ends) at `at`: I, we, she, Ada, the human; or None."""
    w = _word(ws, at)
    if w in ("i", "we"):
        return "i", at + 1
    if w in names:
        return w, at + 1
    if w in ("she", "he", "they") and len(names) == 1:
        return next(iter(names)), at + 1
    if w == "the" and _word(ws, at + 1) in THIRD and len(names) == 1:
        return next(iter(names)), at + 2
    if w in ("my", "our") and _word(ws, at + 1) == "turn":  # "my turn to hand you the cup"
        return "i", at + 2
    return None


def _given(ws: list[str], names: set[str]) -> str | None:
    at = 0
    while _word(ws, at) in MODALS | {"it", "is", "now", "ok", "okay", "so", "alright", "here", "me", "us", "soon", "then",
                                     "next", "first", "right", "and", "well", "also"} \
            and _giver(ws, at, names) is None:
        at += 1  # "can I", "let me", "it's my turn"
    if _word(ws, at - 1) in ("me", "us") and _word(ws, at - 2) in ("let", "allow"):
        giver, at = "i", at
    else:
        found = _giver(ws, at, names)
        if found is None:
            return None
        giver, at = found
    while _word(ws, at) in AUXILIARIES | DEGREE | LEADS or _word(ws, at) == "the" and _word(ws, at + 1) == "one":
        at += 2 if _word(ws, at) == "the" else 1  # "I'll be the one giving you the cup"
    if not _gives(_word(ws, at)):
        return None
    at += 1 + (_word(ws, at + 1) == "over" and _word(ws, at + 2) in ("to", "you"))
    thing = _dative(ws, at)
    return None if thing is None else f"{giver} will hand you {thing}"


def _dative(ws: list[str], at: int) -> str | None:
    """The thing of a dative after a verb of giving: "you the cup", "the cup (over) to you", "it to you"."""
    if _word(ws, at) in ("you", "u"):
        thing = _closed(ws[at + 1:])
        return thing or "it"
    rest = ws[at:]
    for i in range(1, len(rest)):
        if rest[i] == "to" and _word(rest, i + 1) in ("you", "u") or rest[i] == "over" and _word(rest, i + 1) == "to" \
                and _word(rest, i + 2) in ("you", "u"):
            if _closed(rest[i + 2 + (rest[i] == "over"):]):
                return None  # words after "to you" that say more than when
            return " ".join(rest[:i])
    return None


def _received(ws: list[str], names: set[str]) -> str | None:
    """"you will receive the cup from me", "you are getting the cup from Ada", "you'll be given the cup",
    "grab the cup from me" (the robot told to take it from the giver)."""
    at = 1 if _word(ws, 0) in ("you", "please") else 0
    while at and _word(ws, at) in AUXILIARIES | DEGREE | LEADS:
        at += 1
    passive = _gives(_word(ws, at)) and _word(ws, at - 1) in ("be", "been", "being", "get", "getting", "are", "is")
    if not (_receives(_word(ws, at)) or passive):
        return None
    if ws[:1] == ["you"] and at == 1 and _word(ws, at) in ("take", "grab", "get", "have", "catch", "keep"):
        return None  # "you take the cup": the robot's own taking, not a hand-over
    rest = ws[at + 1:]
    if "from" not in rest[1:]:
        return f"i will hand you {_closed(rest)}" if passive and _closed(rest) else None
    i = rest.index("from")
    if rest[i - 1] in DISTANCES or rest[i - 1].endswith("est"):
        return None  # "grab the block furthest from me": a distance from the speaker, not a giver
    found = _giver(rest, i + 1, names) or (("i", i + 2) if _word(rest, i + 1) in ("me", "us", "my") else None)
    if found is None:
        return None
    giver, end = found
    end += _word(rest, end) in ("hand", "hands")
    if _closed(rest[end:]):
        return None
    return f"{giver} will hand you {' '.join(rest[:i])}"


def _coming(ws: list[str], names: set[str]) -> str | None:
    """"the cup is coming to you from me", "here comes the cup" is `roles`'s."""
    if "to" not in ws or "you" not in ws:
        return None
    i = ws.index("to")
    if _word(ws, i + 1) != "you" or i < 3:
        return None
    j = i - 1
    while j > 0 and ws[j] in MOVING | {"its", "way"}:
        j -= 1
    if j == i - 1 or ws[j] not in AUXILIARIES:
        return None
    while j > 0 and ws[j - 1] in AUXILIARIES:
        j -= 1
    thing = ws[:j]
    rest = ws[i + 2:]
    giver = "i"
    if rest[:1] == ["from"]:
        found = _giver(rest, 1, names) or (("i", 2) if _word(rest, 1) in ("me", "us") else None)
        if found is None:
            return None
        giver, end = found
        rest = rest[end:]
    if _closed(rest) or not thing:
        return None
    return f"{giver} will hand you {' '.join(thing)}"


def _closed(words: list[str]) -> str:
    """The words without the closers after them ("now", "please", "in a second")."""
    end = len(words)
    while end and words[end - 1] in CLOSERS:
        end -= 1
    return " ".join(words[:end])


def _word(ws: list[str], at: int) -> str:
    return ws[at] if 0 <= at < len(ws) else ""


@functools.lru_cache(maxsize=4096)
def _lemma(word: str) -> str:
    from engine.nlu import dictionary

    return dictionary.lemma(word, dictionary.VERB)


def _gives(word: str) -> bool:
    return bool(word) and _lemma(word) in GIVING


def _receives(word: str) -> bool:
    return bool(word) and _lemma(word) in RECEIVING
