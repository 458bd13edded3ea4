"""Sentences that present things before a command (docs/language/plurals.md, section 3): what the
robot looks for first, so that the command after them acts on what they presented ("it", "the
one ...", "the red one").

English presents a thing in several shapes, each read as "find NP (PP)":
- the existential: "There is a block near the edge.", "There are two cups." (with "so", "now",
  "okay" before it);
- a locative said first: "On the table there are two blocks.", "Next to it is a cup.", "On the
  left are two blocks." (the inverted locative: its subject after the verb);
- an indefinite subject of a locative copula: "Two blocks are on the table.", "A cup is next to
  the knife.";
- seeing: "I see two blocks.", "You will see a cup on the left.", "Do you see the blocks?", "You
  see the two blocks?", "See the cup?";
- the thing meant, described: "The block I want is red." (find the block that is red), "The one I
  mean is further from you.", "I want the one on the left.", "What I want is the cup.", "The block
  is the one closest to you.", "It's the one on the left." (said before the command it describes).
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import NamedTuple

_OPENERS = r"(?:(?:so|now|okay|ok|well|and|then)\s*,?\s+)*"
_NUMBERS = ("a", "an", "one", "two", "three", "four", "five", "six", "some", "several", "a few", "a couple of")
_BE = (r"(?:is|are|'s|sits|sit|stands|stand|lies|lie|rests|rest"
       r"|is sitting|are sitting|is lying|are lying|is standing|are standing)")
_MEANT = (r"(?:want|mean|need|am talking about|'m talking about|am thinking of|'m thinking of|am looking for"
          r"|'m looking for|have in mind)")
_END = r"[\s.!?]*$"
_ASKED = r"\s*\?\s*$"


class _Shape(NamedTuple):
    pattern: re.Pattern
    looked_for: str  # "find {what} {place}"
    only_before_a_command: bool = False  # seeing said or asked: before anything else, answered as said


def _shape(pattern: str, looked_for: str, only_before_a_command: bool = False) -> _Shape:
    return _Shape(re.compile(rf"^{_OPENERS}{pattern}", re.I), looked_for, only_before_a_command)


@lru_cache(maxsize=1)
def _shapes() -> tuple[_Shape, ...]:
    """The shapes, in the order tried (the places from the lexicon's relation words)."""
    from engine.nlu.lexicon import load

    relations = sorted((w for w in load().predicate_words if not w.startswith(("that ", "which "))), key=len, reverse=True)
    place = (r"(?P<place>(?:(?:on|in|at|to) (?:the|your|my) (?:left|right|far|near|other|top|bottom|back|front)"
             r"(?: hand)? (?:side|end|edge|corner|half|part) of\b|" + "|".join(map(re.escape, relations))
             + r"|on (?:the|your|my) (?:left|right|far side|near side)|in the (?:middle|centre|center|back|front)"
             r"|at the (?:back|front|end)|to (?:the|your|my) (?:left|right))\b[^,]*?)")
    indefinite = r"(?P<what>(?:" + "|".join(map(re.escape, _NUMBERS)) + r"|\d+)\s+[^,]+?)"
    one = r"(?:the|a)\s+(?:one|thing)\b"
    return (
        _shape(rf"there\s*(?:is|are|'s)\s+(?P<what>.+?){_END}", "find {what}"),
        _shape(rf"{place}\s*,?\s+there\s*(?:is|are|'s)\s+(?P<what>.+?){_END}", "find {what} {place}"),
        _shape(rf"{place}\s*,?\s+{_BE}\s+{indefinite}{_END}", "find {what} {place}"),
        _shape(rf"{place}\s*,?\s+{_BE}\s+(?P<what>(?:the)\b.+?){_END}", "find {what} {place}"),
        _shape(rf"{indefinite}\s+{_BE}\s+{place}{_END}", "find {what} {place}"),
        _shape(rf"(?:i|we)\s+(?:can\s+)?(?:see|notice|spot)\s+(?P<what>.+?){_END}", "find {what}", True),
        _shape(rf"you(?:'ll| will| should| can)?\s+(?:see|notice|find)\s+(?P<what>.+?){_END}", "find {what}", True),
        _shape(rf"(?:do|can)\s+you\s+(?:see|spot|notice)\s+(?P<what>.+?){_ASKED}", "find {what}", True),
        _shape(rf"see\s+(?P<what>(?:the|that|those|these|a|an|two|three)\b.+?){_ASKED}", "find {what}", True),
        _shape(rf"(?:the|that)\s+(?P<noun>\w+)\s+(?:that\s+|which\s+)?i\s+{_MEANT}\s+(?:is|are)\s+(?P<pred>.+?){_END}",
               "find the {noun} that is {pred}"),
        _shape(rf"(?:what|the thing)\s+i\s+{_MEANT}\s+is\s+(?P<what>.+?){_END}", "find {what}"),
        _shape(rf"(?:the|that)\s+(?P<noun>\w+)\s+is\s+(?P<pred>{one}.+?){_END}", "find the {noun} that is {pred}"),
        _shape(rf"it(?:'s|\s+is)\s+(?P<what>the\s+(?:one|thing)\b.+?){_END}", "find {what}"),
        _shape(rf"i\s+{_MEANT}\s+(?P<what>the\s+.+?){_END}", "find {what}"),
    )


_INVERTED = re.compile(r"^(?P<open>(?:(?:so|now|okay|ok|well|and|then)\s*,?\s+)*)(?P<place>(?:on|in|at|to|near|next to|beside|"
                       r"behind|by|in front of|under|above|below|around)\s+\S.*?)\s*,?\s+(?P<be>is|are)\s+"
                       r"(?P<what>(?:a|an|one|two|three|four|five|six|seven|eight|nine|ten|some|several|\d+)\s+[^,]+?)"
                       r"(?P<end>[\s.!]*)$", re.I)


def as_existential(sentence: str) -> str:
    """'On the left side of the table are two blocks.' -> 'there are two blocks on the left side of the
    table.': a locative said first with its subject after the verb (the inverted locative) is the claim
    that such things are there; any other sentence as it is."""
    m = _INVERTED.match(sentence.strip())
    if m is None:
        return sentence
    return f"{m['open']}there {m['be'].lower()} {m['what']} {m['place'][0].lower()}{m['place'][1:]}{m['end']}"


def presented(sentence: str, before_a_command: bool = True) -> str | None:
    """'There is a block in the middle.' -> 'find a block in the middle', 'Next to it is a cup.' ->
    'find a cup next to it': what a sentence that presents a thing before a command asks
    (looking for it first); None for any other sentence. Seeing said or asked ("I see two
    blocks.", "Do you see the cup?") presents only `before_a_command`."""
    text = sentence.strip()
    for shape in _shapes():
        m = shape.pattern.match(text)
        if m is None:
            continue
        if shape.only_before_a_command and not before_a_command:
            return None
        said = {k: _HERE.sub("", v.strip()) for k, v in m.groupdict().items() if v}  # "two blocks here": in sight
        one = _THE_ONE.match(said.get("pred", ""))
        if one:  # "the block I want is the (blue) one (on the left)": find the (blue) block (on the left)
            return " ".join(f"find the {one.group('modifiers')} {said['noun']} {said['pred'][one.end():]}".split())
        return " ".join(shape.looked_for.format(**said).split())
    return None


_THE_ONE = re.compile(r"^(?:the|a|an)\s+(?P<modifiers>(?:[a-z]+\s+){0,3}?)(?:one|thing)\b\s*(?:(?:that|which)\s+(?:is|are)\s+)?",
                      re.I)
_HERE = re.compile(r"\s+(?:over\s+|right\s+)?(?:here|there)$", re.I)
