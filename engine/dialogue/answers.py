"""Answers to a person's questions, from the state (issue 17, point 1), in words.

Each function takes the projections it reads (world, goals, language) and returns what the
robot says; none of them shows a predicate's syntax. `answer(question, ...)` picks one by the
question's name (askAbilities, askLearned, askAbout(o), ...), as `engine.nlu`'s lexicon writes
it in `QUESTION(speaker, self, question)`.
"""

from __future__ import annotations

from typing import Callable

from engine import world as world_
from engine.dialogue import past, together, wh_answers, world_answers
from engine.wording import generate, lesson_words
from schemas.scripts import IfElse
from schemas.terms import Predicate, Term, conj, pred

SIDE_M = 0.08  # nearer the robot's middle line than this is "in front of me"
NEAR_M = 0.5  # nearer the robot than this is "close to me"
FAR_M = 0.75  # further than this is "on your side of the table"


class View:
    """What the answers read, and how they name things for the person asking."""

    def __init__(self, world, goals, language, speaker: str, robot: str, robot_name: str, memory=None,
                 now_ns: int = 0) -> None:
        from engine.dialogue import memory as memory_

        self.now_ns = now_ns  # when the question was asked (the journal's simulated time)
        self.world, self.goals, self.language = world, goals, language
        self.memory = memory if memory is not None else memory_.initial()
        self.speaker, self.robot, self.robot_name = speaker, robot, robot_name
        self.groundings = {e.ref_id: e.percept for e in language.refs.entities if e.percept is not None}
        self.groundings.update(getattr(goals, "groundings", {}))
        self.described = {e.ref_id: tuple(e.properties) for e in language.refs.entities}

    def entity(self, value: str) -> str | None:
        """The object a reference id (or an object id) stands for, if it is in sight; an unbound
        reference ('is there a spoon?') stands for the one object its words fit, if one does."""
        oid = self.groundings.get(value, value)
        if oid in self.world.objects:
            return oid
        fitting = self.fitting(value)
        return fitting[0] if len(fitting) == 1 else None

    def fitting(self, value: str) -> list[str]:
        """The objects in sight an unbound reference's words fit ('spoon', 'silver')."""
        words = self.described.get(value)
        if not words or value in self.groundings:
            return []
        return [oid for oid in sorted(self.world.objects) if set(words) <= world_answers.words_of(self.world.objects[oid])]

    def name(self, value: str) -> str:
        """'the blue cup', 'you', 'me' (a value of a goal: a reference, an object, an agent, a word)."""
        if value == self.robot:
            return "me"
        if value == self.speaker:
            return "you"
        if value in self.world.agents:
            return self.world.agents[value].name or value
        oid = self.entity(value)
        if oid is not None:
            o = self.world.objects[oid]
            return generate.noun_phrase((o.colour, o.type) if o.colour else (o.type,))
        if self.described.get(value):  # a reference no object stands for: its words, never its id
            return generate.noun_phrase(self.described[value], "a")
        return value.replace("_", " ")

    def holder(self, oid: str) -> str | None:
        for term in sorted(self.world.facts, key=world_.fact_order):
            if isinstance(term, Predicate) and term.name == "holding" and term.arity == 2 and str(term.args[1]) == oid:
                return str(term.args[0])
        return None

    def held_by(self, agent: str) -> list[str]:
        return [oid for oid in world_.held_by(self.world, agent) if oid in self.world.objects]


def _capitalised(text: str) -> str:
    return text[:1].upper() + text[1:]


def _listing(items: list[str]) -> str:
    if not items:
        return ""
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


PLACE = "placeObject"
# What engine.goals.placing does with the robot's placeObject ("put the cup next to the plate").
PLACING_WORDS = "put things on, next to, to the left or right of, in front of or behind other things"
PLACING_VERBS = ("put", "place", "set")
PLACING_RELATION_WORDS = frozenset({"on", "onto", "next", "beside", "left", "right", "front", "behind"})


def _primitives(view: View) -> list[str]:
    """The robot's own primitives; placeObject is said apart (`robot_places`): people always
    place objects, the robot only in a scene that lets it."""
    names = []
    for _, caps in sorted(view.world.adapters.items()):
        for p in caps.primitives:
            if p.name not in names and p.name != PLACE:
                names.append(p.name)
    return names


def robot_places(view: View) -> bool:
    """Whether the robot puts objects down itself here: a primitive placeObject is offered and
    the world reports places(<robot>) (adapters/sim/reports.py), a belief like any other."""
    offered = any(p.name == PLACE for caps in view.world.adapters.values() for p in caps.primitives)
    return offered and pred("places", view.robot) in view.world.facts


def _step_words(step, params: tuple[str, ...]) -> str:
    """One learned step in words: ?actor.graspObject(?object) -> 'grasp the object'."""
    actor, *args = step.values()
    who = "" if actor == "?actor" else ("you " if actor.startswith("?") else f"{actor} ")
    return who + generate.step_words(step.name, args)


def _node_words(node, params: tuple[str, ...]) -> str:
    """A learned step in words, or a step under a condition: 'put the object on the white plate
    when the object is a block' (a repeat is not said)."""
    if isinstance(node, IfElse) and node.then:
        condition = lesson_words.condition(node.condition, lesson_words.learned_value)
        return f"{_listing([_node_words(n, params) for n in node.then])} when {condition}"
    return _step_words(node, params) if hasattr(node, "name") else ""


def _script_words(script) -> str:
    return _listing([w for w in (_node_words(s, script.params) for s in script.body) if w]) or "nothing yet"


# --- the answers -----------------------------------------------------------------------------------
def abilities(view: View) -> str:
    done = [generate.verb(n) for n in _primitives(view)]
    learned = [generate.verb(n) for n in sorted(view.goals.scripts)]
    can = f"I can {_listing(done)} things" if done else "I cannot act on anything: no simulation is connected"
    if done and robot_places(view):
        can += f", and {PLACING_WORDS}"
    taught = f", and you taught me how to {_listing(learned)}" if learned else ""
    return f"{can}{taught}. You can teach me more: say 'I will teach you how to ...'."


def learned(view: View) -> str:
    parts = [f"how to {generate.verb(name)} ({_script_words(s)})" for name, s in sorted(view.goals.scripts.items())]
    now = ""
    if view.goals.learning:
        top = view.goals.learning[-1]
        shown = _listing([w for w in (_node_words(s, ()) for s in top.steps) if w]) or "no steps yet"
        now = f" I am learning how to {generate.verb(top.name)}; so far: {shown}."
    if not parts:
        return "I have not learned any action yet." + now
    return f"I have learned {_listing(parts)}." + now


def about(view: View, value: str) -> str:
    oid = view.entity(value)
    if oid is None:
        return _each(view, value, about)
    holder = view.holder(oid)
    if holder == view.robot:
        held = "I am holding it"
    elif holder == view.speaker:
        held = "you are holding it"
    elif holder:
        held = f"{view.name(holder)} is holding it"
    else:
        held = "nobody is holding it"
    return f"{_capitalised(view.name(value))} is {where_words(view, oid)}; {held}."


def _each(view: View, value: str, answer_one: Callable[[View, str], str]) -> str:
    """The answer for each object an unbound reference fits ('tell me about a block': both blocks),
    or that none is in sight."""
    several = view.fitting(value)
    if not several:
        return f"I do not see {view.name(value)}."
    return " ".join(answer_one(view, oid) for oid in several)


def where_words(view: View, oid: str) -> str:
    x, y = view.world.objects[oid].pose[0], view.world.objects[oid].pose[1]
    side = "on my left" if y > SIDE_M else "on my right" if y < -SIDE_M else "straight in front of me"
    reach = "close to me" if x < NEAR_M else "on your side of the table" if x > FAR_M else "in the middle of the table"
    return f"{reach}, {side}"


def where(view: View, value: str) -> str:
    oid = view.entity(value)
    if oid is None:
        return _each(view, value, where)
    holder = view.holder(oid)
    if holder == view.robot:
        return f"I am holding {view.name(value)}."
    if holder == view.speaker:
        return f"You are holding {view.name(value)}."
    return f"{_capitalised(view.name(value))} is {where_words(view, oid)}."


def colour(view: View, value: str) -> str:
    oid = view.entity(value)
    if oid is None:
        return _each(view, value, colour)
    o = view.world.objects[oid]
    return f"{_capitalised(generate.noun_phrase((o.type,)))} is {o.colour}." if o.colour else f"I cannot tell the colour of {view.name(value)}."


def seeing(view: View, value: str) -> str:
    oid = view.entity(value)
    if oid is not None:
        return f"Yes, I see {view.name(oid)}, {where_words(view, oid)}."
    several = view.fitting(value)
    if several:
        return f"Yes, I see {_listing([view.name(o) for o in several])}."
    if view.world.objects and not set(view.described.get(value, ())) - world_answers.VAGUE_KINDS - world_answers.NOT_KINDS:
        return f"Yes, {seen(view)}"  # "can you see something?": what it sees, never the reference's id
    return f"No, I do not see {view.name(value)}."


def seen(view: View) -> str:
    things = [generate.noun_phrase((o.colour, o.type) if o.colour else (o.type,), "a") for _, o in sorted(view.world.objects.items())]
    people = [view.world.agents[a].name or a for a in sorted(view.world.agents) if a not in (view.robot,)]
    if not things:
        return "I do not see any objects."
    you = f", and {'you' if view.speaker in view.world.agents else _listing(people)}" if people else ""
    return f"I see {_listing(things)}{you}."


def doing(view: View) -> str:
    goals = view.goals
    active = goals.active
    if active is not None and active.stack:
        frame = active.stack[-1]
        words = " ".join([generate.ing(generate.verb(frame.name))] + [view.name(a) for a in frame.names])
        if active.wait is not None and active.wait.other_agent and frame.actor != view.robot:
            who = "you" if frame.actor == view.speaker else view.name(frame.actor)
            return f"I am waiting for {who} to {' '.join([generate.verb(frame.name)] + [view.name(a) for a in frame.names])}."
        return f"I am {words}."
    if goals.learning:
        return f"I am learning how to {generate.verb(goals.learning[-1].name)}, and waiting for the next step."
    last = past.last_done(view)
    then = f" The last thing I did: I {last}." if last else ""
    return f"Nothing at the moment; I am waiting for your instructions.{then}"


def holder(view: View, value: str) -> str:
    """'Who is holding the knife?'"""
    oid = view.entity(value)
    if oid is None:
        return f"I do not see {view.name(value)}."
    who = view.holder(oid)
    if who is None:
        return f"Nobody is holding {view.name(value)}."
    subject = {view.robot: "I am", view.speaker: "You are"}.get(who, f"{_capitalised(view.name(who))} is")
    return f"{subject} holding {view.name(value)}."


def holding_this(view: View, value: str) -> str:
    """'Are you holding the knife?'"""
    oid = view.entity(value)
    if oid is None:
        return f"No, I do not see {view.name(value)}."
    if view.holder(oid) == view.robot:
        return f"Yes, I am holding {view.name(value)}."
    return f"No, I am not holding {view.name(value)}."


def holding(view: View) -> str:
    held = [view.name(o) for o in view.held_by(view.robot)]
    return f"I am holding {_listing(held)}." if held else "I am not holding anything."


def name(view: View) -> str:
    return f"I am {view.robot_name}, a robot. You can teach me new actions."


def speaker(view: View) -> str:
    agent = view.world.agents.get(view.speaker)
    return f"You are {agent.name}." if agent is not None and agent.name else "I do not know your name."


def where_self(view: View) -> str:
    return "I am on my side of the table, across from you."


def where_speaker(view: View) -> str:
    return "You are across the table from me."


def know_how(view: View, words: str) -> str:
    """'Do you know how to pick up the cup?': the verb that begins the words, learned or a primitive."""
    said = words.split("_")
    for name in sorted(view.goals.scripts, key=lambda n: -len(generate.verb(n).split())):
        verb = generate.verb(name).split()
        if said[: len(verb)] == verb or (said and _is_synonym(said[0], name)):
            return f"Yes, I know how to {' '.join(verb)}: you taught me ({_script_words(view.goals.scripts[name])})."
    if _says_placing(said) and robot_places(view):
        return f"Yes, I can {PLACING_WORDS}."
    for name in _primitives(view):
        verb = generate.verb(name).split()
        if said[: len(verb)] == verb or (said and _is_synonym(said[0], name)):
            return f"Yes, I can {' '.join(verb)} things."
    return f"No, I do not know how to {' '.join(said)} yet. You can teach me."


def _says_placing(said: list[str]) -> bool:
    """'put the cup on the plate', 'place it next to the knife' (not 'put it down': a release)."""
    return bool(said) and said[0] in PLACING_VERBS and bool(PLACING_RELATION_WORDS & set(said[1:]))


def _is_synonym(word: str, action: str) -> bool:
    """Whether `word` is one of the action's lexicon words, or of the lexicon action it is taught
    under another word of ('give' for a learned 'hand', both `pass` in the lexicon)."""
    try:
        from engine.nlu.lexicon import load

        lexicon = load()
        actions = [action] + [a for a, words in sorted(lexicon.action_words.items())  # its alias group has it
                              if action == a or action in map(generate.name_of, words)]
        return any(word in lexicon.action_words.get(a, ()) or word == a for a in actions)
    except Exception:  # noqa: BLE001 - a broken lexicon must not stop an answer
        return False


ABOUT_OBJECT: dict[str, Callable[[View, str], str]] = {
    "askAbout": about, "askWhere": where, "askColour": colour, "askSeeing": seeing, "askKnowHow": know_how,
    "askHolder": holder, "askHoldingThis": holding_this}
PLAIN: dict[str, Callable[[View], str]] = {
    "askAbilities": abilities, "askLearned": learned, "askSeen": seen, "askDoing": doing, "askHolding": holding,
    "askName": name, "askSpeaker": speaker, "askWhereSelf": where_self, "askWhereSpeaker": where_speaker,
    "askDone": past.done}
WORLD_QUESTIONS = ("askCan", "askCount", "askDid", "askExists", "askHow", "askIf", "askRelated", "askWhat", "askWhen",
                   "askWhy", together.ASKED)
QUESTIONS = tuple(sorted(ABOUT_OBJECT)) + tuple(sorted(PLAIN)) + WORLD_QUESTIONS


_SUBJECT_AT = {"related": 1, "holding": 1, "hasProperty": 0}  # where a claim's subject is among its arguments


def _indefinite_subject(view: View, claim) -> object | None:
    """The subject of a yes/no question's claim when it names no one thing but a description said
    with "a", "any", "anything" (one the robot has not taken for one thing): asked as whether one is."""
    at = _SUBJECT_AT.get(claim.name) if isinstance(claim, Predicate) else None
    if at is None or claim.arity <= at:
        return None
    subject = claim.args[at]
    value = str(subject)
    return subject if view.entity(value) is None and value in view.described else None


# The questions of one term: a conjunction about `what`, an action of the robot's past.
OF_ONE_TERM: dict[str, Callable[[View, object], str]] = {
    "askWhat": wh_answers.ask_what, "askExists": wh_answers.ask_exists, "askWhy": past.why, "askHow": past.how,
    "askDid": past.did, "askWhen": past.when}


def _world_question(view: View, term: Predicate) -> str | None:
    """The questions over the world and the robot's past (engine/dialogue/world_answers.py, past.py)."""
    args = [str(a) for a in term.args]
    told = {c.claim: c.speaker for c in view.memory.told}
    if term.name == "askIf" and term.arity == 1:
        some = _indefinite_subject(view, term.args[0])
        if some is not None:  # "is a block on the plate?", "is anything in your hand?": is there one
            return wh_answers.ask_exists(view, conj([Predicate(wh_answers.ASKED, (some,)), term.args[0]]))
        return world_answers.ask_if(view, term.args[0], told)
    if term.name == together.ASKED:  # "are the blocks red?": askIf of each, answered once
        return together.answered_once(term.args, lambda q: answer(q, view), view.name)
    if term.name == "askCan" and term.arity == 1:
        return world_answers.ask_can(view, term.args[0])
    if term.name == "askRelated" and term.arity in (2, 3):  # askRelated(on,plate_0[,cup])
        return wh_answers.ask_what(view, wh_answers.asked_of(args[2] if term.arity == 3 else "", args[0], args[1]))
    if term.name == "askCount" and term.arity == 1:  # askCount(block), askCount(cup(what) ∧ seen(what))
        asked = term.args[0]
        return wh_answers.ask_count(view, asked if isinstance(asked, Predicate) else wh_answers.asked_of(args[0]))
    one = OF_ONE_TERM.get(term.name)
    if one is not None and term.arity == 1:
        return one(view, term.args[0])
    return None


def world_check(command, view: View) -> Predicate | None:
    """The goal that asks the world before the answer ("Can you reach the spoon?"), or None."""
    if command.name == "askCan" and len(command.args) == 1:
        return world_answers.can_check(view, command.args[0])
    return None


def answer(term: Term, view: View) -> str:
    """The answer to a question, the term of its command: askColour(object_2), askIf(hasProperty(cup,clean))."""
    if isinstance(term, Predicate) and term.name in WORLD_QUESTIONS:
        said = _world_question(view, term)
        if said is not None:
            return said
    if isinstance(term, Predicate) and term.name in ABOUT_OBJECT and term.arity == 1:
        return ABOUT_OBJECT[term.name](view, str(term.args[0]))
    name_ = term.name if isinstance(term, Predicate) else str(term)
    if name_ in PLAIN:
        return PLAIN[name_](view)
    return generate.cannot_answer()
