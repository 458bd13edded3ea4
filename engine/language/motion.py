"""The robot's own motion, as people ask for it: moving itself ("go to the end of the hall",
"move forward four feet", "back up"), which an arm fixed to the table cannot do and says so in
one sentence; turning toward a side, which is its `look` (a turn by so many degrees is a look
that way, the measure left out and said: its gaze turns a fixed way); the robot's own side
("to your right"), which is its right for a look or a move of what it holds and the person's
left for a placement; and what a fragment said with nothing to go on with is asked back."""

from __future__ import annotations

import re

from engine import world
from engine.language import acts, proposals
from schemas.directions import split_degree
from schemas.references import Pending
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

MOVE_SELF = "moveSelf"  # the lexicon's verbs of moving oneself (no action of any world's)
GOING = frozenset({"go", "come", "walk", "drive", "head", "move", "turn", "back"})  # they open a command of moving oneself
LOOK = "look"
MOVE = "moveObject"
OWN_SIDES = {"your_left": "left", "your_right": "right"}  # the robot's own side -> its side as its moves take it
FACING = {"left": "right", "right": "left"}  # a side as the person facing the robot sees it
DISTANCES = frozenset({"foot", "feet", "step", "steps", "meter", "meters", "metre", "metres", "yard", "yards", "mile",
                       "miles", "pace", "paces"})  # units of a way gone, not of a turn


TURNING = frozenset({"turn", "face", "pivot", "rotate", "spin", "look", "orient", "straighten"})  # a turn of its own
_COMPASS_WORD = re.compile(r"(north|south|east|west)", re.IGNORECASE)
_COMPASS = re.compile(r"\b(north|south)[- ]?(east|west)\b|\b(north|south|east|west)\b")
_WORDS = re.compile(r"[a-z]+(?:-[a-z]+)?")
AROUND = "around"  # the lexicon's moveSelf(a,around): turning itself round ("turn around")


def cannot_move_itself(semantics: Term | None = None) -> str:
    """Why a move of its own is refused; a turn round says which way its gaze can turn instead."""
    core = acts.core(semantics) if semantics is not None else None
    if core is not None and core.arity == 2 and str(core.args[1]) == AROUND:
        return ("I cannot turn around: I am an arm fixed to the table; I can look left, right, up, down "
                "or straight ahead.")
    return "I cannot move myself: I am an arm fixed to the table."


def compass_point(text: str) -> str | None:
    """The compass point a turn of the robot's is asked toward ("turn ten degrees south", "face west",
    "pivot northeast <pause>", "turn to the north east"), or None: an arm at a table has no compass,
    and which way north is it cannot tell. A turn is said by a verb of turning or facing, never of
    going ("go north" is a move of its own, refused as one)."""
    if _COMPASS_WORD.search(text) is None:
        return None
    ws = _WORDS.findall(text.lower())
    if not any(w in TURNING for w in ws) or any(w in GOING - {"turn"} for w in ws):
        return None
    found = _COMPASS.search(" ".join(ws))
    return found.group(0).replace("-", " ") if found else None


def no_compass(point: str) -> str:
    return (f"I cannot tell which way {point} is from this table: I can look left, right, up, down "
            f"or straight ahead.")


def turned_by(verb_phrase: str, measures: list[str]) -> str:
    """A look said with a measure ("turn forty five degrees to the right"): done, the measure left out."""
    quoted = ", ".join(f"'{m}'" for m in measures)
    return (f"I will {verb_phrase}, leaving out {quoted}: I turn my gaze a fixed way, straight ahead, left, right, "
            f"up or down, not by a measure.")


def no_further(direction: str) -> str:
    side = _side_words(direction)
    return f"I cannot turn further {side}: I am looking {side} already, and my gaze turns only a fixed way."


def nothing_to_go_on(direction: str | None) -> str:
    """A fragment ("and down", "twenty degrees") with no move of the robot's before it."""
    if direction is None:
        return "There is no move of mine to go on with: which way should I look?"
    return f"There is no move of mine to go on with: should I look {_side_words(direction)}?"


def moves_itself(semantics: Term, measures: list[str]) -> bool:
    """A move of the robot itself: a verb of going, or "move" with a way gone and no object ("move
    twenty feet", where "move" alone would ask "Move what?")."""
    core = acts.core(semantics)
    if core is not None and core.name == MOVE_SELF:
        return True
    if acts.core_name(semantics) != MOVE or (core is not None and core.arity > 1):
        return False
    return any(m.split()[-1] in DISTANCES for m in measures)


def in_own_frame(state, robot: str, semantics: Term, entity) -> Term:
    """The robot's own side ("your_right") as the action takes it: its right for a look and for
    a move of what it holds, the person's left for a move that is a placement (an object it
    does not hold). `entity`: a reference id -> the object id it is bound to."""
    if not isinstance(semantics, Predicate) or semantics.name != "INSTRUCT" or semantics.arity != 3:
        return semantics
    core, *said = conjuncts(semantics.args[2])
    if not isinstance(core, Predicate) or not core.args:
        return semantics
    side = core.args[-1]
    if not isinstance(side, Constant):
        return semantics
    base, _ = split_degree(side.name)
    own = OWN_SIDES.get(base)
    if own is None:
        return semantics
    placed = core.name == MOVE and core.arity >= 3 and not _held(state, robot, entity(str(core.args[1])))
    taken = FACING[own] if placed else own
    core = Predicate(core.name, core.args[:-1] + (Constant(taken + side.name[len(base):]),))
    return Predicate(semantics.name, semantics.args[:2] + (conj([core, *said]),))


def _held(state, robot: str, obj: str) -> bool:
    return obj in world.held_by(state.world, robot)


def measured_look(semantics: Term, measures: list[str]) -> bool:
    """A look said with a measure of a turn ("forty five degrees"): done without the measure."""
    return acts.core_name(semantics) == LOOK and bool(measures)


def which_way_to_look(speaker: str) -> Pending:
    """"Which way should I look?" pending: a side answers it (a direction asked for)."""
    asked = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Predicate(LOOK, (Constant("self"), Variable("D9")))))
    return Pending(asked, speaker, "D9", (acts.DIRECTION,), ())


def look_that_way(speaker: str, direction: str) -> Predicate:
    """A look `direction`, as `speaker` would have asked for it."""
    return Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Predicate(LOOK, (Constant("self"), Constant(direction)))))


def _side_words(direction: str) -> str:
    base = split_degree(direction)[0]
    base = OWN_SIDES.get(base, base)
    return {"forward": "straight ahead", "backward": "back"}.get(base, base)


def measures_said(words) -> list[str]:
    """The measures among the words set aside ("ninety degrees", "another five feet")."""
    from engine.nlu import utterances  # the parser's data, for deciding only
    from engine.nlu.lexicon import load

    return [w for w in words if utterances.without_measures(w.split(), load())[1] == [w]]


def ask_instead(turn, refs, said: Term, measures: list[str]) -> bool:
    """A fragment with no move of the robot's to go on with: a side said ("and down") is asked
    back as a look that way, a measure alone ("twenty degrees") as which way to look; "more"
    alone is left to the follow-up's own reason. True when it asked."""
    direction = _said_direction(said)
    if direction is None and not measures:
        return False
    question, reason = nothing_to_go_on(direction), "no move to go on with"
    if direction is None:
        proposals.ask(turn, refs, which_way_to_look(turn.speaker), question, reason)
    else:  # "yes" looks that way
        proposals.ask_to_do(turn, refs, (look_that_way(turn.speaker, direction),), question, reason)
    return True


def _said_direction(said: Term) -> str | None:
    """The side a fragment said ("and down": down), or None (a measure or "more" alone)."""
    if acts.is_reply(said) and isinstance(said.args[2], Constant):
        return said.args[2].name
    return None


def turned_already(turn, refs, follow) -> bool:
    """'A bit more.', 'Another fifteen degrees to your right.' after a look that way: the gaze
    turns a fixed way and is there already, so it cannot go further; said in one sentence. True
    when it said so."""
    from engine.dialogue import followups

    core = acts.core(in_own_frame(turn.state, turn.settings.robot, follow.semantics, lambda value: value))
    last = followups.last_move(turn.state, turn.speaker)
    if core is None or core.name != LOOK or last is None or last.name != LOOK or follow.way not in ("repeat", "redirect"):
        return False
    if split_degree(str(core.args[-1]))[0] != split_degree(last.direction)[0]:
        return False
    turn.record(refs, turn.nlu.Resolution("failed", reason="the gaze turns a fixed way"))
    turn.say(no_further(last.direction))
    return True


MAX_PREFIX_TRIES = 8  # the longest beginnings of an unparsed utterance tried as a move of the robot's own ...
PREFIX_WORDS = 36  # ... and the words they parse in all (every beginning of nine words): a long one, fewer


def moves_itself_in_part(text: str, speaker: str, robot_name: str, agents: tuple[tuple[str, str], ...]) -> bool:
    """An utterance that did not parse but begins with a move of the robot's own ("go through door
    on right"): whatever else it says, the move is what is refused. Only tried when it opens with
    a phrase of going ("keep going", not "keep in mind"), and on its longest beginnings only (a
    bound on the work: each is a parse, of at most PREFIX_WORDS words in all, so a long
    instruction costs a few parses, not one per word)."""
    from engine.nlu import parse, utterances
    from engine.nlu.lexicon import load

    lexicon = load()
    ws = utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name)
    if not opens_with_going(ws, lexicon):  # "keep going", not "keep in mind"
        return False
    parsed_words = 0
    for n in range(len(ws) - 1, max(0, len(ws) - 1 - MAX_PREFIX_TRIES), -1):
        parsed_words += n
        if parsed_words > PREFIX_WORDS and n < len(ws) - 1:  # the longest beginning is always tried
            break
        said = parse(" ".join(ws[:n]), speaker, robot_name, agents)
        if said.ok and not said.parts and moves_itself(said.semantics, said.ignored_words):
            return True
    return False


def opens_with_going(ws: list[str], lexicon) -> bool:
    """Whether the words open with one of the lexicon's phrases of moving oneself ("go", "back up")."""
    return going_said(ws, lexicon) > 0


def going_said(ws: list[str], lexicon) -> int:
    """How many first words are the longest of the lexicon's phrases of moving oneself; 0 for none."""
    return max((len(p) for p in _going_phrases(lexicon) if tuple(ws[:len(p)]) == p), default=0)


_GOING_PHRASES: dict[int, tuple[tuple[str, ...], ...]] = {}


def _going_phrases(lexicon) -> tuple[tuple[str, ...], ...]:
    """The words of the lexicon's phrases of moving oneself ("go", "back up", "keep going")."""
    found = _GOING_PHRASES.get(id(lexicon))
    if found is None:
        found = tuple(tuple(key.split("_")) for key, tokens in sorted(lexicon.entries.items())
                      if any(MOVE_SELF in str(t.semantics()) for t in tokens))
        _GOING_PHRASES.clear()
        _GOING_PHRASES[id(lexicon)] = found
    return found
