"""Natural-language generation for the robot's replies (every reply the seeds show).

Functions take terms and ids plus a `describe(id) -> "the knife"` callback, so the
caller decides how referents are named (from beliefs, percepts or reference state).
"""

from __future__ import annotations

import re
from typing import Callable, Iterable, Sequence

from common.relation_forms import RELATION_PHRASES
from schemas.directions import split_degree
from schemas.terms import Predicate, Term

Describe = Callable[[str], str]


# How the robot names each known action (a person may use other words: the lexicon's). Any other
# name is read as its words, goToLocation -> 'go to location' (tests/nlu/test_nlu_generate.py
# checks that this names every action of the lexicon by one of its words).
_VERBS = {
    "forget": "forget about",
    "putObject": "put",
    "graspObject": "grasp",
    "findObject": "find",
    "moveObject": "move",
    "releaseObject": "release",
    "pointTo": "point to",
    "pickUp": "pick up",
    "look": "look",
    "pass": "pass",
    "placeObject": "place",
    "makeObject": "make",
    "addObject": "add",
}


def ok() -> str:
    """The acknowledgement."""
    return "Ok."


def unknown_action(name: str = "", variant: str = "don't") -> str:
    """The reply for an action the robot does not know; variant "don't" or "do not" (the seed uses both)."""
    negation = "do not" if variant == "do not" else "don't"
    return f"Sorry, I {negation} know how to do that."


def cannot_answer() -> str:
    """The reply to a question the robot has no answer for."""
    return "Sorry, I cannot answer that yet."


def own_reading_fault() -> str:
    """The reply when reading an utterance met a fault in the robot's own parser (the journal keeps its error)."""
    return "Sorry, reading that met a fault of my own, not of your words; everything I had is kept, so please say it another way."


def own_deciding_fault() -> str:
    """The reply when deciding what to do with an utterance met a fault of the robot's own (the journal keeps it)."""
    return "Sorry, working out what to do with that met a fault of my own, not of your words; everything I had is kept."


def not_understood(word: str) -> str:
    """The reply for a word that was not understood."""
    return f"I did not understand '{word}'."


def unknown_word(word: str) -> str:
    """A word said alone that the robot does not know and does not take for a verb ("qwerty")."""
    return (f"I don't know the word '{word}'. If it is something I should do, you can teach me: "
            f"say 'I will teach you how to {word}'.")


def unknown_verb(word: str) -> str:
    """An English verb said alone whose action the robot lacks ("go"): it is a verb, so the
    robot says it cannot do it yet and how to teach it."""
    return f"I do not know how to {word} yet. You can teach me: say 'I will teach you how to {word}'."


def unknown_thing(verb_phrase: str, noun: str, lemma: str) -> str:
    """A command of a known verb whose thing is a word the robot does not know ("find the
    doorway"): what it cannot do and why, in one sentence."""
    what = f"{noun} are" if lemma != noun else f"{indefinite((noun,))} is"
    return f"I cannot {verb_phrase}: I do not know what {what}."


def did_you_mean(said: str) -> str:
    """An unknown verb close to one the robot knows: the utterance reworded with it."""
    return f"Do you mean {said}?"


def thing_meant(properties: Sequence[str], thing: str) -> str:
    """A thing the robot lacks, close to one in sight ("a blue mug", the cup): asked about."""
    return f"I do not see {indefinite(properties)}. Do you mean {thing}?"


def yes_or_no() -> str:
    """Anything but yes or no to 'Do you mean ...?'."""
    return "Please say yes or no: do you mean what I asked?"


def leaving_out(verb_phrase: str, verb_words: str, directions: Sequence[str], manners: Sequence[str],
                ways: Sequence[str] = (), unknown: Sequence[str] = (), things: Sequence[str] = (),
                places: Sequence[str] = (), distances: Sequence[str] = ()) -> str:
    """Done without the words its action does not take: 'I will raise the cup, leaving out 'up':
    raising takes no direction.' / '... leaving out 'quickly': I don't know how to do it quickly.'
    / '... leaving out 'with your left hand': I don't know how to do it that way.' (`ways`: other
    phrases set aside, an instrument or a means; `things`: nouns of things it has no word for, whose
    commands it set aside: "... leaving out the stapler: I do not know what a stapler is."; `places`: a
    second place of a placement, "... leaving out 'behind the plate': I place a thing by one other at a time.";
    `distances`: a distance said with a place by a thing, "... leaving out 'two spaces': I put a thing right beside
    another, not a distance from it.")."""
    quoted = ", ".join([f"'{w}'" for w in (*directions, *manners, *ways, *places, *distances, *unknown)]
                       + [f"the {t}" for t in things])
    reasons = ([f"{ing(verb_words)} takes no direction"] if directions else []) + (
        [f"I don't know how to do it {' '.join(manners)}"] if manners else []) + (
        ["I don't know how to do it that way"] if ways else []) + (
        ["I place a thing by one other at a time"] if places else []) + (
        ["I put a thing right beside another, not a distance from it"] if distances else []) + (
        [f"I don't know what {_quoted_words(unknown)} {'means' if len(unknown) == 1 else 'mean'}"] if unknown else []) + (
        [f"I do not know what {_indefinite_noun(t)} is" for t in things])
    return f"I will {verb_phrase}, leaving out {quoted}: {'; '.join(reasons)}."


def _indefinite_noun(noun: str) -> str:
    return indefinite((noun,))


def no_measure(verb_phrase: str, measure: str) -> str:
    """A command said with a measure no action of the robot takes ("look left ninety degrees")."""
    return (f"I cannot {verb_phrase} by '{measure}': my moves are of a fixed size. "
            f"You can say 'a bit' or 'a lot' instead.")


def _quoted_words(ws: Sequence[str]) -> str:
    quoted = [f"'{w}'" for w in ws]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " and " + quoted[-1]


def alias_question(alias: str, known_verb: str) -> str:
    """Teaching a verb that is an alias of a known action: asked before anything is learned."""
    return f"I know '{alias}' as '{known_verb}'. Shall I learn '{alias}' as a new action?"


def alias_kept(alias: str, known_verb: str) -> str:
    """'No' to `alias_question`: nothing learned, the alias kept."""
    return f"Ok, I will keep '{alias}' as '{known_verb}'; nothing new is learned."


def nested_lesson(inner_verb: str, outer_verb: str) -> str:
    """A lesson begun while another is open: it becomes one of the other's steps."""
    return (f"I will learn how to {inner_verb} as a step of how to {outer_verb}, which I am still learning; "
            f"when you have shown me how to {inner_verb}, I will go on with how to {outer_verb}.")


def still_learning(verb_words: str) -> str:
    """Said when an utterance was not understood while a lesson is open."""
    return f"I am still learning how to {verb_words}: say 'that is all' when you have shown me every step."


def not_learning_anything() -> str:
    """'That's all.' with no lesson open."""
    return "I am not learning an action now, so there is nothing to end."


def put_down_first(what: str) -> str:
    """Asked to take something with a full hand: what it holds is put down first."""
    return f"I will put {what} down first."


def put_down_again(what: str) -> str:
    """'Undo.' right after it took a thing: that thing is put down again."""
    return f"I will put {what} down again."


def which_answer(direction: bool = False, place: bool = False) -> str:
    """A yes to a question that asks which one (or which way, or where)."""
    return "Which way?" if direction else "Where should I put it?" if place else "Which one do you mean?"


def what_instead(done: bool = True) -> str:
    """'You made a mistake.' (`done`: after a command; else an insult with nothing done yet): what to do asked."""
    return "Sorry. What should I do instead?" if done else "Sorry. What should I do?"


def doing_nothing_with(thing: str) -> str:
    """'That is not needed', with no task shown: nothing is kept as a rule, so it says so."""
    return f"Noted: I am not doing anything with {thing}."


def dropped_question(verb_words: str) -> str:
    """A no to the robot's own question: the question, and what it asked for, are dropped."""
    return f"Ok, I will not {verb_words} anything then." if verb_words else "Ok, I will leave it."


def say_it_another_way() -> str:
    """'No' to 'Do you mean ...?' of an utterance that did not parse as said."""
    return "Then I did not understand you. Please say it another way."


def moving_held(what: str, direction: str) -> str:
    """A held object's move along the robot's own left and right (the world's moveObject)."""
    return f"I will move {what} {direction}, as I see it."


def object_phrase(objects, object_id: str) -> str:
    """An object as the robot names it: 'the cup'; 'the red block' when another object is a block too."""
    obj = objects.get(object_id)
    if obj is None:
        return default_describe(object_id)
    shared = any(o.type == obj.type for oid, o in objects.items() if oid != object_id)
    return noun_phrase((obj.colour, obj.type) if shared and obj.colour else (obj.type,))


def default_describe(name: str) -> str:
    """'blue_block' -> 'the blue block' (for ids that are type names)."""
    return "the " + name.replace("_", " ")


def describe_agent(agent_id: str, speaker: str, robot_name: str, describe: Describe = default_describe) -> str:
    """An agent as the robot says it to the speaker: 'I', 'you', the robot's name or a description."""
    if agent_id == "self":
        return "I"
    if agent_id == speaker:
        return "you"
    if agent_id.lower() == robot_name.lower():
        return robot_name
    return describe(agent_id)


def verb(action: str) -> str:
    """The base verb phrase of an action name: pickUp -> 'pick up', pass -> 'pass'."""
    if action in _VERBS:
        return _VERBS[action]
    return re.sub(r"(?<!^)([A-Z])", r" \1", action).lower()


def name_of(phrase: str) -> str:
    """The action name a verb phrase gives, `verb`'s way back: 'hand' -> hand, 'pick up' -> pickUp."""
    first, *rest = phrase.split()
    return first + "".join(w[:1].upper() + w[1:] for w in rest)


def ing(phrase: str) -> str:
    """The -ing form of a verb phrase's first word: 'move' -> 'moving', 'pick up' -> 'picking up'."""
    first, _, rest = phrase.partition(" ")
    vowels = "aeiou"
    if first.endswith("ie"):
        word = first[:-2] + "ying"
    elif first.endswith("e") and not first.endswith("ee") and len(first) > 2:
        word = first[:-1] + "ing"
    elif (len(first) >= 3 and first[-1] not in vowels + "wxy" and first[-2] in vowels
          and first[-3] not in vowels and sum(c in vowels for c in first) == 1):
        word = first + first[-1] + "ing"  # grab -> grabbing, drop -> dropping
    else:
        word = first + "ing"
    return f"{word} {rest}".strip()


def _object_of(action: Term, describe: Describe) -> str:
    """The thing an action is about: its last non-agent, non-direction argument."""
    if not isinstance(action, Predicate):
        return describe(str(action))
    args = [str(a) for a in action.args[1:]]
    if action.name == "moveObject" and len(args) >= 2:
        args = args[:1]
    if action.name == "pass" and len(args) >= 2:
        args = args[-1:]
    return describe(args[-1]) if args else ""


def failure(action: Term, reason: str, describe: Describe = default_describe, speaker: str = "human", robot_name: str = "Simon") -> str:
    """Say why an action failed; reason is not_found | not_able | not_observed | simulation_lost, or free text."""
    name = action.name if isinstance(action, Predicate) else str(action)
    actor = str(action.args[0]) if isinstance(action, Predicate) and action.args else "self"
    v = verb(name)
    obj = _object_of(action, describe)
    tail = f" {obj}" if obj else ""
    if reason == "not_found":
        return f"I could not {v}{tail}."
    if reason == "not_able":
        return f"I was not able to {v}{tail}."
    if reason == "not_observed":
        who = describe_agent(actor, speaker, robot_name, describe)
        return f"I did not see {'myself' if who == 'I' else who} {v}{tail}."
    if reason == "simulation_lost":
        return f"The simulation went away while I was {ing(v)}{tail}."
    if reason == "unknown_action":
        return unknown_action(name)
    return f"I could not {v}{tail}: {reason}."


def _relation_text(rel: Term, describe: Describe) -> str:
    if isinstance(rel, Predicate) and rel.arity == 2:
        phrase = RELATION_PHRASES.get(rel.name, rel.name.replace("_", " ").lower())
        return f"{describe(str(rel.args[0]))} to be {phrase} {describe(str(rel.args[1]))}"
    return str(rel)


def objective(relations: Iterable[Term], describe: Describe = default_describe) -> str:
    """'I believe the objective is for the blue block to be next to the blue keystone and ...'."""
    parts = [_relation_text(r, describe) for r in relations]
    if not parts:
        return "I do not know the objective yet."
    return "I believe the objective is for " + " and ".join(parts) + "."


def _one(colour_or_place: str) -> str:
    return f"the {colour_or_place} one" if colour_or_place not in ("left", "right", "middle") else (
        "the one in the middle" if colour_or_place == "middle" else f"the one on the {colour_or_place}")


def _side(place: str, whose: str) -> str:
    return "the one in the middle" if place == "middle" else f"the one on {whose} {place}"


def ambiguity_question(noun: str, candidates: Sequence[tuple]) -> str:
    """Ask which of several things is meant, by the property that tells them apart: colour, then
    type, then side (saying whose: the robot's). Candidates are (colour, (x, y, z)) or (colour,
    (x, y, z), type); +y is the robot's left."""
    head = f"Which {noun} do you mean"
    colours = [c[0] for c in candidates]
    types = [c[2] if len(c) > 2 else "" for c in candidates]
    ys = [c[1][1] for c in candidates]
    if colours and all(colours) and len(set(colours)) == len(colours):
        options = sorted(_one(c) for c in colours)
    elif all(types) and len(set(types)) == len(types):
        options = sorted(f"the {t.replace('_', ' ')}" for t in types)
    elif len(candidates) in (2, 3) and len(set(ys)) == len(ys):
        places = ["left", "right"] if len(candidates) == 2 else ["left", "middle", "right"]
        options = [_side(p, "my") for p in places]
    else:
        return f"{head}? I can see {len(candidates)} of them."
    return f"{head}, {', '.join(options[:-1])} or {options[-1]}?"


# --- describing things ------------------------------------------------------------------------
COLOURS = ("red", "blue", "green", "yellow", "white", "black", "orange", "purple", "grey", "brown", "silver")
_MODIFIERS = COLOURS + ("big", "small", "large", "left", "right", "middle")


def noun_phrase(properties: Sequence[str], article: str = "the") -> str:
    """Words that describe a thing, modifiers before the noun: ('cup', 'red') -> 'the red cup'."""
    words = [p.replace("_", " ") for p in properties if p not in ("one", "thing")]
    modifiers = [w for w in words if w in _MODIFIERS]
    nouns = [w for w in words if w not in _MODIFIERS] or ["thing"]
    phrase = " ".join(modifiers + nouns)
    if article == "a":
        article = "an" if phrase[:1] in "aeio" else "a"
    return f"{article} {phrase}"


def indefinite(properties: Sequence[str]) -> str:
    return noun_phrase(properties, "a")


def _others(similar: Sequence[tuple[str, str]]) -> str:
    things = [noun_phrase((c, t), "a") for c, t in similar]
    return things[0] if len(things) == 1 else ", ".join(things[:-1]) + " and " + things[-1]


def not_found(properties: Sequence[str], similar: Sequence[tuple[str, str]] = ()) -> str:
    """A command named a thing nothing in sight fits."""
    tail = f"; I can see {_others(similar)}" if similar else ""
    return f"I could not find {indefinite(properties)}{tail}."


def not_seen(properties: Sequence[str], similar: Sequence[tuple[str, str]] = ()) -> str:
    """A question named a thing nothing in sight fits."""
    tail = f", but I see {_others(similar)}" if similar else ""
    return f"I do not see {indefinite(properties)}{tail}."


def not_resolved(reason: str) -> str:
    """A reference that could not be resolved ('it' with nothing in focus), as a sentence."""
    return sentence(f"Sorry, I do not know what you mean: {reason}")


def sentence(text: str) -> str:
    """A parser's message as something said: 'could not understand ...' -> 'I did not understand ...'."""
    text = text.strip()
    if text.startswith("could not understand"):
        text = "I did not understand" + text[len("could not understand"):]
        text = text.replace("; the longest part understood is", "; I only understood")
    elif not (text.startswith("I ") or text.startswith("Sorry")):
        text = f"I did not understand that: {text}"
    return ended(text)


def ended(text: str) -> str:
    """`text` with a full stop, unless it already ends a sentence ("I am already holding the cup")."""
    return text if text.endswith((".", "?", "!")) else text + "."


def taken_without(verb_phrase: str, why: str) -> str:
    """A thing described by what fits nothing in sight, taken as the only one of its kind: 'I will
    pick up the blue block, the only one I see: none is left of the red block.'; a thing it was
    described by seen fewer times than said: '..., though I see only one red block, not two.'"""
    notes = why.split("; ")
    unfit, fewer = [n for n in notes if not n.startswith("I see ")], [n for n in notes if n.startswith("I see ")]
    only = f", the only one I see: {'; '.join(unfit)}" if unfit else ""
    though = f"{', and' if unfit else ', though'} {' and '.join(fewer)}" if fewer else ""
    return f"I will {verb_phrase}{only}{though}."


def taken_leaving_out(verb_phrase: str, modifier: str) -> str:
    """A thing described by words not understood, taken as the only one of its kind."""
    return f"I will {verb_phrase}, the only one I see, leaving out '{modifier}': I did not understand that part."


def which_by(question: str, modifier: str) -> str:
    """An `ambiguity_question` that names the description it could not use: 'Which blue block do
    you mean by 'in the left portion of the group', the one on my left or the one on my right?'"""
    return question.replace(" do you mean", f" do you mean by '{modifier}'", 1)


def what_to_do_with(thing: str) -> str:
    """The one focused question for an utterance of which only a thing was understood."""
    return f"I did not follow all of that. What should I do with {thing}?"


def nothing_asked() -> str:
    return "I did not ask anything."


def named_alone(thing: str) -> str:
    """A thing named alone when nothing was asked ("A block, a red block."): what it is for."""
    return f"What should I do with {thing}?"


def what_question(verb_words: str) -> str:
    """The question for a missing object: 'Grasp what?'."""
    return f"{verb_words[:1].upper()}{verb_words[1:]} what?"


def which_way_question(verb_words: str, looking: bool = False) -> str:
    """The question for a missing direction."""
    return "Which way should I look?" if looking else f"Which way should I {verb_words} it?"


_SOCIAL = {
    "greet": "Hello! I am ready.",
    "met": "Nice to meet you too! I am ready.",
    "thank": "You are welcome.",
    "praise": "Thank you!",
    "farewell": "Goodbye!",
    "howAreYou": "Hello! I am fine and ready to help.",
    "close": "You are welcome. Tell me when you need me again.",
    "listening": "I am listening.",
    "explaining": "Go ahead, I am listening.",
    "obeying": "I do what you ask when I can, and say why when I cannot.",
    "updating": "I say when I have done each thing you ask, and why when I could not.",
}


def social(kind: str) -> str:
    """The reply to a greeting, thanks or praise."""
    return _SOCIAL.get(kind, "Hello!")


def refuse_negation(action: Term, describe: Describe | None = None) -> str:
    """'Don't drop the knife': the robot takes no standing constraints yet, and says so; with
    `describe`, naming what it was told not to touch ('not to release the knife')."""
    name = action.name if isinstance(action, Predicate) else str(action)
    what = _object_of(action, describe) if describe is not None and isinstance(action, Predicate) else ""
    return (f"I cannot take an instruction not to {verb(name)}{' ' + what if what else ''}: I do not keep such "
            "rules yet. Tell me what to do instead.")


# --- conditions in words -----------------------------------------------------------------------
_UNMET = {
    "holding": ("I am not holding {1}", "{0} is not holding {1}"),
    "touching": ("I am not touching {1}", "{0} is not touching {1}"),
    "reachable": ("{1} is out of my reach", "{1} is out of {0}'s reach"),
    "visible": ("I cannot see {1}", "{0} cannot see {1}"),
}


def condition_unmet(term: Term, describe: Describe = default_describe) -> str:
    """A condition that does not hold, as words: holding(self,cup) -> 'I am not holding the cup'."""
    negated = isinstance(term, Predicate) and term.name == "not" and term.arity == 1
    inner = term.args[0] if negated else term
    if not isinstance(inner, Predicate):
        return f"{term} is not so"
    args = [describe(str(a)) for a in inner.args]
    if negated:
        return f"{' and '.join(args) or 'it'} must not be {inner.name.replace('_', ' ')}"
    forms = _UNMET.get(inner.name)
    if forms and len(args) == 2:
        mine = str(inner.args[0]) == "self" or args[0] == "me"
        return (forms[0] if mine else forms[1]).format(*args)
    if len(args) == 1:
        return f"{args[0]} is not {inner.name.replace('_', ' ')}"
    return f"the condition {inner.name.replace('_', ' ')} of {' and '.join(args)} is not met"


_DIRECTIONS = ("up", "down", "left", "right", "forward", "forwards", "back", "backward", "backwards")


def is_direction(value: str) -> bool:
    """'left', 'up_a_bit': a direction argument, said without a preposition ('look left')."""
    return split_degree(value)[0] in _DIRECTIONS


_ROLE_AS_SAID = {"location": "thing", "var": "thing", "arg": "thing", "agent": "person"}


def _argument_words(name: str, arg: str, position: int) -> str:
    """One argument of a learned step in words: a variable by its role ('the object', 'the thing'),
    a constant as said ('up', 'the blue cup')."""
    if not arg.startswith("?"):
        return arg.replace("_", " ")
    role = arg[1:].rstrip("0123456789").strip("_")
    if role == "direction":
        return "the way you say" if position > 0 else "at the thing"  # move it <dir>; look at <it>
    return "the " + _ROLE_AS_SAID.get(role, role.replace("_", " "))


def step_words(name: str, args: Sequence[str]) -> str:
    """A learned step in words: graspObject(?object) -> 'grasp the object', moveObject(?object,up) ->
    'move the object up', look(?direction) (an object looked at) -> 'look at the thing'."""
    words = [_argument_words(name, a, i) for i, a in enumerate(args)]
    if name == "look" and args and not is_direction(args[0]) and not words[0].startswith("at "):
        words[0] = "at " + words[0]  # looking at a thing, not looking up
    return " ".join([verb(name)] + words)
