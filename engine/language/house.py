"""A house robot's commands said to an arm at one table (issue 27.1/27.4; docs/language/words.md
section 6): following ("follow me to the table"; going, "go to the kitchen", is motion.py's), working a device
("turn the shower on", "switch off the light"), and rooms and furniture as a destination or as
where a thing is ("bring the pillow to the couch of the bedroom", "take the laptop near the table
of the dining room"). None of these can be done here, and none is done in part: a grasp that
drops the destination is not what was asked. The command is refused in one sentence that says
it back from the robot's side and why ("I cannot take the cup to the dining room: I am an arm at
this table, not in the dining room.").

And a description of the place ("this is a bedroom", "it's a dining room with a glass table",
"we are in the kitchen"): taken as the person's word and said so; the robot knows only its table.

Which words name a room or a piece of a house is WordNet's: a noun the lexicon lacks whose most
frequent senses are a kind of a room or a building (`places.PLACE_KINDS`), of furniture, a fixture,
a home appliance, a storage space or a support (a shelf, a rack). Everything here is a shallow
reading of the words: it runs on every utterance, so it leaves at once when no word is one of these."""

from __future__ import annotations

import functools
import re

from engine.language import places
from engine.nlu import dictionary, wordnet

HOUSE_KINDS = frozenset({
    3405725,  # furniture (a couch, a bed, a counter, a desk, a cabinet)
    3354613,  # fixture (a sink, a shower, a toilet bowl)
    3528263,  # home appliance (a fridge, a stove, a dishwasher)
    4328946,  # storage space (a cupboard, a closet, a drawer)
    4359589,  # support (a shelf, a rack)
})
ROOM_KINDS = places.BUILT_PLACES  # a room, a building, a passage, an establishment ("the corner" is a location)
SENSES = 2  # "microwave": radiation first, the oven second
DEPTH = 8
ROOM_ENDING = "room"  # "diningroom", "bedroom": a compound a dictionary may lack
ELSEWHERE = frozenset({"upstairs", "downstairs", "outdoors", "abroad"})

FOLLOWING = frozenset({"follow", "accompany", "escort", "guide", "lead", "chase", "join"})
GOING = frozenset({"go", "come", "walk", "drive", "head", "run", "move", "navigate", "proceed", "travel", "hurry",
                   "step", "return", "enter", "leave", "exit", "approach", "get"})  # "turn to your right" is a look
TOWARDS = frozenset({"to", "into", "towards", "toward", "across", "through", "inside", "in", "out", "up", "down",
                     "upstairs", "downstairs", "outside", "over", "back", "home", "along", "past", "around", "here",
                     "there", "forward", "forwards", "straight", "until"})  # ("go ahead and ...": a discourse opener)
WORKING = frozenset({"turn", "switch", "flip", "flick", "power"})  # ("put down what you are holding" is a placement)
WORKED = frozenset({"on", "off", "up", "down"})
DEVICE_VERBS = frozenset({"dim", "brighten", "unplug", "plug", "mute", "unmute"})  # (opening: places.py, unknown_words)  # ("stop the current task" stops the robot; "start the dishwasher": a thing of a house)
CLAUSE_ENDS = frozenset({",", "then", ";", "."})
BODY = frozenset({"hand", "hands", "gripper", "fingers", "finger", "fist", "claw", "arm", "eyes", "grip", "left", "right"})
SERIAL_GOING = frozenset({"go", "come"})  # "go get", "come grab": a verb of going said before the verb asked for
LET = (("let", "us"), ("let", "'s"), ("lets",))
ASKING = tuple(tuple(a.split()) for a in (
    "can you", "could you", "would you", "will you", "can you please", "could you please", "would you please",
    "i want you to", "i need you to", "i really need you to", "i would like you to", "you should", "you can",
    "you could", "you need to", "you have to", "you must", "please"))

_FROM_MY_SIDE = {"me": "you", "my": "your", "mine": "yours", "myself": "yourself", "us": "you", "our": "your",
                 "ours": "yours", "your": "my", "yours": "mine", "yourself": "myself", "i": "you", "you": "I"}
_AGREEING = (("I are", "I am"), ("you am", "you are"), ("'s", "is"))
ARM_FIXED = "I am an arm fixed to this table"


def reply(text: str, robot_name: str, kinds: frozenset[str] = frozenset()) -> str | None:
    """What the robot says to a command it cannot do here (`refused`) or a description of the
    place (`described`); None for any other words (most utterances, told apart at once). `kinds`:
    the kinds of thing in the robot's world ("cup", "block")."""
    from engine.nlu import utterances
    from engine.nlu.lexicon import load

    lexicon = load()
    said = _without_board_restatements(utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name,
                                                                   commas=True), lexicon)
    if not _may_name_elsewhere(said, lexicon):
        return None
    return refused(text, robot_name, kinds) or described(text, robot_name)


def _may_name_elsewhere(ws: list[str], lexicon) -> bool:
    """Whether the words could be a command of going, following or working a device, or name a
    place: a word the lexicon lacks, or one of those verbs where it would open such a command."""
    said = set(ws)
    if FOLLOWING & said or DEVICE_VERBS & said:
        return True
    if any(w in GOING and after in TOWARDS or w in WORKING and after in WORKED for w, after in zip(ws, ws[1:])):
        return True
    if WORKING & said and ws[-1] in WORKED:  # "turn the radio off"
        return True
    unknown = (w for w in ws if w.isalpha() and not lexicon.knows(w) and not lexicon.is_function_word(w))
    return any(w in ELSEWHERE or _a_room(w, lexicon) or _of_a_house(w, lexicon) for w in unknown)


def refused(text: str, robot_name: str, kinds: frozenset[str] = frozenset()) -> str | None:
    """The one sentence that refuses a command of going, following, working a device or naming a
    room or a piece of furniture that is not at this table; None for anything else."""
    from engine.nlu.lexicon import load

    lexicon = load()
    ws = _command_words(text, lexicon, robot_name)
    if len(ws) < 2 or not _a_verb(ws[0], lexicon):
        return None
    room, thing = _named_place(ws, lexicon)
    if ws[0] in FOLLOWING:
        return _cannot(ws, len(ws), f"{ARM_FIXED}.", text)
    if _going_at(ws, lexicon) is not None:  # "walk to the sink": a move of its own, refused by engine/language/motion.py
        return None
    worked = _device(ws, lexicon, kinds)
    if worked is None and ws[0] not in lexicon.verb_words:  # "deliver the stapler to the copy room": the
        return None  # verb it lacks is what is refused, and how to teach it said (unknown_words)
    if room is None and thing is None and worked is None:
        return None
    where = room if room is not None else thing if thing is not None else worked
    end = _clause_end(ws, where[0], lexicon)
    noun = " ".join(ws[where[0]:where[1]])
    if noun in ELSEWHERE:
        return _cannot(ws, end, f"{ARM_FIXED}.", text)
    if room is not None:
        return _cannot(ws, end, f"I am an arm at this table, not in the {noun}.", text)
    plural = dictionary.lemma(ws[where[1] - 1], dictionary.NOUN) != ws[where[1] - 1]
    return _cannot(ws, end, f"I am an arm at this table, and there {'are' if plural else 'is'} no {noun} here.", text)


def _command_words(text: str, lexicon, robot_name: str) -> list[str]:
    """The words of a command: addressing, politeness and a request's frame taken off ("can you",
    "I want you to"), and a "let's" said first."""
    from engine.nlu import reasons, requests, utterances

    ws = utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name, commas=True)
    ws = requests.without_frames(ws, robot_name, lambda w: w in lexicon.verb_words or dictionary.is_verb(w))
    ws = reasons.without_purpose(ws, lexicon)[0]  # "so as to make room": no room is a place said
    ws = utterances.with_location_joined(_without_board_restatements(ws, lexicon), lexicon)  # "find my cup it should be in the kitchen"
    for frame in sorted(LET + ASKING, key=len, reverse=True):
        if tuple(ws[:len(frame)]) == frame:
            ws = ws[len(frame):]
            break
    while ws and ws[0] in (",", "just", "now", "please", "then"):
        ws = ws[1:]
    if len(ws) > 2 and ws[0] in SERIAL_GOING and ws[1] in lexicon.verb_words and ws[1] not in TOWARDS:
        ws = ws[1:]  # "let's go get my book in the living room": the getting is what is asked
    return ws


def _without_board_restatements(ws: list[str], lexicon) -> list[str]:
    """'put X above Y in the same vertical line': what restates a placement names no place (engine/nlu/board_adjuncts.py)."""
    from engine.nlu import board_adjuncts

    return board_adjuncts.without_restatements(ws, lexicon.placement_words)[0]


def _a_verb(word: str, lexicon) -> bool:
    return (word in lexicon.verb_words or dictionary.is_verb(word)) and not lexicon.is_function_word(word)


def _named_place(ws: list[str], lexicon) -> tuple[tuple[int, int] | None, tuple[int, int] | None]:
    """Where the words name a room (with its compound: "dining room") and a piece of a house
    ("couch", "sink top"), each (start, end) or None; the first of each."""
    room = thing = None
    for i, w in enumerate(ws):
        if room is None and (w in ELSEWHERE and i > 0 or _a_room(w, lexicon) and _in_a_place_slot(ws, i, lexicon)):
            room = (_compound_start(ws, i, lexicon), i + 1)
        elif thing is None and _of_a_house(w, lexicon) and _in_a_place_slot(ws, i, lexicon):
            thing = (i, i + 1)
    return room, thing


PLACE_WORDS = frozenset({"on", "onto", "in", "into", "inside", "to", "towards", "toward", "from", "off", "of", "at",
                         "near", "by", "beside", "under", "underneath", "below", "above", "behind", "next", "out",
                         "across", "through", "past", "front", "top", "side", "over", "around", "along", "within"})
MOST_NOUN_PHRASE = 5  # the words of a noun phrase before its noun, at most ("the big old wooden kitchen")


def _in_a_place_slot(ws: list[str], i: int, lexicon) -> bool:
    """Whether the noun at i is said where a place is ("to the couch", "near the table of the
    kitchen", "from the counter"), not as a thing acted on among others ("the plate and the lamp")."""
    for j in range(i - 1, max(-1, i - 1 - MOST_NOUN_PHRASE), -1):
        if ws[j] in PLACE_WORDS:
            return True
        if ws[j] in (",", "and", "or") or j == 0:
            return False
    return False


def _compound_start(ws: list[str], i: int, lexicon) -> int:
    """The first word of a compound ending at i ("dining room", "guest room", "laundry room")."""
    start = i
    while (start > 0 and ws[start - 1].isalpha() and not lexicon.is_function_word(ws[start - 1])
           and not lexicon.knows(ws[start - 1]) and _an_unknown_noun(ws[start - 1], lexicon)
           and ws[start - 1] not in GOING):
        start -= 1
    return start


def _a_room(word: str, lexicon) -> bool:
    if not word.isalpha() or lexicon.knows(word) or lexicon.is_function_word(word):
        return False
    return (word.endswith(ROOM_ENDING) and len(word) > len(ROOM_ENDING) + 2) or _of_kinds(word, ROOM_KINDS, 1)


def _of_a_house(word: str, lexicon) -> bool:
    if not word.isalpha() or lexicon.knows(word) or lexicon.is_function_word(word):
        return False
    return _of_kinds(word, HOUSE_KINDS, SENSES)


@functools.lru_cache(maxsize=4096)
def _of_kinds(word: str, kinds: frozenset[int], senses: int) -> bool:
    """Whether one of a noun's first `senses` senses is a kind of `kinds`, by WordNet."""
    if not wordnet.available():
        return False
    found = wordnet.senses(word, wordnet.NOUN) or wordnet.senses(dictionary.lemma(word, dictionary.NOUN), wordnet.NOUN)
    for sense in found[:senses]:
        if sense.offset in kinds or any(s.offset in kinds for s, _ in wordnet.hypernym_closure(
                wordnet.NOUN, sense, DEPTH)):
            return True
    return False


def _going_at(ws: list[str], lexicon) -> int | None:
    """Where a clause opens with a move of the robot's own ("walk to the sink", "turn right and walk
    to the stove", "continue through the doorway": the lexicon's phrases of moving oneself, or a verb
    of going before where it goes); None when no clause does ("go get the cup" asks for the cup)."""
    from engine.language import motion

    for i, w in enumerate(ws):
        if not (i == 0 or ws[i - 1] in CLAUSE_ENDS or ws[i - 1] == "and"):
            continue
        if w in GOING and i + 1 < len(ws) and ws[i + 1] in TOWARDS:
            if w in ("get", "put") and ws[i + 1] not in ("to", "into", "upstairs", "downstairs", "inside", "out"):
                continue
            return i
        said = motion.going_said(ws[i:], lexicon)  # "continue through the doorway", "back up to the wall"
        if said and (i + said == len(ws) or ws[i + said] in TOWARDS):
            return i
    return None


def _device(ws: list[str], lexicon, kinds: frozenset[str]) -> tuple[int, int] | None:
    """The thing a device verb works when the robot has no word for it ("turn the shower on",
    "switch off the light", "open the fridge") or none is in its world ("close the door"), (start,
    end); None otherwise (the robot's own hand, a thing on its table: "close the plate" has a reply
    of its own)."""
    verb, rest = ws[0], ws[1:]
    worked = verb in WORKING and (rest[0] in WORKED or WORKED & set(rest))
    if not (worked or verb in DEVICE_VERBS):
        return None
    for i, w in enumerate(ws[1:], 1):
        if w in CLAUSE_ENDS or w == "and":
            break
        if w in lexicon.closed_class or w in BODY or w in kinds or w == "table":
            continue
        if _an_unknown_noun(w, lexicon) or lexicon.word_kind(w) == "noun":
            end = i + 1
            while end < len(ws) and _an_unknown_noun(ws[end], lexicon):
                end += 1  # "the air conditioner", "the tv remote"
            return (i, end)
    return None


def _an_unknown_noun(word: str, lexicon) -> bool:
    return (word.isalpha() and word not in WORKED and not lexicon.knows(word) and not lexicon.is_function_word(word)
            and _a_noun(word))


def _a_noun(word: str) -> bool:
    return dictionary.NOUN in dictionary.kinds(word) or bool(wordnet.available() and wordnet.senses(word, wordnet.NOUN))


def _clause_end(ws: list[str], at: int, lexicon) -> int:
    """Where the clause with word `at` ends: at a comma, "then", or an "and" before a verb."""
    for i in range(at, len(ws)):
        if ws[i] in CLAUSE_ENDS or (ws[i] == "and" and i + 1 < len(ws) and _a_verb(ws[i + 1], lexicon)
                                    and ws[i + 1] not in ("the", "a")):
            return i
    return len(ws)


def _cannot(ws: list[str], end: int, why: str, text: str) -> str:
    """'I cannot <the command's words up to `end`, from the robot's side>: <why>', a name said
    with capitals kept ("follow Ada")."""
    capitals = {w.lower(): w for w in _SAID.findall(text)[1:] if w[:1].isupper() and w.lower() != w}
    said = " ".join(capitals.get(w, _FROM_MY_SIDE.get(w, w) if w != "you" else w) for w in ws[:end] if w != ",")
    return f"I cannot {said}: {why}"


_SAID = re.compile(r"[A-Za-z]+")


# ---- descriptions of the place -------------------------------------------------------------------
DEICTIC = frozenset({"this", "that", "it", "here"})
BE = frozenset({"is", "'s", "are", "am"})
WE_ARE = frozenset({"we", "you", "i"})
OPENERS = frozenset({"a", "an", "the", "my", "our", "your", "his", "her", "their"})
AFTER_THE_ROOM = frozenset({"with", "of", "in", "and", "now", "here", "there", "where", "that", "which", "for", "on",
                            "at", "upstairs", "downstairs"})


def described(text: str, robot_name: str) -> str | None:
    """'this is a bed room', "it's a diningroom with a table of glass in it", 'we are in the
    kitchen', 'this room is the study': the person's word taken and said so, from the robot's
    side; None for any other words."""
    from engine.nlu.lexicon import load
    from engine.nlu import utterances

    lexicon = load()
    ws = [w for w in utterances.strip_addressing(utterances.words(text, lexicon), lexicon, robot_name) if w != ","]
    at = _place_said_at(ws)
    if at is None:
        return None
    if at >= len(ws) or ws[at] not in OPENERS:  # "that is how you store the cup": a lesson's end
        return None
    i = at + 1
    while i < len(ws) and ws[i].isalpha() and not _a_room(ws[i], lexicon) and ws[i] != "room" \
            and not lexicon.is_function_word(ws[i]) and ws[i] not in lexicon.verb_words:
        i += 1  # the modifiers before the room's name ("a small office", "the laundry room")
    if i >= len(ws) or i - at > 4 or not (_a_room(ws[i], lexicon) or ws[i] == "room" and i > at + 1):
        return None
    if i + 1 < len(ws) and ws[i + 1] not in AFTER_THE_ROOM:  # "this is the store cupboard": no room
        return None
    said = " ".join(_FROM_MY_SIDE.get(w, w) for w in ws)
    for wrong, right in _AGREEING:
        said = said.replace(wrong, right)
    return f"I take it that {said}; I know only this table and what is on it."


def _place_said_at(ws: list[str]) -> int | None:
    """Where the predicate naming the place begins: after "this is", "it's", "here is", "we are
    in", "this room is", "the room you are in is"; None when the words do not open that way."""
    if len(ws) < 3:
        return None
    if ws[0] in DEICTIC and ws[1] in BE:
        return 2
    if ws[0] in WE_ARE and ws[1] in BE:
        j = 2 + (ws[2] in ("now", "here", "already"))
        return j + 1 if j < len(ws) and ws[j] == "in" else None
    if ws[0] in ("this", "the") and ws[1] in ("room", "place"):
        j = next((k for k in range(2, min(len(ws), 7)) if ws[k] in BE and k + 1 < len(ws)
                  and ws[k + 1] in OPENERS), None)  # "this room is the study", "the room you are in is a kitchen"
        return None if j is None else j + 1
    return None
