"""Places a person names that are not in the robot's world ("the kitchen", "the conference room",
"throughout the building"): the robot is an arm at one table, so an utterance it did not
understand because of such a place is answered in one sentence that says so, not as words it
did not understand.

A word is a place when WordNet says its most frequent sense as a noun is a kind of a
room, a building, an establishment, a passage, a road or a geographic location (`PLACE_KINDS`, within `DEPTH`
steps): "kitchen" (a room), "house" (a building), "hallway" (a passage), "city" (a location), "office" (an establishment), "doorway" (an entrance);
"drawer", "door" and "shelf" are parts of things, not places. The words the lexicon lacks said just
before it are its name too ("the conference room")."""

from __future__ import annotations

from engine.nlu import dictionary, wordnet
from engine.nlu.lexicon import load
from engine.nlu.meant import said_words

PLACE_KINDS = frozenset({
    4105893,  # room
    2913152,  # building, edifice
    3895293,  # passage (a corridor, a hallway)
    4096066,  # road, route
    27167,  # location (a region, a city)
    3297735,  # establishment (an office, a shop)
    3290771,  # entrance, entranceway (a doorway, a gateway)
})
SENSES = 1
DEPTH = 8
# A thing acted on is a place only when it is a room, a building, a passage, a road, an
# establishment or an entrance: "the edge of the plate" is a location too, a part of a thing.
BUILT_PLACES = PLACE_KINDS - {27167}


def is_place(word: str, kinds: frozenset[int] = PLACE_KINDS) -> bool:
    """Whether an English noun names a place (see the module's note), of `kinds`."""
    if not wordnet.available() or not word.isalpha() or dictionary.NOUN not in dictionary.kinds(word):
        return False
    lemma = dictionary.lemma(word, dictionary.NOUN)
    for sense in wordnet.senses(lemma, wordnet.NOUN)[:SENSES]:
        if sense.offset in kinds or any(s.offset in kinds for s, _ in wordnet.hypernym_closure(
                wordnet.NOUN, sense, DEPTH)):
            return True
    return False


# Locations that are parts of a thing ("the side of the block", "the far corner", "the top edge"):
# WordNet files them under location too, but they are on this table, never a place it is not in.
THING_PARTS = frozenset({
    8630039,  # region: the extended spatial location of something (a side, a top, an edge, an end, a tip)
    8497294,  # area (a corner, a centre, a middle)
    8620061,  # point (a spot, a position, the left)
})
PART_SENSES = 2


def thing_part(word: str) -> bool:
    """Whether a noun names a part of a thing or a spot on the table, by one of its first senses
    (not a room, a building, a passage, a road, an establishment or an entrance)."""
    if not wordnet.available() or not word.isalpha() or is_place(word, BUILT_PLACES):
        return False
    lemma = dictionary.lemma(word, dictionary.NOUN)
    for sense in wordnet.senses(lemma, wordnet.NOUN)[:PART_SENSES]:
        up = {s.offset for s, _ in wordnet.hypernym_closure(wordnet.NOUN, sense, DEPTH)}
        if sense.offset in THING_PARTS or sense.offset not in PLACE_KINDS and up & THING_PARTS and not up & REGIONS_ELSEWHERE:
            return True
    return False


REGIONS_ELSEWHERE = frozenset({8574314})  # geographical area (a park, a city, a field)


def place_named(text: str, unknown: list[str], robot_name: str) -> str | None:
    """The first place the utterance names among the words not understood, with the unknown
    words said just before it ("conference room"); None when it names none. A part of a thing
    ("surrounded on three sides", "by its edge") names no place: the line is read as it can be."""
    ws = said_words(text, robot_name)
    for i, w in enumerate(ws):
        if w in unknown and is_place(w) and not thing_part(w):
            start = i
            while start > 0 and ws[start - 1] in unknown and dictionary.NOUN in dictionary.kinds(ws[start - 1]):
                start -= 1
            return " ".join(ws[start : i + 1])
    return None


def reply(text: str, unknown: list[str], robot_name: str) -> str | None:
    """What the robot says to an utterance it did not understand that names a place it is not in:
    a command is refused, anything else answered; None when no place is named."""
    if not unknown:
        return None
    place = place_named(text, unknown, robot_name)
    if place is None:
        return None
    ws, lexicon = said_words(text, robot_name), load()
    if ws and (ws[0] in lexicon.verb_words or dictionary.is_verb(ws[0])) and not lexicon.is_function_word(ws[0]):
        return no_such_place(place)
    return f"I know only this table and what is on it, so I cannot tell you about the {place}."


def no_such_place(place: str) -> str:
    return f"Sorry, I cannot do that: there is no {place} here, I am an arm at this table."


def place_acted_on(semantics) -> str | None:
    """What the robot says to a command whose thing is a place it is not in ("find the kitchen",
    "look for a doorway"): that place is no thing on its table; None for any other command."""
    from engine.language import acts
    from schemas.terms import Predicate, conjuncts

    if acts.core(semantics) is None or not isinstance(semantics, Predicate) or semantics.arity != 3:
        return None
    lexicon = load()
    for p in conjuncts(semantics.args[2])[1:]:
        if isinstance(p, Predicate) and p.arity == 1 and not lexicon.knows(p.name) and is_place(p.name, BUILT_PLACES):
            return no_such_place(p.name.replace("_", " "))
    return None


# ---- things that open and close, and the table itself (words, issue 27.4) ------------------------
# "Close the plate.": the robot has no action that opens or closes, and a plate is nothing that does;
# "close the box" names a container, which it could be taught to close. WordNet says which: a thing
# opens and closes when one of its first senses is a kind of these (within `OPENS_DEPTH` steps) and
# not of tableware (WordNet files a cup and a spoon under containers too).
OPENS_KINDS = frozenset({
    3094503,  # container (a box, a jar, a drawer, a cup)
    3795580,  # movable barrier (a door, a gate, a lid)
    3080309,  # compartment
    4105893,  # room (a pantry, a closet)
    3528263,  # home appliance (a fridge, a microwave)
})
OPEN_WARE = frozenset({4381994})  # tableware (a cup, a spoon, a dish): a container that has no lid
OPENS_DEPTH = 6
OPENING = frozenset({"open", "close", "shut", "lock", "unlock", "seal", "unseal", "unlatch", "latch"})


def opens_and_closes(kind: str) -> bool:
    """Whether a kind of thing ("box", "plate") is one that opens and closes, by WordNet."""
    if not wordnet.available() or not kind.replace("_", "").isalpha():
        return True  # not known to be otherwise: it could be taught
    for sense in wordnet.senses(kind.replace("_", " "), wordnet.NOUN)[:2]:
        kinds = {sense.offset} | {s.offset for s, _ in wordnet.hypernym_closure(wordnet.NOUN, sense, OPENS_DEPTH)}
        if kinds & OPENS_KINDS and not kinds & OPEN_WARE:
            return True
    return False


def opening_verb(text: str, robot_name: str) -> str | None:
    """The verb of opening or closing an utterance opens with ("close", "shut"), or None."""
    ws = said_words(text, robot_name)
    return ws[0] if ws and ws[0] in OPENING else None


def cannot_open(verb: str, thing: str, kind: str) -> str:
    """'Close the plate.' (one in sight): that it has no such action, and whether it could learn it."""
    if opens_and_closes(kind):
        return (f"I do not know how to {verb} {thing} yet. You can teach me: say "
                f"'I will teach you how to {verb} {thing}'.")
    noun = kind.replace("_", " ")
    return f"I cannot {verb} {thing}: {_a(noun)} does not open or close."


def _a(noun: str) -> str:
    return f"{'an' if noun[:1] in 'aeiou' else 'a'} {noun}"


TABLE = "table"
SEEING = frozenset({"look", "findObject", "pointTo"})  # actions that may be done at the table itself
SETTING = frozenset({"set", "lay", "clear", "prepare", "arrange", "tidy", "clean", "wipe"})


ASKED_WHERE = frozenset({"askWhere", "askAbout"})  # "where is the table?", "describe the table"
_FOUND = frozenset({"findObject", "pointTo"})
_TABLE_WORDS = ("table", "tabletop")


def the_table_asked_after(semantics) -> str | None:
    """'Where is the table?', 'describe the table', 'find the table', 'point at the table': the
    table is what the things stand on, not a thing the robot sees ('I do not see a table' was
    wrong); said where it is. None for anything else."""
    from engine.language import acts
    from schemas.terms import Predicate, conjuncts

    if not isinstance(semantics, Predicate) or semantics.arity != 3:
        return None
    parts = conjuncts(semantics.args[2])
    core = parts[0]
    asked = semantics.name == "QUESTION" and isinstance(core, Predicate) and core.name in ASKED_WHERE and core.arity == 1
    found = acts.core(semantics) is not None and acts.core(semantics).name in _FOUND and core.arity == 2
    if not (asked or found) or not any(Predicate(word, (core.args[-1],)) in parts[1:] for word in _TABLE_WORDS):
        return None
    return "The table is the one I work at, right in front of me: the things I see stand on it."


def looked_at_the_table(semantics):
    """'Look at the table': looking down at it (the table is no thing to turn to)."""
    from engine.language import acts
    from schemas.terms import Constant, Predicate, conjuncts

    core = acts.core(semantics)
    if core is None or core.name != "look" or core.arity != 2 or Predicate(TABLE, (core.args[1],)) not in conjuncts(semantics.args[2])[1:]:
        return semantics
    return Predicate(semantics.name, semantics.args[:2] + (Predicate("look", (core.args[0], Constant("down"))),))


def table_itself(semantics, text: str, robot_name: str) -> str | None:
    """A command whose object is the table the robot works at ("grab the table", "set the table"),
    not a thing on it: the table is no object of its actions, so "I could not find a table" would
    be wrong. "Set the table" and the like are a task it has not learned (said how to teach it);
    any other verb is refused, saying what it can act on. None for any other command."""
    from engine.language import acts
    from engine.wording import generate
    from schemas.terms import Predicate, conjuncts

    core = acts.core(semantics)
    if core is None or core.arity != 2 or not isinstance(semantics, Predicate) or semantics.arity != 3 \
            or core.name in SEEING:
        return None  # "look at the table", "find the table": the_table_asked_after, looked_at_the_table
    thing = core.args[1]
    if Predicate(TABLE, (thing,)) not in conjuncts(semantics.args[2])[1:]:
        return None
    ws = said_words(text, robot_name)
    verb = ws[0] if ws else ""
    base = verb if verb in SETTING else dictionary.lemma(verb, dictionary.VERB)  # "lay", not "lie"
    if base in SETTING:
        task = f"{base} the table"
        return f"I do not know how to {task} yet. You can teach me: say 'I will teach you to {task}'."
    return f"I cannot {generate.verb(core.name)} the table: it is the table I work at; I can act on the things on it."

