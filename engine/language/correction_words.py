"""Corrections as people word them, read from the words when the grammar has no parse for them:
"Not the red one, the blue one.", "The cup, not the block.", "The knife instead of the cup.",
"Oops, the blue one.", "I meant to say the cup.", "Make that the plate.", "Wrong block.", "Try
the other one.", "Not that block."

A correction has an opener said before it (no, oops, sorry, wait, actually ...), a thing said
instead (a noun phrase, parsed alone by the grammar as a reply is), a thing said not to be
meant ("not X"), or both. What is said instead re-describes the last command's reference
(`corrections.corrected`); only a thing said not to be meant is the other one of its kind.
Anything else, a command among them ("No, grab the cup."), is left to the grammar. A correction
of the last action keeps its thing and says the verb instead ("I said grab it.", "Not point,
grab.", `action_instead`). A yes or a no is `yes_no`'s; the next thing of a series `series`'s.
"""

from __future__ import annotations

import re
from typing import Callable, NamedTuple

from engine.dialogue import followups
from engine.language import judgements
from engine.language.corrections import PLACE, noun_of
from schemas.terms import Constant, Predicate, Term, Variable, conj, conjuncts

# Said before a correction, changing nothing of it ("no, no, sorry, the blue one").
OPENERS = {("no",), ("nope",), ("nah",), ("oops",), ("whoops",), ("sorry",), ("wait",), ("actually",), ("oh",),
           ("hmm",), ("uh",), ("um",), ("incorrect",), ("wrong",), ("not", "quite"), ("my", "mistake"), ("my", "bad"),
           ("hold", "on"), ("oh", "no"), ("no", "wait"), ("or", "rather"), ("i", "am", "sorry"), ("correction",), ("rather",),
           ("scratch", "that"), ("well",), ("ah",), ("then",), ("err",), ("er",), ("erm",), ("instead",),
           ("let", "us"), ("hey",), ("whoa",)}
# Said before the thing meant instead where the grammar of what was meant (`judgements.meant`: "I
# meant", "I was hoping for", "I'd rather have", "it should have been", "I didn't ask for") does not reach.
INTRODUCERS = {("make", "that"), ("make", "it"), ("what", "i", "meant", "was"), ("what", "i", "wanted", "was"),
               ("i", "was", "after")}
# Verbs said before the thing meant instead, a correction only after an opener, with "instead" or
# of "the other one" ("Try the other one.", "No, use the cup."; "Take the cup." is a command).
VERB_INTRODUCERS = {("try",), ("use",), ("take",), ("go", "for"), ("choose",), ("pick",), ("get",)}
# Verbs of changing one thing for another, a correction however said: "switch to the cup", "swap
# it for the cup", "exchange the plate for the knife" (the thing after for/with is meant).
SWITCHES = {("switch", "to"), ("change", "to"), ("move", "on", "to"), ("go", "for"), ("go", "with"),
            ("swap", "to"), ("switch", "over", "to")}
SWAPS = ("swap", "exchange", "trade", "switch", "replace", "substitute")
_SWAP_TEXT = re.compile(r"\b(?:swap|exchange|trade|switch|replace|substitute|change|move on|go for|go with)\b", re.I)
# Said after it, changing nothing of it ("the blue one instead, please").
CLOSERS = {("instead",), ("please",), ("then",), ("this", "time"), ("instead", "please"), ("thanks",),
           ("thank", "you"), ("rather",), ("now",), ("i", "meant"), ("i", "mean"), ("actually",)}
# Between the thing said instead and the thing not meant: "the cup instead of the block".
INSTEAD_OF = (("instead", "of"), ("rather", "than"), (",", "and", "not"), (",", "but", "not"), ("and", "not"),
              ("but", "not"), (",", "not"), ("not",))
# Between the thing not meant and the thing said instead: "not the red one but the blue one".
BUT = ((",", "but", "rather"), (",", "but"), (",", "i", "meant"), (",", "i", "mean"), (",", "i", "said"),
       (",", "rather"), (",", "instead"), (",",), ("but", "rather"), ("but",), ("rather",), ("i", "meant"), ("i", "mean"),
       ("i", "said"), ("instead",))
COMMA_OPENERS = {("wrong",), ("incorrect",), ("then",), ("well",), ("instead",)}  # openers only before a comma


class Correction(NamedTuple):
    """The correction read: what is meant instead and what is not meant, as word lists."""

    instead: tuple[str, ...]
    not_meant: tuple[str, ...]


def read(words: list[str]) -> Correction | None:
    """The correction the words make, or None when they make none this module reads."""
    words = [w for w in words if w not in (".", "!", "?", ";", ":", "-")]
    opened = False
    while (rest := _opened(words) or _judged_first(words)) is not None:
        words, opened = rest, True
    instead = False
    while (rest := without_suffix(words, CLOSERS)) is not None and rest:
        instead = instead or words[-1] in ("instead", "rather")
        words = rest
    introduced = without_prefix(words, INTRODUCERS)
    if introduced:
        words, opened = introduced, True
    elif (said := judgements.meant(words)) is not None and not said.action and (said.back or opened):  # "I meant the cup"
        rest = _words(words)[said.length:]
        if said.polarity < 0 and rest:  # "I didn't ask for the red block": the other one of its kind
            return Correction((), rest)
        words, opened = list(rest), True
    by_verb = without_prefix(words, VERB_INTRODUCERS)
    if by_verb and (opened or instead or "other" in by_verb):
        words, opened = by_verb, True
    opened = opened or instead
    switched = without_prefix(words, SWITCHES)
    if switched:
        return Correction(_words(switched), ())
    swapped = _swapped(words)
    if swapped is not None:
        return swapped
    wrong = _wrong(_as_wrong([w for w in words if w != ","]))
    if wrong is not None:
        return Correction((), wrong)
    if words[:1] == ["not"]:
        for i in range(2, len(words)):
            for marker in BUT:
                if tuple(words[i:i + len(marker)]) == marker and words[i + len(marker):]:
                    return Correction(_words(words[i + len(marker):]), _words(words[1:i]))
        return Correction((), _words(words[1:])) if len(words) > 1 else None
    for i in range(1, len(words)):
        for marker in INSTEAD_OF:
            if tuple(words[i:i + len(marker)]) == marker and words[i + len(marker):]:
                return Correction(_words(words[:i]), _words(words[i + len(marker):]))
    return Correction(_words(words), ()) if opened and _words(words) else None


# A statement about the thing just acted on that judges it badly is a correction of it, not a
# claim to check ("That's the wrong block.", "That is the incorrect one."): the statement's parse
# sets these words aside, so the correction's reading comes first.
BAD = frozenset({"wrong", "incorrect", "mistaken"})
# "That is not the right block.", "that isn't the correct one", "that's not the one I wanted":
# the same judgement, negated.
GOOD = frozenset({"right", "correct"})
_WANTED = frozenset({"wanted", "meant", "needed", "asked", "want", "mean", "need"})


def _judges_badly(parsed, text: str) -> bool:
    """Whether a statement's parse set aside a word that judges the thing it is about badly, or
    its words deny that the thing is the right one."""
    semantics = parsed.semantics
    if not (isinstance(semantics, Predicate) and semantics.name == "STATEMENT"):
        return False
    if any(w.lower() in BAD for w in (*parsed.unknown_words, *parsed.ignored_words)):
        return True
    return "negated(" in str(semantics) and _NOT_GOOD.search(text) is not None


_NOT_GOOD = re.compile(r"\b(?:not|n't)\s+(?:the\s+)?(?:right|correct)\b", re.I)


def _as_wrong(words: list[str]) -> list[str]:
    """'that is not the right block' -> 'that is the wrong block'; 'that is not the one I wanted'
    -> 'that is the wrong one'; 'the incorrect one' -> 'the wrong one'."""
    words = ["wrong" if w in BAD else w for w in words]
    for i, w in enumerate(words):
        if w != "not":
            continue
        rest = words[i + 1:]
        the = rest[:1] == ["the"]
        body = rest[1:] if the else rest
        if body[:1] and body[0] in GOOD:
            return words[:i] + ["the", "wrong"] + body[1:]
        if body[:1] == ["one"] and len(body) > 1 and (body[1] in _WANTED or body[2:3] and body[2] in _WANTED):
            return words[:i] + ["the", "wrong", "one"]
    return words


def _swapped(words: list[str]) -> Correction | None:
    """'swap it for the cup', 'exchange the plate for the knife', 'replace it with the cup':
    the thing after for/with meant instead of the one before it."""
    if not words or words[0] not in SWAPS:
        return None
    for marker in ("for", "with"):
        if marker in words[2:]:
            at = words.index(marker, 2)
            instead, not_meant = words[at + 1:], words[1:at]
            if instead:
                return Correction(_words(instead), () if not_meant in (["it"], ["that"], ["this"]) else _words(not_meant))
    return None


def _judged_first(words: list[str]) -> list[str] | None:
    """The words after a judgement of the thing taken and its comma ("wrong thing, the cup",
    "that's the wrong one, I meant the knife"), or None."""
    if "," not in words:
        return None
    at = words.index(",")
    before, rest = words[:at], words[at + 1:]
    if not rest or not (judgements.judges_all(_without_openers(before)) or len(before) > 1 and _wrong(_as_wrong(before)) is not None
                        or _what_it_is(_without_openers(before)) and _back(rest)):
        return None
    return rest


def _what_it_is(words: list[str]) -> bool:
    """'that is a block', 'this is the red one': what the thing taken is, said before what was meant."""
    return words[:1] in (["that"], ["this"], ["it"]) and words[1:2] in (["is"], ["was"]) and len(words) > 2 and "not" not in words


def _back(words: list[str]) -> bool:
    """Whether the words open by saying what was meant of the request before ("I asked for the cup")."""
    said = judgements.meant(words)
    return said is not None and said.back and not said.action


def _without_openers(words: list[str]) -> list[str]:
    """'no that is wrong' -> 'that is wrong'."""
    while (rest := without_prefix(words, OPENERS)) is not None and rest:
        words = rest
    return words


def _opened(words: list[str]) -> list[str] | None:
    """The words after an opener and its comma, or None (an opener that is also a description,
    'wrong', counts only before a comma: "Wrong, the cup." but "Wrong cup."); a retry said before
    the thing to retry with opens one too ("try again with the other block")."""
    if (retry := judgements.retry_opening(words)) > 0:
        return words[retry:]
    for n in (3, 2, 1):
        if tuple(words[:n]) in OPENERS and words[n:] and (words[n] == "," or tuple(words[:n]) not in COMMA_OPENERS):
            rest = words[n:]
            return rest[1:] if rest[:1] == [","] else rest
    return None


def _words(words) -> tuple[str, ...]:
    """A span's words without commas; 'the other' as 'the other one'."""
    out = tuple(w for w in words if w != ",")
    return out + ("one",) if out[-1:] == ("other",) else out


def _wrong(words: list[str]) -> tuple[str, ...] | None:
    """'The wrong block', 'that is the wrong one', 'wrong cup': the words of the thing not meant
    (the kind, with 'that'), or None."""
    if "wrong" not in words:
        return None
    i = words.index("wrong")
    head = words[:i]
    if head and head[-1] in ("the", "a"):
        head = head[:-1]
    if head not in ([], ["that", "is"], ["this", "is"], ["it", "is"], ["you", "took"], ["you", "have"],
                    ["you", "got"], ["you", "grabbed"], ["you", "picked"], ["you", "have", "got"], ["that", "was"]):
        return None
    kind = words[i + 1:]
    return ("that", *kind) if len(kind) <= 2 else None


def without_prefix(words: list[str], phrases: set) -> list[str] | None:
    for n in (4, 3, 2, 1):
        if tuple(words[:n]) in phrases:
            return words[n:]
    return None


def without_suffix(words: list[str], phrases: set) -> list[str] | None:
    for n in (2, 1):
        if len(words) > n and tuple(words[-n:]) in phrases:
            return words[:-n - 1] if words[-n - 1] == "," else words[:-n]
    return None




def as_reply(said: Correction, speaker: str, description: Callable[[str], list[Term] | None]) -> Term | None:
    """REPLY(speaker,self,correction(X) ∧ ...): what is meant instead, else the other one of the
    kind not meant. `description(text)`: the conjuncts of a noun phrase as the grammar parses it
    alone ([X, blue(X), definite(X)]), or None when it is no noun phrase."""
    if said.instead:
        parts = description(" ".join(said.instead))
        if parts is None:
            return None
        x, *props = parts
        if isinstance(x, Predicate):  # "No, next to the knife.": a place, which re-targets the last placement
            return _reply(speaker, parts)
        return _reply(speaker, [Predicate("correction", (x,)), *props])
    words = said.not_meant
    if words[:1] in (("that",), ("this",)):
        words = ("the", *words[1:])
    if words in ((), ("the",), ("the", "one")):
        kind = None
    else:
        parts = description(" ".join(words))
        if parts is None:
            return None
        kind = next((k for p in parts[1:] if isinstance(p, Predicate) and p.arity == 1 and (k := noun_of(p.name))), None)
    x = Variable("X")
    return _reply(speaker, [Predicate("correction", (x,)), *([Predicate(kind, (x,))] if kind else []),
                            Predicate("other", (x,)), Predicate("definite", (x,))])


def _reply(speaker: str, parts: list[Term]) -> Predicate:
    return Predicate("REPLY", (Constant(speaker), Constant("self"), conj(parts)))


def noun_phrase(nlu, speaker: str, robot_name: str, agents) -> Callable[[str], list[Term] | None]:
    """`as_reply`'s `description`, by the grammar: a text that parses alone as a reply naming a thing."""

    def parts(text: str) -> list[Term] | None:
        parsed = nlu.parse(text, speaker, robot_name, agents)
        if not parsed.ok or parsed.unknown_words or not (isinstance(parsed.semantics, Predicate)
                                                         and parsed.semantics.name == "REPLY"):
            return None
        found = conjuncts(parsed.semantics.args[2])
        if isinstance(found[0], Predicate) and found[0].name == PLACE and found[0].arity == 2:
            return found  # a place said alone: "next to the knife"
        if not isinstance(found[0], Variable) or any(isinstance(p, Predicate) and p.name == "correction" for p in found):
            return None
        return found

    return parts


def said_words(text: str, robot_name: str) -> list[str]:
    """The words as said, with their commas and fillers out: a noun phrase said again is kept
    (the parser keeps the last version, but "not the red block, the blue block" says both)."""
    from engine.nlu import lexicon, utterances  # the parser's data, for deciding only

    fillers = set(lexicon.load().settings.fillers) | {robot_name.lower()}
    return [w for w in utterances.words(text, lexicon.load(), disfluent=True) if w not in fillers]


_RETRY_TEXT = re.compile(r"\b(?:again|more|redo)\b", re.I)
_SAID_BY_ME = re.compile(r"\bI\s+(?:said|meant|mean|asked|wanted|should|told|did|was|had|would|intended)\b", re.I)


def reread(nlu, parsed, text: str, speaker: str, robot_name: str, agents):
    """The parse of a correction the grammar did not take as one ("Not the red one, the blue
    one."; "Oops, the blue one." parses as a description alone, "Try the other one." as a verb
    it lacks), or None: a parse that is a command of a known verb, a question, a statement or a
    correction already is left as it is."""
    semantics = parsed.semantics
    alone = isinstance(semantics, Predicate) and semantics.name == "REPLY" and isinstance(
        conjuncts(semantics.args[2])[0], Variable)
    judged = parsed.ok and _judges_badly(parsed, text)  # "That's the wrong block.": no claim that it is a block
    said_by_me = parsed.ok and (_SAID_BY_ME.search(text) is not None  # "I asked for the cup, not the block."
                                or _SWAP_TEXT.search(text) is not None)  # "Go for the knife.", "Switch to the cup."
    retried = parsed.ok and _RETRY_TEXT.search(text) is not None and judgements.retry_opening(
        _without_openers([w for w in said_words(text, robot_name) if w != ","])) > 0  # "no, try again with the cup"
    if parsed.ok and not alone and not parsed.inferred_verbs and not judged and not said_by_me and not retried:
        return None  # "Wrong block.": no verb to learn
    words = said_words(text, robot_name)
    if alone and words[:1] and words[0] in followups.CORRECTION_MARKERS:  # "Actually, the cup.": a follow-up
        return None
    said = read(words)
    if said is None:
        return None
    reply = as_reply(said, speaker, noun_phrase(nlu, speaker, robot_name, agents))
    if reply is None:
        return None
    import msgspec

    return msgspec.structs.replace(parsed, ok=True, semantics=reply, parts=[], error="", unknown_words=[],
                                   ignored_words=[], understood="")


# A correction of the last action, its thing kept, as people say it: an opener or a judgement
# ("wrong action"), what they said or meant ("I said", "I meant", "I asked you to", "you should
# have" + its participle), then the verb phrase meant, with the one not meant said beside it or
# not ("grab it, not point at it", "not point, grab", "instead of pointing at it, grab it"). A verb
# said alone acts on what the last command did ("Grab, not point.": grab it).
# Beside the grammar of what was meant (`judgements.meant`: "I said", "I wanted you to", "you were
# supposed to"), the openings it does not read.
ACTION_INTRODUCERS = {("what", "i", "said", "was"), ("rather",), ("i", "said", "you", "should"),
                      ("i", "meant", "you", "should")}
PERFECT_INTRODUCERS = {("you", "should", "have"), ("you", "should", "have", "just"), ("you", "were", "to", "have"),
                       ("you", "ought", "to", "have")}
_ACTION_CORRECTION = re.compile(r"\b(?:not|instead|rather|said|meant|mean|should|supposed|wrong|asked|told)\b", re.I)


def action_instead(nlu, parsed, text: str, speaker: str, robot_name: str, agents):
    """The parse of the command a correction of the last action says instead ("I said grab it.",
    "Not point, grab.", "You should have grabbed it."), or None: a command the grammar took as
    one already, or words that say no command instead."""
    if _ACTION_CORRECTION.search(text) is None:
        return None  # most utterances
    if parsed.ok and not parsed.inferred_verbs and not parsed.unknown_words and _instructs(parsed.semantics):
        return None  # "No, grab it.": the grammar's own
    words = [w for w in said_words(text, robot_name) if w not in (".", "!", "?", ";", ":", "-")]
    changed = False
    while (rest := _opened(words) or _judged_first(words)) is not None:
        words, changed = rest, True
    perfect = without_prefix(words, PERFECT_INTRODUCERS)
    if perfect:
        from engine.nlu import dictionary

        words, changed = [dictionary.lemma(perfect[0], dictionary.VERB)] + perfect[1:], True
    introduced = without_prefix(words, ACTION_INTRODUCERS)
    said = None if introduced else judgements.meant(words)
    if said is not None and said.polarity > 0:  # "I wanted you to grab it", "you were supposed to grab it"
        introduced = [w for w in words if w != ","][said.length:]
    if introduced:
        words, changed = introduced, True
    meant = _meant_of_contrast(words)
    if meant is not None:
        words, changed = meant, True
    words = [w for w in words if w != ","]
    from engine.nlu.lexicon import load  # the parser's data, for deciding only

    if not changed or not words or words[0] not in load().verb_words:  # "that is not the spoon": no command
        return None
    for said in ((words + ["it"], words) if len(words) <= 2 else (words,)):  # "grab, not point": grab it
        found = nlu.parse(" ".join(said), speaker, robot_name, agents)
        if found.ok and not found.inferred_verbs and not found.unknown_words and _instructs(found.semantics):
            return found
    return None


def _meant_of_contrast(words: list[str]) -> list[str] | None:
    """'grab it, not point at it' / 'not point, grab' / 'instead of pointing at it, grab it' /
    'grab it instead of pointing': the words of the part meant, or None."""
    for opener in (("instead", "of"), ("rather", "than"), ("not",)):
        if tuple(words[:len(opener)]) == opener and "," in words:
            rest = words[words.index(",") + 1:]
            return rest or None
    for marker in ((",", "not"), ("not",), ("instead", "of"), ("rather", "than"), (",", "instead", "of")):
        for i in range(1, len(words)):
            if tuple(words[i:i + len(marker)]) == marker and words[i + len(marker):]:
                return words[:i]
    return None


def _instructs(semantics) -> bool:
    return isinstance(semantics, Predicate) and semantics.name == "INSTRUCT" and semantics.arity == 3
