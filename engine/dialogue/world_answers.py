"""Statements and questions about the world, checked against what the robot believes (issue 27.3).

A person's statement ("the spoon is next to the cup", "the cup is red", "you are holding the
cup") is agreed with or corrected from what the robot sees; what it cannot see for itself ("the
cup is clean") is taken as a belief, and it says so. Yes/no questions ask the same claims;
wh-questions ask what is where, and how many. Relations are judged by the models a placement
uses (`engine.goals.placing.holds`), left and right from the asker's side.

The claims, as the parser writes them (after resolution, ids for references):
related(<relation>,X,Y), hasProperty(X,<word>), holding(<agent>,X).
"""

from __future__ import annotations

from typing import NamedTuple

from engine.dialogue import ownership, table_parts
from engine import world
from engine.goals import hands, placing
from engine.wording import generate
from engine.wording.said import say
from schemas.commands import Command
from schemas.terms import Predicate, Term

SIZE_WORDS = {"big": 1, "large": 1, "huge": 1, "bigger": 1, "biggest": 1, "larger": 1, "largest": 1,
              "small": -1, "little": -1, "tiny": -1, "smaller": -1, "smallest": -1}
TALL_WORDS = {"tall": 1, "taller": 1, "tallest": 1, "high": 1, "short": -1, "low": -1, "flat": -1}
IN_HAND = "in_hand"
ABOVE, BELOW = "above", "below"
RELATION_WORDS = {IN_HAND: "in the hand of", ABOVE: "above", BELOW: "below", placing.ON: "on",
                  placing.NEXT_TO: "next to", placing.LEFT_OF: "to the left of", placing.RIGHT_OF: "to the right of",
                  placing.IN_FRONT_OF: "in front of", placing.BEHIND: "behind"}
SAID_INSTEAD = tuple(RELATION_WORDS)  # what is said to hold instead: the sides, not the diagonals they make
RELATION_WORDS |= {d: placing.spoken(d) for d in placing.DIAGONALS}  # "southeast of": asked and judged
SIDED = (placing.LEFT_OF, placing.RIGHT_OF, placing.IN_FRONT_OF, placing.BEHIND, *placing.DIAGONALS)


class Judgement(NamedTuple):
    """A claim judged: True/False by what the robot sees, None when it cannot see it."""

    holds: bool | None
    said: str  # the claim in words: "the cup is on the plate"
    instead: str = ""  # when it does not hold: what the robot sees instead


def judge(view, claim: Term) -> Judgement | None:
    """The claim judged against the world; None for a claim of a form not known."""
    if not isinstance(claim, Predicate):
        return None
    args = [str(a) for a in claim.args]
    if claim.name == "related" and len(args) == 3:
        return _related(view, *args)
    if claim.name == "hasProperty" and len(args) == 2:
        return _property(view, args[0], args[1])
    if claim.name == "holding" and len(args) == 2:
        return _holding(view, args[0], args[1])
    if claim.name == NEGATED and len(args) == 1:
        return _negated(view, claim.args[0])
    if ownership.is_ownership(claim):
        return ownership.judged(view, claim)
    if claim.name == HELD and len(args) == 2:
        return _held(view, args[0], args[1])
    if claim.name == table_parts.TABLE_PART and len(args) == 2:
        return table_parts.judged(view, args[0], args[1])
    if claim.name == "than" and len(args) == 3:
        return _compared(view, *args)
    if claim.name == SEEN and len(args) == 1:
        return _there(view, args[0])
    if len(args) == 1 and claim.name not in NOT_KINDS:
        return _kind(view, args[0], claim.name)
    return None


NEGATED = "negated"
SEEN = "seen"  # "on the table", "here", "in sight": that it is there (lexicon.toml)


def _there(view, value: str) -> Judgement | None:
    """'Is the cup on the table?', 'the knife is here': every thing the robot sees is on the table,
    in its hand, or in the person's; where it is, said."""
    oid = view.entity(value)
    if oid is None:
        return None
    holder = view.holder(oid)
    if holder is not None:
        who, be = _subject(view, holder)
        return Judgement(False, f"{view.name(value)} is on the table", f"{who} {be} holding it")
    return Judgement(True, f"{view.name(value)} is {where_words(view, oid)}")
# Unary marks of a reference that say nothing of what kind of thing it is.
NOT_KINDS = frozenset({"plural", "seen", "definite", "indefinite", "inFocus", "activated", "familiar", "every", "other"})
VAGUE_KINDS = frozenset({"object", "thing", "one", "item", "something"})


def _negated(view, inner: Term) -> Judgement | None:
    """'The cup is not on the plate': the claim judged, the other way round."""
    judged = judge(view, inner)
    if judged is None:
        return None
    said = _negated_words(judged.said)
    if judged.holds is None:
        return Judgement(None, said)
    return Judgement(not judged.holds, said, "" if judged.holds is False else judged.said)


def _negated_words(said: str) -> str:
    """'the cup is on the plate' -> 'the cup is not on the plate'."""
    for verb in (" is ", " are ", " am "):
        if verb in said:
            head, _, rest = said.partition(verb)
            return f"{head}{verb}not {rest}"
    return f"it is not so that {said}"


def _kind(view, value: str, kind: str) -> Judgement | None:
    """'This is a knife', 'the red block is a cup': what kind of thing it is, from the object's
    type and colour; a kind word the robot has no objects of is taken as the person's name for it."""
    oid = view.entity(value)
    words = kind.split("_")
    said = f"{view.name(value)} is {generate.noun_phrase(tuple(words), 'a')}"
    if oid is None:
        return Judgement(None, said) if view.described.get(value) else None
    o = view.world.objects[oid]
    if set(words) <= words_of(o) or kind in VAGUE_KINDS:
        return Judgement(True, f"that is {view.name(oid)}")
    if any(known_kind(w) or w in generate.COLOURS for w in words) or any(
            set(words) <= words_of(other) for other in view.world.objects.values()):
        return Judgement(False, said, f"that is {view.name(oid)}")
    return Judgement(None, f"{view.name(oid)} is {generate.noun_phrase(tuple(words), 'a')}")


def known_kind(word: str) -> bool:
    """Whether the robot knows what a word's things look like: a noun of its lexicon (not a size
    word, "the biggest"). A kind it does not know it cannot tell apart, so it takes the person's word."""
    from engine.nlu.lexicon import load  # the dialogue decides; reading a journal never comes here

    lexicon = load()
    return word not in lexicon.sizes and any(str(t.categ()) == "N" for t in lexicon.entries.get(word, ()))


def words_of(obj) -> set[str]:
    """The words that fit an object: its type (and a compound type's words), colour, 'object'."""
    return {obj.type, *obj.type.split("_"), obj.colour, "object", "thing", "one"} - {""}


def _subject(view, agent: str) -> tuple[str, str]:
    """(subject, verb 'to be') for an agent: ('I', 'am'), ('you', 'are'), ('Ada', 'is')."""
    if agent == view.robot:
        return "I", "am"
    if agent == view.speaker:
        return "you", "are"
    return view.name(agent), "is"


def _holding(view, agent: str, value: str) -> Judgement | None:
    oid = view.entity(value)
    if oid is None:
        return None
    who, be = _subject(view, agent)
    said = f"{who} {be} holding {view.name(value)}"
    holder = view.holder(oid)
    if holder == agent:
        return Judgement(True, said)
    if holder is None:
        return Judgement(False, said, f"nobody is holding {view.name(value)}")
    other, other_be = _subject(view, holder)
    return Judgement(False, said, f"{other} {other_be} holding it")


HELD = "held"  # held(<agent>,X): the agent held X at some time (the robot: from what it asked the world to do)


def _held(view, agent: str, value: str) -> Judgement | None:
    """'You had the blue cup in your hand': whether the robot grasped it before, or holds it now."""
    oid = view.entity(value)
    if oid is None or agent != "self":
        return None
    said = f"I have held {view.name(oid)}"
    if view.holder(oid) == view.robot:
        return Judgement(True, f"I am holding {view.name(oid)}")
    grasped = any(d.name == "graspObject" and oid in d.args and d.actor in ("self", view.robot) for d in view.memory.done)
    return Judgement(grasped, said, "" if grasped else f"I have not held {view.name(oid)}")


def _bodies(view):
    return placing.bodies(view.world.objects, view.world.agents, view.robot)


def relation_holds(view, relation: str, oid: str, ref: str) -> bool | None:
    """Whether object `oid` is `relation` of entity `ref` now (None: a relation not judged)."""
    if relation == IN_HAND:
        return view.holder(oid) == ref
    if relation in (ABOVE, BELOW):
        a, b = view.world.objects.get(oid), view.world.objects.get(ref)
        if a is None or b is None:
            return None
        over = all(abs(a.pose[i] - b.pose[i]) <= (a.size[i] + b.size[i]) / 2 for i in (0, 1))
        return over and (a.pose[2] > b.pose[2]) == (relation == ABOVE)
    return placing.holds(oid, relation, ref, _bodies(view), view.speaker)


def _related(view, relation: str, value: str, ref_value: str) -> Judgement | None:
    oid, ref = view.entity(value), _entity_or_agent(view, ref_value)
    if relation not in RELATION_WORDS:
        return None
    said = _related_words(view, value, [relation], ref_value)
    if oid is None or ref is None:  # "a blue block is on a small location": no such thing in sight
        return Judgement(None, said) if _described(view, value, oid) and _described(view, ref_value, ref) else None
    holds = relation_holds(view, relation, oid, ref)
    if holds is None or holds:
        return Judgement(holds, said)
    true = [r for r in SAID_INSTEAD if r != relation and relation_holds(view, r, oid, ref)]
    instead = (_related_words(view, "it", true, ref_value) if true else f"it is {where_words(view, oid)}")
    return Judgement(False, said, instead)


def _related_words(view, value: str, relations: list[str], ref_value: str) -> str:
    """'the cup is to the left of and behind the plate, as you see it'."""
    subject = "it" if value == "it" else view.name(value)
    return f"{subject} is {where_phrase(view, relations, ref_value)}"


def where_phrase(view, relations: list[str], ref_value: str) -> str:
    side = ", as you see it" if any(r in SIDED for r in relations) else ""
    return f"{_listing([RELATION_WORDS[r] for r in relations])} {view.name(ref_value)}{side}"


def _described(view, value: str, entity: str | None) -> bool:
    """Whether a claim's value is something the robot can name: one it sees, or words said of one."""
    return entity is not None or bool(view.described.get(value))


def _entity_or_agent(view, value: str) -> str | None:
    return value if value in view.world.agents else view.entity(value)


def _property(view, value: str, word: str) -> Judgement | None:
    oid = view.entity(value)
    said = f"{view.name(value)} is {word.replace('_', ' ')}"
    if oid is None:
        return Judgement(None, said) if view.described.get(value) else None
    o = view.world.objects[oid]
    if word in generate.COLOURS:
        return Judgement(o.colour == word, said, f"it is {o.colour}" if o.colour else "")
    if word == o.type or word == o.type.split("_")[-1]:
        return Judgement(True, f"{view.name(value)} is {generate.noun_phrase((word,), 'a')}")
    if word in SIZE_WORDS or word in TALL_WORDS:
        return _size(view, oid, value, word, said)
    if word in SUPPORT_WORDS:
        return _supported(view, oid, said)
    shape = _shape_of(word)
    if shape:  # "is the cup square?": from its dimensions (engine/nlu/shapes.py)
        from engine.nlu import shapes

        return Judgement(shape in shapes.of_size(tuple(o.size)), said) if len(o.size) == 3 else Judgement(None, said)
    return Judgement(None, said)


def _shape_of(word: str) -> str:
    from engine.nlu.lexicon import load  # the language decider's own NLU; never read from a journal

    return load().shapes.get(word, "")


SUPPORT_WORDS = frozenset({"supported", "held up", "resting"})


def _compared(view, word: str, value: str, other: str) -> Judgement | None:
    """'Is the red block bigger than the cup?', 'the knife is longer than the spoon': the two
    objects' dimensions on the word's measure (engine/nlu/grounding.py), as a reference compares them."""
    from engine.nlu.grounding import exceeds, of_size
    from engine.nlu.lexicon import load  # the language decider's own NLU; never read from a journal

    sizes = load().sizes
    oid, theirs_id = view.entity(value), view.entity(other)
    said = f"{view.name(value)} is {word} than {view.name(other)}"
    if word not in sizes or sizes[word][0] == "distance" or oid is None or theirs_id is None:
        return None
    what, more, _ = sizes[word]
    mine = of_size(view.world.objects[oid].size, what)
    theirs = of_size(view.world.objects[theirs_id].size, what)
    if mine is None or theirs is None:
        return Judgement(None, said)
    if exceeds(mine, theirs, more):
        return Judgement(True, said)
    as_much = not exceeds(theirs, mine, more)  # within the margin either way: as big
    measure_word = {"volume": "big", "height": "tall", "length": "long", "width": "wide", "extent": "long"}[what]
    return Judgement(False, said, f"it is about as {measure_word} as {view.name(other)}" if as_much else
                     f"it is {_COMPARATIVES[what, not more]} than {view.name(other)}")


_COMPARATIVES = {("volume", True): "bigger", ("volume", False): "smaller", ("height", True): "taller",
                 ("height", False): "shorter", ("length", True): "longer", ("length", False): "shorter",
                 ("width", True): "wider", ("width", False): "narrower", ("extent", True): "longer",
                 ("extent", False): "shorter"}


def _supported(view, oid: str, said: str) -> Judgement:
    """'Is it supported?': by a hand that holds it, by what it rests on, or by the table."""
    holder = view.holder(oid)
    if holder is not None:
        who, be = _subject(view, holder)
        return Judgement(True, f"{who} {be} holding it")
    under = [k for k in sorted(view.world.objects) if k != oid and relation_holds(view, placing.ON, oid, k)]
    return Judgement(True, f"it is on {view.name(under[0])}" if under else "the table holds it up")


def _size(view, oid: str, value: str, word: str, said: str) -> Judgement:
    """Big or small, tall or short, against the other objects in sight (their volume, height)."""
    tall = word in TALL_WORDS
    middle, mine = _median_other(view, oid, tall), _measure(view.world.objects[oid], tall)
    if middle is None:
        return Judgement(None, said)
    sign = (SIZE_WORDS | TALL_WORDS)[word]
    holds = mine > middle if sign > 0 else mine < middle
    return Judgement(holds, said, f"it is {size_compared(view, oid, tall)}")


def _measure(o, tall: bool) -> float:
    return float(o.size[2]) if tall else float(o.size[0] * o.size[1] * o.size[2])


def _median_other(view, oid: str, tall: bool) -> float | None:
    others = sorted(_measure(o, tall) for k, o in sorted(view.world.objects.items()) if k != oid and len(o.size) >= 3)
    return others[len(others) // 2] if others else None


def size_compared(view, oid: str, tall: bool = False) -> str:
    """'bigger than most things here' (volume) or 'taller than ...' (height); '' with nothing to compare."""
    o = view.world.objects[oid]
    middle = _median_other(view, oid, tall)
    if middle is None or len(o.size) < 3:
        return ""
    mine = _measure(o, tall)
    if mine == middle:
        return "about as tall as most things here" if tall else "about as big as most things here"
    if tall:
        return "taller than most things here" if mine > middle else "shorter than most things here"
    return "bigger than most things here" if mine > middle else "smaller than most things here"


def where_words(view, oid: str) -> str:
    from engine.dialogue import answers  # answers imports this module

    return answers.where_words(view, oid)


def _listing(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _capitalised(text: str) -> str:
    return text[:1].upper() + text[1:]


# --- the answers ------------------------------------------------------------------------------
def statement_reply(view, claim: Term, told: dict[Term, str]) -> tuple[str, str, str]:
    """(judged: agreed | corrected | believed, the reply, what it sees instead) to a person's
    statement. `told`: claims already taken as beliefs (claim -> speaker)."""
    judgement = judge(view, claim)
    if judgement is None:
        return "believed", "I take your word for it; I cannot check that myself.", ""
    if judgement.holds is True:
        return "agreed", f"Yes, {judgement.said}.", ""
    if judgement.holds is False:
        return "corrected", f"No, {judgement.instead}." if judgement.instead else (
            f"I do not think {judgement.said}."), judgement.instead
    return "believed", f"I take your word for it that {judgement.said}: I cannot see that for myself.", ""


def ask_if(view, claim: Term, told: dict[Term, str]) -> str:
    """'Is the cup on the plate?', 'Is the cup red?'."""
    judgement = judge(view, claim)
    if judgement is None:
        unknown = _unknown_property(claim)
        return f"I do not know enough about '{unknown}' to answer that." if unknown else "I cannot tell."
    if judgement.holds is True:
        return f"Yes, {judgement.said}."
    if judgement.holds is False:
        return f"No, {judgement.instead}." if judgement.instead else "No."
    if claim in told:
        who = "you" if told[claim] == view.speaker else view.name(told[claim])
        return f"{_capitalised(who)} told me that {judgement.said}; I cannot see it for myself."
    if ownership.is_ownership(claim):
        return ownership.untold(view, claim)
    return f"I cannot tell whether {judgement.said}."


def _unknown_property(claim: Term) -> str:
    """The word of a property the lexicon does not know ("are you tired?": hasProperty(self,tired)), or ""."""
    if not (isinstance(claim, Predicate) and claim.name == "hasProperty" and claim.arity == 2):
        return ""
    from engine.nlu.lexicon import load  # the language decider's own NLU; never read from a journal

    word = str(claim.args[1])
    return "" if load().knows(word) else word


def ask_can(view, action: Term) -> str:
    """'Can you reach the plate?' answered from the state alone: not in sight, or already held.
    Anything else the world is asked (`can_check`), as a grasp asks it."""
    if not isinstance(action, Predicate) or action.arity < 2:
        return "I cannot tell."
    value = str(action.args[1])
    oid = view.entity(value)
    if oid is None:
        return f"I do not see {view.name(value)}."
    if view.holder(oid) == view.robot:
        return f"Yes, I am holding {view.name(value)}."
    return f"I cannot tell whether I can {generate.verb(action.name)} {view.name(value)}."


def can_check(view, action: Term) -> Predicate | None:
    """The goal that asks the world whether the robot could do `action` now (the preconditions
    its own step would check: "Grab the spoon." refused as out of reach is answered "No" here
    for the same reason), or None when the state answers (`ask_can`)."""
    goal = hands.can_goal(view.robot, action)
    if goal is None or world.primitive(view.world, action.name) is None:
        return None
    oid = view.entity(str(action.args[1]))
    return goal if oid is not None and view.holder(oid) != view.robot else None


CLAIM = "claim"  # STATEMENT(s,self,claim(...)): the dialogue command of a person's statement


def claim_judged(view, seq: int, command: Command) -> list:
    """The events of a person's statement, its command claim(C): how C was judged (`claim_judged`,
    what the dialogue's memory keeps when taken as a belief) and the reply."""
    from schemas import events

    claim = command.args[0] if command.name == CLAIM and command.arity == 1 else command.term
    if ownership.is_ownership(claim):  # whose a thing is: kept as told, never checked
        return ownership.told(view, seq, claim)
    told = {c.claim: c.speaker for c in view.memory.told}
    judged, reply, instead = statement_reply(view, claim, told)
    return [events.ClaimJudged(cause=seq, speaker=view.speaker, claim=claim, judged=judged, seen=instead),
            say(seq, reply, view.speaker)]
