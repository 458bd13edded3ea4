"""A placement's place said in another order or in other words than the grammar's `VERB X REL Y` (issue 27.3;
docs/language/blocks.md, shape 17), said again in that order before the words are parsed:

- the place first: "To the left of Y, place X.", "Under Y and to the left of Z, place X." (the second place then
  left out as any second place is: engine/nlu/block_moves.py `without_second_place`);
- the place as what X is to be: "move X to be below Y", "slide X so as to be left of Y";
- nearness as the place: "place X as close as possible to Y", "put X as close to Y as you can": next to Y;
- a slide into line: "then slide it up into line with Z": until it is in line with Z (the until-clause's shape).
"""

from __future__ import annotations

import re
from typing import Callable, NamedTuple

from engine.nlu import block_moves

_VERBS = "(?:" + "|".join(block_moves.PLACING_VERBS) + ")"
_NP = r"(?:(?:the|a|an) (?:[a-z0-9']+ ){0,3}?[a-z0-9']+|it|them)"
# a side of a thing said as its own: "Y's left", "on its left side" after "next to Y", "the bottom of Y" touched
_SIDE_OF = {"left": "to the left of", "right": "to the right of", "top": "above", "upper": "above", "bottom": "below",
            "lower": "below", "north": "north of", "south": "south of", "east": "east of", "west": "west of"}
# "so that Y is directly under it": X is put on the other side of Y
_CONVERSE = {"under": "above", "below": "above", "beneath": "above", "underneath": "above", "above": "below",
             "over": "below", "on top of": "below", "to the left of": "to the right of", "left of": "right of",
             "to the right of": "to the left of", "right of": "left of", "next to": "next to", "beside": "beside",
             "north of": "south of", "south of": "north of", "east of": "west of", "west of": "east of",
             "in front of": "behind", "behind": "in front of"}
_SIDE = r"(?:left|right|top|bottom|upper|lower|north|south|east|west)"
_SIDE_WORDS = frozenset({"left", "right", "top", "bottom", "upper", "lower", "north", "south", "east", "west"})
# "in the same column as Y, above": the side of Y said after its row or column is the place
_SIDE_AFTER = {"above": "above", "below": "below", "under": "below", "underneath": "below", "beneath": "below",
               "to the left": "to the left of", "to the right": "to the right of", "on the left": "to the left of",
               "on the right": "to the right of", "left": "left of", "right": "right of"}
# "start to form a line by placing X left of Y": what is done is the means
_PURPOSE = r"(?:start|begin|try|continue|go on|proceed)?(?: to)? ?(?:form|make|build|create|complete|continue|extend|start|begin|finish)"
# "so its aligned with Y", typed for "so it's": a result clause (not "so its left edge touches Y", a corner's shape)
_ITS = r"\bso (?P<that>that )?its (?=(?:aligned|lined|placed|positioned|sitting|directly|right|just|above|below|under|next|beside|touching|even|level|flush|in line|in the same|to the (?:left|right))\b)"


class _Rule(NamedTuple):
    """One rewrite: tried only when the words hold one of `needs`; its pattern built with the placement phrases."""
    needs: frozenset[str]
    pattern: Callable[[str], str]
    said: str | Callable[[re.Match], str]


_D = block_moves.DEGREE
_RULES = (
    _Rule(frozenset({"its"}), lambda places: _ITS, lambda m: f"so {m.group('that') or ''}it is "),
    # "aligned vertically with Y and horizontally with Z": the second alignment said in full, a second place
    _Rule(frozenset({"vertically", "horizontally"}),
          lambda places: rf"\b(?P<a>aligned|lined up) (?P<w1>vertically|horizontally) with (?P<y>{_NP}) and "
                         rf"(?P<w2>vertically|horizontally) with ", r"\g<a> \g<w1> with \g<y> and aligned \g<w2> with "),
    _Rule(frozenset({"be"}), lambda places: rf"\b(?P<v>{_VERBS}) (?P<np>{_NP}) (?:so as |in order )?to be (?P<d>{_D})"
                                            rf"(?=(?:{places}) )", r"put \g<np> "),
    _Rule(frozenset({"close", "near"}),
          lambda places: rf"\b(?P<head>{_VERBS} {_NP}) as (?:close|near) as (?:possible|you can|it can go) to ",
          r"\g<head> next to "),
    _Rule(frozenset({"close", "near"}), lambda places: rf"\b(?P<head>{_VERBS} {_NP}) as (?:close|near) to (?P<ref>{_NP}) as "
                                                       rf"(?:possible|you can|it can go)\b", r"\g<head> next to \g<ref>"),
    _Rule(frozenset({"line", "alignment"}),
          lambda places: rf"\b(?P<head>{_VERBS} {_NP}(?: (?:up|down|left|right|forward|backward|north|south|east|west))?)"
                         rf" (?:into|in) (?:line|alignment) with ", r"\g<head> until it is in line with "),
    _Rule(frozenset({"so"}), lambda places: rf"\b(?P<v>{_VERBS}) (?P<x>{_NP}) so (?:that )?(?P<y>{_NP}) is (?:{_D})"
                                            rf"(?P<rel>{'|'.join(_CONVERSE)}) (?:it|them)$",
          lambda m: f"put {m.group('x')} {_CONVERSE[m.group('rel')]} {m.group('y')}"),
    _Rule(frozenset({"straight"}), lambda places: rf"\b(?P<v>{_VERBS}) (?P<x>{_NP}) straight (?=up|down|left|right|north|"
                                                  rf"south|east|west|(?:{places}) )", r"\g<v> \g<x> "),
    _Rule(frozenset({"up", "down"}), lambda places: rf"\b(?P<v>{_VERBS}) (?P<x>{_NP}) (?:up|down) (?=(?:above|below|under|"
                                                    rf"beneath|underneath) (?:the|a|an)\b)", r"\g<v> \g<x> "),
    _Rule(frozenset({"lined", "aligned", "line", "level", "even"}),
          lambda places: rf"\b(?:lined up|aligned|in line|level|even) with and (?=(?:{_D})(?:{places}) )", ""),
    _Rule(frozenset({"and", "then"}), lambda places: rf"\b(?P<j>and|then|and then) (?P<v>put|place|set|move|slide) "
                                                     rf"(?=(?:{_D})(?:{places}) (?:the|a|an)\b)", r"\g<j> \g<v> it "),
    _Rule(frozenset({"such"}), lambda places: rf"\b(?P<v>{_VERBS}) (?P<x>{_NP}) such that ", r"\g<v> \g<x> so that "),
    _Rule(frozenset({"over", "across", "back"}),
          lambda places: rf"\b(?P<v>{_VERBS}) (?P<x>{_NP}) (?:over|across|back) (?=to the (?:{_SIDE})\b)", r"\g<v> \g<x> "),
    _Rule(_SIDE_WORDS, lambda places: rf"\b(?:on|to|at) (?P<y>{_NP}) ?'s (?P<s>{_SIDE})(?: (?:side|hand side))?"
                                                 rf"(?=$| ,| and\b| then\b)",
          lambda m: f"{_SIDE_OF[m.group('s')]} {m.group('y')}"),  # "on the blue block's left"
    _Rule(frozenset({"next"}), lambda places: rf"\bnext to (?P<y>{_NP}) on (?:its|the|their) (?P<s>{_SIDE})"
                                              rf"(?: (?:side|hand side))?(?=$| ,| and\b| then\b)",
          lambda m: f"{_SIDE_OF[m.group('s')]} {m.group('y')}"),
    _Rule(frozenset({"touching", "touches", "against", "meets", "meeting"}),
          lambda places: rf"\bso (?:that )?it (?:is )?(?:touching|touches|against|next to|meets|meeting) (?:the )?"
                         rf"(?P<s>{_SIDE})(?: (?:side|edge|end|part))? of ",
          lambda m: f"so that it is {_SIDE_OF[m.group('s')]} "),  # "so that it is touching the bottom of Y"
    _Rule(frozenset({"side"}), lambda places: rf"\b(?P<p>on|to|at) the (?P<s>{_SIDE}) side (?=(?:the|a|an|it)\b)",
          r"\g<p> the \g<s> side of "),  # "on the left side the blue block": its "of" left out
    _Rule(frozenset({"row", "column"}), lambda places: rf"\b(?:in|into|to|on) the same (?:row|column) as (?P<ref>{_NP})"
                                                       rf"(?: ,)? (?P<side>{'|'.join(_SIDE_AFTER)})(?= ,| and\b|$)",
          lambda m: f"{_SIDE_AFTER[m.group('side')]} {m.group('ref')}"),  # "in the same column as Y, above"
    _Rule(frozenset({"by"}), lambda places: rf"^{_PURPOSE}\b.*? by (?:placing|putting|moving|sliding|setting|positioning) "
                                            rf"(?P<np>{_NP}) (?=(?:{places}) )", r"put \g<np> "),
)


def as_said_in_order(ws: list[str], placement_words: tuple[str, ...], is_verb: Callable[[str], bool]) -> list[str]:
    """The words with a placement said in one of the module's shapes said as `VERB X REL Y`; the same words else."""
    if not ws or not (block_moves.PLACING_VERBS_SET.intersection(ws) or "by" in ws):
        return ws
    text = original = " ".join(ws)
    places = block_moves.placement_pattern(placement_words)
    if not is_verb(ws[0]):
        text = _place_first(text, places)
    said = set(ws)
    for rule in _RULES:
        if rule.needs & said:
            text = block_moves.compiled(rule.pattern(places)).sub(rule.said, text)
    return ws if text == original else text.split()


def _place_first(text: str, places: str) -> str:
    """'to the left of Y , place X': 'place X to the left of Y' (the place, with a second joined by 'and')."""
    one = rf"(?:{block_moves.DEGREE})(?:{places}) {_NP}"
    m = block_moves.compiled(rf"^(?P<place>{one}(?: and {one})?) ,? ?(?P<v>{_VERBS}) (?P<np>{_NP})$").match(text)
    return f"{m.group('v')} {m.group('np')} {m.group('place')}" if m else text
