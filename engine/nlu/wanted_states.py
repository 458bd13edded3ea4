"""A state the person wants, said in a frame around it (issue 27.3; docs/language/words.md section 8):
"what I would like is for the cup to be beside the plate", "ensure that the cup ends up next to the
plate", "see to it that the knife is on the plate", "make it so the block is left of the cup",
"preferably the blue block would sit left of the cup", "have the blue block next to the knife",
"I'd like it on the plate".

The frame says only that the state is wanted; the state is a thing and its place. Each frame is taken
off and the state said as the one shape the grammar reads as a request to bring it about: "X should be
PLACE" (engine/nlu/block_moves.py, shape 6: put X there), or "i want X PLACE" for a want. A clause that
names no place ("ensure that you are careful") is left as said.

The frames are closed: a verb of bringing about with "that" (`BRINGING_ABOUT`), a pseudo-cleft of wanting
("what I want is"), a causative ("have|let X (be) PLACE", "get X to be PLACE": "get the plate beside the cups"
fetches the plate), and a stance adverb said first (`STANCES`).
"""

from __future__ import annotations

import functools
import re
from typing import Callable

BRINGING_ABOUT = ("ensure", "see to it", "see", "make it so", "make certain", "arrange it so", "arrange things so",
                  "get it so", "set it up so", "fix it so", "make sure", "be sure", "be certain")
STANCES = ("ideally", "preferably", "hopefully", "eventually", "in the end", "at the end", "by the end", "optimally",
           "basically")
_WANTING = r"(?:want|need|would like|would love|wish|prefer|am after|am looking for)"
_CUES = frozenset({"ensure", "see", "make", "be", "arrange", "get", "set", "fix", "what", "have", "let", "want", "like",
                   "ideally", "preferably", "hopefully", "eventually", "end", "optimally", "basically", "it", "them"})
# the verb of a state's clause as the base form "should" takes: "the cup ends up next to the plate"
_FINITE = {"is": "be", "are": "be", "sits": "sit", "lies": "lie", "rests": "rest", "stands": "stand",
           "ends up": "end up",
           "goes": "go", "gets": "get", "will be": "be", "would be": "be", "should be": "be", "would sit": "sit",
           "will sit": "sit", "should sit": "sit", "would go": "go", "will end up": "end up", "would end up": "end up",
           "to be": "be", "be": "be"}


# ("X goes next to Y" is left to the task learner, whose demonstrations say it: docs/language/blocks.md shape 10)
_TOLD_MOVES = "moves|slides|travels|shifts|is moved|gets moved|is slid|is pushed"
_TOLD = frozenset({"moves", "slides", "travels", "shifts", "moved", "slid", "pushed"})


@functools.lru_cache(maxsize=4)
def _patterns(places: str) -> tuple[re.Pattern, ...]:
    verbs = "|".join(sorted(_FINITE, key=len, reverse=True))
    mover = r"(?P<np>(?:the|a|an|my|your|this|that)(?: [a-z']+){1,4}?)"
    last_place = rf"(?P<place>(?:{places}) (?:the|a|an|it)\b(?:(?!\b(?:{places})\b).)*?)"
    state = rf"(?P<np>(?:the|a|an|my|your|this|that|it|its|both|all)\b.*?) (?P<verb>{verbs}) (?P<place>(?:{places}) .+)"
    small = rf"(?P<np>(?:(?:the|a|an|my|your|this|that|both|all)(?: [a-z']+)+?|it|them)) (?P<place>(?:{places}) .+)"
    # a causative's thing is one on the table ("have a pattern on the front" says what something has)
    definite = rf"(?P<np>(?:the|this|that|my|your|both)(?: [a-z']+)+?|it|them) (?P<place>(?:{places}) .+)"
    about = "|".join(BRINGING_ABOUT)
    stance = "|".join(STANCES)
    return (
        re.compile(rf"^(?:please )?(?:{about}) (?:that )?{state}$"),  # "ensure that the cup ends up next to Y"
        re.compile(rf"^what (?:i|we) {_WANTING} (?:is|are) (?:for )?{state}$"),  # "what i want is for X to be P"
        re.compile(rf"^what (?:i|we) {_WANTING} (?:is|are) {small}$"),  # "what i want is the cup next to Y"
        re.compile(rf"^(?:{stance}) {state}$"),  # "preferably the blue block would sit left of the cup"
        re.compile(rf"^(?:please )?(?:have|let) {definite}$"),  # "have the blue block next to the knife"
        re.compile(rf"^(?:please )?(?:have|get|let) (?P<np>.+?) (?P<verb>to be|be) (?P<place>(?:{places}) .+)$"),
        re.compile(rf"^(?P<np>i|we) {_WANTING} (?P<place>(?:it|them) (?:{places}) .+)$"),  # "i would like it on Y"
        # a move told step by step, in the present: it ends where its last place says ("X moves left and then sits
        # beside Y", "X slides up, then down until it is below Y"); "X moved ..." stays a report
        re.compile(rf"^{mover} (?:{_TOLD_MOVES}) .* (?:then|and) (?:[a-z]+ ){{0,6}}?(?P<verb>){last_place}"
                   rf"(?: (?:just )?touching(?: it| them)?)?$"),
    )


# "X should be moved up and placed beside Y", "X should be slid up left beside Y", "X is taken from above Y and
# placed next to Z", "X has to move down from Y": the move wanted, said of the thing moved, is the command
# to move it so (its last verb: "taken from above Y" says only where it was)
_MODAL = ("should", "must", "needs to", "need to", "has to", "have to", "ought to", "is to", "will need to",
          "would need to")
_PASSIVE = re.compile(r"^(?P<np>(?:the|a|an|this|that)(?: [a-z']+){1,4}?) "
                      r"(?:(?:" + "|".join(_MODAL) + r") be|is|are|gets|get) (?P<rest>.+)$")
_ACTIVE = re.compile(r"^(?P<np>(?:the|a|an|this|that)(?: [a-z']+){1,4}?) (?:" + "|".join(_MODAL) + r") (?P<rest>.+)$")
# "X's top right corner should touch Y's bottom left corner", "the left edge of X should meet ...": a part of the
# thing said where it is to be, the result of moving the thing so
_PART = re.compile(r"^(?P<part>(?:(?P<np>(?:the|a|an) [a-z]+(?: [a-z]+){0,2}?)(?:'s| s)|(?:its|the)) (?:[a-z-]+ ){0,2}"
                   r"(?:corner|corners|edge|edges|side|sides|top|bottom|left|right)(?: of (?P<of>(?:the|a|an) [a-z]+"
                   r"(?: [a-z]+){0,2}?))?) (?:" + "|".join(_MODAL) + r") (?P<verb>touch|meet|be against|line up with|"
                   r"be aligned with|be even with|be level with|be flush with) (?P<rest>.+)$")
_PRESENT = {"touch": "touches", "meet": "meets", "be against": "is against", "line up with": "lines up with",
            "be aligned with": "is aligned with", "be even with": "is even with", "be level with": "is level with",
            "be flush with": "is flush with"}


def as_moved(ws: list[str], is_moving: Callable[[str], str | None]) -> list[str]:
    """The words with a wanted move said of the thing moved ("X should be moved up and placed beside Y", "X has
    to move down from Y", "X's top right corner should touch Y's bottom left corner") said as the command ("place X
    beside Y", "move X down from Y", "move X so that X's top right corner touches ..."); the same words when none
    is said. `is_moving`: the verb of moving or placing a word is a form of ("placed" -> "place"), or None."""
    if not (_MODAL_WORDS.intersection(ws) or _PASSIVE_WORDS.intersection(ws[2:7])) or len(ws) < 4:
        return ws
    parts = _PART_WORDS.intersection(ws)
    if not parts and not any(is_moving(w) for w in ws[2:8]):  # most statements: no part, no verb of moving
        return ws
    text = " ".join(ws)
    part = _PART.match(text) if parts else None
    if part and (part["np"] or part["of"]):
        thing = part["np"] or part["of"]
        return f"move {thing} so that {part['part']} {_PRESENT[part['verb']]} {part['rest']}".split()
    for pattern in (_PASSIVE, _ACTIVE):
        m = pattern.match(text)
        said = m["rest"].split() if m else []
        verbs = [i for i, w in enumerate(said) if is_moving(w) and (i == 0 or said[i - 1] == "and")]
        told = m is not None and pattern is _PASSIVE and not _MODAL_WORDS.intersection(text.split()[:8]) - {"is"}
        if m and verbs and verbs[0] == 0 and not (told and len(verbs) == 1):  # "X is moved to Y": block_moves' own
            last = verbs[-1]
            rest = said[last + 1:]
            return [is_moving(said[last]), *m["np"].split(), *(rest[2:] if rest[:2] == ["to", "be"] else rest)]
    return ws


_PART_WORDS = frozenset({"corner", "corners", "edge", "edges", "side", "sides", "top", "bottom", "left", "right"})
_MODAL_WORDS = frozenset({"should", "must", "needs", "need", "has", "have", "ought", "is"})
_PASSIVE_WORDS = frozenset({"is", "are", "gets", "get"})


def as_wanted(ws: list[str], places: str) -> list[str]:
    """The words with a wanted state's frame taken off and the state said as "X should be PLACE" (or a
    want of a thing in a place as "i want it PLACE"); the same words when no frame is said.
    `places`: the placement phrases as one pattern (block_moves.placement_pattern)."""
    if not _CUES.intersection(ws[:3]) and not _TOLD.intersection(ws[1:6]):  # most utterances: no frame opens them
        return ws
    text = " ".join(ws)
    patterns = _patterns(places)
    for i, pattern in enumerate(patterns):
        m = pattern.match(text)
        if m is None or " and " in m["np"] or " then " in text and i < len(patterns) - 1:  # a told move goes on
            continue
        if "verb" not in m.groupdict():  # a want of a thing in a place, as said with a thing
            if m.groupdict().get("np") in ("i", "we"):
                return f"put {m['place']}".split()
            return f"put {m['np']} {m['place']}".split()
        verb = _FINITE.get(m["verb"], m["verb"]) or "be"
        return f"{m['np']} should {verb} {m['place']}".split()
    return ws
