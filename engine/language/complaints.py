"""What people type when the robot did the wrong thing (the arm users' corrections, issue 27):
"no that's not it", "that's not what i meant", "wrong you fucking donkey", "incorrect, try
again", "you screwed up", "no it not what i want i want you to take the plum".

    S -> Opener* Judgement+ Insult? Retry?          "no no that is wrong", "wrong one stupid robot",
                                                    "incorrect, try again", "that isn't it"
       | Insult                                     "stupid", "you idiot", "stupid robot"
       | Opener* Judgement+ Insult? ,? Command      "that's not it grab the cup", "wrong, i want you to take the plate"
    Opener    -> no | nope | nah | oh | oops | ugh | hey
    Judgement -> Thing | Robot
    Thing     -> Subject? (the)? (wrong | incorrect) (one | thing)?     "wrong", "that is the wrong one"
               | Subject? not (it | that | this)? (one)?               "not that one", "that is not it"
               | Subject? not (the)? (right | correct) (one)?          "that is not correct"
               | Subject? not the one (i Want)?                        "that's not the one i wanted"
    Subject   -> that is | that was | it is | it was | this is | it | that
    Want      -> meant | mean | wanted | want | asked for | asked | said | need | needed | had in mind
    Robot     -> Subject? not what i Want                                 "it not what i want", "not what i asked for"
               | you (are | were) (wrong | mistaken | making a mistake) | you (made | make) a mistake
               | you (messed | screwed | fucked) (it | that)? up | you (got | did) (it | that)? wrong | bad robot
    Insult    -> you? Curse* (idiot | fool | donkey | moron | dummy | robot | machine | bot)   "you fucking donkey"
    Retry     -> try again | again | try that again | (do | try) it again | one more time | once more | redo (it)?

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

from engine.language import correction_words, retries
from engine.language.acts import UNDO_STEP
from schemas.terms import Constant, Predicate

OPENERS = frozenset({"no", "nope", "nah", "oh", "oops", "ugh", "hey", "argh", "damn", "hmm"})
SUBJECTS = (("that", "is"), ("that", "was"), ("it", "is"), ("it", "was"), ("this", "is"), ("this", "was"),
            ("it",), ("that",))
WANTS = (("meant",), ("mean",), ("wanted",), ("want",), ("asked", "for"), ("asked",), ("said",), ("need",),
         ("needed",), ("had", "in", "mind"), ("asked", "you", "for"), ("was", "asking", "for"))
BAD = frozenset({"wrong", "incorrect"})
GOOD = frozenset({"right", "correct"})
THINGS = frozenset({"one", "thing", "object", "item"})
ROBOT_JUDGEMENTS = frozenset({
    ("you", "are", "wrong"), ("you", "were", "wrong"), ("you", "are", "mistaken"), ("you", "were", "mistaken"),
    ("you", "are", "making", "a", "mistake"), ("you", "made", "a", "mistake"), ("you", "make", "a", "mistake"),
    ("you", "made", "an", "error"), ("you", "messed", "up"), ("you", "messed", "it", "up"),
    ("you", "messed", "that", "up"), ("you", "screwed", "up"), ("you", "screwed", "it", "up"),
    ("you", "screwed", "that", "up"), ("you", "fucked", "up"), ("you", "fucked", "it", "up"),
    ("you", "got", "it", "wrong"), ("you", "got", "that", "wrong"), ("you", "have", "got", "it", "wrong"),
    ("you", "did", "it", "wrong"), ("you", "did", "that", "wrong"), ("you", "got", "wrong"), ("bad", "robot"),
    ("bad",), ("mistake",), ("you", "failed"), ("that", "was", "a", "mistake"), ("that", "is", "a", "mistake")})
CURSES = frozenset({"fucking", "stupid", "dumb", "silly", "bloody", "damn", "freaking", "useless", "dumbass", "idiotic"})
INSULTS = frozenset({"idiot", "fool", "donkey", "moron", "dummy", "robot", "machine", "bot", "dumbass", "imbecile"})
DO_AGAIN = "doAgain"  # the lexicon's "try again"
RETRIES = frozenset({("try", "again"), ("again",), ("try", "that", "again"), ("try", "it", "again"),
                     ("do", "it", "again"), ("one", "more", "time"), ("once", "more"), ("redo",), ("redo", "it"),
                     ("try", "once", "more"), ("try", "one", "more", "time"), ("please",), ("please", "try", "again"),
                     ("try", "again", "please"), ("instead",)})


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
        thing = _thing_judged(ws)
        if thing is not None:
            n, named, whom = thing
            judged, kind, ws = judged if judged == "thing" else whom, kind or named, _after_comma(ws[n:])
            continue
        robot = next((n for n in (5, 4, 3, 2, 1) if tuple(ws[:n]) in ROBOT_JUDGEMENTS), 0)
        if robot:
            judged, ws = judged or "robot", _after_comma(ws[robot:])
            continue
        insult = _insult(ws)
        if insult:  # "stupid robot" alone judges the robot
            judged, ws = judged or "robot", _after_comma(ws[insult:])
            continue
        break
    if not judged:
        bare = opened and not ws and words.count("no") + words.count("nope") <= 2
        return Complaint("robot", bare=True) if bare else None
    if tuple(ws) in RETRIES:
        ws = []
    return Complaint(judged, kind, tuple(ws))


def _after_comma(ws: list[str]) -> list[str]:
    return ws[1:] if ws[:1] == [","] else ws


def _thing_judged(ws: list[str]) -> tuple[int, tuple[str, ...], str] | None:
    """(words taken, a kind named, whom it judges) when the words open by judging what was done:
    the thing taken ("that is not it"), or what the robot made of the words ("not what i meant":
    it says no more than that the robot erred); else None."""
    for subject in (*SUBJECTS, ()):
        if tuple(ws[:len(subject)]) != subject:
            continue
        at = len(subject)
        at += ws[at:at + 1] in (["the"], ["a"])
        if ws[at:at + 1] and ws[at] in BAD:  # "(that is) the wrong one", "wrong block"
            at += 1
            kind = ()
            if ws[at:at + 1] and ws[at] in THINGS:
                at += 1
            elif ws[at:at + 1] and ws[at] not in ("you", ",", "try") and len(ws) > at and not subject:
                kind, at = (ws[at],), at + 1  # "wrong block": the other block
            return at, kind, "thing"
        if ws[at:at + 1] != ["not"] or ws[at - 1:at] in (["the"], ["a"]):
            continue
        at += 1
        if tuple(ws[at:at + 3]) == ("what", "i", ws[at + 2] if len(ws) > at + 2 else ""):
            want = next((w for w in WANTS if tuple(ws[at + 2:at + 2 + len(w)]) == w), None)
            if want is not None:  # "not what i meant"
                return at + 2 + len(want), (), "robot"
            continue
        at += ws[at:at + 1] == ["the"]
        if ws[at:at + 1] and ws[at] in GOOD:  # "not (the) right one"
            return at + 1 + (ws[at + 1:at + 2] != [] and ws[at + 1] in THINGS), (), "thing"
        if ws[at:at + 1] and ws[at] in ("it", "that", "this", "one"):  # "not it", "not that one", "not the one"
            at += 1 + (ws[at] in ("that", "this") and ws[at + 1:at + 2] == ["one"])
            if ws[at:at + 1] == ["i"]:
                want = next((w for w in WANTS if tuple(ws[at + 1:at + 1 + len(w)]) == w), None)
                at += 1 + len(want) if want else 0
            return (at, (), "thing") if subject or at == len(ws) or ws[at] in (",", "you") or ws[at] in CURSES else None
        return None
    return None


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
    if complaint.rest:
        command = nlu.parse(" ".join(complaint.rest), speaker, robot_name, agents)
        if command.ok and not command.unknown_words and not command.inferred_verbs and _instructs(command.semantics):
            return command
        return None
    if teaching:
        return None
    if complaint.judged == "robot" or not after_a_command:
        mistake = Predicate("INSTRUCT", (Constant(speaker), Constant("self"), Constant(retries.MISTAKE)))
        return _as(parsed, mistake)
    said = correction_words.Correction((), ("that", *complaint.kind))
    reply = correction_words.as_reply(said, speaker, correction_words.noun_phrase(nlu, speaker, robot_name, agents))
    return None if reply is None else _as(parsed, reply)


def _as(parsed, semantics):
    return msgspec.structs.replace(parsed, ok=True, semantics=semantics, parts=[], error="", unknown_words=[],
                                   ignored_words=[], inferred_verbs=[], understood="")


def _instructs(semantics) -> bool:
    return isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3
