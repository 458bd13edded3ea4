"""What people type when the robot did the wrong thing (the arm users' corrections, issue 27):
"no that's not it", "that's not what i meant", "wrong you fucking donkey", "incorrect, try
again", "you screwed up", "no it not what i want i want you to take the plum".

    S -> Opener* (Judgement | Insult)+ Retry?        "no no that is wrong", "wrong one stupid robot",
                                                    "incorrect, try again", "that isn't it", "stupid robot"
       | Opener* (Judgement | Insult)+ ,? Rest       "that's not it grab the cup", "wrong, i want you to take the plate",
                                                    "that one's no good, the cup please", "wrong spot, behind the knife"
    Opener    -> no | nope | nah | oh | oops | ugh | hey
    Judgement -> any clause saying the last deed was bad, read by its parts (`judgements`): "that is not
                 the one i wanted", "you misunderstood me", "you didn't do what I asked", "this was a blunder"
    Insult    -> you? Curse* (idiot | fool | donkey | moron | dummy | robot | machine | bot)   "you fucking donkey"
    Retry     -> words of another go only (try, again, once, more, redo, please, instead ...): "try that again"
    Rest      -> a command, or what is meant instead (a noun phrase, a place, "i need the knife": `correction_words`)

Meanings, said right after the robot did what it was asked and while nothing is taught or asked:
a judgement of the thing (Thing) means the other one of its kind, as "wrong" alone does
(`correction_words`: the robot puts what it holds down first); a judgement of the robot alone
(Robot, or a bare "no") says it erred without saying in what, so the robot asks what to do instead
(`retries.mistake`), as an insult alone does (with nothing done before it, too: "stupid robot"); a
command after either is the correction itself ("No, grab the cup.").
A judgement while a step is being taught is left to the lesson's own undo.
"""

from __future__ import annotations

import msgspec

from engine.language import correction_words, judgements, retries
from engine.language.acts import UNDO_STEP
from schemas.terms import Constant, Predicate

OPENERS = frozenset({"no", "nope", "nah", "oh", "oops", "ugh", "hey", "argh", "damn", "hmm"})
CURSES = frozenset({"fucking", "stupid", "dumb", "silly", "bloody", "damn", "freaking", "useless", "dumbass", "idiotic"})
INSULTS = frozenset({"idiot", "fool", "donkey", "moron", "dummy", "robot", "machine", "bot", "dumbass", "imbecile"})
DO_AGAIN = "doAgain"  # the lexicon's "try again"
# Words of a retry said after a judgement, which ask for nothing but another go ("try that again",
# "once more", "redo it please", "instead"); a rest made only of them, with one that asks for the go, is dropped.
RETRY_WORDS = frozenset({"try", "again", "that", "it", "do", "redo", "one", "more", "time", "once", "please",
                         "instead", "differently", "this", "go", "another", "have", "give", "a", "now"})
RETRYING = frozenset({"again", "redo", "more", "instead", "differently", "try", "another", "please"})
SOCIAL = frozenset({"sorry", "please", "thanks", "buddy", "mate", "pal", "dude", "man", "ok", "okay", "lol", "sir"})


class Complaint(msgspec.Struct, frozen=True):
    """A complaint read: whom it judges ('thing' or 'robot'), the kind named ("wrong block"), the words after it."""

    judged: str
    kind: tuple[str, ...] = ()
    rest: tuple[str, ...] = ()
    bare: bool = False  # a no and nothing else


def read(words: list[str]) -> Complaint | None:
    """The complaint the words open with, or None when they open with none (most utterances)."""
    ws = [w for w in words if w not in (".", "!", "?", ";", ":", "-")]
    while ws[:1] == [","]:
        ws = ws[1:]
    opened = False
    while ws[:1] and ws[0] in OPENERS:
        ws, opened = _after_comma(ws[1:]), True
    judged, kind = "", ()
    while ws:
        found = judgements.read(ws)
        if found is not None:  # "that is not it", "you misunderstood me", "that block is no good"
            whom, ws = found.judged, _after_comma(ws[found.length:])
            if ws[:1] and ws[0] in INSULTS:  # "bad robot": an adjective said of the robot
                whom, ws = "robot" if found.length == 1 else whom, _after_comma(ws[1:])
            judged, kind = judged if judged == "thing" else whom, kind or found.kind
            continue
        insult = _insult(ws)
        if insult:  # "stupid robot" alone judges the robot
            judged, ws = judged or "robot", _after_comma(ws[insult:])
            continue
        break
    if not judged:
        bare = opened and not ws and words.count("no") + words.count("nope") <= 2
        return Complaint("robot", bare=True) if bare else None
    if set(ws) <= SOCIAL | {","}:  # "wrong one, sorry", "that's not it, thanks": nothing after it
        ws = []
    if ws and set(ws) <= RETRY_WORDS and set(ws) & RETRYING:
        ws = []
    return Complaint(judged, kind, tuple(ws))


def _after_comma(ws: list[str]) -> list[str]:
    return ws[1:] if ws[:1] == [","] else ws


def _insult(ws: list[str]) -> int:
    """The words an insult said to the robot takes ("you fucking donkey", "stupid robot", "you idiot"), or 0."""
    at = ws[:1] == ["you"]
    cursed = 0
    while ws[at + cursed:at + cursed + 1] and ws[at + cursed] in CURSES:
        cursed += 1
    end = at + cursed
    if ws[end:end + 1] and ws[end] in INSULTS and (ws[end] not in ("robot", "machine", "bot") or cursed):
        return end + 1
    return end if cursed and end == len(ws) else 0


def joined_to_what_follows(said: tuple[str, ...], robot_name: str) -> tuple[str, ...]:
    """A complaint said as a sentence of its own before the rest, joined to it ("That's not it.
    Take the knife." -> "That's not it, take the knife.": one correction, not two)."""
    if len(said) < 2:
        return said
    complaint = read(correction_words.said_words(said[0], robot_name))
    if complaint is None or complaint.rest:
        return said
    return (said[0].strip().rstrip(".!") + ", " + said[1][:1].lower() + said[1][1:],) + said[2:]


def may_judge(parsed) -> bool:
    """Whether a parse leaves room for a complaint: anything but a command the grammar read in
    full ("No, grab the cup." is the grammar's), except its own judgements ("that is wrong") and
    a retry whose judgement it dropped ("incorrect, try again": doAgain)."""
    if not (parsed.ok and _instructs(parsed.semantics)) or parsed.inferred_verbs or parsed.unknown_words:
        return True
    core = parsed.semantics.args[2]
    return isinstance(core, Constant) and core.name in (retries.MISTAKE, UNDO_STEP, DO_AGAIN)


def reread(nlu, parsed, text: str, speaker: str, robot_name: str, agents, teaching: bool, after_a_command: bool):
    """The parse of a complaint about what the robot just did, or None: the other one of the
    kind judged (as the reply 'the other one'), the question what to do instead, or the command
    said after the complaint. `teaching`: a step is being taught (its undo is the lesson's);
    `after_a_command`: there is a command it judges (else a complaint judges what the robot is
    doing or said, "that's not it", "stupid robot": the question what to do; a no alone answers
    nothing)."""
    words = correction_words.said_words(text, robot_name)
    complaint = read(words)
    if complaint is None or not after_a_command and complaint.bare:
        return None
    if complaint.rest and _says_what_was_meant(list(complaint.rest)):  # "wrong one, I need the knife"
        return None if teaching else _meant_instead(nlu, parsed, complaint.rest, speaker, robot_name, agents)
    if complaint.rest:
        command = nlu.parse(" ".join(complaint.rest), speaker, robot_name, agents)
        if command.ok and not command.unknown_words and not command.inferred_verbs and _instructs(command.semantics):
            return command
        return None if teaching else _meant_instead(nlu, parsed, complaint.rest, speaker, robot_name, agents)
    if teaching:
        return None
    if complaint.judged == "robot" or not after_a_command:
        mistake = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Constant(retries.MISTAKE)))
        return _as(parsed, mistake)
    said = correction_words.Correction((), ("that", *complaint.kind))
    reply = correction_words.as_reply(said, speaker, correction_words.noun_phrase(nlu, speaker, robot_name, agents))
    return None if reply is None else _as(parsed, reply)


def _says_what_was_meant(rest: list[str]) -> bool:
    """Whether the words after a complaint open by saying what was meant ("I need the knife", "it
    should have been the cup") or by switching to it ("go with the other block"), not by a command."""
    said = judgements.meant(rest)
    return said is not None and not said.action or correction_words.without_prefix(rest, correction_words.SWITCHES) is not None


def _meant_instead(nlu, parsed, rest: tuple[str, ...], speaker: str, robot_name: str, agents):
    """The parse of what a complaint says is meant instead, when that is no command: a thing or a
    place ("that one's no good, the cup please", "wrong spot, behind the knife", "mistake! I need
    the knife"), read as a correction opened by the complaint; else None."""
    said = correction_words.read(["no", ",", *rest])  # the complaint opens the correction as a no does
    if said is None:
        return None
    reply = correction_words.as_reply(said, speaker, correction_words.noun_phrase(nlu, speaker, robot_name, agents))
    return None if reply is None else _as(parsed, reply)


def _as(parsed, semantics):
    return msgspec.structs.replace(parsed, ok=True, semantics=semantics, parts=[], error="", unknown_words=[],
                                   ignored_words=[], inferred_verbs=[], understood="")


def _instructs(semantics) -> bool:
    return isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3
