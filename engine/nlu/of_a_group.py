"""One thing picked out of a group said after it with "of" (docs/language/descriptions.md, section 5):
"the middle one of the three blue blocks", "the block of those two that is closest to you", "the
middle of the three blue blocks", "the closest of the cups", "pick the middle one of the three".

The lexicon reads "of" after a noun as the first noun's ("the end of the hall", "the pile of
blocks": the thing is the first noun), so the group would be dropped unsaid. After "one", a noun or
a superlative, and before a definite plural ("the three blue blocks", "those two", "all the cups"),
"of" is the partitive: the words are read with "among" instead, which the lexicon has as
part(among,x,GROUP). A group said by its number alone ("of the three", "of those 2") is the group
just spoken of ("among them", "among those"), or, said again after the group itself ("Of the three blue
blocks, pick the middle one of the three"), nothing more. Read before the first parse (the words as said parse,
wrongly); any other "of" is left as said.
"""

from __future__ import annotations

import re

from engine.nlu import quantities
from engine.nlu.lexicon import Lexicon

_NUMBER = re.compile(r"^(two|three|four|five|six|seven|eight|nine|ten|\d+)$")
_GROUP_OPENERS = frozenset({"the", "those", "these", "all"})
# Nouns whose "of" names what they are a part or a group of, never a thing picked among it.
_PART_NOUNS = frozenset({"side", "end", "edge", "top", "bottom", "back", "front", "corner", "center", "centre",
                         "rest", "pile", "group", "cluster", "row", "line", "set", "stack", "pair", "bunch", "heap",
                         "column", "half", "part", "number", "couple", "lot", "kind", "type", "colour", "color",
                         "shape", "size", "picture", "photo", "image", "arrangement", "collection", "series"})
_QUANTIFIERS = frozenset({"one", "each", "both", "all", "none", "any", "some", "most", "many", "few", "either",
                          "neither", "every", "several"})
_PLACE_BEFORE = frozenset({"in", "at", "from", "to", "towards", "toward", "into", "on", "near", "by"})
_SUPERLATIVE = re.compile(r"^(\w{3,}est|\w{3,}most|middle|first|second|third|fourth|fifth|last)$")


_COMPOUND_GROUP = re.compile(r"\b(?P<det>the|a|that|this)\s+(?P<n>two|three|four|five|six|seven|eight|nine|ten|\d+)\s+"
                             r"(?P<mod>(?:[a-z]+\s+)?)(?P<noun>[a-z]+?)(?:s|es)?\s+"
                             r"(?P<group>cluster|group|grouping|row|line|pile|stack|set|formation|arrangement)\b",
                             re.IGNORECASE)


def as_among(lexicon: Lexicon, text: str) -> str:
    """`text` with each partitive "of" after a thing picked from a group read as "among", and a group
    said as a compound ("the five blue block cluster") as the group of them ("the cluster of five
    blue blocks")."""
    if _COMPOUND_GROUP.search(text):
        text = _COMPOUND_GROUP.sub(lambda m: f"{m['det']} {m['group']} of {m['n']} {m['mod']}"
                                   f"{quantities.plural_of(m['noun'])}", text)
    if " of " not in text.lower():
        return text
    ws = text.split()
    bare = [w.lower().strip(",.;:!?") for w in ws]
    for i in range(1, len(ws) - 2):
        if bare[i] != "of" or ws[i - 1].endswith((",", ";", ".")) or not _picked_before(lexicon, bare, i):
            continue
        group = _group_after(lexicon, bare, i + 1)
        if group is None:
            continue
        ws[i] = "among"
        ending = ws[i + 2][len(ws[i + 2].rstrip(",.;:!?")):]
        if group == "by its number" and bare[i + 2] in bare[:i]:  # "Of the three blocks, pick the middle one of the three"
            ws[i - 1] += ending
            del ws[i:i + 3]
            return as_among(lexicon, " ".join(ws))
        if group == "by its number":  # "of the three", "of those 2": the group just spoken of
            ws[i + 1:i + 3] = [("them" if bare[i + 1] == "the" else bare[i + 1]) + ending]
        if _SUPERLATIVE.match(bare[i - 1]) and bare[i - 2] == "the":  # "the middle of the blocks": the middle one
            ws.insert(i, "one")
        return as_among(lexicon, " ".join(ws))
    return text


def _picked_before(lexicon: Lexicon, bare: list[str], i: int) -> bool:
    """Whether the words before "of" end a noun phrase that picks one thing: "the middle one",
    "the blue block", "the closest" (not "one of", "the side of", "in the middle of")."""
    last, before = bare[i - 1], bare[i - 2] if i >= 2 else ""
    if last in ("one", "ones"):
        return before not in _QUANTIFIERS and (before in ("the", "this", "that") or before in lexicon.adjectives
                                              or bool(_SUPERLATIVE.match(before)))
    if last in ("you", "me") and before in ("to", "from"):  # "the closest to you of the three"
        return True
    if last in _PART_NOUNS or last in _QUANTIFIERS:
        return False
    if _SUPERLATIVE.match(last) and before == "the":
        return (bare[i - 3] if i >= 3 else "") not in _PLACE_BEFORE
    return lexicon.word_kind(last) == "noun"


def _group_after(lexicon: Lexicon, bare: list[str], j: int) -> str | None:
    """'a plural' for "the three blue blocks", "all (of) the cups"; 'by its number' for "the
    three", "those 2" said with no noun; None for anything else ("the table", "red blocks")."""
    if bare[j] not in _GROUP_OPENERS:
        return None
    k = j + 1
    if bare[j] == "all":
        k += bare[k:k + 1] == ["of"]
        if bare[k:k + 1] != ["the"]:
            return None
        k += 1
    if k < len(bare) and _NUMBER.match(bare[k]) and bare[j] != "all":
        after = bare[k + 1] if k + 1 < len(bare) else ""
        if not after or after in ("that", "which", "who", "and", "is", "on", "in", "to", "from", "closest", "nearest"):
            return "by its number"
    for w in bare[k:k + 4]:
        if w.endswith("s") and any(lexicon.word_kind(stem) == "noun" for stem in (w[:-1], w[:-2]) if stem):
            return "a plural"
    return None


_FRONTED_BY_NUMBER = re.compile(r"^(?P<of>of|among|amongst|out of|from)\s+(?P<det>the|those|these|all|both)?\s*"
                                r"(?P<n>both|two|three|four|five|six|seven|eight|nine|ten|\d+)?\s*,\s*", re.IGNORECASE)


def fronted_by_number(text: str) -> str:
    """'Of those two, point at the one on the left', 'Among the three, grab the red one', 'Of both, ...':
    a group said first by its number alone is the group just spoken of ("of those", "of them");
    the text itself otherwise."""
    m = _FRONTED_BY_NUMBER.match(text)
    if m is None or not (m["n"] or m["det"] in ("both", "all")) or (m["det"] is None and m["n"] is None):
        return text
    back = m["det"].lower() if m["det"] and m["det"].lower() in ("those", "these") else "them"
    return f"{m['of'].lower()} {back}, {text[m.end():]}"
