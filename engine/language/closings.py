"""A lesson's end as a grammar (docs/language/dialogue.md, section 6): any declarative that the lesson,
the task or the teaching is over, read by its parts, in any person and tense ("we're all wrapped up
here", "that finishes the lesson", "you've now seen every step", "I have nothing else to show you",
"the clearing is complete", "class dismissed"), with praise or thanks beside it in clauses of their own
("lesson's finished, well done").

    Said     -> Clause (, Clause)*             one clause a Closing, the others Social
    Closing  -> Opener* Subject? (Aux | Neg | Adv)* Predicate Rest?
    Subject  -> I | we | you | it | that | this | everything | Det? LessonNoun | Det? Gerund   "the clearing"
    Predicate-> Done (with ...)?                "done", "finished", "over", "complete", "all set", "wrapped up", "dismissed"
              | Ending up? Object               "finishes the lesson", "concludes it", "wraps things up"
              | Total                           "everything", "all", "enough", "the end", "the whole thing", "the last step"
              | (nothing | no) (more | else)    "nothing else to show you", "no more steps"
              | Knowing Object                  (you) "know it", "have seen every step", "have got it", "have learned everything"
              | Showing you Total               (I, we) "have shown you everything", "taught you all of it"
    Rest     -> a relative or an infinitive after a Total or nothing-more ("you need to know", "there is to it", "to do")

A negation turns it ("we are not done", "that is not all"): an odd count of them is no end. The
closing is read only while an action's lesson is open (`lessons.closing_parse`).
"""

from __future__ import annotations

import functools

from engine.language.judgements import AUXILIARIES, DEGREE

DONE = frozenset({"done", "finished", "over", "complete", "completed", "ended", "through", "concluded", "dismissed",
                  "settled", "wrapped", "finito", "fin", "set", "sorted", "accomplished", "achieved", "covered",
                  "taught", "shown"})
ENDING = frozenset({"finish", "end", "complete", "conclude", "wrap", "close", "dismiss", "cover", "settle", "round"})
LESSONS = frozenset({"lesson", "task", "demonstration", "demo", "teaching", "training", "class", "session", "tutorial",
                     "exercise", "instruction", "instructions", "job", "work", "lecture", "course", "learning",
                     "procedure", "process", "sequence", "routine", "recipe", "chore", "activity", "action", "practice"})
TOTALS = frozenset({"everything", "all", "enough", "it", "that", "end"})
WHOLE = frozenset({"whole", "entire", "complete", "full"})
LAST = frozenset({"last", "final", "concluding", "closing", "ending"})
PARTS = frozenset({"step", "part", "bit", "one", "thing", "piece", "stage", "move", "action", "lesson", "task", "item",
                   "steps", "parts", "things", "bits", "stages", "moves", "lot", "of"})
KNOWING = frozenset({"know", "learn", "see", "get", "master", "understand", "have", "grasp", "memorize", "remember"})
SHOWING = frozenset({"show", "teach", "tell", "demonstrate", "give"})
SUBJECTS = frozenset({"i", "we", "you", "it", "that", "this", "everything", "lesson", "class", "task"})
DETERMINERS = frozenset({"the", "this", "that", "our", "my", "your", "today's", "a"})
# Words of a clause that says nothing but praise, thanks or discourse ("well done", "good job", "thanks").
SOCIAL = frozenset({"ah", "oh", "ok", "okay", "great", "good", "alright", "all", "right", "so", "and", "perfect",
                    "excellent", "well", "yes", "yeah", "now", "cool", "nice", "awesome", "job", "thanks", "thank",
                    "you", "there", "voila", "then", "please", "here", "for", "today", "robot", "simon", "buddy",
                    "bravo", "wonderful", "brilliant", "fantastic", "superb", "amazing", "work", "lovely", "sweet",
                    "fine", "yay", "hooray", "wow", "hey", "hmm", "um", "uh", "very", "much", "a", "lot", "really",
                    "i", "think", "guess", "believe", "suppose", "looks", "like", "seems", "it", "done", "that", "is", "go", "yep",
                    "yup", "sure", "right"})
OPENERS = SOCIAL - {"done", "that", "is", "it", "you", "i", "all", "a"}
_NEGATIONS = frozenset({"not", "never"})
HEDGES = frozenset({("i", "think"), ("i", "guess"), ("i", "believe"), ("i", "suppose"), ("i", "reckon"), ("it", "seems"),
                    ("looks", "like"), ("seems", "like"), ("it", "looks"), ("i", "would"), ("you", "see")})


def closes(words: list[str]) -> bool:
    """Whether the words end a lesson: a clause of them is a closing and the others are social."""
    clauses = _clauses(_possessives_as_copula([w for w in words if w not in ("!", ".", "?", ";", ":", "-")]))
    closing = [c for c in clauses if _closing(c)]
    return bool(closing) and all(c in closing or set(c) <= SOCIAL for c in clauses)


def _clauses(words: list[str]) -> list[list[str]]:
    out, current = [], []
    for w in words:
        if w == ",":
            out, current = out + [current] if current else out, []
        else:
            current.append(w)
    return out + [current] if current else out


def _possessives_as_copula(words: list[str]) -> list[str]:
    """"lesson's finished": "lesson is finished"."""
    out = []
    for w in words:
        out += [w[:-2], "is"] if w.endswith("'s") and w[:-2] in LESSONS | SUBJECTS else [w]
    return out


def _closing(ws: list[str]) -> bool:
    at = 0
    while at < len(ws) and (ws[at] in OPENERS or _hedge(ws, at)) and not _starts_closing(ws, at):
        at += 1 + _hedge(ws, at)
    subject, at = _subject(ws, at)
    negations, copula = 0, False
    while at < len(ws) and (ws[at] in AUXILIARIES or ws[at] in _NEGATIONS or ws[at] in DEGREE or _adverb(ws[at])):
        if ws[at] == "do" and _word(ws, at + 1) in ("", "it"):
            break  # "that'll do (it)": the predicate
        if ws[at] == "all" and _word(ws, at + 1) not in DONE:
            break  # "that is all there is to it": the total, not a degree ("we are all done")
        negations += ws[at] in _NEGATIONS
        copula = copula or ws[at] in ("is", "was", "are", "were", "be", "been", "am")
        at += 1
    end = _predicate(ws, at, subject, copula)
    return end is not None and negations % 2 == 0 and _rest_ok(ws, end)


def _hedge(ws: list[str], at: int) -> bool:
    """'I think', 'I guess', 'it seems', 'looks like' before a closing."""
    return (ws[at], _word(ws, at + 1)) in HEDGES


def _starts_closing(ws: list[str], at: int) -> bool:
    """'all done', 'that is all', 'done': an opener word that is the closing's own."""
    return ws[at] in ("that", "it", "all", "done", "you", "i") and _closing_from(ws, at)


def _closing_from(ws: list[str], at: int) -> bool:
    subject, end = _subject(ws, at)
    while end < len(ws) and (ws[end] in AUXILIARIES or ws[end] in DEGREE - {"all"} or _adverb(ws[end])):
        end += 1
    found = _predicate(ws, end, subject, True)
    return found is not None and _rest_ok(ws, found)


def _subject(ws: list[str], at: int) -> tuple[str, int]:
    w = _word(ws, at)
    if w in DETERMINERS and (_word(ws, at + 1) in LESSONS or _gerund(_word(ws, at + 1))):
        return "lesson", at + 2
    if w in LESSONS:
        return "lesson", at + 1
    if w in ("i", "we"):
        return "teacher", at + 1
    if w == "you":
        return "robot", at + 1
    if w in ("it", "that", "this", "everything") and _word(ws, at + 1) in AUXILIARIES | {"all", "will", "should"} | ENDING_FORMS:
        return "it", at + 1
    return "none", at


def _predicate(ws: list[str], at: int, subject: str, copula: bool) -> int | None:
    """Where a predicate of completion ends, or None."""
    w = _word(ws, at)
    if not w:
        return None
    if w in DONE and not (w in ("taught", "shown", "covered", "set") and subject == "none"):
        end = at + 1
        if w in ("wrapped", "rounded") or _word(ws, end) == "up":
            end += _word(ws, end) == "up"
        if _word(ws, end) in ("teaching", "showing", "explaining"):
            return len(ws)  # "finished teaching you"
        if _word(ws, end) == "with":  # "done with the lesson", not "done with the cup"
            return _object(ws, end + 1) if _word(ws, end + 1) not in ("you",) else end + 2
        return end
    if w == "all" and _word(ws, at + 1) in ("set", "done", "finished", "over"):
        return at + 2
    if _lemma(w) in ENDING and subject in ("it", "teacher", "lesson", "none"):  # "that finishes the lesson"
        end = at + 1 + (_word(ws, at + 1) == "up")
        obj = _object(ws, end)
        if obj is not None:
            return obj
        if subject in ("lesson", "teacher") and _lemma(w) in ("end", "finish", "conclude", "wrap"):
            return end
    if _lemma(w) == "stop" and subject in ("robot", "none") and _word(ws, at + 1) in ("learning", "now", "here", "there", ""):
        return at + 2  # "you can stop now", "stop learning"
    if w == "do" and subject == "it":  # "that'll do", "that should do it"
        return at + 1 + (_word(ws, at + 1) == "it")
    if _lemma(w) == "call" and _word(ws, at + 1) == "it" and _word(ws, at + 2) in ("a", "quits"):
        return len(ws) if ws[at + 2:] in (["a", "day"], ["quits"], ["a", "wrap"], ["a", "night"]) else None
    if w in ("nothing", "no") and _word(ws, at + 1) in ("more", "else", "further", "other", "left"):
        return len(ws)  # "nothing else to show you", "no more steps"
    if w in ("nothing",) and subject == "teacher":
        return len(ws) if _word(ws, at + 1) in ("to", "left", "more", "else") else None
    if subject == "robot" and _lemma(w) in KNOWING and w not in AUXILIARIES - {"have", "got"} | {"had"}:
        obj = _object(ws, at + 1)
        return obj if obj is not None else None
    if subject == "teacher" and _lemma(w) in SHOWING and w != _lemma(w) and _word(ws, at + 1) == "you":  # "shown you all"
        return _object(ws, at + 2)
    if copula or subject == "none":
        return None if w == "it" and not copula else _total(ws, at)  # "that's it", not "it" alone
    return None


def _object(ws: list[str], at: int) -> int | None:
    """Where the lesson or the whole of it as an object ends ("the lesson", "it", "everything", "every step",
    "how to do it"), or None."""
    w = _word(ws, at)
    if w in ("it", "that", "this", "everything", "things", "all"):
        return at + 1 + (w == "all" and _word(ws, at + 1) == "of") * 2
    if w in ("every", "each") and _word(ws, at + 1) in PARTS:
        return at + 2
    if w in ("how", "what") and _word(ws, at + 1) in ("to", "it", "you", "i", "we") and at + 2 < len(ws):
        return len(ws)
    if w in DETERMINERS and (_word(ws, at + 1) in LESSONS | PARTS or _gerund(_word(ws, at + 1))):
        return at + 2
    if w in LESSONS:  # "end of lesson"
        return at + 1
    if w in DETERMINERS and _word(ws, at + 1) in WHOLE and _word(ws, at + 2) in LESSONS | PARTS:
        return at + 3
    if w in ("all", "the") and _word(ws, at + 1) in ("the", "steps"):
        return _object(ws, at + 1) if _word(ws, at + 1) == "the" else at + 2
    return None


def _total(ws: list[str], at: int) -> int | None:
    """Where a total said of what was shown ends ("everything", "all there is to it", "the whole thing",
    "the last step", "the end of the lesson", "how you do it"), or None."""
    w = _word(ws, at)
    if w in ("everything", "all", "enough", "it"):
        end = at + 1
        if w == "all" and _word(ws, end) == "of":
            end = (_object(ws, end + 1) or end + 1)
        elif w == "all" and _word(ws, end) == "the" and _word(ws, end + 1) in PARTS:
            end += 2
        return end
    if w in ("the", "that", "this", "my", "our") and _word(ws, at + 1) in WHOLE | LAST and _word(ws, at + 2) in PARTS | LESSONS:
        return at + 3
    if w == "the" and _word(ws, at + 1) in ("lot", "works"):  # "that's the lot"
        return at + 2
    if w == "the" and _word(ws, at + 1) == "end":
        end = at + 2
        return _object(ws, end + 1) if _word(ws, end) == "of" else end
    if w == "end":  # "end of lesson", "end of the demonstration"
        return at + 1 if at + 1 == len(ws) else _object(ws, at + 2) if _word(ws, at + 1) == "of" else None
    if w == "how" and _word(ws, at + 1) in ("you", "we", "to", "one", "it", "that", "this") and at + 2 < len(ws):
        return len(ws)
    if w in ("every", "each") and _word(ws, at + 1) in PARTS:
        return at + 2
    return None


def _rest_ok(ws: list[str], end: int) -> bool:
    """The words after a closing's predicate: none, social words, or a relative or an infinitive that adds
    nothing to it ("you need to know", "there is to it", "for now", "for this one")."""
    rest = ws[end:]
    if not rest or set(rest) <= SOCIAL | {"for", "this", "one", "now", "here", "lesson", "already"}:
        return True
    return rest[0] in ("you", "i", "we", "there", "to", "that", "for", "of") and len(rest) <= 6 and not set(rest) & _NEGATIONS


def _word(ws: list[str], at: int) -> str:
    return ws[at] if 0 <= at < len(ws) else ""


ENDING_FORMS = frozenset({"finishes", "ends", "completes", "concludes", "wraps", "closes", "finished", "ended",
                          "completed", "concluded", "wrapped", "closed", "covers", "covered", "settles"})


@functools.lru_cache(maxsize=4096)
def _lemma(word: str) -> str:
    from engine.nlu import dictionary

    return dictionary.lemma(word, dictionary.VERB)


@functools.lru_cache(maxsize=4096)
def _gerund(word: str) -> bool:
    """'the clearing', 'the sorting': the action taught, named by its -ing."""
    from engine.nlu import dictionary

    return word.endswith("ing") and len(word) > 4 and dictionary.is_verb(word)


@functools.lru_cache(maxsize=4096)
def _adverb(word: str) -> bool:
    from engine.nlu import dictionary

    return word.endswith("ly") and dictionary.kinds(word) == frozenset({dictionary.ADV})
