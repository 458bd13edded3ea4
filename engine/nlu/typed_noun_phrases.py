"""A thing named by its rank as people type it to a blocks agent (SHRDLURN's crowd-workers;
docs/language/terse.md section 2): each a rewrite of the words into a noun phrase the lexicon has,
tried as one of noun_phrases' readings when the words as said do not parse.

- a plural typed without its determiner as the thing a placing verb moves, before its place, read
  with "the" before the first parse (`placed_plural_with_the`): "put red things on top of blue
  things", "put red ones on blue ones" -> "put the red things on top of blue things" (as said, the
  place would be read as what the things are: "the red things that are on the blue things");
- a shade of a colour, left out before the first parse (`without_shades`): "remove light red block",
  "dark blue blocks" -> "red block", "blue blocks": our colours are the scene's, and a shade names no
  other one;
- a rank with no determiner: "remove first block", "add red block to first block", "remove top red
  block", "toss leftmost blue" -> "remove the first block", ... ("the" said before the rank);
- a colour for the thing after a rank: "remove the rightmost red", "the first blue", "the top reds"
  -> "the rightmost red one", "the top red ones";
- a colour in the plural for the things, with no determiner: "remove reds and blue", "stack blues on
  red" -> "remove the red ones and blue", ... (a colour alone in the singular is the lexicon's);
- "all" typed for all the things, and "but" for "except" after it, before the first parse (`all_typed`): "remove
  all", "move all", "remove all except sixth", "take away all blocks but left red block" -> "remove all the
  things", ..., "remove all the things except the sixth one", "take away all the blocks except the left red block"."""

from __future__ import annotations

import re

from engine.nlu.lexicon import Lexicon

RANKS = frozenset({"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth", "ninth", "tenth",
                   "1st", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th", "9th", "10th", "last", "top", "bottom",
                   "topmost", "bottommost", "leftmost", "rightmost", "outermost", "innermost", "closest", "nearest",
                   "furthest", "farthest", "biggest", "smallest", "largest", "tallest"})
SHADES = frozenset({"light", "dark", "pale", "bright", "deep", "darker", "lighter"})
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your", "its", "every", "each",
                          "all", "both"})
_OPENING = frozenset({"to", "on", "onto", "from", "of", "at", "in", "into", "off", "away", "out", "up", "down", "with",
                      "by", "near", "beside", "behind", "above", "below", "under", "and"})


def rewrites():
    """The rewrites of this module, in the order noun_phrases.reading tries them (the rank's
    determiner before its colour's noun)."""
    return (rank_with_the, plural_colour_as_things), (colour_after_rank,)


_PLACING = ("put", "place", "set", "stack", "lay", "move", "pile")
_PLACE = r"(?:on top of|on|onto|next to|beside|above|behind|in front of|left of|right of|to the left of|to the right of|near)"
_VAGUE_PLURAL = r"(?:[a-z]+\s+){0,2}?(?:things|ones|items|objects|pieces)\b"
_PLACED_PLURAL = re.compile(r"^(?P<verb>(?:\w+\s+)?(?:" + "|".join(_PLACING) + r"))\s+(?P<thing>" + _VAGUE_PLURAL + r")\s+"
                            + _PLACE + r"\s+(?P<place>" + _VAGUE_PLURAL + r")?", re.IGNORECASE)
_PLURAL_COLOUR = re.compile(r"\b([a-z]+)s\b(?!\s+(?:of|ones?)\b)", re.IGNORECASE)  # "blues": the blue ones
_COUNTED = _DETERMINERS | {"some", "two", "three", "four", "all", "both", "any", "other"}


def placed_plural_with_the(lexicon: Lexicon, text: str) -> str:
    """'put red things on blue things' -> 'put the red things on the blue things', 'stack blues on
    red' -> 'stack the blue ones on red'; the text itself when no placing verb moves a plural typed
    without its determiner to a place."""
    if not text.lower().startswith(_PLACING) and not any(f" {p} " in f" {text.lower()} " for p in _PLACING):
        return text
    text = _PLURAL_COLOUR.sub(lambda m: f"{m[1]} ones" if m[1].lower() in lexicon.colours else m.group(), text)
    if not any(p in text.lower() for p in ("things", "ones", "items", "objects", "pieces")):
        return text
    m = _PLACED_PLURAL.match(text)
    if m is None or m["thing"].split()[0].lower() in _COUNTED:
        return text
    out = text
    for group in ("place", "thing"):  # the later first, so that the earlier's offset holds
        if m[group] and m[group].split()[0].lower() not in _COUNTED:
            out = f"{out[:m.start(group)]}the {out[m.start(group):]}"
    return out


_SHADE = re.compile(r"\b(?:" + "|".join(sorted(SHADES)) + r")[ -](?=(?P<colour>[a-z]+)\b)", re.IGNORECASE)


def without_shades(lexicon: Lexicon, text: str) -> str:
    """'remove light red block' -> 'remove red block': a shade word before a colour left out."""
    if not any(s in text.lower() for s in SHADES):
        return text
    return _SHADE.sub(lambda m: "" if m["colour"].lower() in lexicon.colours else m.group(), text)


def rank_with_the(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'remove first block' -> 'remove the first block': a rank said right after a verb or a
    preposition, before the thing it ranks, with no determiner."""
    if not RANKS.intersection(ws):
        return None
    out: list[str] = []
    for i, w in enumerate(ws):
        opened = i and (ws[i - 1] in _OPENING or ws[i - 1] in lexicon.verb_words)
        if w in RANKS and opened and ws[i - 1] not in _DETERMINERS and _a_thing_follows(lexicon, ws[i + 1:]):
            out.append("the")
        out.append(w)
    return out if len(out) > len(ws) else None


def plural_colour_as_things(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'remove reds and blue' -> 'remove the red ones and blue': a colour said in the plural with no
    determiner, after a verb, a preposition or a conjunction, and no noun after it."""
    out: list[str] = []
    for i, w in enumerate(ws):
        plural = w.endswith("s") and _a_colour(lexicon, w[:-1])
        opened = i and (ws[i - 1] in _OPENING or ws[i - 1] in lexicon.verb_words or ws[i - 1] == ",")
        if plural and opened and not (i + 1 < len(ws) and (_noun(lexicon, ws[i + 1]) or ws[i + 1] in ("one", "ones"))):
            out += ["the", w[:-1], "ones"]
        else:
            out.append(w)
    return out if out != ws else None


def colour_after_rank(lexicon: Lexicon, ws: list[str]) -> list[str] | None:
    """'the rightmost red' -> 'the rightmost red one', 'the top reds' -> 'the top red ones': a
    colour said for the thing after a determiner and a rank, with no noun after it."""
    out = list(ws)
    for i in range(len(ws) - 1, 1, -1):
        word = ws[i]
        plural = word.endswith("s") and _a_colour(lexicon, word[:-1])
        if not (_a_colour(lexicon, word) or plural) or ws[i - 1] not in RANKS or ws[i - 2] not in _DETERMINERS:
            continue
        if i + 1 < len(ws) and (_noun(lexicon, ws[i + 1]) or ws[i + 1] in ("one", "ones")):
            continue
        out[i:i + 1] = [word[:-1], "ones"] if plural else [word, "one"]
    return out if out != ws else None


def _a_colour(lexicon: Lexicon, word: str) -> bool:
    return word in lexicon.colours


def _noun(lexicon: Lexicon, word: str) -> bool:
    return any(lexicon.word_kind(w) == "noun" for w in (word, word[:-1] if word.endswith("s") else "") if w)


def _a_thing_follows(lexicon: Lexicon, ws: list[str]) -> bool:
    """Whether the words begin with a thing's noun, a colour or "one" (after any modifiers)."""
    for w in ws[:3]:
        if w in ("one", "ones") or _noun(lexicon, w) or _a_colour(lexicon, w) or (w.endswith("s") and _a_colour(lexicon, w[:-1])):
            return True
        if w not in lexicon.adjectives and w not in RANKS:
            return False
    return False


_ALL_ALONE = re.compile(r"\ball(?=\s*$|\s+(?:except|but)\b)", re.IGNORECASE)
_ALL_PLURAL = re.compile(r"\ball\s+(?!the\b)(?P<np>(?:[a-z]+\s+){0,2}?(?:blocks|things|pieces|ones|objects|cubes))\b",
                         re.IGNORECASE)
_EXCEPT = re.compile(r"\b(?:except|but)\s+(?!the\b|a\b|an\b|for\b|not\b|it\b|them\b|one\b)(?P<np>[a-z0-9]+(?:\s+[a-z]+){0,2})\s*$",
                     re.IGNORECASE)
_PARTICLES = frozenset({"away", "off", "out", "up", "down"})


def all_typed(lexicon: Lexicon, text: str) -> str:
    """'remove all except sixth' -> 'remove all the things except the sixth one'; the text itself when "all" is not
    typed as the object of a verb (said right after one) or "but" after it for "except"."""
    if "all" not in text.lower().split():
        return text
    ws = text.split()
    at = next((i for i, w in enumerate(ws) if w.lower() == "all"), 0)
    before = ws[at - 1].lower() if at else ""
    if not (before in lexicon.verb_words or before in _PARTICLES):
        return text
    out = _ALL_ALONE.sub("all the things", text, count=1)
    out = _ALL_PLURAL.sub(lambda m: f"all the {m['np']}", out, count=1)
    if out == text and not re.search(r"\ball the \w", out, re.IGNORECASE):
        return text

    def excepted(m: re.Match) -> str:
        # a colour or a kind only: "all but red", "except blue block" (the exception is read as "that are not
        # ..."; a rank or a side in it is not: "all the blocks that are not the left red block" excludes nothing)
        said = m["np"].lower().split()
        if not all(w in lexicon.colours or _a_kind(lexicon, w) for w in said):
            return m.group()
        return f"except the {m['np']}" + ("" if _a_kind(lexicon, said[-1]) else " one")
    out = _EXCEPT.sub(excepted, out)
    exception = re.search(r"\b(?:except|but)\s+(?P<rest>.*)$", out, re.IGNORECASE)
    return text if exception and not exception["rest"].lower().startswith(("the ", "a ", "an ")) else out


def _a_kind(lexicon: Lexicon, word: str) -> bool:
    return (word not in lexicon.colours and word not in RANKS and word not in lexicon.adjectives and lexicon.knows(word)
            and word not in lexicon.verb_words)
