"""Asking the robot to remember a thing, as the users of a tabletop arm typed it (docs/language/aalborg.md):
"remember this object it is a hammer", "save detected object as can", "this is a grey can please remember
it", "look this small grey object here is called a marble got it", "save this object to your memory".
A memory verb (remember, save, store, learn, memorise, keep ... in mind) with the thing (said, or the one
in focus), where it is kept (to your memory, in your database: adding nothing) and a name given by "as",
by a clause ("it is (called) a marble", "we call it ...") or said first ("this is a marble, remember
it"). What is said of the thing's looks after its name is left out and said so: the robot goes by what it
sees. Recognised here; decided as a naming by engine/language/naming.py."""

from __future__ import annotations

import re
from typing import NamedTuple

_LEAD = (r"^(?:(?:please|ok|okay|look|hey|so|now|and|robot|{name}|i want you to|i would like you to|can you|could you"
         r"|will you|would you|try to)\s+)*")
_VERB = r"(?P<verb>remember|save|store|learn|memori[sz]e|keep)"
_THING = r"(?P<what>(?:this|that|it|the|a|an|one|object|item|thing|detected|new)(?: [a-z0-9'-]+)*?)"
_PLACE = (r"(?:(?:to|in|into|inside|on) (?:your |the )?(?:memory|memories|database|mind|head|system|brain|storage"
          r"|hard drive|hard disk|disk|drive|files|records)|for (?:future|later|next) (?:tasks|use|time)|for later)")
_NAMING = r"(?:it is|its called|its named|this is|that is|its name is|we call it|call it|you can call it|which is|here is)"
# "remember this object it is a hammer", "save in your memory an object ... called an apple", "save it as widget"
_ASKED = (_VERB + rf"(?: {_PLACE})?(?: {_THING})?(?: (?P<place>{_PLACE}))?"
          rf"(?: (?:as (?P<as>.+)|(?P<clause>{_NAMING}(?: .+)?)))?$")
# "learn white bottle", "remember red cube": a name said with no article, for the thing in focus
_BARE = r"(?P<verb>remember|learn|memori[sz]e) (?P<bare>[a-z][a-z0-9'-]*(?: [a-z][a-z0-9'-]*){0,3})$"
_NOT_A_NAME = frozenset({"the", "a", "an", "this", "that", "it", "my", "your", "is", "are", "how", "to", "that", "what", "where", "when", "why", "who", "which", "if", "me", "you", "us",
                         "everything", "all", "them", "those", "these", "again", "more", "about", "from", "with"})
# "this is a grey can please remember it", "it is a mouth remember", "this is a sprocket remember that"
_NAMED_FIRST = (rf"(?P<clause>(?:this|that|it) is (?:an? |the )?.+?) (?:please )?(?P<verb>remember|save|store|learn|memori[sz]e)"
                r"(?: (?:it|that|this|this one))?(?: (?:got it|ok|okay|thanks|thank you))?$")
# "look this small grey object here is called a marble got it"
_CALLED = (r"(?P<what>(?:this|that|it|the)(?: [a-z0-9'-]+)*?) (?:here )?is (?:called|named) (?P<clause>.+)$")
_NAME_AFTER = re.compile(r"(?:^|\b)(?:called|named|is|call it|as)\s+(?P<name>.+)$")
_CALLED_IN = re.compile(r"\b(?:called|named)\s+(?P<name>.+)$")  # "an object that is red ... and it is called X"
_ARTICLE = re.compile(r"^(?:an?|the|my|our)\s+")
# where a name ends and the rest of a description begins ("a computer tool the colour of this tool is ...")
_NAME_ENDS = frozenset({"the", "its", "it", "it's", "and", "with", "tag", "that", "which", "got", "please", "remember",
                        "save", "this", "in", "is", "ok", "okay", "thanks", "now", "so", "then", "but", "because"})
MAX_NAME_WORDS = 4
_GENERIC = frozenset({"this", "that", "it", "the", "a", "an", "one", "object", "item", "thing", "detected", "new"})
_FILLERS = frozenset({"got", "it", "ok", "okay", "thanks", "thank", "you", "please", "remember", "that", "this"})


class Remembered(NamedTuple):
    what: str  # the description of the thing ("this object", "the red block"); "it" when none was said
    name: str  # the name given ("marble", "computer tool"); "" when none was
    left_out: bool  # more was said of the thing than its name (its looks, its size)
    verb: str = ""  # the memory verb said ("store"): a learned action of that name is meant instead


def normalised(text: str) -> str:
    """Lower case, apostrophes straight, punctuation gone, "it's" spelled out."""
    plain = re.sub(r"[.,!?;:]+", " ", text.lower().replace("’", "'"))
    plain = re.sub(r"\b(it|that|what)'s\b", r"\1 is", plain)
    return " ".join(plain.split())


def recognise(text: str, robot_name: str = "simon", learned=lambda verb: False) -> Remembered | None:
    """The thing asked to be remembered and its name, if the utterance asks that; None for any other
    and when its memory verb is an action the person taught (`learned(verb)`: "store the knife")."""
    said = _recognised(text, robot_name)
    return None if said is None or said.verb and learned(said.verb) else said


def _recognised(text: str, robot_name: str) -> Remembered | None:
    plain = normalised(text)
    if not re.search(r"\b(?:remember|save|store|learn|memori[sz]e|keep|called|named)\b", plain):
        return None  # every other utterance: nothing more is tried
    lead = _LEAD.format(name=re.escape(robot_name.lower()))
    m = re.match(lead + _ASKED, plain)
    if m and _asks_to_remember(m):
        what = _thing_said(m.group("what"))
        name, left = _name_of(m.group("as"), m.group("clause"))
        what = _described_by(what, m.group("clause") or "")
        return Remembered(what, name, left, m.group("verb"))
    m = re.match(lead + _BARE, plain)
    if m and not _NOT_A_NAME.intersection(m.group("bare").split()):  # "learn white bottle": the thing in focus named
        return Remembered("it", " ".join(m.group("bare").split()[:MAX_NAME_WORDS]), False, m.group("verb"))
    m = re.match(lead + _NAMED_FIRST, plain)
    if m:
        name, left = _name_of(None, m.group("clause"))
        return Remembered("it", name, left, m.group("verb")) if name else None
    m = re.match(lead + _CALLED, plain)
    if m:
        name, left = _name_of(None, "called " + m.group("clause"))
        return Remembered(_thing_said(m.group("what")), name, left) if name else None
    return None


def _asks_to_remember(m: re.Match) -> bool:
    """Not "remember the cup is red" (a statement to keep) nor "keep the cup" (holding it)."""
    what = m.group("what") or ""
    if re.search(r"\b(?:is|are|was|were|how|to)\b", what):
        return False
    if m.group("verb") in ("save", "store") and what and not (m.group("place") or m.group("as") or m.group("clause")) \
            and (m.group("verb") == "store" or not _GENERIC.issuperset(what.split())):
        return False  # "store the cup", "save the knife": putting it away, an action to learn ("save this object": kept)
    return m.group("verb") != "keep" or bool(m.group("place")) and "mind" in m.group("place")


def _thing_said(what: str | None) -> str:
    """The description to resolve: "this new object" -> "this object"; "it" when none was said."""
    words = [w for w in (what or "").split() if w not in ("new", "detected", "one")]
    if not words:
        return "it"
    if words[0] in ("object", "item", "thing"):
        words = ["this", *words]
    if words[-1] in ("this", "that"):
        return "it"
    return " ".join(words)


def _described_by(what: str, clause: str) -> str:
    """ "an object that is red coloured ... called a brick": the thing the clause describes, "the red
    object" (the robot finds it by the first word said of it); any other description as it was."""
    said_of = re.match(r"^(?:that|which) is (?P<word>[a-z]+)", clause)
    if said_of is None or what.split()[0] not in ("a", "an"):
        return what
    return f"the {said_of.group('word')} {what.split()[-1]}"


def _name_of(as_said: str | None, clause: str | None) -> tuple[str, bool]:
    """The name in "as a widget" or in "it is called a computer tool the colour of ...", and whether
    more was said after it."""
    if as_said is not None:
        tail = as_said
    elif clause:
        found = _CALLED_IN.search(clause) or _NAME_AFTER.search(clause)
        if found is None:
            return "", False
        tail = found.group("name")
        while True:  # "it is called a gizmo": the last naming word
            again = _NAME_AFTER.search(tail)
            if again is None or again.start() != 0:
                break
            tail = again.group("name")
    else:
        return "", False
    words = _ARTICLE.sub("", tail).split()
    name: list[str] = []
    for w in words:
        if w in _NAME_ENDS or len(name) == MAX_NAME_WORDS:
            break
        name.append(w)
    rest = [w for w in words[len(name):] if w not in _FILLERS]
    return " ".join(name), bool(rest)


# ---- deciding ------------------------------------------------------------------------------------------
def decide(nlu, language, state, seq: int, speaker: str, said: Remembered, refs, knows, robot_name: str) -> list:
    """The thing found and named (a `thing_named` event), agreed with when the name is its kind, or
    said to be known already when no name was given; one reply."""
    from engine.language import naming
    from engine.wording import generate
    from engine.wording.said import say

    w = state.world
    entity, why = _thing_meant(nlu, state, refs, speaker, robot_name, naming.spelled_out(language.naming, w, said.what))
    if entity is None:
        return [say(seq, generate.sentence(f"Sorry, I cannot tell what to remember: {why}"), speaker)]
    phrase = generate.object_phrase(w.objects, entity)
    if not said.name:
        return [say(seq, f"I know {phrase} already: I see it here. Tell me what to call it and I will use that name.",
                    speaker)]
    named, _ = naming.thing_described(nlu, state, refs, speaker, robot_name, f"the {said.name}")
    if named == entity:
        return [say(seq, f"Yes, that is {phrase}; I know it already.", speaker)]
    if named is not None:
        return [say(seq, f"No, that is {phrase}, not {generate.object_phrase(w.objects, named)}.", speaker)]
    if knows(said.name):
        return [say(seq, f"I know '{said.name}' as a word for other things, so I will not call {phrase} that.", speaker)]
    decided = naming.name_thing(language.naming, w, seq, speaker, said.name, entity)
    if said.left_out and decided.events:
        decided = decided._replace(reply=generate.ended(decided.reply).rstrip(".")
                                   + "; I did not keep what you said of how it looks: I go by what I see.")
    return naming.say_all(seq, speaker, decided)


# the words for any thing: "the small grey object" the robot cannot match is the one in focus
_ANY_THING = frozenset({"object", "objects", "item", "items", "thing", "things", "one"})


def _thing_meant(nlu, state, refs, speaker: str, robot_name: str, what: str) -> tuple[str | None, str]:
    """The thing described; a "this ..." the robot cannot match is the one in focus ("this small grey
    object" of the cup just found), and "an object that is red ..." the one of that colour. A "the ..."
    falls to the one in focus only when it says "object", "item" or "thing": "the current location",
    "the answer" (Rosie's lessons) are no thing on the table, and naming the cup after them is wrong."""
    from engine.language import naming

    entity, why = naming.thing_described(nlu, state, refs, speaker, robot_name, what)
    if entity is not None or what == "it":
        return entity, why
    words = what.split()
    if words[0] in ("this", "that") or words[0] == "the" and words[-1] in _ANY_THING:
        found, _ = naming.thing_described(nlu, state, refs, speaker, robot_name, "it")
        if found is not None:
            return found, ""
    return entity, why
