"""Places a person names that are not in the robot's world ("the kitchen", "the conference room",
"throughout the building"): the robot is an arm at one table, so an utterance it did not
understand because of such a place is answered in one sentence that says so, not as words it
did not understand.

A word is a place when WordNet says its most frequent sense as a noun is a kind of a
room, a building, an establishment, a passage, a road or a geographic location (`PLACE_KINDS`, within `DEPTH`
steps): "kitchen" (a room), "house" (a building), "hallway" (a passage), "city" (a location), "office" (an establishment);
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
})
SENSES = 1
DEPTH = 8


def is_place(word: str) -> bool:
    """Whether an English noun names a place (see the module's note)."""
    if not wordnet.available() or not word.isalpha() or dictionary.NOUN not in dictionary.kinds(word):
        return False
    lemma = dictionary.lemma(word, dictionary.NOUN)
    for sense in wordnet.senses(lemma, wordnet.NOUN)[:SENSES]:
        if sense.offset in PLACE_KINDS or any(s.offset in PLACE_KINDS for s, _ in wordnet.hypernym_closure(
                wordnet.NOUN, sense, DEPTH)):
            return True
    return False


def place_named(text: str, unknown: list[str], robot_name: str) -> str | None:
    """The first place the utterance names among the words not understood, with the unknown
    words said just before it ("conference room"); None when it names none."""
    ws = said_words(text, robot_name)
    for i, w in enumerate(ws):
        if w in unknown and is_place(w):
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
        return f"Sorry, I cannot do that: there is no {place} here, I am an arm at this table."
    return f"I know only this table and what is on it, so I cannot tell you about the {place}."
