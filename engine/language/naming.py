"""Names and word kinds a person teaches by talking (issue 27): "Call the biggest block
'superblock'.", "It is called Rex.", "Rocky is the top right one." give a thing a name that
means it in any later command ("pick up superblock"; "shelf B is the top right one", a label of a kind no
thing on the table is, is a claim about what the robot cannot see); "Mauve is a colour.", "In-a-row is a
relation.", "A widget is a kind of block." keep a new word with its kind, said back with what
the robot can and cannot do with it. Each is kept as an event (`thing_named`, `word_taught`)
and folded into the language projection; a name already used for another thing is asked about."""

from __future__ import annotations

import re
from typing import NamedTuple

from engine import world
from engine.language import known, remembering
from engine.language.projection import Naming
from engine.wording import generate
from engine.wording.said import say
from schemas import events

_QUOTED = r"""["'“‘](?P<qname>[^"'”’]+)["'”’]"""
_NAME = rf"(?:{_QUOTED}|(?P<name>[a-z][a-z0-9-]*(?: [a-z0-9])?))"
_END = r"\s*[.!]?\s*$"
# "call X Y", "name X Y", "let's call X Y", "we will call X Y": the thing first, its name last
_CALL = re.compile(rf"^(?:please )?(?:let'?s |let us |we will |we'll |i will |i'll )?(?:call|name) (?P<what>.+?) (?:as )?{_NAME}{_END}",
                   re.IGNORECASE)
# "X is called Y", "X is named Y"; "its name is Y" (of the thing in focus)
_CALLED = re.compile(rf"^(?P<what>.+?) (?:is|will be) (?:called|named) {_NAME}{_END}", re.IGNORECASE)
_ITS_NAME = re.compile(rf"^(?:its|his|her) name is {_NAME}{_END}", re.IGNORECASE)
# "shelf B is the top right one": an unknown name given by a definite description
_IS_THE = re.compile(rf"^(?P<name>[a-z][a-z0-9-]*(?: [a-z0-9])?) is (?P<what>(?:the|this) .+?){_END}", re.IGNORECASE)
# "mauve is a colour", "in-a-row is a relation", "a widget is a kind of block"
_KIND = re.compile(r"^(?:an? |the )?(?P<word>[a-z][a-z-]*) (?:is|means) (?:an? )?(?:(?P<kind>colou?r|relation|shape)"
                   r"|(?:kind|type|sort) of (?:an? )?(?P<of>[a-z]+))(?: word)?" + _END, re.IGNORECASE)
# wh-words and others a "<name> is the ..." never begins with ("where is the cup")
_NOT_NAMES = frozenset({"where", "what", "which", "who", "whose", "how", "why", "when", "there", "here", "it", "this",
                        "that", "he", "she", "they", "mine", "yours", "so", "now", "then"})
_YES = frozenset({"yes", "yes please", "yeah", "yep", "sure", "ok", "okay", "do that", "yes do"})


# ---- using the names ------------------------------------------------------------------------------
def spelled_out(naming: Naming, w: world.World, text: str) -> str:
    """The utterance with each name the person gave replaced by the robot's own phrase for the
    thing ("pick up superblock" -> "pick up the red block"), so any command can use it."""
    for name, entity in sorted(naming.names, key=lambda pair: -len(pair[0])):
        if entity not in w.objects or name not in text.lower():
            continue
        phrase = generate.object_phrase(w.objects, entity)
        text = re.sub(rf"(?:\bthe )?[\"'“‘]?\b{re.escape(name)}\b[\"'”’]?", phrase, text, flags=re.IGNORECASE)
    return text


def none_of_that_size(reason: str) -> str:
    """'The blocks are both the same size, so neither is the large one.': a reference that its
    size words fit nothing, said as the answer it is; "" for any other failure."""
    from engine.nlu.references import singles_out_none

    return generate.ended(reason[:1].upper() + reason[1:]) if singles_out_none(reason) else ""


def taught_in(naming: Naming, w: world.World, text: str) -> str:
    """What the robot cannot do with a taught word the utterance uses ("grab the mauve block"
    when nothing is mauve, "grab the widget", "are they in-a-row?"), in one sentence; "" when
    it uses none, or a colour something here has."""
    lowered = text.lower()
    for word, kind, of in naming.words:
        m = re.search(rf"(?<![a-z-]){re.escape(word)}(?![a-z-])(?: (?P<noun>[a-z]+))?", lowered)
        if m is None:
            continue
        if kind == "colour" and all(o.colour != word for o in w.objects.values()):
            noun = m.group("noun") if m.group("noun") in {o.type for o in w.objects.values()} else "thing"
            return f"I see no {word} {noun} here."
        if kind == "kind":
            return f"Sorry, I cannot tell which {of}s here are {word}s."
        if kind == "relation":
            return f"Sorry, I do not know yet when things are {word}."
        if kind == "shape":
            return f"Sorry, I cannot see shapes, so I cannot tell what is {word}."
    return ""


# ---- recognising a naming or a word's kind ----------------------------------------------------------
class NamingSaid(NamedTuple):
    way: str  # "name" | DESCRIBED | "kind" | "confirm" | "known"
    name: str
    what: str = ""  # the description of the thing named ("the biggest block", "it")
    kind: str = ""  # a word's kind: colour, relation, shape, kind (of `of`)
    of: str = ""


def recognise(naming: Naming, text: str, knows) -> NamingSaid | None:
    """The naming or word teaching the utterance is, if any. `knows(word)`: the lexicon has it."""
    plain = " ".join(text.strip().split())
    if naming.asked and plain.lower().rstrip(".!") in _YES:
        return NamingSaid("confirm", naming.asked[0])
    for pattern in (_CALL, _CALLED):
        m = pattern.match(plain)
        if m and not m.group("qname") and knows(m.group("name").lower()):  # "name the cup red"
            return NamingSaid("known", m.group("name").lower(), m.group("what"))
        if m:
            return NamingSaid("name", (m.group("qname") or m.group("name")).lower(), m.group("what"))
    m = _ITS_NAME.match(plain)
    if m:
        return NamingSaid("name", (m.group("qname") or m.group("name")).lower(), "it")
    m = _KIND.match(plain)
    if m and not knows(m.group("word").lower()):
        kind = (m.group("kind") or "kind").lower().replace("color", "colour")
        return NamingSaid("kind", m.group("word").lower(), kind=kind, of=(m.group("of") or "").lower())
    m = _IS_THE.match(plain)
    parts = m.group("name").lower().split() if m else []
    if m and not any(part in _NOT_NAMES or _slip_of_a_question_word(part) for part in parts) \
            and not all(knows(part) for part in parts):
        return NamingSaid(DESCRIBED, m.group("name").lower(), m.group("what"))
    return None


DESCRIBED = "described"  # "shelf B is the top right one": a name given by a definite description


def _label_of_another_kind(name: str, w: world.World) -> bool:
    """'shelf b', 'crate 2', 'locker y': a kind's word and a label, naming a thing of that kind; when no thing on
    the table is of that kind it is a claim about something the robot cannot see (engine/dialogue/statements.py),
    not a name for the thing described ("block a is the top right one" still names a block)."""
    from engine.nlu import dictionary  # the parser's data, for deciding only

    kind, *label = name.split()
    return (len(label) == 1 and len(label[0]) <= 2 and dictionary.is_english(kind)
            and kind not in {o.type for o in w.objects.values()})


def _slip_of_a_question_word(word: str) -> bool:
    """'whre', 'wher', 'waht': a question word typed with a slip ("whre is the cup" asks where it
    is; it names nothing). A real word is its own ("were", "hat")."""
    from engine.nlu import dictionary, near_words  # the parser's data, for deciding only

    if word in _NOT_NAMES or dictionary.is_english(word) or len(word) < 3:
        return False
    return any(near_words.edits(word, q) <= near_words.allowed_edits(word)
               for q in _QUESTION_WORDS if q[0] == word[0])


_QUESTION_WORDS = ("where", "what", "which", "who", "whose", "how", "why", "when")


# ---- deciding -----------------------------------------------------------------------------------------
class Decided(NamedTuple):
    events: list
    reply: str


def name_thing(naming: Naming, w: world.World, seq: int, speaker: str, name: str, entity: str) -> Decided:
    """The name given to `entity`, or asked about when it already means another thing."""
    phrase = generate.object_phrase(w.objects, entity)
    before = dict(naming.names).get(name)
    if before == entity:
        return Decided([], f"I already call {phrase} '{name}'.")
    if before is not None and before in w.objects:
        other = generate.object_phrase(w.objects, before)
        return Decided([events.ThingNamed(cause=seq, name=name, entity=entity, speaker=speaker, confirmed=False,
                                          replaced=before)],
                       f"I call {other} '{name}'. Shall I call {phrase} '{name}' instead?")
    return Decided([events.ThingNamed(cause=seq, name=name, entity=entity, speaker=speaker)],
                   f"I will call {phrase} '{name}'.")


def confirm(naming: Naming, w: world.World, seq: int, speaker: str) -> Decided:
    name, entity = naming.asked
    before = dict(naming.names).get(name, "")
    return Decided([events.ThingNamed(cause=seq, name=name, entity=entity, speaker=speaker, replaced=before)],
                   f"I will call {generate.object_phrase(w.objects, entity)} '{name}' now.")


def teach_word(w: world.World, seq: int, speaker: str, word: str, kind: str, of: str, types: set[str]) -> Decided:
    """The word kept with its kind, and said back with what the robot can do with it here."""
    if kind == "kind" and of not in types:
        return Decided([], f"Sorry, I cannot take '{word}' as a kind of {of}: I do not know what {generate.indefinite(of)} is.")
    event = events.WordTaught(cause=seq, word=word, word_kind=kind, of=of, speaker=speaker)
    if kind == "colour":
        some = sorted(o.id for o in w.objects.values() if o.colour == word)
        here = (f"{generate.object_phrase(w.objects, some[0])} is {word}." if some
                else f"nothing here is {word}.")
        return Decided([event], f"Now I know '{word}' as a colour; {here}")
    if kind == "relation":
        return Decided([event], f"Now I know '{word}' as a relation, but I do not know yet when things are {word}, "
                                f"so I cannot check it or make it true.")
    if kind == "shape":
        return Decided([event], f"Now I know '{word}' as a shape, but I cannot see shapes, so I cannot tell what is {word}.")
    return Decided([event], f"Now I know '{word}' as a kind of {of}, but I cannot tell which {of}s here are {word}s.")


def say_all(seq: int, speaker: str, decided: Decided) -> list:
    return decided.events + [say(seq, generate.ended(decided.reply), speaker)]


def decide(nlu, language, state, seq: int, speaker: str, text: str, refs, knows, robot_name: str) -> list | None:
    """The events and reply of an utterance that names a thing or teaches a word; None for any other.
    `refs()`: the discourse memory with today's percepts (made only for a naming); `robot_name`: the
    name the person may call the robot by."""
    remembered = None if language.naming.asked else remembering.recognise(
        text, robot_name, lambda verb: known.action_params(state, verb) is not None)
    said = recognise(language.naming, text, knows) if remembered is None else None
    w: world.World = state.world
    if remembered is not None:  # "remember this object it is a hammer", "save this object to your memory"
        return [_parsed(seq, speaker, text)] + remembering.decide(nlu, language, state, seq, speaker, remembered, refs(),
                                                                  knows, robot_name)
    if said is None:  # every other utterance passes here: nothing is built for it
        cannot = taught_in(language.naming, w, text) if language.naming.words else ""
        return [_parsed(seq, speaker, text), say(seq, cannot, speaker)] if cannot else None
    out: list = [_parsed(seq, speaker, text)]
    if said.way == "confirm":
        return out + say_all(seq, speaker, confirm(language.naming, w, seq, speaker))
    if said.way == "known":
        return out + [say(seq, f"Sorry, I cannot use '{said.name}' as a name: it is a word I already know.", speaker)]
    if said.way == DESCRIBED and _label_of_another_kind(said.name, w):
        return None
    if said.way == "kind":
        types = {o.type for o in w.objects.values()} | {"block", "cup", "plate", "knife", "spoon", "thing", "object"}
        return out + say_all(seq, speaker, teach_word(w, seq, speaker, said.name, said.kind, said.of, types))
    entity, why = thing_described(nlu, state, refs(), speaker, robot_name, spelled_out(language.naming, w, said.what))
    if entity is None:
        return out + [say(seq, generate.sentence(f"Sorry, I cannot tell what to call '{said.name}': {why}"), speaker)]
    return out + say_all(seq, speaker, name_thing(language.naming, w, seq, speaker, said.name, entity))


def _parsed(seq: int, speaker: str, text: str) -> events.UtteranceParsed:
    return events.UtteranceParsed(cause=seq, speaker=speaker, text=text, ok=True)


def thing_described(nlu, state, refs, speaker: str, robot_name: str, what: str) -> tuple[str | None, str]:
    """The object a description means ("the biggest block", "it"), or None and why not."""
    parsed = nlu.parse(f"Find {what}.", speaker, robot_name, ())
    if not parsed.ok or parsed.semantics is None:
        return None, _lowered(parsed.error or f"I did not understand '{what}'")
    if len(parsed.parts or ()) > 1:
        return None, "a name is for one thing"
    after, resolution = nlu.resolve(refs, parsed.semantics, speaker)
    tie = resolution.question.split(". Which ")[0] if resolution.status == "ambiguous" else ""
    if tie and none_of_that_size(tie):  # "the biggest block" of two alike: the tie is why, not which one
        return None, _lowered(tie)
    if resolution.status == "ambiguous":
        m = re.match(r"^Which (.+?) do you mean(.*)\?$", resolution.question)
        return None, (f"I do not know which {m.group(1)} you mean{m.group(2)}." if m else _lowered(resolution.question))
    if resolution.status == "failed" or resolution.hypothesised or resolution.each:
        return None, (_lowered(resolution.reason) if resolution.status == "failed" and resolution.reason
                      else f"I do not know what you mean by '{what}'")
    grounded = after.groundings()
    entities = [grounded[r] for r in sorted(resolution.bindings.values()) if r in grounded]
    if not entities or entities[0] not in state.world.objects:
        return None, f"I do not know what you mean by '{what}'"
    return entities[0], ""


def _lowered(text: str) -> str:
    return text[:1].lower() + text[1:] if text[:2] != "I " else text
