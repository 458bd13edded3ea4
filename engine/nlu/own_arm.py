"""The robot's own arm moved, as the users of a tabletop arm typed it (docs/language/aalborg.md): "move your
arm to take the grapes and lift it", "move your right arm over the apple", "reach down to the cup and clasp
it", "please move your right arm inward lower your arm and then grasp and pick up the banana".

A clause that moves the robot's arm, hand or gripper to a thing ("move your hand to X", "reach for X") is
the way to an action on that thing said after it, which the action does itself: the clause is dropped and
the thing named in the action ("move your hand to the knife and grab it": grab the knife). Said alone, it
is pointing at the thing (the arm goes towards it). A clause that moves the arm in a direction with no thing
("lower your arm", "move your right arm inward") is how to act: after a grasp, up or down moves what is
held ("... and grab it and move your hands to upwards": move it up); otherwise it is set aside and said."""

from __future__ import annotations

import re

BODY = frozenset({"arm", "arms", "hand", "hands", "gripper", "grippers", "fingers", "claw", "effector"})
_SIDE = r"(?:(?:right|left|other|robot|robotic|mechanical|end) )*"
_VERB = r"(?:move|bring|put|extend|stretch|swing|position|get|lower|raise|lift|slide|go)"
_TOWARD = (r"(?:(?:out|down|up|over|right|closer|all the way|slowly|carefully) )*"
           r"(?:to|towards|toward|over|above|near|next to|on top of|onto|at|by|up to|down to|over to|in front of|up)")
_THING = r"(?P<thing>(?:the|that|this|a|an|it)(?: [a-z0-9'-]+)*?)"
_BY_BODY = rf"^{_VERB}(?: (?:your|the|its|my))? {_SIDE}(?:{'|'.join(sorted(BODY))})(?: out)? {_TOWARD} {_THING}$"
_REACH = rf"^reach(?: (?:out|down|over|across))?(?: (?:to|for|towards|toward)) {_THING}$"
# "go to the strawberry and pick it up": an arm goes to a thing only with its hand, on the way to acting on it
_GOING = rf"^(?:go|move|come|head|get)(?: (?:over|down|up|right|straight))? (?:to|towards|toward|up to|near) {_THING}$"
_GOING_FIRST = re.compile(r"^(?:please |now |first |ok |okay )?(?:go|move|come|head|get) ")
_IN_A_DIRECTION = (rf"^(?P<verb>{_VERB})(?: (?:your|the))? {_SIDE}(?:{'|'.join(sorted(BODY))})"
                   r"(?: (?:to )?(?P<dir>up|upwards|down|downwards|inward|inwards|in|out|outward|left|right|forward|back))?"
                   r"(?= |$)")
# "move your arm to take the grapes": the arm moved for the action said after "to"
_FOR_AN_ACTION = rf"^{_VERB}(?: (?:your|the))? {_SIDE}(?:{'|'.join(sorted(BODY))}) (?:in order )?to (?P<action>.+)$"
_CLAUSE_BREAK = re.compile(r",| and then | then | and ")
_ACTS_ON = re.compile(r"^(?:grab|grasp|take|pick|get|catch|hold|lift|raise|clasp|grip|seize|collect|obtain|point|touch)\b")
_UP = {"up", "upwards", "raise", "lift"}
_DOWN = {"down", "downwards", "lower"}


def rewritten(text: str) -> tuple[str, tuple[str, ...]]:
    """The utterance with its own-arm clauses read (dropped, or said as pointing or a move of what is
    held), and the clauses set aside as how to act; the text as it was when it has none."""
    lowered = text.lower()
    if not any(word in BODY for word in re.findall(r"[a-z]+", lowered)) and "reach" not in lowered \
            and _GOING_FIRST.match(lowered) is None:
        return text, ()  # most utterances
    clauses = [c.strip() for c in _CLAUSE_BREAK.split(re.sub(r"[.!?]+$", "", lowered.strip())) if c.strip()]
    clauses = [re.sub(r"^(?:please|now|first|ok|okay) ", "", c) for c in clauses]
    out: list[str] = []
    aside: list[str] = []
    changed = False
    holding = False
    for i, clause in enumerate(clauses):
        later = clauses[i + 1:]
        toward = re.match(_BY_BODY, clause) or re.match(_REACH, clause) or _going_to_act_on_it(clause, later)
        if toward:
            changed = True
            thing = toward.group("thing")
            acted = next((j for j, c in enumerate(later) if _ACTS_ON.match(c)), None)
            if acted is None:
                out.append(f"point at {thing}")
            else:  # the action's own way there: "it" in it is the thing
                clauses[i + 1 + acted] = re.sub(r"\bit\b", thing, later[acted], count=1)
            continue
        purpose = re.match(_FOR_AN_ACTION, clause)
        if purpose and _ACTS_ON.match(purpose.group("action")):
            changed = True
            clause = purpose.group("action")
        moves = _moves_in_a_direction(clause)
        if moves and (out or later):
            changed = True
            for said, way in moves:
                if holding and way in _UP | _DOWN:
                    out.append("move it up" if way in _UP else "move it down")
                else:
                    aside.append(said)
            continue
        holding = holding or bool(_ACTS_ON.match(clause))
        out.append(clause)
    if not changed or not out:
        return text, ()
    return " and ".join(out), tuple(aside)


def _going_to_act_on_it(clause: str, later: list[str]) -> re.Match | None:
    """'go to the cup' said first, the next clause an action on it ("and grab it"): the way to the
    thing, as a reach is; said alone or before another thing's action it stays a move of its own (a
    room is no thing on the table: the house's words are judged on the utterance as said)."""
    going = re.match(_GOING, clause)
    if going is None or not later or not _ACTS_ON.match(later[0]) or re.search(r"\bit\b", later[0]) is None:
        return None
    return going


def _moves_in_a_direction(clause: str) -> list[tuple[str, str]]:
    """The clause as arm moves with no thing, each (its words, its way): "move your right arm inward lower
    your arm" -> [("move your right arm inward", "inward"), ("lower your arm", "lower")]; [] when it is not."""
    moves: list[tuple[str, str]] = []
    rest = clause
    while rest:
        m = re.match(_IN_A_DIRECTION, rest)
        if m is None:
            return []
        moves.append((m.group(0), m.group("dir") or m.group("verb")))
        rest = rest[m.end():].strip()
    return moves
