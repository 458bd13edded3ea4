"""A request embedded in another clause, as the command it asks for (issue 27.1/27.4, the function
words family): "I would tell the robot to pick up the cup", "I'd ask you to grab it", "I need the
robot to look left", "you need to point at the plate", "your job is to find the knife", "what I
want you to do is grab the spoon", "try to look up", "make sure you grab the cup". The frame says
who wants it and how politely; what is done is the verb phrase it embeds, so the frame is taken
off before the words are parsed, as "go ahead and ..." is.

A frame is one of these shapes, said at the start of a command (after a conjunction or a comma too):
- a speaker, words of mood or time, a verb of asking or wanting, the robot, "to" ("I would tell
  the robot to", "we want you to", "I am asking Simon to", "I'd like for you to");
- the robot and a modal of obligation or intent ("you need to", "you should", "the robot has to",
  "you are going to", "you will want to");
- a role or a pseudo-cleft ("your job is to", "the next step is to", "what I want you to do is",
  "all you have to do is");
- a verb of trying or taking care before the verb phrase ("try to", "try and", "make sure to",
  "be sure to", "remember to", "don't forget to", "feel free to", "proceed to").
A speaker's frame that is negated ("I don't want you to grab it", "I would never ask you to") asks
the robot not to: "do not grab it"."""

from __future__ import annotations

from typing import Callable

SPEAKERS = frozenset({"i", "we"})
ROBOT = frozenset({"you", "robot", "yourself"})
# Words between a speaker and the verb of asking: mood, time, degree ("I would really like you to")
MOOD = frozenset({"would", "will", "do", "does", "did", "not", "never", "just", "really", "now", "also", "then", "am", "are", "was", "were",
                  "should", "might", "could", "must", "kindly", "only", "actually", "again", "still", "first"})
# Verbs of asking or wanting that take the robot and a "to" clause, in the forms said
ASKING = frozenset({"tell", "telling", "told", "ask", "asking", "asked", "want", "wanted", "need", "needed",
                    "like", "love", "instruct", "instructing", "order", "ordering", "command", "request", "requesting",
                    "expect", "require", "wish", "direct", "advise", "invite", "beg", "urge", "encourage", "prefer",
                    "get", "have", "make", "let", "help"})
TELLING = frozenset({"tell", "telling", "told", "ask", "asking", "asked", "instruct", "instructing", "order", "command",
                     "direct", "get", "have", "make", "let"})  # the robot told or caused to: "it" may be the robot
CAUSING = frozenset({"have", "make", "let", "help"})  # ... with the verb phrase bare: "I would have the robot grab it"
SAYING = frozenset({"say", "type", "write", "tell it", "command", "instruct"})  # the words said to the robot follow
# What the robot is said to have to do, after it: "you need to", "you are going to"
OBLIGED = (("need", "to"), ("needs", "to"), ("have", "to"), ("has", "to"), ("must",), ("should",), ("ought", "to"),
           ("are", "going", "to"), ("is", "going", "to"), ("are", "to"), ("is", "to"), ("are", "supposed", "to"),
           ("is", "supposed", "to"), ("will", "need", "to"), ("will", "have", "to"), ("will", "want", "to"),
           ("might", "want", "to"), ("may", "want", "to"), ("would", "need", "to"), ("got", "to"),
           ("have", "got", "to"), ("can", "now"), ("can", "go", "ahead", "and"), ("may", "now"), ("can", "just"),
           ("should", "now"), ("must", "now"), ("need", "to", "now"))
ROLES = frozenset({"job", "task", "mission", "assignment", "duty", "instruction", "instructions", "step", "thing",
                   "move", "request", "order", "challenge", "aim"})
ROLE_OWNERS = frozenset({"your", "the", "my", "our", "this", "its"})
ROLE_WORDS = frozenset({"next", "first", "last", "final", "only", "main", "new", "second", "third", "now", "here",
                        "today", "then"})
CLEFTS = (("what", "i", "want", "you", "to", "do", "is"), ("what", "i", "need", "you", "to", "do", "is"),
          ("what", "i", "would", "like", "you", "to", "do", "is"), ("what", "you", "need", "to", "do", "is"),
          ("what", "you", "have", "to", "do", "is"), ("what", "you", "should", "do", "is"),
          ("all", "you", "have", "to", "do", "is"), ("all", "you", "need", "to", "do", "is"),
          ("all", "i", "want", "you", "to", "do", "is"), ("the", "thing", "to", "do", "is"),
          ("the", "next", "thing", "to", "do", "is"), ("the", "next", "thing", "you", "do", "is"),
          ("the", "next", "thing", "i", "want", "you", "to", "do", "is"), ("what", "we", "want", "you", "to", "do", "is"),
          ("what", "we", "need", "you", "to", "do", "is"))
TRYING = (("try", "to"), ("try", "and"), ("attempt", "to"), ("make", "sure", "to"), ("make", "sure", "you"),
          ("make", "sure", "that", "you"), ("be", "sure", "to"), ("remember", "to"), ("do", "not", "forget", "to"),
          ("feel", "free", "to"), ("proceed", "to"), ("go", "on", "and"), ("be", "so", "kind", "as", "to"),
          ("do", "me", "a", "favour", "and"), ("do", "me", "a", "favor", "and"), ("please", "try", "to"),
          ("see", "if", "you", "can"), ("see", "whether", "you", "can"), ("manage", "to"))
# Suggestions and wishes around the verb phrase ("how about you grab it", "it would be great if you
# could grab it", "would it be possible to grab it", "let's grab it", "can you help me grab it")
SUGGESTING = tuple(tuple(p.split()) for p in (
    "how about you", "why do not you", "why not", "let us", "it would be great if you could",
    "it would be nice if you could", "it would be good if you could", "it would be helpful if you could",
    "it would help if you could", "it would be great if you would", "it would be nice if you would",
    "would it be possible to", "would it be possible for you to", "is it possible to", "is it possible for you to",
    "could it be possible for you to", "can you help me", "could you help me", "would you help me", "help me",
    "can you help me to", "could you help me to", "it is time to", "it is time for you to", "time to", "now it is time to",
    "i would appreciate it if you could", "i would appreciate it if you would", "i would be grateful if you could",
    "do you think you could", "do you think you can", "think you could", "is it ok if you", "please go ahead and",
    "would you be so kind as to", "could you be so kind as to", "would you be kind enough to", "could you be kind enough to",
    "would you be so good as to", "be kind enough to", "be so good as to"))
# Reassurance said before a command ("no worries, point at the knife", "but it's okay, put it there";
# alone, "it's fine" is a yes, and "it is okay to ..." a permission: a verb must follow)
REASSURING = tuple(tuple(p.split()) for p in (
    "but", "it is okay", "it is ok", "it is fine", "it is alright", "it is all right", "that is fine", "that is okay",
    "that is ok", "that is alright", "no problem", "no worries", "all good", "but it is okay", "but it is fine",
    "but that is fine", "but that is okay"))
# ... and before a verb in its -ing form ("would you mind grabbing it", "how about grabbing it")
GERUND = tuple(tuple(p.split()) for p in (
    "would you mind", "do you mind", "could you try", "would you try", "how about", "what about", "try",
    "i would appreciate you", "start", "begin", "keep on", "keep", "go on", "continue"))
NOT_TRYING = (("try", "not", "to"), ("make", "sure", "not", "to"), ("be", "sure", "not", "to"), ("remember", "not", "to"),
              ("make", "sure", "you", "do", "not"), ("be", "careful", "not", "to"), ("take", "care", "not", "to"))
NEGATIONS = frozenset({"not", "never", "no"})
OPENINGS = frozenset({",", "and", "then", "and_then", "after_that"})  # where a command starts, besides the first word


def without_frames(ws: list[str], robot_name: str, is_verb: Callable[[str], bool]) -> list[str]:
    """The words with every request frame taken off the command it opens, when a verb follows it
    (`is_verb`: a word the lexicon has as a verb, or an English verb); as said when there is none."""
    robot = ROBOT | {robot_name.lower()}
    out: list[str] = []
    i, framed = 0, False
    while i < len(ws):
        if not out or out[-1] in OPENINGS:
            end, negated = frame_end(ws, i, robot)
            gerund = _gerund_end(ws, i) if end is None else None
            if gerund is not None:  # "would you mind grabbing the cup": grab the cup
                out.append(base_form(ws[gerund]))
                i = gerund + 1
                continue
            if end is not None and end < len(ws) and is_verb(ws[end]):
                if negated:  # "I don't want you to grab it", "try not to drop it": do not
                    out += ["do", "not"]
                i, framed = end, True
                continue
            if framed and ws[i] == "to" and i + 1 < len(ws) and is_verb(ws[i + 1]):  # "..., then to pick up the cup"
                i += 1
                continue
        out.append(ws[i])
        i += 1
    return out


def _gerund_end(ws: list[str], i: int) -> int | None:
    """Where the -ing verb after a frame that takes one at word i is ("would you mind grabbing"), or None."""
    for frame, _ in _GERUNDS.get(ws[i], ()):
        end = i + len(frame)
        if tuple(ws[i:end]) == frame and end < len(ws) - 1 and ws[end].endswith("ing") and len(ws[end]) > 4 \
                and base_form(ws[end]) != ws[end]:
            return end
    return None


def base_form(ing: str) -> str:
    """A verb's base form from its -ing form ("grabbing" -> "grab"), by lemminflect's tables."""
    from engine.nlu import dictionary

    return dictionary.lemma(ing, dictionary.VERB)


def frame_end(ws: list[str], i: int, robot: frozenset[str]) -> tuple[int | None, bool]:
    """Where the verb phrase a frame at word i embeds begins (None when no frame opens at i), and
    whether the frame asks the robot not to do it."""
    end = _asked(ws, i, robot)
    if end is not None:
        return end, bool(NEGATIONS.intersection(ws[i:end]))
    for shape in (_obliged, _role):
        end = shape(ws, i, robot)
        if end is not None:
            return end, False
    for sequence, kind in _FIXED.get(ws[i], ()):
        end = i + len(sequence)
        if tuple(ws[i:end]) != sequence or kind == _SUGGESTED and ws[end:end + 1] == ["stop"]:
            continue  # ("let us stop" is a lesson's end)
        end += kind == _CLEFT and end < len(ws) and ws[end] == "to"
        return end + (end < len(ws) - 1 and ws[end] in ("just", "now", "simply")), kind == _NOT
    return None, False


_CLEFT, _TRIED, _SUGGESTED, _NOT = range(4)


def _by_first_word(kinds) -> dict[str, tuple[tuple[tuple[str, ...], int], ...]]:
    """The fixed frames by their first word, longest first: a word is matched only against those it opens."""
    index: dict[str, list[tuple[tuple[str, ...], int]]] = {}
    for sequences, kind in kinds:
        for sequence in sequences:
            index.setdefault(sequence[0], []).append((sequence, kind))
    return {w: tuple(sorted(seqs, key=lambda s: -len(s[0]))) for w, seqs in index.items()}


def _robot_at(ws: list[str], i: int, robot: frozenset[str]) -> int | None:
    """Where the words naming the robot at i end ("you", "the robot", "Simon"), or None."""
    if i < len(ws) and ws[i] in robot:
        return i + 1
    if i + 1 < len(ws) and ws[i] in ("the", "my", "this") and ws[i + 1] in robot - {"you", "yourself"}:
        return i + 2
    return None


def _asked(ws: list[str], i: int, robot: frozenset[str]) -> int | None:
    """'I would tell the robot to', 'we want you to', "I'd like for you to", 'can I ask you to',
    'I would have the robot', 'tell the robot to' (said to someone else), 'I would say'."""
    j = i
    if j + 1 < len(ws) and ws[j] in ("can", "could", "may", "might") and ws[j + 1] in SPEAKERS:
        j += 1  # "can I ask you to"
    if j < len(ws) and ws[j] in TELLING and j == i:  # "tell the robot to ...": the robot is told
        after = _robot_at(ws, j + 1, robot | {"it"})
        return after + 1 if after is not None and after + 1 < len(ws) and ws[after] == "to" else None
    if j >= len(ws) or ws[j] not in SPEAKERS:
        return None
    j += 1
    while j < len(ws) and ws[j] in MOOD:
        j += 1
    if j < len(ws) and ws[j] in SAYING:  # "I would say pick up the blue block"
        return j + 1 + (j + 1 < len(ws) and ws[j + 1] in ("to", "that"))
    if j >= len(ws) or ws[j] not in ASKING:
        return None
    verb = ws[j]
    j += 1
    j += j < len(ws) and ws[j] == "for"  # "I would like for you to"
    after = _robot_at(ws, j, robot | {"it"} if verb in TELLING else robot)
    if after is None or after >= len(ws):
        return None
    if ws[after] == "to":
        return after + 1
    return after if verb in CAUSING or verb in TELLING else None  # "I would have the robot pick it up"
def _obliged(ws: list[str], i: int, robot: frozenset[str]) -> int | None:
    """'you need to', 'the robot should', 'you are going to', 'Simon, you have to'."""
    j = _robot_at(ws, i, robot)
    if j is None:
        return None
    j += j < len(ws) and ws[j] in ("now", "just", "then", "really")
    for modal in OBLIGED:
        end = j + len(modal)
        if tuple(ws[j:end]) == modal and end < len(ws) and ws[end] not in NEGATIONS:
            return end + (ws[end] in ("just", "now", "then", "simply", "first"))
    return None


def _role(ws: list[str], i: int, robot: frozenset[str]) -> int | None:
    """'your job is to', 'the next step is to', 'your task now is to'."""
    if i >= len(ws) or ws[i] not in ROLE_OWNERS:
        return None
    j = i + 1
    while j < len(ws) and ws[j] in ROLE_WORDS:
        j += 1
    if j >= len(ws) or ws[j] not in ROLES:
        return None
    j += 1
    while j < len(ws) and ws[j] in ROLE_WORDS:
        j += 1
    if tuple(ws[j:j + 2]) == ("is", "to") or tuple(ws[j:j + 2]) == ("will", "be"):
        return j + 2 + (tuple(ws[j:j + 3]) == ("will", "be", "to"))
    return j if ws[i] != "the" or ws[i + 1] in ROLE_WORDS else None  # "your next task: find the knife" (the colon dropped)


_FIXED = _by_first_word(((CLEFTS, _CLEFT), (NOT_TRYING, _NOT), (TRYING, _TRIED), (SUGGESTING, _SUGGESTED),
                         (REASSURING, _SUGGESTED)))
_GERUNDS = _by_first_word(((GERUND, 0),))
