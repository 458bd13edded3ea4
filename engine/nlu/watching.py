"""Searching until a thing is seen, as the search for it (issue 27.1, the function words family):
"explore until you see the cup", "keep looking around till you spot the red block", "turn until
you find the plate", "stop turning when you see the knife", "look around and stop once you see
the spoon". The robot's search for a thing (findObject) turns its gaze until it sees it, so a
verb of searching or turning whose end is seeing a thing means looking for that thing.

What is said before the clause must be a verb of searching or turning (with "keep" or "continue"
and its -ing form, or "stop" and its -ing form before "when"): a verb the lexicon has for looking
or finding, or an English verb whose most frequent senses WordNet files under searching or
looking ("explore", "scan", "wander"). A clause after another verb ("move the cup left until
you see the plate") is left as said: that is a condition the robot cannot watch for while it acts."""

from __future__ import annotations

from typing import Callable

UNTIL = frozenset({"until", "till", "til"})
WHEN = frozenset({"when", "once", "whenever"})
SEEING = frozenset({"see", "find", "spot", "notice", "reach", "locate", "come across", "detect", "discover",
                    "get to", "spy", "sight", "can see", "have found", "have spotted", "see it is", "are looking at"})
TELLING_WHEN = frozenset(tuple(p.split()) for p in ("let me know", "tell me", "say so", "shout", "call out",
                                                   "say something", "let me know right away"))  # ... when you see X
GOING_ON = frozenset({"keep", "continue", "go on", "carry on"})
SUBJECT = ("you",)
_OWN_SEARCHING = frozenset({"look", "turn", "search", "find", "locate", "scan", "rotate", "spin", "pan", "sweep",
                            "explore", "seek", "hunt", "browse", "look around", "turn around", "glance"})
SEARCH_SENSES = frozenset({"search", "look", "look for", "seek", "explore", "examine", "scan", "rotate", "look around"})


def as_search(ws: list[str], is_searching: Callable[[str], bool]) -> list[str] | None:
    """'explore until you see the cup' -> 'find the cup'; None when the words are no such search."""
    clause = _seeing_clause(ws)
    if clause is None:
        return None
    start, thing = clause
    said = ws[:start]
    if said and said[0] == "stop" and len(said) > 1 and said[1].endswith("ing"):  # "stop turning when ..."
        said = [_base(said[1])] + said[2:]
    elif said and said[0] in GOING_ON and len(said) > 1 and said[1].endswith("ing"):  # "keep looking until ..."
        said = [_base(said[1])] + said[2:]
    elif tuple(said) in TELLING_WHEN and ws[start] in WHEN | {"if"}:  # "let me know when you see the cup"
        return ["find", *thing]
    elif ws[start] not in UNTIL and not (said and said[-1] == "stop"):
        return None  # "look around when you see the cup": not the end of the search
    while said and said[-1] in ("and", "then", ",", "stop", "just"):
        said = said[:-1]
    if not said or not thing or len(said) > 3 or not is_searching(" ".join(said)) and not is_searching(said[0]):
        return None
    return ["find", *thing]


# Looking round the table with no thing to find: its gaze turns one way, then the other.
SCANS = tuple(tuple(p.split()) for p in (
    "look around", "look round", "look about", "have a look around", "take a look around", "look all around",
    "look everywhere", "look around the table", "scan the table", "scan the scene", "scan around", "scan",
    "search around", "look around you", "have a look round", "glance around", "look around the room", "explore",
    "explore the table", "search the table", "look over the table", "search everywhere", "look all over"))
SCAN_AFTER = frozenset({"and", "then", "you", "please", "just"})  # "can you look around", "and then look around"
_SCAN_FIRST = frozenset(s[0] for s in SCANS)
SCANNED = ["look", "left", "and", "then", "look", "right"]


def as_scan(ws: list[str]) -> list[str] | None:
    """'look around' (said alone, or before a conjunction) -> 'look left and then look right';
    None when no scan is said."""
    for i in range(len(ws)):
        if i and ws[i - 1] not in SCAN_AFTER or ws[i] not in _SCAN_FIRST:
            continue
        for scan in SCANS:
            end = i + len(scan)
            if tuple(ws[i:end]) != scan:
                continue
            if end == len(ws) or ws[end] in ("and", "then"):
                return ws[:i] + SCANNED + ws[end:]
            if ws[end] == "for" and end + 1 < len(ws):  # "look around the table for the cup": looking for it
                rest = ws[end + 1:]
                stop = next((k for k, r in enumerate(rest) if r in ("and", "then")), len(rest))
                return ws[:i] + ["find", *rest[:stop]] + rest[stop:]
    return None


def _seeing_clause(ws: list[str]) -> tuple[int, list[str]] | None:
    """(where the clause starts, the thing it names) of "until/when you see X", or None."""
    for i, w in enumerate(ws):
        if w not in UNTIL and w not in WHEN and w != "if":
            continue
        j = i + 1
        if tuple(ws[j:j + len(SUBJECT)]) == SUBJECT:
            j += len(SUBJECT)
        else:
            continue
        for seeing in sorted(SEEING, key=lambda s: -len(s.split())):
            n = len(seeing.split())
            if " ".join(ws[j:j + n]) == seeing:
                rest = ws[j + n:]
                end = next((k for k, r in enumerate(rest) if r in (",", "and", "then")), len(rest))
                return i, rest[:end]
    return None


def _base(ing: str) -> str:
    from engine.nlu import dictionary

    return dictionary.lemma(ing, dictionary.VERB)


def searching(verb: str, lexicon) -> bool:
    """Whether a verb (or verb phrase) is one of searching or turning: the lexicon's for looking
    or finding, or one whose first two senses WordNet files under searching or looking."""
    if verb in _OWN_SEARCHING or any(verb in lexicon.action_words.get(a, ()) for a in SEARCH_ACTIONS):
        return True
    return not lexicon.knows(verb) and _searching_sense(verb)


SEARCH_ACTIONS = ("look", "findObject")


def _searching_sense(verb: str) -> bool:
    from engine.nlu import dictionary, wordnet

    if not wordnet.available() or not verb.replace(" ", "").isalpha():
        return False
    lemma = dictionary.lemma(verb, dictionary.VERB) if " " not in verb else verb
    for sense in wordnet.senses(lemma, wordnet.VERB)[:2]:
        if SEARCH_SENSES.intersection(sense.words) - {lemma}:
            return True
        if any(SEARCH_SENSES.intersection(wordnet.synset(wordnet.VERB, h).words) for h in sense.hypernyms):
            return True
    return False
