"""A placement's place said in another order or in other words than the grammar's `VERB X REL Y` (issue 27.3;
docs/language/blocks.md, shape 17), said again in that order before the words are parsed:

- the place first: "To the left of Y, place X.", "Under Y and to the left of Z, place X." (the second place then
  left out as any second place is: engine/nlu/block_moves.py `without_second_place`);
- the place as what X is to be: "move X to be below Y", "slide X so as to be left of Y";
- nearness as the place: "place X as close as possible to Y", "put X as close to Y as you can": next to Y;
- a slide into line: "then slide it up into line with Z": until it is in line with Z (the until-clause's shape).
"""

from __future__ import annotations

from typing import Callable

from engine.nlu import block_moves

_VERBS = "(?:" + "|".join(block_moves.PLACING_VERBS) + ")"
_NP = r"(?:(?:the|a|an) (?:[a-z0-9']+ ){0,3}?[a-z0-9']+|it|them)"
_WORDS = frozenset({"be", "close", "near", "closer", "line", "alignment", "its", "side", "by", "above", "below", "left",
                    "right", "under"})
_SIDE = r"(?:left|right|top|bottom|upper|lower|north|south|east|west)"
# "in the same column as Y, above": the side of Y said after its row or column is the place
_SIDE_AFTER = {"above": "above", "below": "below", "under": "below", "underneath": "below", "beneath": "below",
               "to the left": "to the left of", "to the right": "to the right of", "on the left": "to the left of",
               "on the right": "to the right of", "left": "left of", "right": "right of"}
# "start to form a line by placing X left of Y": what is done is the means
_PURPOSE = r"(?:start|begin|try|continue|go on|proceed)?(?: to)? ?(?:form|make|build|create|complete|continue|extend|start|begin|finish)"
# "so its aligned with Y", typed for "so it's": a result clause (not "so its left edge touches Y", a corner's shape)
_ITS = r"\bso (?P<that>that )?its (?=(?:aligned|lined|placed|positioned|sitting|directly|right|just|above|below|under|next|beside|touching|even|level|flush|in line|in the same|to the (?:left|right))\b)"


def as_said_in_order(ws: list[str], placement_words: tuple[str, ...], is_verb: Callable[[str], bool]) -> list[str]:
    """The words with a placement said in one of the module's shapes said as `VERB X REL Y`; the same words else."""
    if not ws or not (block_moves.PLACING_VERBS_SET.intersection(ws) or "by" in ws):
        return ws
    text = original = " ".join(ws)
    places = block_moves.placement_pattern(placement_words)
    if not is_verb(ws[0]):
        text = _place_first(text, places)
    if _WORDS.intersection(ws):
        text = block_moves.compiled(_ITS).sub(lambda m: f"so {m.group('that') or ''}it is ", text)
        # "aligned vertically with Y and horizontally with Z": the second alignment said in full, a second place
        text = block_moves.compiled(rf"\b(?P<a>aligned|lined up) (?P<w1>vertically|horizontally) with (?P<y>{_NP}) and "
                                    rf"(?P<w2>vertically|horizontally) with ").sub(
            r"\g<a> \g<w1> with \g<y> and aligned \g<w2> with ", text)
        text = block_moves.compiled(rf"\b(?P<v>{_VERBS}) (?P<np>{_NP}) (?:so as |in order )?to be (?P<d>{block_moves.DEGREE})"
                                    rf"(?=(?:{places}) )").sub(r"put \g<np> ", text)
        text = block_moves.compiled(rf"\b(?P<head>{_VERBS} {_NP}) as (?:close|near) as (?:possible|you can|it can go) to ").sub(
            r"\g<head> next to ", text)
        text = block_moves.compiled(rf"\b(?P<head>{_VERBS} {_NP}) as (?:close|near) to (?P<ref>{_NP}) as "
                                    rf"(?:possible|you can|it can go)\b").sub(r"\g<head> next to \g<ref>", text)
        text = block_moves.compiled(rf"\b(?P<head>{_VERBS} {_NP}(?: (?:up|down|left|right|forward|backward|north|south|"
                                    rf"east|west))?) (?:into|in) (?:line|alignment) with ").sub(
            r"\g<head> until it is in line with ", text)
        text = block_moves.compiled(rf"\b(?P<p>on|to|at) the (?P<s>{_SIDE}) side (?=(?:the|a|an|it)\b)").sub(
            r"\g<p> the \g<s> side of ", text)  # "on the left side the blue block": its "of" left out
        text = block_moves.compiled(rf"\b(?:in|into|to|on) the same (?:row|column) as (?P<ref>{_NP})(?: ,)? "
                                    rf"(?P<side>{'|'.join(_SIDE_AFTER)})(?= ,| and\b|$)").sub(
            lambda m: f"{_SIDE_AFTER[m.group('side')]} {m.group('ref')}", text)
        text = block_moves.compiled(rf"^{_PURPOSE}\b.*? by (?:placing|putting|moving|sliding|setting|positioning) "
                                    rf"(?P<np>{_NP}) (?=(?:{places}) )").sub(r"put \g<np> ", text)
    return ws if text == original else text.split()


def _place_first(text: str, places: str) -> str:
    """'to the left of Y , place X': 'place X to the left of Y' (the place, with a second joined by 'and')."""
    one = rf"(?:{block_moves.DEGREE})(?:{places}) {_NP}"
    m = block_moves.compiled(rf"^(?P<place>{one}(?: and {one})?) ,? ?(?P<v>{_VERBS}) (?P<np>{_NP})$").match(text)
    return f"{m.group('v')} {m.group('np')} {m.group('place')}" if m else text
