"""What people add after a placement on the board (issue 27.4; docs/language/blocks.md, shape 16): phrases that
restate what the placement means, taken out, and phrases it cannot honour, taken out and said left out.

Restated (placing's models are adjacent, a diagonal's corners meet, a thing beside another is in its row):
- touching: ", with corners just touching", "with the edge touching Y", "with their edges touching",
  "so (that) both logos touch each other and get aligned", "so both logos are in touch";
- in line: "on the same horizontal line", "in the same vertical line", "so that they line up", "making sure they
  are aligned", "keeping it in line with Y", "REL and lined up with Y";
- near: "as close as possible to Y", "as close to it as possible";
- a small gap: ", but leave a half block space between them", "leaving a little room between them".
Left out, and said so in the robot's reply: a gap of a whole space or more ("with one intervening empty block
space in between": a distance, see engine/nlu/board_distances.py) and a part of the board ("in the bottom half of
the board", "in the top right corner of the page": our table has no board; a second place, said as one).

Each phrase is taken out only after a placement by a thing ("REL the|a|it ..."), so "with the knife" or "on the same
line" said otherwise stays for the grammar."""

from __future__ import annotations

import re
from typing import Callable

from engine.nlu import block_moves, board_distances

_WORDS = frozenset({"touching", "touch", "touches", "line", "aligned", "lined", "close", "near", "between", "board",
                    "page", "screen", "mat", "grid", "picture", "image", "contact", "level", "even", "flush", "same",
                    "sure", "ensure", "centered", "centred", "height", "no"})
_LINED_WORDS = frozenset({"lined", "aligned", "line", "level", "even", "flush"})
_END = r"(?=$| ,| then\b| and\b| \.)"
_THEY = r"(?:both logos|both blocks|the logos|the blocks|the two blocks|the two|both|they|their logos|both of them)"
_TOUCH = r"(?:touch(?:ing)?(?: each other)?|are touching|are in touch|in touch|in contact|meet|are meeting)"
_ALIGN = r"(?:(?:get|are|be|is|will be) )?(?:aligned|lined up|in line|level|even|flush)"
_ALIGN_VERB = r"(?:line up|align|are aligned|are lined up|are in line|are level|are even)"
_REF = r"(?:it|them|the [a-z]+(?: [a-z]+){0,2}?)"
_RESTATED = (
    rf",? (?:with|having) (?:the |their |its |both |all )?(?:corners?|edges?|sides?)(?: just| barely| directly| exactly)?"
    rf" (?:touching|meeting|together|in contact|against each other)(?: (?:each other|{_REF}))?",
    rf",? (?:so|so that|such that|that|and)(?: {_THEY})? (?:{_TOUCH})(?: and {_ALIGN})?",
    rf",? (?:so|so that|such that|and) {_THEY} (?:{_ALIGN_VERB}|{_TOUCH})",
    rf",? (?:so|so that) (?:the |their |its )?(?:corners?|edges?|sides?) (?:are |is )?(?:touching|touch|meet)",
    rf",? (?:on|in|along|at) (?:the|a) same (?:horizontal |vertical |straight )?(?:line|row|column|level|axis)",
    rf",? (?:making sure|to make sure|ensuring|so that|so) (?:that )?(?:they|it|both) (?:are |is )?{_ALIGN}(?: with {_REF})?",
    rf",? keeping (?:it|them) {_ALIGN} with {_REF}",
    rf",? (?:and )?(?:make sure|making sure|ensure|be sure) (?:that )?(?:it|they|both) (?:touch|touches|is touching|are touching"
    rf"|is against it|are against each other)(?: (?:it|them|each other|{_REF}))?",
    rf",? (?:but|and|yet) not (?:quite )?touching(?: (?:it|them|each other|{_REF}))?",  # the model's small gap
    rf",? as (?:close|near) (?:to {_REF} )?as (?:possible|you can|it can go)",
    rf",? (?:and )?(?:centered|centred|centered up|right in the middle)(?: (?:under|below|above|over|on|beside|next to|"
    rf"against|with) (?:it|them|{_REF}))?",
    rf",? (?:at|on) the same (?:height|level)(?: as (?:it|{_REF}))?",
    rf",? (?:with|leaving) no (?:space|gap|room)(?: (?:between|in between) (?:them|the two|the blocks))?",
    rf",? (?:but |and )?(?:leave|leaving|with|keeping) (?:only )?(?:a |an )?(?:half(?: a)?|small|little|tiny|slight|bit of)"
    rf"(?: (?:a|block|blocks|bit|of))* (?:space|gap|room)(?: of space)? (?:between|in between)(?: them| the two| the blocks)?",
)
_GAP = (r"(?:a|an|one|two|three|four|five|six|seven|eight|nine|ten|[0-9]+) (?:full |whole )?(?:(?:intervening|empty|open|free|blank) )*(?:block |blocks )?"
        r"(?:space|spaces|gap|square|spot|block)s?(?: of space)?")
_GAP_LEFT_OUT = (rf",? (?:but |and )?(?:leave |leaving |with |keeping )?(?P<gap>{_GAP}) (?:in between|between)"
                 rf"(?: them| the two| the blocks)?(?: in between)?")
_BOARD_PART = (r",? (?P<part>(?:in|on|at|near|toward|towards) the (?:(?:very|far|top|bottom|upper|lower|left|right|middle|"
               r"center|centre) )*(?:half|corner|part|side|third|quarter|portion|middle|center|centre|edge|area|end|"
               r"2/3rds|2/3|two thirds|region)s? of the (?:board|page|screen|mat|table|grid|picture|image|field|space))")
_LINED_UP = r"\b(?P<p>{places}) and (?:lined up|in line|aligned|level|even|flush) with "


def without_restatements(ws: list[str], placement_words: tuple[str, ...]) -> tuple[list[str], list[str], list[str]]:
    """The words without what restates a placement said before them; and, taken out too, the gaps of a whole space
    or more (to be said as distances left out) and the parts of the board (as places left out)."""
    if not _WORDS.intersection(ws):
        return ws, [], []
    text = original = " ".join(ws)
    places = block_moves.placement_pattern(placement_words)
    placed = block_moves.compiled(rf"\b(?:{places}) (?:the|a|an|it|them)\b")
    gaps: list[str] = []
    parts: list[str] = []

    def after_a_placement(kept: list[str] | None, group: str):
        def taken(m: re.Match) -> str:
            if not placed.search(text[:m.start()]):
                return m.group(0)
            if kept is not None:
                kept.append(m.group(group))
            return ""
        return taken

    if placed.search(text):  # each phrase is taken out only after a placement by a thing: none, nothing to try
        for pattern in _RESTATED:
            text = block_moves.compiled(pattern + _END).sub(after_a_placement(None, ""), text)
        text = block_moves.compiled(_GAP_LEFT_OUT + _END).sub(after_a_placement(gaps, "gap"), text)
        text = block_moves.compiled(_BOARD_PART + _END).sub(after_a_placement(parts, "part"), text)
    if _LINED_WORDS.intersection(ws):
        text = block_moves.compiled(_LINED_UP.format(places=places)).sub(r"\g<p> ", text)
    return (ws, [], []) if text == original else (text.split(), [f"{g} between them" for g in gaps], parts)


def is_gap(words: str) -> bool:
    """Whether words set aside are a gap of a whole space or more ("one empty block space between them")."""
    return words.endswith(" between them") and block_moves.compiled(_GAP).fullmatch(words[:-len(" between them")]) is not None


_GOES_ON = frozenset({"then", "and", "next", "now", "after", "afterwards", "finally", "lastly", "also", "please", "thanks",
                      "thank", "ok", "okay", "do", "don't", "dont", "not"})
_AWAY = block_moves.compiled(r"^(?:about |approximately |roughly |around |maybe |some )?(?P<d>.+?) (?:away|apart|away from it|"
                             r"away from (?:the|a) [a-z]+(?: [a-z]+)?|off)$")


def trailing_phrase(ws: list[str], said_text: str, placement_words: tuple[str, ...],
                    is_verb: Callable[[str], bool]) -> tuple[list[str], list[str], list[str]]:
    """A last phrase after a comma that says more of how a placement before it is done ("move X left of Y, about a block
    away", "put X above Y, offset to the right by half a block"): the words without it, and what to say left out: a
    distance of more than one unit (as a distance), any other phrase as said (its reason by its words: an unknown word,
    a way of doing it). Nothing when the phrase has a verb (a command of its own) or no placement by a thing is before it."""
    if "," not in said_text:
        return ws, [], []
    tail = re.findall(r"[a-z0-9']+", said_text.lower().rsplit(",", 1)[1])
    if (not tail or len(tail) > 8 or len(tail) >= len(ws) or ws[-len(tail):] != tail or any(is_verb(w) for w in tail)
            or tail[0] in _GOES_ON):  # "..., then up one space": a command of its own
        return ws, [], []
    before = " ".join(ws[:-len(tail)])
    places = block_moves.placement_pattern(placement_words)
    if not block_moves.compiled(rf"\b(?:{places}) (?:the|a|an|it|them)\b").search(before):
        return ws, [], []
    phrase = re.sub(r"^(?:but|and|yet|though) ", "", " ".join(tail))
    away = _AWAY.match(phrase)
    if away and board_distances.is_distance(away.group("d")):
        return before.split(), [away.group("d")], []
    if away and board_distances.is_one_unit(away.group("d")):
        return before.split(), [], []
    return before.split(), [], [phrase]
