"""A judgement of what the robot just did, read as a grammar of evaluation (docs/language/dialogue.md,
section 8): any sentence whose meaning is that the last deed was bad, in any tense, person and wording
the parts allow ("that block is no good", "this isn't the block I was hoping for", "you misunderstood
me", "you didn't do what I asked", "that was never the one I wanted", "you've lifted the wrong block").

    Judgement -> Subject? (Aux | Neg | Adv)* Predicate Tail*
    Subject   -> you | that | this | it | (that | this | the) Noun | what you (just)? did
    Predicate -> Evaluative Noun? Relative?                 "wrong", "no good", "incorrect choice"
               | Det (Adv | Evaluative)* Noun Relative?     "the wrong block", "a bad move", "the one I wanted", "an error"
               | it | that | this                           after a copula: "that's not it"
               | (what | where | how) Relative              "what I told you to do", "where I wanted it"
               | Verb Object? Particle? Evaluative?         "misunderstood me", "messed that one up", "got it wrong",
                                                            "lifted the wrong block", "did what I asked"
    Relative  -> (that | which)? (I | we) (Aux | Neg | Adv)* Want Particle* (you? to Verb Object?)?
    Tail      -> at all | there | again | this time | ... (words that judge nothing)

The meaning is composed, not listed: an evaluative word has a polarity (wrong -, right +), so has a noun
of error (mistake -), a verb of erring (misunderstand -); what the speaker wanted ("the one I wanted",
"what I asked", "it" after a copula) is +; each negation turns the polarity ("not", "never", "no good",
and a negation inside the relative: "the one I didn't want"). A clause whose polarity comes out - judges
the last deed bad. Whom it judges: a thing when its predicate is a thing's noun or an evaluative said of
"that"/"this"/"it" (the robot then takes the other one of the kind, `complaints`); the robot when it
is a verb of the robot's, an error, or what the speaker wanted done (the robot asks what instead).
"""

from __future__ import annotations

import functools
from typing import NamedTuple

NEGATIONS = frozenset({"not", "never", "no", "nothing", "hardly"})
AUXILIARIES = frozenset({"is", "was", "are", "were", "be", "been", "being", "am", "has", "have", "had", "do", "does",
                         "did", "will", "would", "should", "could", "can", "may", "might", "must", "shall", "gonna"})
# Degree and stance words, which change no polarity ("definitely not", "totally wrong", "just not it").
DEGREE = frozenset({"just", "so", "quite", "all", "even", "still", "really", "exactly", "very", "too", "kind", "sort",
                    "pretty", "rather", "simply", "again", "actually", "now", "then", "also", "clearly", "ever"})
BAD = frozenset({"wrong", "incorrect", "bad", "mistaken", "false", "poor", "terrible", "awful", "horrible", "faulty",
                 "useless", "unacceptable", "inaccurate", "improper", "erroneous", "lousy", "rubbish", "off", "silly",
                 "stupid", "dumb", "crap", "crappy", "worse", "worst", "unwanted", "broken", "weird", "strange", "badly",
                 "wrongly", "incorrectly", "poorly", "terribly", "awfully", "horribly"})
GOOD = frozenset({"right", "correct", "good", "fine", "ok", "okay", "proper", "accurate", "intended", "desired",
                  "requested", "expected", "acceptable", "great", "perfect", "appropriate", "better", "best",
                  "needed", "asked", "wanted", "same", "well", "correctly", "properly", "rightly"})
ERRORS = frozenset({"mistake", "error", "blunder", "failure", "mess", "fault", "slip", "screwup", "fail", "goof",
                    "misunderstanding", "disaster", "fiasco", "miss", "oversight"})
# Lemmas of verbs of erring, said of the robot ("you misunderstood", "you messed it up", "you mixed them up").
ERRING = frozenset({"misunderstand", "misread", "mishear", "misinterpret", "mess", "screw", "fuck", "botch", "bungle",
                    "blow", "goof", "err", "fail", "confuse", "mix", "miss", "muddle", "foul", "ruin", "spoil", "mistake",
                    "misjudge", "bugger", "cock", "stuff"})
# Lemmas of verbs of wanting and asking: what the speaker wanted is what was meant.
WANTING = frozenset({"want", "mean", "ask", "say", "tell", "need", "hope", "expect", "intend", "request", "like",
                     "prefer", "wish", "order", "instruct", "specify", "choose", "pick", "have", "look", "think",
                     "point", "refer", "talk", "describe", "name", "indicate", "select", "plan", "aim", "hint",
                     "show", "suggest", "command", "demand", "seek", "envision", "imagine", "picture"})
# Verbs that link a subject to how it seems, as the copula does ("that doesn't look right").
SEEMING = frozenset({"look", "looks", "looked", "seem", "seems", "seemed", "appear", "appears", "appeared", "feel",
                     "feels", "felt", "sound", "sounds", "sounded", "like"})
PARTICLES = frozenset({"for", "of", "at", "to", "about", "in", "mind", "up", "out", "on"})
# Nouns of a thing judged (beside the lexicon's kinds): "the wrong one", "an incorrect choice".
THINGS = frozenset({"one", "thing", "object", "item", "choice", "pick", "selection", "piece", "stuff", "ones", "things"})
# Nouns of a place or a deed judged: the robot erred, and is asked what instead.
DEEDS = frozenset({"move", "action", "step", "motion", "movement", "turn", "idea", "way", "place", "spot", "position",
                   "location", "side", "direction", "area", "corner", "job", "work", "answer", "guess",
                   "attempt", "call", "decision", "option", "result", "outcome", "task"})
DETERMINERS = frozenset({"the", "a", "an", "that", "this", "my", "your", "what", "which", "any", "those", "these"})
PRONOUNS = frozenset({"it", "that", "this", "them", "those", "these", "me", "everything", "things", "one"})
TAILS = frozenset({"there", "again", "here", "now", "then", "today", "anymore", "either", "though", "buddy", "mate",
                   "pal", "dude", "man", "sir", "friend", "please", "lol", "haha", "honestly", "totally", "completely",
                   "entirely", "at", "this", "time", "whatsoever", "mind", "you", "know"})
AGENTS = frozenset({"robot", "machine", "bot", "simon", "computer", "arm", "idiot", "fool", "donkey", "moron"})
VOCATIVES = frozenset({"buddy", "mate", "pal", "dude", "man", "sir", "friend", "robot", "simon", "bro", "please"})
RELATIVE_MARKERS = frozenset({"that", "which", "who"})
DESIRERS = frozenset({"i", "we"})


class Judgement(NamedTuple):
    """A judgement read: the words it took, whom it judges ('thing' or 'robot'), the kind named ("wrong block")."""

    length: int
    judged: str
    kind: tuple[str, ...] = ()


class _Predicate(NamedTuple):
    end: int
    polarity: int  # -1 bad, +1 good (what was wanted)
    judged: str
    kind: tuple[str, ...] = ()


def read(words: list[str]) -> Judgement | None:
    """The judgement the words open with, the longest reading first, or None when they open with none
    (most utterances). `words`: said words, lower case, contractions spelled out ("is not")."""
    ws = _possessives_as_copula(words)
    if len(ws) != len(words):  # "that one's no good": the judgement's words are counted in the words said
        found = read(ws)
        if found is None:
            return None
        return found._replace(length=max(1, found.length - (len(ws) - len(words))))
    subject, at = _subject(ws)
    negations, at, copula = _modifiers(ws, at)
    predicate = _predicate(ws, at, subject, copula)
    if predicate is None:
        return None
    if predicate.polarity * (-1) ** negations > 0:
        return None
    end = _tail(ws, predicate.end)
    judged = predicate.judged
    if judged == "thing" and subject[0] in ("you", "deed") and not predicate.kind and _is_adjective_predicate(ws, at):
        judged = "robot"  # "you are wrong", "your action is incorrect": the robot erred
    kind = predicate.kind or subject[1]
    return Judgement(end, judged, kind)


def judges_all(words: list[str]) -> bool:
    """Whether the words are a judgement and nothing else ("that's the wrong one", "not what I meant")."""
    found = read([w for w in words if w != ","])
    return found is not None and found.length == len([w for w in words if w != ","])


def _possessives_as_copula(words: list[str]) -> list[str]:
    """"one's", "lesson's" before a word that is no noun: the noun and "is" ("that one's no good")."""
    out = []
    for i, w in enumerate(words):
        if w.endswith("'s") and len(w) > 2 and (i + 1 == len(words) or not _is_noun(words[i + 1])):
            out += [w[:-2], "is"]
        else:
            out.append(w)
    return out


def _subject(ws: list[str]) -> tuple[tuple[str, tuple[str, ...]], int]:
    """(the subject: 'you', 'that' or 'none', with the kind it names), and where it ends."""
    first = ws[:1]
    if first == ["you"]:
        return ("you", ()), 1
    if first == ["what"] and ws[1:2] == ["you"]:  # "what you did was wrong"
        at = 2
        while ws[at:at + 1] and ws[at] in DEGREE | AUXILIARIES:
            at += 1
        if ws[at:at + 1] and _lemma(ws[at]) in ("do", "make", "pick", "take", "grab", "choose"):
            return ("you", ()), at + 1
        return ("none", ()), 0
    if first and first[0] in ("your", "my", "the", "that", "this") and _word(ws, 1) in DEEDS:  # "your action is incorrect"
        return ("deed", ()), 2
    if first and first[0] in ("that", "this", "it", "which", "the", "those", "these"):
        noun = ws[1:2]
        if noun and first[0] != "it" and (noun[0] in THINGS or _is_kind(noun[0])):
            at = 2
            if ws[at:at + 1] == ["you"] and ws[at + 1:at + 2] and _is_verb(ws[at + 1]):  # "the block you took"
                at += 2
            return ("that", _kind(noun[0])), at
        if first[0] != "the" and ws[1:2] and (ws[1] in AUXILIARIES or ws[1] in NEGATIONS or ws[1] in DEGREE):
            return ("that", ()), 1
        if first[0] in ("that", "this", "it") and len(ws) > 1 and ws[1] in ("one",):
            return ("that", ()), 2
    return ("none", ()), 0


def _modifiers(ws: list[str], at: int) -> tuple[int, int, bool]:
    """(negations said, where the predicate begins, whether a copula was said) after the subject."""
    negations, copula = 0, False
    while at < len(ws):
        w = ws[at]
        if w in NEGATIONS and not (w == "no" and ws[at + 1:at + 2] and _is_noun(ws[at + 1]) and ws[at + 1] not in GOOD):
            negations += 1
        elif w in AUXILIARIES or w in SEEMING and _word(ws, at + 1) not in DETERMINERS:
            copula = copula or w in ("is", "was", "are", "were", "be", "been", "am") or w in SEEMING
        elif not (w in DEGREE or _is_adverb(w)):
            break
        at += 1
    return negations, at, copula


def _predicate(ws: list[str], at: int, subject, copula: bool) -> _Predicate | None:
    if at >= len(ws):
        return None
    w = ws[at]
    if w in BAD or w in GOOD and w not in ("asked", "wanted", "needed", "same"):  # "wrong", "not right", "incorrect choice"
        polarity = -1 if w in BAD else 1
        end, kind = at + 1, ()
        judged = "thing"
        if _word(ws, end) in DEEDS:  # "wrong spot", "bad move"
            judged, end = "robot", end + 1
        elif _word(ws, end) in THINGS or _is_kind(_word(ws, end)):
            kind, end = _kind(ws[end]), end + 1
        relative = _relative(ws, end)
        if relative is not None:
            end = relative[0]
        return _Predicate(end, polarity, "robot" if _word(ws, end) == "to" else judged, kind)
    if w in ERRORS:  # "mistake!", "error"
        return _Predicate(at + 1, -1, "robot")
    if w in ("that", "this", "those", "these") and not copula and subject[0] == "none" and at > 0:
        noun = _word(ws, at + 1)  # "not this block", "not that one": not the one meant
        if noun in THINGS or _is_kind(noun):
            return _Predicate(at + 2, 1, "thing", _kind(noun))
        return _Predicate(at + 1, 1, "thing")
    if w in DETERMINERS and w not in ("what", "which") or w in ("no",):
        return _noun_phrase(ws, at)
    if w in ("it", "that", "this") and copula:  # "that's not it"
        end = at + 1
        relative = _relative(ws, end)
        if relative is not None:  # "that's not it i wanted": what was meant still
            end = relative[0] if relative[1] > 0 else end
        return _Predicate(end, 1, "thing")
    if w in ("what", "where", "how", "whatever") and ws[at + 1:at + 2] != ["you"]:
        relative = _relative(ws, at + 1)
        if relative is None:
            return None
        return _Predicate(relative[0], relative[1], "robot")
    if w in ("what",) and ws[at + 1:at + 2] == ["you"]:  # "not what you were told"
        end = at + 2
        while ws[end:end + 1] and ws[end] in AUXILIARIES | DEGREE:
            end += 1
        if ws[end:end + 1] and _lemma(ws[end]) in WANTING:
            return _Predicate(_particles(ws, end + 1), 1, "robot")
        return None
    if subject[0] in ("you", "none") and _is_verb(w):
        return _verb_phrase(ws, at)
    return None


def _noun_phrase(ws: list[str], at: int) -> _Predicate | None:
    """'the wrong block', 'a bad move', 'the one I wanted', 'no good', 'an error': its polarity and whom it judges."""
    end, polarity, noun, negated = at + 1, 0, "", ws[at] == "no"
    while end < len(ws):
        w = ws[end]
        if w in BAD:
            polarity = -1
        elif w in GOOD:
            polarity = polarity or 1
        elif w in ERRORS:
            return _Predicate(end + 1, -1, "robot")
        elif w in THINGS or _is_kind(w) or w in DEEDS:
            noun = w
            end += 1
            break
        elif not (w in DEGREE or _is_adverb(w) or w in ("other", "big", "huge", "total", "complete", "real")
                  or _is_colour(w)):
            break
        end += 1
    if negated:  # "no good": the negation is the determiner's
        polarity = -polarity
        if not noun:
            return _Predicate(end, polarity, "thing") if polarity else None
    relative = _relative(ws, end) if noun else None
    if relative is not None:
        end, polarity = relative[0], polarity or relative[1]
    elif noun in ("one", "ones") and not polarity and ws[at] in ("the",):  # "that isn't the one"
        polarity = 1
    if not noun or not polarity:
        return None
    judged = "robot" if noun in DEEDS else "thing"
    return _Predicate(end, polarity, judged, _kind(noun))


def _verb_phrase(ws: list[str], at: int) -> _Predicate | None:
    """'misunderstood me', 'messed that one up', 'got it wrong', 'lifted the wrong block', 'did what I asked'."""
    verb = _lemma(ws[at])
    end = at + 1
    if verb in ERRING:
        while end < len(ws) and (ws[end] in PRONOUNS or ws[end] in ("up", "out", "the", "all", "whole", "thing", "task",
                                                                     "two", "both", "order", "my", "words")
                                 or _is_kind(ws[end])):
            end += 1
        return _Predicate(end, -1, "robot")
    if ws[end:end + 1] and ws[end] in PRONOUNS:  # "got it wrong", "did that right"
        at_object = end + 1 + (ws[end + 1:end + 2] == ["one"])
        if ws[at_object:at_object + 1] and (ws[at_object] in BAD or ws[at_object] in GOOD):
            return _Predicate(at_object + 1, -1 if ws[at_object] in BAD else 1, "robot")
        return None
    if ws[end:end + 1] and (ws[end] in BAD or ws[end] in GOOD) and ws[end] not in ("asked", "wanted", "needed", "same"):
        return _Predicate(end + 1, -1 if ws[end] in BAD else 1, "robot")  # "you did wrong"
    if ws[end:end + 1] == ["what"]:  # "you didn't do what I asked"
        relative = _relative(ws, end + 1)
        return None if relative is None else _Predicate(relative[0], relative[1], "robot")
    end += _word(ws, end) in ("at", "to", "up", "on", "for", "out", "in") and _word(ws, end + 1) in DETERMINERS
    if ws[end:end + 1] and (ws[end] in DETERMINERS or ws[end] == "no"):  # "you took the wrong block", "a mistake"
        found = _noun_phrase(ws, end)
        if found is not None and found.judged == "thing" and not found.kind:
            return found._replace(judged="robot")  # "you grabbed the wrong one": it erred, in what it does not say
        return found
    return None


def _relative(ws: list[str], at: int) -> tuple[int, int] | None:
    """(where a relative of wanting ends, its polarity: + what was wanted, - what was not), or None:
    "(that) I wanted", "I was hoping for", "I told you to do", "we had in mind", "I did not ask for"."""
    at += _word(ws, at) in RELATIVE_MARKERS
    if not (ws[at:at + 1] and ws[at] in DESIRERS):
        return None
    at += 1
    negations = 0
    while ws[at:at + 1] and (ws[at] in AUXILIARIES or ws[at] in DEGREE or ws[at] in ("not", "never") or _is_adverb(ws[at])) \
            and not _having(ws, at):
        negations += ws[at] in ("not", "never")
        at += 1
    if not (ws[at:at + 1] and _lemma(ws[at]) in WANTING):
        return None
    return _particles(ws, at + 1), (-1) ** negations


def _particles(ws: list[str], at: int) -> int:
    """Where the words after a verb of wanting end: its particles, a 'you', and 'to' with a verb and its object."""
    while _word(ws, at) in PARTICLES - {"to"} and not (ws[at] == "at" and _word(ws, at + 1) == "all"):
        at += 1
    at += ws[at:at + 1] == ["you"] and ws[at + 1:at + 2] in (["to"], ["for"])
    at += ws[at:at + 1] == ["for"]
    if _word(ws, at) == "to" and (_word(ws, at + 1) in ("do", "have", "be", "get") or _is_verb(_word(ws, at + 1))):
        at += 2
        at += _word(ws, at) in PRONOUNS
    elif ws[at:at + 1] and ws[at] in ("it", "that", "this", "them"):  # "where I wanted it"
        at += 1
    return at


def _word(ws: list[str], at: int) -> str:
    return ws[at] if at < len(ws) else ""


def _tail(ws: list[str], at: int) -> int:
    """Past the words after a judgement that judge nothing ("at all", "there", "this time", ", buddy")."""
    if _word(ws, at) == "," and at + 2 == len(ws) and ws[at + 1] in VOCATIVES:
        return len(ws)
    while ws[at:at + 1] and (ws[at] in TAILS or _is_adverb(ws[at])):
        if ws[at] == "at" and ws[at + 1:at + 2] != ["all"]:
            break
        if ws[at] in ("you", "this", "mind", "know", "time") and not _tail_phrase(ws, at):
            break
        at += 2 if ws[at] in ("at", "you", "this") else 1
    return at


def _tail_phrase(ws: list[str], at: int) -> bool:
    return tuple(ws[at:at + 2]) in (("you", "know"), ("this", "time"), ("at", "all"))


def _is_adjective_predicate(ws: list[str], at: int) -> bool:
    return at < len(ws) and (ws[at] in BAD or ws[at] in GOOD)


def _kind(noun: str) -> tuple[str, ...]:
    return (noun,) if noun not in THINGS and noun not in DEEDS and _is_kind(noun) else ()


@functools.lru_cache(maxsize=4096)
def _is_kind(word: str) -> bool:
    """A kind of thing the lexicon knows ("block", "cup")."""
    from engine.nlu import lexicon  # the parser's data, for deciding only

    return word not in DEEDS | ERRORS | AGENTS and lexicon.load().word_kind(word) == "noun"


@functools.lru_cache(maxsize=4096)
def _is_colour(word: str) -> bool:
    from engine.nlu import lexicon

    return word in lexicon.load().colours


@functools.lru_cache(maxsize=4096)
def _is_noun(word: str) -> bool:
    from engine.nlu import dictionary

    return word in THINGS or _is_kind(word) or dictionary.kinds(word) == frozenset({dictionary.NOUN})


@functools.lru_cache(maxsize=4096)
def _is_verb(word: str) -> bool:
    from engine.nlu import dictionary

    return word not in NEGATIONS and word not in AUXILIARIES and dictionary.is_verb(word)


@functools.lru_cache(maxsize=4096)
def _is_adverb(word: str) -> bool:
    """An adverb of degree or manner ("definitely", "totally"): a word ending in -ly that is an adverb only."""
    from engine.nlu import dictionary

    return word.endswith("ly") and dictionary.kinds(word) == frozenset({dictionary.ADV})


@functools.lru_cache(maxsize=4096)
def _lemma(word: str) -> str:
    from engine.nlu import dictionary

    return dictionary.lemma(word, dictionary.VERB)


class Meant(NamedTuple):
    """What the words open with that says what the speaker meant: its length, and whether what follows
    is meant (+1: "I wanted", "it should have been") or not meant (-1: "I didn't ask for"); `action`:
    a verb phrase follows ("I wanted you to", "you were supposed to")."""

    length: int
    polarity: int
    action: bool = False
    back: bool = True  # said of the request before ("I meant", "I wanted", "it should have been"), not a new one ("I'd like")


OBLIGED = frozenset({"supposed", "meant", "expected", "required", "asked", "told", "needed", "had", "ought", "have",
                     "need"})
_BE = frozenset({"be", "been", "is", "was"})


def meant(words: list[str]) -> Meant | None:
    """The opening of the thing or the deed meant, read by its parts, or None:
        (I | we) (Aux | Neg | Adv)* Want Particle* (you)? (to)?   "I'd rather have", "I was hoping for", "I wanted you to"
        (it | that | this) Aux* (be | been)                     "it should have been", "that was supposed to be"
        you Aux* Obliged to                                     "you were supposed to", "you had to", "you should have"
    """
    ws = [w for w in words if w != ","]
    first = _word(ws, 0)
    if first in DESIRERS:
        at, negations = 1, 0
        while (_word(ws, at) in AUXILIARIES | DEGREE | {"not", "never"} or _is_adverb(_word(ws, at))) \
                and not _having(ws, at):
            negations += ws[at] in ("not", "never")
            at += 1
        if not (_word(ws, at) and _lemma(ws[at]) in WANTING) or at + 1 >= len(ws):
            return None
        back = _said_back(ws, at)
        at += 1
        while _word(ws, at) in PARTICLES - {"to"}:
            at += 1
        told = _word(ws, at) == "you"
        at += told
        said = 0 if told else _to_say(ws, at)
        if said:  # "I meant to say the cup"
            return Meant(at + said, (-1) ** negations, False, back)
        action = _word(ws, at) == "to" and (told or _is_verb(_word(ws, at + 1)) or _word(ws, at + 1) in ("do", "have", "get"))
        return Meant(at + action, (-1) ** negations, action, back)
    if first in ("it", "that", "this"):
        at = 1
        while _word(ws, at) in AUXILIARIES | DEGREE | OBLIGED | {"to"}:
            at += 1
        if at > 2 and ws[at - 1] in _BE:  # "it should have been", "that was supposed to be"; not "it is" (a statement)
            return Meant(at, 1)
        return None
    if first == "you":
        at = 1
        while _word(ws, at) in AUXILIARIES | DEGREE and ws[at] not in OBLIGED:
            at += 1
        if _word(ws, at) in OBLIGED and _word(ws, at + 1) == "to":
            return Meant(at + 2, 1, True)
    return None


def _said_back(ws: list[str], at: int) -> bool:
    """Whether a verb of wanting speaks of the request before: a past form ("wanted", "was hoping"), "mean",
    or a plain "want"/"need" ("I want the cup" after the wrong one); not a wish said with a modal ("I'd like")."""
    verb = ws[at]
    if _lemma(verb) == "mean" or verb != _lemma(verb) and not verb.endswith("ing") or "was" in ws[1:at] or "were" in ws[1:at]:
        return True
    return verb in ("want", "need") and not set(ws[1:at]) & {"would", "could", "will", "should", "might"}


def _having(ws: list[str], at: int) -> bool:
    """'have' as the verb of wanting, not an auxiliary: "I'd rather have the cup", "I had in mind the plate"."""
    return ws[at] in ("have", "had", "has") and _word(ws, at + 1) in DETERMINERS | {"in", "it", "that", "this", "one"}


def _to_say(ws: list[str], at: int) -> int:
    """'to say', 'to ask for' after a verb of wanting: the thing meant follows ("I meant to say the cup")."""
    if _word(ws, at) == "to" and _word(ws, at + 1) in ("say", "ask", "write", "type"):
        return 2 + (_word(ws, at + 2) == "for")
    return 0


RETRYING = frozenset({"try", "again", "it", "that", "do", "once", "more", "one", "time", "redo", "please", "go"})


def retry_opening(words: list[str]) -> int:
    """The length of a retry said before the thing to retry with ("try again with", "once more on",
    "redo it using"), or 0."""
    at = 0
    while _word(words, at) in RETRYING:
        at += 1
    asks = set(words[:at]) & {"try", "again", "more", "redo"}
    return at + 1 if asks and _word(words, at) in ("with", "on", "using", "for") and at + 1 < len(words) else 0
