"""A thing named by an attribute alone, as people type it (docs/language/attribute_things.md): each a
rewrite of the words into a noun phrase the lexicon has, tried as one of noun_phrases' readings when the
words as said do not parse (`without_more` before the first parse).

- a colour or a size with no determiner, after a verb, a preposition, "and" or a comma, before a side,
  is the thing of that colour there: "remove red on left", "remove red left", "grab big middle", "remove
  red right end" -> "the red one on the left", "the big one in the middle", "the red one on the right
  end" (before anything else a colour alone is the lexicon's own noun phrase: "put red on blue");
- a side typed without its determiner after a preposition is the side: "on left", "to right side",
  "in middle" -> "on the left", ...; "on the middle" is "in the middle";
- a colour after a side, with no noun after it: "the left red", "take right blue" -> "the left red one";
- "how many" with no noun after it is of things: "how many are there?", "how many are blue?", "how
  many do you see?" -> "how many things are there?", ... (of a group just spoken of, "how many of them
  are red?", is not read: the count is of all in sight);
- a count relative to what is there, "N more" before a thing: "add four more red blocks" -> "add four
  red blocks": the robot makes nothing, and says so as of any thing it is asked to add; what is there
  already is not counted in.
"""

from __future__ import annotations

from engine.nlu.lexicon import Lexicon

SIDES = {"left": "on", "right": "on", "middle": "in", "center": "in", "centre": "in"}
_SIZES = frozenset({"big", "small", "large", "little", "tall", "short", "medium"})
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your", "its", "every", "each",
                          "all", "both", "some", "any", "another", "other", "one"})
_OPENING = frozenset({"to", "on", "onto", "from", "of", "at", "in", "into", "off", "away", "out", "up", "down",
                      "with", "by", "near", "beside", "behind", "above", "below", "under", "and", ",", "then", "but"})
_PLACE_PREPOSITIONS = frozenset({"on", "to", "in", "at", "towards", "toward", "from", "onto", "into"})
_COUNTS = frozenset({"one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "a", "few",
                     "several", "some", "1", "2", "3", "4", "5", "6", "7", "8", "9", "10"})


def rewrites():
    """The rewrites of this module, in the order noun_phrases.reading tries them (the side's
    determiner before the bare colour's noun, so that "red on left" reads as the red one on the left)."""
    return (side_with_the, attribute_as_thing, colour_after_side, count_without_noun)


def _attribute(lexicon: Lexicon, word: str) -> bool:
    return word in lexicon.colours or word in _SIZES and word in lexicon.adjectives


def _noun_or_one(lexicon: Lexicon, word: str) -> bool:
    return word in ("one", "ones") or any(lexicon.word_kind(w) == "noun"
                                          for w in (word, word[:-1] if word.endswith("s") else "") if w)


def _opened(lexicon: Lexicon, ws: list[str], i: int) -> bool:
    """Whether the word at i starts a noun phrase with no determiner: after a verb, a preposition,
    a conjunction or a comma."""
    return i > 0 and ws[i - 1] not in _DETERMINERS and (ws[i - 1] in _OPENING or ws[i - 1] in lexicon.verb_words)


def without_more(lexicon: Lexicon, text: str) -> str:
    """'add four more red blocks' -> 'add four red blocks': "more" after a count, before a thing, read
    before the first parse (a reading would take the thing's place for its modifier:
    "put two more red blocks on the plate"); the text itself when there is none."""
    if " more" not in text.lower():
        return text
    ws = text.split()
    lowered = [w.lower().strip(",.;:!?") for w in ws]
    out = [w for i, w in enumerate(ws)
           if not (lowered[i] == "more" and w.lower() == "more" and i and lowered[i - 1] in _COUNTS
                   and lowered[i - 1] != "a" and i + 1 < len(ws)
                   and (_attribute(lexicon, lowered[i + 1]) or _noun_or_one(lexicon, lowered[i + 1])))]
    return " ".join(out) if len(out) != len(ws) else text


def side_with_the(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'on left' -> 'on the left', 'to right side' -> 'to the right side': a side after a preposition."""
    if not SIDES.keys() & set(ws):
        return None
    out: list[str] = []
    for i, w in enumerate(ws):
        place = w in SIDES and i and ws[i - 1] in _PLACE_PREPOSITIONS
        if place and not (i + 1 < len(ws) and _noun_or_one(lexicon, ws[i + 1])):
            out.append("the")
        if w in SIDES and SIDES[w] == "in" and out[-2:] in (["on", "the"], ["on"]):
            out[-2 if out[-1] == "the" else -1] = "in"  # "on the middle": in it, as the lexicon has the middle
        out.append(w)
    return out if out != ws else None


def attribute_as_thing(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'remove red on the left' -> 'remove the red one on the left'; 'remove red left' -> 'remove the
    red one on the left'; 'remove red right end' -> 'remove the red one on the right end'; not before a thing of
    that side ("stack red on right red": on the right red one). Only before a
    side: the lexicon reads a colour alone as the thing ("put red on blue"), not with a modifier after it."""
    out: list[str] = []
    i = 0
    while i < len(ws):
        w = ws[i]
        after = ws[i + 1:]
        if not (_attribute(lexicon, w) and _opened(lexicon, ws, i) and _side_follows(lexicon, after)):
            out.append(w)
            i += 1
            continue
        out += ["the", w, "one"]
        i += 1
        if after[0] in SIDES:  # a side typed right after the thing: where it is
            if after[1:2] == ["end"]:
                out += ["on", "the", after[0], "end"]
                i += 2
            else:
                out += [SIDES[after[0]], "the", after[0]]
                i += 1
    return out if out != ws else None


def _side_follows(lexicon: Lexicon, ws: list[str]) -> bool:
    """Whether the words open with a side, said alone ("left") or after a preposition ("on the far left")."""
    at = 1 if ws[:1] and ws[0] in _PLACE_PREPOSITIONS else 0
    at += ws[at:at + 1] == ["the"]
    at += ws[at:at + 1] in (["far"], ["very"])
    if at >= len(ws) or ws[at] not in SIDES:
        return False
    after = ws[at + 1:at + 2]
    return not after or after[0] not in ("of",) and not _attribute(lexicon, after[0]) and not _noun_or_one(lexicon, after[0])


def colour_after_side(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'the left red' -> 'the left red one', 'take right blue' -> 'take the right blue one'."""
    out: list[str] = []
    for i, w in enumerate(ws):
        side_before = i and ws[i - 1] in ("left", "right", "middle")
        if w in lexicon.colours and side_before and not (i + 1 < len(ws) and _noun_or_one(lexicon, ws[i + 1])):
            if not (i >= 2 and ws[i - 2] in _DETERMINERS):
                if not (i >= 2 and (ws[i - 2] in _OPENING or ws[i - 2] in lexicon.verb_words)):
                    out.append(w)
                    continue
                out.insert(len(out) - 1, "the")
            out += [w, "one"]
            continue
        out.append(w)
    return out if out != ws else None


_COUNTED_VERBS = frozenset({"are", "is", "were", "was", "do", "did", "can", "could", "have", "you", "there"})


def count_without_noun(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'how many are there' -> 'how many things are there': "how many" with a verb right after it."""
    for i in range(len(ws) - 2):
        if ws[i] == "how" and ws[i + 1] == "many" and ws[i + 2] in _COUNTED_VERBS:
            return [*ws[:i + 2], "things", *ws[i + 2:]]
    return None
