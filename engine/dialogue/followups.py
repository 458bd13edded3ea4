"""Follow-ups: what a person says next to go on from the robot's last move.

After "Grab the cup." "Move it up.", a person says "Higher.", "Now to the left." (a new
direction for the same object: `redirect`), "More.", "A bit further." (the same move once more,
with the degree said: `repeat`), or, after a command went wrong, "Actually, the cup." (a
correction, like "No, the cup."). Each is resolved here to the full command it stands for, on
the object last moved, and the language decider records it as `follow_up_resolved` before it
acts on that command as if it had been said in full ("Move it higher.", "Move it up a bit.").

"Again." stays the goal manager's `doAgain` (any last goal, not only a move); after a follow-up
it repeats the follow-up's command, which is the speaker's last goal.
"""

from __future__ import annotations

from typing import NamedTuple

import msgspec

from engine import world
from engine.settings import Settings
from schemas import events
from schemas.directions import DEGREES, split_degree
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

FURTHER = "moveFurther"  # the lexicon's "more", "further", "farther": the last move once more
DIRECTED = ("moveObject", "look")  # the actions a follow-up goes on with: the last argument is the direction
TAKES_DEGREE = ("moveObject",)  # as the parser writes degrees (engine/nlu/parser.py, `_with_degree`)
CORRECTION_MARKERS = ("actually",)
DIRECTION_CORRECTIONS = (("no",), ("actually",), ("sorry",), ("i", "meant"), ("i", "mean"), ("i", "said"))
COMMAND_CORRECTIONS = (("no",), ("nope",), ("not", "that"))  # "Actually, the cup.": the marker the parser drops makes it a correction
LEARNING_GOALS = ("startActionLearning", "endActionLearning")
STOP = "stopActing"
NOTHING_MOVED = "I cannot go on: the last thing you asked me was not a move in a direction."


class FollowUp(NamedTuple):
    """A follow-up resolved: what to record, and the semantics to act on (None: said `reason`)."""

    way: str  # events.FollowUpWay
    semantics: Term | None
    follows: int = 0
    reason: str = ""

    def event(self, seq: int) -> events.FollowUpResolved:
        return events.FollowUpResolved(cause=seq, way=self.way, command=self.semantics,
                                       follows=self.follows, reason=self.reason)


class Move(NamedTuple):
    """The speaker's last goal when it was a directed move: moveObject(self,object_0,up_a_bit)."""

    goal_id: int
    name: str
    args: tuple[Term, ...]  # the arguments before the direction
    direction: str


def resolve(semantics: Term, text: str, settings: Settings, state, speaker: str, refs) -> FollowUp | None:
    """The follow-up an utterance (its parse and its text) is, or None when it is not one.
    `refs`: the discourse memory. A question the robot asked is answered first: nothing is a
    follow-up while one is pending."""
    if refs.pending is not None or not isinstance(semantics, Predicate) or semantics.arity != 3:
        return None
    content = semantics.args[2]
    if semantics.name == "INSTRUCT" and isinstance(content, Constant) and content.name == FURTHER:
        return _repeat(state, speaker, _degree_of(_words(text, settings.robot_name)))
    if semantics.name != "REPLY":
        return None  # most utterances, a command: their words are not read again
    if isinstance(content, Constant) and content.name in _directions():
        words = _words(text, settings.robot_name)
        follow = _redirect(state, settings.robot, speaker, refs, content.name, _degree_of(words))
        # "No, lower.", "I meant left.": the last move corrected (while teaching, its step is taken back)
        return follow._replace(way="correction") if _corrects_a_direction(words) else follow
    if content == Constant(OTHER_WAY):  # "No, the other way.", "The other side.": the last move turned round
        return _turned_round(state, speaker)
    if isinstance(conjuncts(content)[0], Variable) and _said_as_correction(_words(text, settings.robot_name)):
        return FollowUp("correction", as_correction(semantics))
    return None


# "The other way", "the other side", "the opposite direction": the direction opposite the last move's.
WAYS = ("way", "side", "direction")
OPPOSITE = {"left": "right", "right": "left", "forward": "backward", "backward": "forward", "up": "down",
            "down": "up", "your_left": "your_right", "your_right": "your_left"}


OTHER_WAY = "otherWay"
_WAY_OPENERS = frozenset({"no", "nope", "nah", "sorry", "oops", "wrong", "way", "not", "that", "i", "meant", "mean",
                          "said", "go", "move", "it", "look", "turn", "in", "to", "towards", "on"})
_WAY_CLOSERS = frozenset({"please", "instead", "then", "now", "rather"})


def other_way(state, parsed, text: str, speaker: str, robot_name: str):
    """The parse of "No, the other way.", "Wrong way, the other direction.", "The opposite side,
    please." (the grammar reads 'way' and 'side' as things, or not at all), as REPLY(otherWay);
    None for any other words, while the robot waits for an answer, or when the speaker's last goal
    was no move in a direction."""
    low = text.lower()
    if "other" not in low and "opposite" not in low:  # most utterances: their words are not read again
        return None
    words = _words(text, robot_name)
    try:
        at = next(i for i, w in enumerate(words) if w in ("other", "opposite"))
    except StopIteration:
        return None
    before, after = words[:at], [w for w in words[at + 1:] if w not in _WAY_CLOSERS and w not in (".", "!")]
    if before[-1:] == ["the"]:
        before = before[:-1]
    if len(after) != 1 or after[0] not in WAYS or any(w not in _WAY_OPENERS | set(WAYS) for w in before):
        return None
    if state.language.refs.pending is not None or last_move(state, speaker) is None:
        return None  # a question of the robot's is answered first
    reply = Predicate("REPLY", (Constant(speaker), Constant("self"), Constant(OTHER_WAY)))
    return msgspec.structs.replace(parsed, ok=True, semantics=reply, parts=[], error="", unknown_words=[],
                                   ignored_words=[], inferred_verbs=[], understood="")


def _turned_round(state, speaker: str) -> FollowUp:
    """The last move again the opposite way, as a correction (its degree kept)."""
    last = last_move(state, speaker)  # there is one (`other_way`)
    base = split_degree(last.direction)[0]
    if base not in OPPOSITE:
        return FollowUp("correction", None, reason=NOTHING_MOVED)
    direction = OPPOSITE[base] + last.direction[len(base):]  # "left_a_bit" -> "right_a_bit"
    return FollowUp("correction", _command(speaker, last.name, last.args, direction), last.goal_id)


def as_correction(reply: Predicate) -> Predicate:
    """REPLY(s,self,X ∧ cup(X) ∧ definite(X)) -> REPLY(s,self,correction(X) ∧ cup(X) ∧ definite(X))."""
    core, *said = conjuncts(reply.args[2])
    return Predicate(reply.name, reply.args[:2] + (conj([Predicate("correction", (core,)), *said]),))


def corrects_a_command(semantics: Term, text: str, robot_name: str) -> bool:
    """'No, pick up the knife.': an instruction said as a correction of the last one."""
    if not (isinstance(semantics, Predicate) and semantics.name == "INSTRUCT") or "no" not in text.lower():
        return False  # most commands: their words are not read again
    if semantics.arity == 3 and semantics.args[2] == Constant(STOP):
        return False  # "No, stop.": stopped once, by the stop itself
    words = _words(text, robot_name)
    return any(words[: len(opening)] == list(opening) for opening in COMMAND_CORRECTIONS)


def _corrects_a_direction(words: list[str]) -> bool:
    return any(words[: len(opening)] == list(opening) for opening in DIRECTION_CORRECTIONS)


def _said_as_correction(words: list[str]) -> bool:
    return bool(words) and words[0] in CORRECTION_MARKERS


def _words(text: str, robot_name: str) -> list[str]:
    """The utterance's words as the parser reads them, without commas and the robot's name."""
    from engine.nlu import lexicon, utterances  # the parser's data, for deciding only

    return [w for w in utterances.words(text, lexicon.load()) if w not in (",", robot_name.lower())]


def _degree_of(words: list[str]) -> str:
    """The degree said with the follow-up ("a bit more": a_bit), which the parser set aside."""
    from engine.nlu import lexicon, utterances

    return utterances.degree_of(words, lexicon.load()) or ""


def _repeat(state, speaker: str, degree: str) -> FollowUp:
    """'More.', 'A bit further.': the last move again, in its direction; a degree said replaces its own."""
    last = last_move(state, speaker)
    if last is None:
        return FollowUp("repeat", None, reason=NOTHING_MOVED)
    base, _ = split_degree(last.direction)
    direction = _with_degree(last.name, base, degree) if degree else last.direction
    return FollowUp("repeat", _command(speaker, last.name, last.args, direction), last.goal_id)


def _redirect(state, robot: str, speaker: str, refs, direction: str, degree: str) -> FollowUp:
    """'Higher.', 'Now to the left.': the last move's object (else the one held) moved that way."""
    last = last_move(state, speaker)
    if last is not None:
        return FollowUp("redirect", _command(speaker, last.name, last.args, _with_degree(last.name, direction, degree)),
                        last.goal_id)
    held = _held_reference(state, robot, refs)
    if held is None:
        return FollowUp("redirect", None, reason=NOTHING_MOVED)
    move = DIRECTED[0]
    return FollowUp("redirect", _command(speaker, move, (Constant(robot), Constant(held)),
                                         _with_degree(move, direction, degree)))


def last_move(state, speaker: str) -> Move | None:
    """The speaker's last goal for the robot, when it was a move in a direction (moveObject, look)."""
    goal_id, term = _last_goal(state, speaker)
    if not isinstance(term, Predicate) or term.name not in DIRECTED or term.arity < 2:
        return None
    direction = term.args[-1]
    if not isinstance(direction, Constant) or split_degree(direction.name)[0] not in _directions():
        return None
    return Move(goal_id, term.name, term.args[:-1], direction.name)


def _last_goal(state, speaker: str) -> tuple[int, Term | None]:
    """(goal id, goal) of the speaker's last goal, not a teaching goal nor an announced action of theirs."""
    records = state.goals.records
    for record in sorted(records.values(), key=lambda r: r.goal_id, reverse=True):
        if record.by == speaker and record.announce != "now" and not _learning_goal(record.goal):
            return record.goal_id, record.goal
    return 0, None


def _learning_goal(goal: Term) -> bool:
    return isinstance(goal, Predicate) and goal.name in LEARNING_GOALS


def _held_reference(state, robot: str, refs) -> str | None:
    """The reference id of the one object the robot (`robot`, its id) holds, if one names it."""
    held = world.held_by(state.world, robot)
    if len(held) != 1:
        return None
    return next((e.ref_id for e in refs.entities if e.percept == held[0]), None)


def _with_degree(action: str, direction: str, degree: str) -> str:
    return f"{direction}_{degree}" if degree in DEGREES and action in TAKES_DEGREE else direction


def _directions() -> tuple[str, ...]:
    from engine.nlu import lexicon  # the parser's data, for deciding only

    return lexicon.load().settings.degree_directions


def _command(speaker: str, name: str, args: tuple[Term, ...], direction: str) -> Predicate:
    return Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Predicate(name, args + (Constant(direction),))))
