"""Two verbs said with one object (docs/language/aalborg.md): "grab and lift the yellow apple", "pick up and
grasp the apple", "find and grab the knife": each verb acts on the thing, in the order said, as "grab the
cup and lift it" does. Only where both are verbs of the robot's actions and the object follows the second."""

from __future__ import annotations

from engine.nlu import utterances
from engine.nlu.lexicon import Lexicon

OBJECT_OPENERS = frozenset({"the", "a", "an", "this", "that", "it", "my", "your", "these", "those", "both", "all"})
ON_A_THING = frozenset({"graspObject", "findObject", "releaseObject", "putObject", "pointTo", "pass", "pickUp",
                        "moveObject"})
PREPOSITIONS = frozenset({"at", "to", "for"})
JOINS = (("and", "then"), ("and",), ("then",))


def rewritten(ws: list[str], lexicon: Lexicon) -> list[str] | None:
    """ "grab and lift the cup" -> "grab the cup and lift it"; None when the words are not two verbs
    sharing the object said after them."""
    if "and" not in ws and "then" not in ws:
        return None
    verbs = utterances.once_per_lexicon(_verb_phrases, lexicon)
    for i in range(1, min(len(ws), 4)):
        first = tuple(ws[:i])
        if first not in verbs and not (i > 1 and first[:-1] in verbs and first[-1] in PREPOSITIONS):
            continue  # not a verb, nor one with its preposition ("point at", "look for")
        join = next((j for j in JOINS if tuple(ws[i:i + len(j)]) == j), None)
        if join is None:  # "point at and ...": a longer first verb may be said
            continue
        rest = ws[i + len(join):]
        second = next((n for n in (3, 2, 1) if tuple(rest[:n]) in verbs), 0)
        second += bool(second) and len(rest) > second and rest[second] in PREPOSITIONS
        thing = rest[second:]
        if not second or not thing or thing[0] not in OBJECT_OPENERS or "and" in thing or "then" in thing:
            return None
        return [*first, *thing, "and", *rest[:second], "it"]
    return None


def _verb_phrases(lexicon: Lexicon) -> frozenset[tuple[str, ...]]:
    """Every phrase that names one of the robot's actions on a thing, as words (made once per lexicon;
    not a look: "look and point at the cup" is two commands)."""
    return frozenset(tuple(p.split()) for action, words in lexicon.action_words.items() if action in ON_A_THING
                     for p in words)
