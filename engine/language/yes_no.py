"""A yes or a no as people say it: a no to the robot's own question made of any of the parts people
put in one ("No thanks.", "Nah, forget about it.", "Never mind, no."), a yes with what it agrees to
("Yeah, that one.", "Yes, the cup."), and a no or a stop among the words said round it that stops
what the robot does for the speaker ("No, wait, stop.", "Stop, that's wrong.", "No!")."""

from __future__ import annotations

import re

import msgspec

from engine.language import acts, correction_words
from schemas.terms import Constant, Predicate, Variable, conj

# A no as people say it to the robot's own question ("No thanks.", "Nah.", "No, never mind.", "Nope,
# forget about it.", "Never mind, no."): openers, then one or more parts each a no or a clause people
# add to one, then closers. A part that declines only after a no ("that is fine", "sorry", "I will
# do it myself") needs one said with it: "That's fine." alone agrees.
NO_WORDS = {("no",), ("nope",), ("nah",), ("no", "way"), ("not", "really"), ("negative",), ("no", "no"),
             ("definitely", "not"), ("of", "course", "not"), ("certainly", "not"), ("absolutely", "not"),
             ("not", "at", "all"), ("rather", "not"), ("i", "would", "rather", "not"), ("not", "now"),
             ("no", "need"), ("no", "need", "to"), ("not", "necessary"), ("actually", "no")}
# A drop: the question and what it was for let go of ("Never mind.", "Forget it.", "Don't worry about
# it.", "Scratch that."), said alone or with a no; to a proposal it is a no whatever was proposed.
DROPPING = {("never", "mind"), ("nevermind",), ("forget", "it"), ("forget", "about", "it"), ("forget", "that"),
            ("forget", "about", "that"), ("forget", "the", "whole", "thing"), ("forget", "what", "i", "said"),
            ("forget", "i", "said", "anything"), ("forget", "i", "asked"), ("cancel", "that"), ("cancel", "it"),
            ("leave", "it"), ("let", "it", "be"), ("skip", "it"), ("skip", "that"), ("let", "us", "skip", "it"),
            ("let", "us", "forget", "it"), ("scratch", "that"), ("ignore", "that"), ("ignore", "it"),
            ("do", "not", "bother"), ("do", "not", "worry"), ("do", "not", "worry", "about", "it"),
            ("it", "does", "not", "matter"), ("does", "not", "matter"), ("no", "matter"), ("not", "important"),
            ("it", "is", "not", "important"), ("that", "is", "not", "important"), ("cancel",),
            ("i", "changed", "my", "mind"), ("i", "have", "changed", "my", "mind")}
DECLINING = DROPPING | {("do", "not"), ("i", "do", "not"), ("do", "not", "do", "it"), ("none",), ("neither",),
                        ("none", "of", "them"), ("neither", "of", "them"), ("neither", "one"), ("not", "either", "one"),
                        ("not", "that"), ("not", "that", "one"), ("not", "those"), ("nothing",)}
AFTER_A_NO = {("sorry",), ("that", "is", "fine"), ("it", "is", "fine"), ("that", "is", "ok"), ("it", "is", "ok"),
               ("that", "is", "okay"), ("it", "is", "okay"), ("that", "is", "all", "right"), ("all", "good"),
               ("i", "will", "do", "it"), ("i", "will", "do", "it", "myself"), ("i", "will", "do", "that"),
               ("i", "will", "do", "it", "later"), ("stop",), ("wait",), ("not", "that", "either")}
_NO_OPENERS = ("oh", "well", "um", "uh", "hmm", "ah", "sorry", "actually", "err", "er", "hey", "just", "then")
_NO_CLOSERS = ("thanks", "thank", "you", "please", "then", "for", "now", "robot")
NO_PARTS = sorted(NO_WORDS | DECLINING | AFTER_A_NO, key=len, reverse=True)


def declines(words: list[str]) -> bool:
    """Whether the words are a no and nothing more: "No, never mind.", "Nah, thanks."."""
    return _declining_parts(words) is not None


def drops(words: list[str]) -> bool:
    """Whether the words are a no that drops the question ("Never mind.", "No, forget it.")."""
    parts = _declining_parts(words)
    return parts is not None and any(p in DROPPING for p in parts)


def _declining_parts(words: list[str]) -> list[tuple[str, ...]] | None:
    """The parts of a no the words are made of, or None when they are not a no and nothing more."""
    words = [w for w in words if w not in (",", ".", "!", ";", ":", "-")]
    while words and words[0] in _NO_OPENERS:
        words = words[1:]
    parts = None
    for end in range(len(words), 0, -1):  # the closers said last, any of them also a part ("not now, thanks")
        if all(w in _NO_CLOSERS for w in words[end:]) and (parts := parts_of(tuple(words[:end]), NO_PARTS)):
            break
    if not parts:
        return None
    said_no = any(p in NO_WORDS for p in parts)  # "Never mind, I'll do it myself.": a drop with what follows it
    return parts if said_no or any(p in DECLINING for p in parts) and all(p in NO_PARTS for p in parts) else None


def parts_of(words: tuple[str, ...], known: list[tuple[str, ...]]) -> list[tuple[str, ...]] | None:
    """The words as a sequence of the `known` parts (longest first where several fit), or None
    when no sequence of them makes the words."""
    if not words:
        return []
    for part in known:
        if words[:len(part)] == part and (rest := parts_of(words[len(part):], known)) is not None:
            return [part, *rest]
    return None


# "No, wait, stop.", "Stop, no.", "No, don't do that.", "Stop, that's wrong.": a stop said with the
# no and the judgement people put round it. A no alone ("No!") stops too, but only while the robot
# does what the speaker asked and asked nothing back (`stopping`).
STOP_WORDS = {("stop",), ("stop", "it"), ("stop", "that"), ("stop", "now"), ("stop", "right", "there"), ("halt",),
               ("do", "not", "do", "that"), ("do", "not", "do", "it"), ("do", "not"), ("quit", "it"),
               ("cut", "it", "out"), ("enough",), ("freeze",), ("stop", "stop")}
AROUND_A_STOP = {("no",), ("nope",), ("no", "no"), ("wait",), ("hold", "on"), ("hang", "on"), ("that", "is", "wrong"),
                  ("wrong",), ("not", "like", "that"), ("that", "is", "not", "right"), ("please",), ("now",),
                  ("that", "is", "not", "it"), ("careful",), ("whoa",), ("hey",), ("oops",)}
_STOP_PARTS = sorted(STOP_WORDS | AROUND_A_STOP, key=len, reverse=True)
STOP = "stopActing"
_STOP_TEXT = re.compile(r"\b(?:no|nope|stop|halt|quit|cut|enough|freeze|don't|do not|dont)\b", re.I)


def stopping(state, parsed, text: str, speaker: str, robot_name: str):
    """The parse of a stop said among no's and judgements ("No, wait, stop.", "Stop, that's
    wrong.", and "No!" alone while the robot does what the speaker asked), as the grammar's
    stopActing; None for any other words, or when nothing of the speaker's runs."""
    if _STOP_TEXT.search(text) is None:
        return None  # most utterances: their words are not read again
    active = state.goals.active
    if active is None or active.by != speaker or acts.core_name(parsed.semantics) == STOP:
        return None
    parts = parts_of(tuple(w for w in correction_words.said_words(text, robot_name) if w not in (",", ".", "!", ";", ":", "-")),
                   _STOP_PARTS)
    if not parts or not any(p in STOP_WORDS for p in parts) and not all(p in (("no",), ("nope",), ("no", "no"))
                                                                          for p in parts):
        return None
    stop = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Constant(STOP)))
    return msgspec.structs.replace(parsed, ok=True, semantics=stop, parts=[], error="", unknown_words=[],
                                   inferred_verbs=[], understood="")


_YES = {("yes",), ("yeah",), ("yep",), ("yup",), ("sure",), ("right",), ("correct",), ("exactly",), ("yes", "yes"),
        ("that", "is", "right"), ("that", "is", "correct"), ("of", "course"), ("indeed",), ("okay",), ("ok",),
        ("all", "right"), ("alright",), ("uh", "huh")}
_THAT_ONE = {("that", "one"), ("this", "one"), ("that",), ("it",), ("that", "is", "it"), ("that", "is", "the", "one"),
             ("please",), ("i", "do"), ("that", "is", "what", "i", "meant"), ("that", "is", "the", "one", "i", "meant")}
# A yes said without a yes word, to a yes/no question: "Go ahead.", "Please do.", "Do it."
AGREEING = {("go", "ahead"), ("please", "do"), ("do", "it"), ("do", "that"), ("please", "do", "it"), ("go", "for", "it"),
            ("please", "go", "ahead"), ("go", "ahead", "please"), ("do", "it", "please"), ("you", "may"),
            ("sounds", "good"), ("that", "works"), ("that", "would", "be", "great"), ("please", "do", "that")}
_OPENERS = ("oh", "well", "um", "uh", "hmm", "ah", "so")


def answered_yes(nlu, parsed, text: str, speaker: str, robot_name: str, agents, pending=None):
    """The parse of a yes said with what it agrees to ("Yeah, that one.", "Go ahead.": yes; "Yes,
    the cup.", "Yes, but the knife.": the cup, the knife, as the answer; "Yes, grab it." to a
    proposal to grab: yes) to the robot's own question, or None when the words are no such yes.
    A reply the grammar took stands ("Yes.", "Yes please.")."""
    if parsed.ok and acts.is_reply(parsed.semantics) and not parsed.inferred_verbs:
        return None
    words = [w for w in correction_words.said_words(text, robot_name) if w not in (".", "!", ";", ":", "-", ",")]
    while words[:1] and words[0] in _OPENERS:
        words = words[1:]
    said_yes = correction_words.without_prefix(words, _YES)
    if said_yes is None and tuple(words) not in AGREEING:
        return None
    said_yes = said_yes if said_yes is not None else []
    while said_yes and (tuple(said_yes[:1]) in _YES or said_yes[0] == "but"):  # "yeah, sure", "yes, but the knife"
        said_yes = said_yes[1:]
    if not said_yes or tuple(said_yes) in _THAT_ONE or tuple(said_yes) in AGREEING:
        content = Constant(acts.YES)
    elif pending is not None and _proposed_again(nlu, " ".join(said_yes), speaker, robot_name, agents, pending):
        content = Constant(acts.YES)
    else:
        parts = correction_words.noun_phrase(nlu, speaker, robot_name, agents)(" ".join(said_yes))
        if parts is None or not isinstance(parts[0], Variable):
            return None
        content = conj(parts)
    reply = Predicate("REPLY", (Constant(speaker), Constant("self"), content))
    return msgspec.structs.replace(parsed, ok=True, semantics=reply, parts=[], error="", unknown_words=[],
                                   inferred_verbs=[], understood="")


def _proposed_again(nlu, text: str, speaker: str, robot_name: str, agents, pending) -> bool:
    """'grab it' after a yes to "Do you mean the cup?" for "Grab the mug.": the proposal said again."""
    from engine.language import proposals

    if not proposals.proposes(pending):
        return False
    said = nlu.parse(text, speaker, robot_name, agents)
    return said.ok and not said.parts[1:] and proposals.on_it(said.semantics, pending.semantics)


_NO_FIRST = frozenset({"no", "nope", "nah", "not"})


def answered_with_a_thing(nlu, parsed, text: str, speaker: str, robot_name: str, agents):
    """To a proposal, a no with the thing meant instead ("Nope, the plate.", "Not the cup, the
    plate.", "Nah, the red block."), as the grammar's correction; a no with only the thing not
    meant ("No, not the cup."), as a no. None for other words, and for a reply the grammar took."""
    if parsed.ok and acts.is_reply(parsed.semantics) and not parsed.inferred_verbs:
        return None
    words = correction_words.said_words(text, robot_name)
    if not words or words[0] not in _NO_FIRST:
        return None
    said = correction_words.read(words)
    if said is None:
        return None
    if said.instead:
        reply = correction_words.as_reply(said, speaker, correction_words.noun_phrase(nlu, speaker, robot_name, agents))
    else:  # the proposal itself said not to be meant
        reply = Predicate("REPLY", (Constant(speaker), Constant("self"), Constant(acts.NO)))
    if reply is None:
        return None
    return msgspec.structs.replace(parsed, ok=True, semantics=reply, parts=[], error="", unknown_words=[],
                                   ignored_words=[], inferred_verbs=[], understood="")


def answered_no(parsed, text: str, speaker: str, robot_name: str):
    """The parse of a no said to the robot's own question ("No thanks.", "Nah.", "No way."), as
    the grammar's own no, or as a drop ("Never mind.", "No, forget it."); None when the words are
    more than a no."""
    words = correction_words.said_words(text, robot_name)
    if not declines(words):
        return None
    no = Predicate("REPLY", (Constant(speaker), Constant("self"), Constant(acts.DROPPED if drops(words) else acts.NO)))
    return msgspec.structs.replace(parsed, ok=True, semantics=no, parts=[], error="", unknown_words=[],
                                   inferred_verbs=[], understood="")
