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

_OPENERS = r"(?:(?:so|now|okay|ok|well|and|then)\s*,?\s+)*"
_NUMBERS = ("a", "an", "one", "two", "three", "four", "five", "six", "some", "several", "a few", "a couple of")
_BE = r"(?:is|are|'s|sits|sit|stands|stand|lies|lie|rests|rest|is sitting|are sitting|is lying|are lying|is standing|are standing)"
_MEANT = r"(?:want|mean|need|am talking about|'m talking about|am thinking of|'m thinking of|am looking for|'m looking for|have in mind)"


@lru_cache(maxsize=1)
def _shapes() -> tuple[tuple[re.Pattern, str], ...]:
    """The shapes, each a pattern and how its thing is looked for (from the lexicon's relation words)."""
    from engine.nlu.lexicon import load

    relations = sorted((w for w in load().predicate_words if not w.startswith(("that ", "which "))), key=len, reverse=True)
    place = (r"(?P<place>(?:" + "|".join(map(re.escape, relations)) + r"|on (?:the|your|my) (?:left|right|far side|near side)"
             r"|in the (?:middle|centre|center|back|front)|at the (?:back|front|end)|to (?:the|your|my) (?:left|right))"
             r"\b[^,]*?)")
    indefinite = r"(?P<what>(?:" + "|".join(map(re.escape, _NUMBERS)) + r")\s+[^,]+?)"
    end = r"[\s.!?]*$"
    return (
        (re.compile(rf"^{_OPENERS}there\s*(?:is|are|'s)\s+(?P<what>.+?){end}", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}{place}\s*,?\s+there\s*(?:is|are|'s)\s+(?P<what>.+?){end}", re.I), "find {what} {place}"),
        (re.compile(rf"^{_OPENERS}{place}\s*,?\s+{_BE}\s+(?P<what>(?:the|a|an|two|three|some)\b.+?){end}", re.I),
         "find {what} {place}"),
        (re.compile(rf"^{_OPENERS}{indefinite}\s+{_BE}\s+{place}{end}", re.I), "find {what} {place}"),
        (re.compile(rf"^{_OPENERS}(?:i|we)\s+(?:can\s+)?(?:see|notice|spot)\s+(?P<what>.+?){end}", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}you(?:'ll| will| should| can)?\s+(?:see|notice|find)\s+(?P<what>.+?){end}", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}(?:do|can)\s+you\s+(?:see|spot|notice)\s+(?P<what>.+?)\s*\?\s*$", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}see\s+(?P<what>(?:the|that|those|these|a|an|two|three)\b.+?)\s*\?\s*$", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}(?:the|that)\s+(?P<noun>\w+)\s+(?:that\s+|which\s+)?i\s+{_MEANT}\s+(?:is|are)\s+(?P<pred>.+?){end}",
                    re.I), "find the {noun} that is {pred}"),
        (re.compile(rf"^{_OPENERS}(?:what|the thing)\s+i\s+{_MEANT}\s+is\s+(?P<what>.+?){end}", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}(?:the|that)\s+(?P<noun>\w+)\s+is\s+(?P<pred>(?:the|a)\s+(?:one|thing)\b.+?){end}", re.I),
         "find the {noun} that is {pred}"),
        (re.compile(rf"^{_OPENERS}it(?:'s|\s+is)\s+(?P<what>the\s+(?:one|thing)\b.+?){end}", re.I), "find {what}"),
        (re.compile(rf"^{_OPENERS}i\s+{_MEANT}\s+(?P<what>the\s+.+?){end}", re.I), "find {what}"),
    )



def presented(sentence: str) -> str | None:
    """'There is a block in the middle.' -> 'find a block in the middle', 'Next to it is a cup.' ->
    'find a cup next to it': what a sentence that presents a thing before a command asks
    (looking for it first); None for any other sentence."""
    text = sentence.strip()
    for pattern, looked_for in _shapes():
        m = pattern.match(text)
        if m:
            said = {k: _HERE.sub("", v.strip()) for k, v in m.groupdict().items() if v}  # "two blocks here": in sight
            one = _AN_NP.match(said.get("pred", ""))
            if one:  # "the block I want is the (blue) one (on the left)": find the (blue) block (on the left)
                return " ".join(f"find the {one.group('modifiers')} {said['noun']} {said['pred'][one.end():]}".split())
            return " ".join(looked_for.format(**said).split())
    return None


_AN_NP = re.compile(r"^(?:the|a|an)\s+(?P<modifiers>(?:[a-z]+\s+){0,3}?)(?:one|thing)\b\s*(?:(?:that|which)\s+(?:is|are)\s+)?",
                    re.I)
_HERE = re.compile(r"\s+(?:over\s+|right\s+)?(?:here|there)$", re.I)
